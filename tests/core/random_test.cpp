// tests/core/random_test.cpp: core/random.hpp. Known answers of SplitMix64 and xoshiro256++,
// stream independence, the polar normal deviates' moments, deterministic_log against std::log
// and against its exponent reduction by halving, and bit-exact normal sequences (checksums from
// an independent Python re-implementation).
#include "liedyn/core/random.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

namespace liedyn {
namespace random_test {
namespace {

// SplitMix64 of seed 0: the first three outputs of splitmix64.c (prng.di.unimi.it), as also
// printed by the reference C compiled outside the repository.
TEST(SplitMix64Test, SeedZeroKnownAnswers) {
  SplitMix64 sm{0};
  EXPECT_EQ(sm.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(sm.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(sm.next(), 0x06c45d188009454fULL);
}

// xoshiro256++ seeded with four SplitMix64(42) outputs: values printed by the reference
// xoshiro256plusplus.c next() and jump() (compiled outside the repository, gcc -O2).
TEST(Xoshiro256ppTest, ReferenceKnownAnswers) {
  Xoshiro256pp g(42);
  EXPECT_EQ(g(), 0xd0764d4f4476689fULL);
  EXPECT_EQ(g(), 0x519e4174576f3791ULL);
  EXPECT_EQ(g(), 0xfbe07cfb0c24ed8cULL);
  EXPECT_EQ(g(), 0xb37d9f600cd835b8ULL);
  for (int i = 0; i < 999996; ++i) static_cast<void>(g());
  EXPECT_EQ(g(), 0x20f90ad983524096ULL);  // the 1,000,001st output
}

TEST(Xoshiro256ppTest, JumpKnownAnswers) {
  Xoshiro256pp g(42);
  g.jump();
  g.jump();
  EXPECT_EQ(g(), 0xbd1a801454ff844bULL);
  EXPECT_EQ(g(), 0x5f49e6691eb48a68ULL);
  EXPECT_EQ(g(), 0x52cfe95503aa75e2ULL);
  // RandomStream(seed, 2) is that generator.
  RandomStream<double> s(42, 2);
  EXPECT_EQ(s.bits(), 0xbd1a801454ff844bULL);
}

TEST(RandomStreamTest, StreamsOfOneSeedDifferAndCopiesReplay) {
  RandomStream<double> a(7, 0);
  RandomStream<double> b(7, 1);
  RandomStream<double> c(8, 0);
  int equal_ab = 0;
  int equal_ac = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.bits();
    equal_ab += x == b.bits() ? 1 : 0;
    equal_ac += x == c.bits() ? 1 : 0;
  }
  EXPECT_EQ(equal_ab, 0);
  EXPECT_EQ(equal_ac, 0);
  RandomStream<float> d(3, 1);
  static_cast<void>(d.normal());  // leaves a spare
  RandomStream<float> e = d;
  for (int i = 0; i < 100; ++i) {
    const float x = d.normal();
    const float y = e.normal();
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << i;
  }
}

template <typename Real>
class RandomMomentsTest : public ::testing::Test {};
using Reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(RandomMomentsTest, Reals, );

// 1e6 draws: a uniform's mean 1/2 and variance 1/12; a normal's mean 0, variance 1, kurtosis 3
// and P(|x| > 2) = 0.0455. Standard errors: mean 1e-3, variance 1.4e-3, 4th moment 1e-2,
// tail 2e-4; the bounds are 4 to 5 standard errors.
TYPED_TEST(RandomMomentsTest, UniformAndNormalMoments) {
  using Real = TypeParam;
  RandomStream<Real> rng(2024, 3);
  const int n = 1000000;
  double su = 0;
  double su2 = 0;
  double umin = 1;
  double umax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = static_cast<double>(rng.uniform());
    su += u;
    su2 += u * u;
    umin = std::min(umin, u);
    umax = std::max(umax, u);
  }
  EXPECT_GE(umin, 0.0);
  EXPECT_LT(umax, 1.0);
  EXPECT_NEAR(su / n, 0.5, 1.5e-3);
  EXPECT_NEAR(su2 / n - (su / n) * (su / n), 1.0 / 12.0, 1e-3);
  double s1 = 0;
  double s2 = 0;
  double s4 = 0;
  int tail = 0;
  for (int i = 0; i < n; ++i) {
    const double x = static_cast<double>(rng.normal());
    ASSERT_TRUE(std::isfinite(x));
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    tail += std::abs(x) > 2.0 ? 1 : 0;
  }
  EXPECT_NEAR(s1 / n, 0.0, 4e-3);
  EXPECT_NEAR(s2 / n, 1.0, 6e-3);
  EXPECT_NEAR(s4 / n, 3.0, 4e-2);
  EXPECT_NEAR(static_cast<double>(tail) / n, 0.0455003, 1e-3);
}

// deterministic_log against the libm's log over (0, 1) and beyond: a few ulp.
TYPED_TEST(RandomMomentsTest, DeterministicLogMatchesStdLog) {
  using Real = TypeParam;
  RandomStream<Real> rng(5, 0);
  const Real eps = std::numeric_limits<Real>::epsilon();
  for (int i = 0; i < 100000; ++i) {
    const Real u = rng.uniform();
    const Real x = i % 2 == 0 ? u : Real(1) / (u + Real(1e-3));
    if (!(x > Real(0))) continue;
    const Real ref = std::log(x);
    const Real got = deterministic_log(x);
    EXPECT_LE(std::abs(got - ref), Real(4) * eps * std::max(std::abs(ref), Real(1)))
        << "x = " << x;
  }
  EXPECT_LE(std::abs(deterministic_log(Real(1))), Real(0));
  EXPECT_NEAR(deterministic_log(Real(2)), Real(0.69314718055994530942), Real(2) * eps);
}

// The reduction x = m 2^e, m in [sqrt(1/2), sqrt(2)), read from the exponent bits, against the
// loop that halves or doubles x until it lies there, then the same series: the same bits, over
// 10^6 normal arguments from 2^-120 to 2^60, and at the subnormals and binade edges listed after
// them (subnormals take the loop in deterministic_log too).
template <typename Real>
Real log_by_halving(Real x) {
  int e = 0;
  while (x >= Real(1.41421356237309504880)) {
    x *= Real(0.5);
    ++e;
  }
  while (x < Real(0.70710678118654752440)) {
    x *= Real(2);
    --e;
  }
  const Real z = (x - Real(1)) / (x + Real(1));
  const Real z2 = z * z;
  constexpr int n = random_detail::log_terms<Real>();
  const Real* const c = random_detail::kLogSeries<Real>.c;
  Real sum = c[n - 1];
  for (int k = n - 2; k >= 0; --k) sum = c[k] + z2 * sum;
  const Real fe = Real(e);
  const Real kLn2Hi = Real(0.693145751953125);
  const Real kLn2Lo = Real(1.42860682030941723212e-06);
  return (fe * kLn2Hi + Real(2) * z * sum) + fe * kLn2Lo;
}

TYPED_TEST(RandomMomentsTest, DeterministicLogReductionIsTheHalvingLoops) {
  using Real = TypeParam;
  RandomStream<Real> rng(9, 0);
  int differ = 0;
  for (int i = 0; i < 1000000; ++i) {
    const int k = static_cast<int>(rng.uniform() * Real(180)) - 120;
    const Real x = std::ldexp(Real(1) + rng.uniform(), k);
    const Real a = deterministic_log(x);
    const Real b = log_by_halving(x);
    differ += std::memcmp(&a, &b, sizeof a) != 0 ? 1 : 0;
  }
  EXPECT_EQ(differ, 0);
  const Real sqrt2 = Real(1.41421356237309504880);
  const Real tiny[] = {std::numeric_limits<Real>::denorm_min(),
                       std::numeric_limits<Real>::min() / Real(3),
                       std::numeric_limits<Real>::min(),
                       Real(1),
                       std::nextafter(Real(1), Real(0)),
                       sqrt2,
                       std::nextafter(sqrt2, Real(0))};
  for (const Real x : tiny) {
    const Real a = deterministic_log(x);
    const Real b = log_by_halving(x);
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << x;
  }
}

// FNV-1a over the bits of the first 1000 normal deviates of RandomStream(7, 0); the expected
// values come from an independent Python re-implementation of the same operations (Python
// floats are IEEE doubles, numpy.float32 IEEE singles, no fused multiply-add), so a mismatch
// means the bits differ from IEEE 754 round-to-nearest arithmetic on this platform.
template <typename Real, typename Bits>
std::uint64_t normal_checksum() {
  RandomStream<Real> rng(7, 0);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (int i = 0; i < 1000; ++i) {
    const Real x = rng.normal();
    Bits b;
    std::memcpy(&b, &x, sizeof b);
    h = (h ^ static_cast<std::uint64_t>(b)) * 0x100000001b3ULL;
  }
  return h;
}

TEST(RandomStreamTest, NormalBitsMatchIndependentImplementation) {
  EXPECT_EQ((normal_checksum<double, std::uint64_t>()), 0x071a0079d7e06eebULL);
  EXPECT_EQ((normal_checksum<float, std::uint32_t>()), 0x95b1056abde4673cULL);
  RandomStream<double> rng(7, 0);
  EXPECT_NEAR(rng.normal(), 1.674036445441065, 1e-15);
  EXPECT_NEAR(rng.normal(), -0.560049561941806, 1e-15);
}

}  // namespace
}  // namespace random_test
}  // namespace liedyn
