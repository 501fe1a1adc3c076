// tests/sensors/quantiser_test.cpp: sensors/quantiser.hpp. round_half_away against std::round,
// bit for bit (halves, the integral threshold, signed zeros, infinities, NaN, random values);
// the clip and the rounding of Quantiser.
#include "liedyn/sensors/quantiser.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "liedyn/core/random.hpp"

namespace liedyn {
namespace quantiser_test {
namespace {

template <typename Scalar>
class QuantiserTypedTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(QuantiserTypedTest, Scalars, );

template <typename S>
bool same_bits(const S& a, const S& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

template <typename S>
void expect_as_std_round(const S& v) {
  const S ours = round_half_away(v);
  const S std_round = std::round(v);
  if (std::isnan(std_round)) {
    EXPECT_TRUE(std::isnan(ours)) << v;
  } else {
    EXPECT_TRUE(same_bits(ours, std_round)) << v << ": " << ours << " against " << std_round;
  }
}

TYPED_TEST(QuantiserTypedTest, RoundIsStdRoundBitForBit) {
  using S = TypeParam;
  using L = std::numeric_limits<S>;
  const S big = S(1) / L::epsilon();  // 2^(p-1): from here on every value is an integer
  const S special[] = {S(0), -S(0), S(0.5), S(-0.5), S(1.5), S(-1.5), S(2.5), S(-2.5),
                       S(0.49999997), S(-0.49999997), std::nextafter(S(0.5), S(0)),
                       std::nextafter(S(-0.5), S(0)), std::nextafter(S(0.5), S(1)), S(0.3),
                       S(-0.3), L::denorm_min(), -L::denorm_min(), L::min(), big,
                       std::nextafter(big, S(0)), -std::nextafter(big, S(0)),
                       big - S(0.5), -(big - S(0.5)), big * S(2) + S(2), L::max(), -L::max(),
                       L::infinity(), -L::infinity(), L::quiet_NaN()};
  for (const S v : special) expect_as_std_round(v);
  // Every half-integer and its neighbours up to 2^12, and random values over many binades.
  for (int k = -4096; k <= 4096; ++k) {
    const S h = S(k) + S(0.5);
    expect_as_std_round(h);
    expect_as_std_round(std::nextafter(h, S(0)));
    expect_as_std_round(std::nextafter(h, L::infinity()));
  }
  RandomStream<S> rng(11, 0);
  for (int i = 0; i < 200000; ++i) {
    const S scale = std::ldexp(S(1), static_cast<int>(rng.uniform() * S(70)) - 10);
    expect_as_std_round((rng.uniform() - S(0.5)) * scale);
  }
}

TYPED_TEST(QuantiserTypedTest, ClipsAndRoundsToTheResolution) {
  using S = TypeParam;
  const S inf = std::numeric_limits<S>::infinity();
  const Quantiser<S> none;
  EXPECT_EQ(none(S(1e6)), S(1e6));
  EXPECT_EQ(none(S(-0.1234)), S(-0.1234));

  const Quantiser<S> clip(S(2), S(0));
  EXPECT_EQ(clip(S(2.5)), S(2));
  EXPECT_EQ(clip(S(-3)), S(-2));
  EXPECT_EQ(clip(S(1.25)), S(1.25));

  // lsb 0.25, range 1.1: q_max = floor(4.4) = 4, outputs in {-1, -0.75, ..., 1}.
  const Quantiser<S> q(S(1.1), S(0.25));
  EXPECT_EQ(q(S(0.3)), S(0.25));
  EXPECT_EQ(q(S(0.375)), S(0.5));   // 1.5 lsb: the half away from zero
  EXPECT_EQ(q(S(-0.375)), S(-0.5));
  EXPECT_EQ(q(S(1.09)), S(1));      // 4.36 lsb rounds to 4
  EXPECT_EQ(q(S(5)), S(1));         // clipped to q_max lsb, inside the range
  EXPECT_EQ(q(S(-5)), S(-1));
  EXPECT_TRUE(std::signbit(q(S(-0.1))));  // -0.4 lsb rounds to -0
  EXPECT_TRUE(std::isnan(q(std::numeric_limits<S>::quiet_NaN())));

  // An infinite range rounds without a clip.
  const Quantiser<S> open(inf, S(0.5));
  EXPECT_EQ(open(S(1e6) + S(0.3)), S(1e6) + S(0.5));
  EXPECT_EQ(open(-inf), -inf);
}

}  // namespace
}  // namespace quantiser_test
}  // namespace liedyn
