/// \file
/// liedyn/core/random.hpp: deterministic random numbers for sensors, turbulence and Monte Carlo:
/// the xoshiro256++ generator, SplitMix64 seeding, independent streams, uniform and normal
/// deviates in float and double. No heap, no exceptions, no function-local statics.
///
/// Generator. xoshiro256++ 1.0 [BV21]: 256 bits of state, period 2^256 - 1, output
///   r = rotl(s0 + s3, 23) + s0, then the linear engine step (the reference xoshiro256plusplus.c
///   of prng.di.unimi.it). The state is filled from a 64-bit seed by SplitMix64 [SLF14] (as the
///   reference code recommends: four successive SplitMix64 outputs), which never gives the
///   all-zero state from a single seed in practice and decorrelates nearby seeds.
/// Streams. RandomStream(seed, stream) seeds with SplitMix64(seed), then calls jump() `stream`
///   times; jump() is equivalent to 2^128 calls of next() [BV21, reference jump()], so the
///   streams of one seed never overlap (each has 2^128 numbers before it reaches the next).
///   One seed per simulated flight, one stream index per sensor and wind model.
/// Uniform. double: (r >> 11) 2^-53 in [0, 1) (53 random bits); float: (r >> 40) 2^-24.
///   Integer shift and an exact power-of-two scale: the same bits everywhere.
/// Normal. Marsaglia's polar method [MB64]: draw (u, v) uniform in (-1, 1)^2 until
///   0 < s = u^2 + v^2 < 1, then u sqrt(-2 ln(s) / s) and v sqrt(-2 ln(s) / s) are two
///   independent N(0, 1) deviates (the second is kept for the next call). Only +, -, *, /
///   and sqrt, which IEEE 754 rounds correctly, and deterministic_log() below (a fixed
///   polynomial in those operations, not the libm's log) are used, so the deviates are the same
///   bits on every IEEE 754 platform in round-to-nearest, PROVIDED the compiler does not
///   contract a*b+c into a fused multiply-add: build with -ffp-contract=off where the target
///   has FMA (AArch64, x86 with -mfma; GCC contracts by default in GNU mode). Nothing else is
///   needed: no std::log, std::sin, std::cos, std::normal_distribution (whose algorithm the C++
///   standard leaves to the library).
///
/// Sources:
///   [BV21] D. Blackman, S. Vigna, "Scrambled linear pseudorandom number generators", ACM Trans.
///          Math. Softw. 47(4), 36 (2021), arXiv:1805.01407; reference code xoshiro256plusplus.c
///          and splitmix64.c, https://prng.di.unimi.it/ (constants of next(), jump(),
///          long_jump() copied from there).
///   [SLF14] G. Steele, D. Lea, C. Flood, "Fast splittable pseudorandom number generators",
///          OOPSLA 2014 (SplitMix64 as in splitmix64.c: increment 0x9e3779b97f4a7c15, the
///          variant-13 mixing constants of D. Stafford's "Better bit mixing").
///   [MB64] G. Marsaglia, T. A. Bray, "A convenient method for generating normal variables",
///          SIAM Review 6(3), 260-264 (1964).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "liedyn/core/float_bits.hpp"

namespace liedyn {

/// SplitMix64 [SLF14]: a 64-bit counter-based generator, used to expand one seed into the
/// 256-bit state of Xoshiro256pp (splitmix64.c of prng.di.unimi.it).
struct SplitMix64 {
  std::uint64_t state = 0;  ///< the counter (the seed at start)

  /// The next 64-bit output.
  constexpr std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
};

/// xoshiro256++ 1.0 [BV21]: a fast 64-bit generator with 256 bits of state (period 2^256 - 1),
/// satisfying UniformRandomBitGenerator. Seeded from one 64-bit value through SplitMix64.
class Xoshiro256pp {
 public:
  using result_type = std::uint64_t;  ///< the output type (64 bits)

  /// The generator of seed 0.
  constexpr Xoshiro256pp() noexcept : Xoshiro256pp(0) {}
  /// State = four successive SplitMix64 outputs started at `seed` (the seeding the reference
  /// code recommends).
  explicit constexpr Xoshiro256pp(std::uint64_t seed) noexcept : s_{} {
    SplitMix64 sm{seed};
    for (auto& w : s_) w = sm.next();
  }
  /// The smallest output, 0.
  static constexpr result_type min() noexcept { return 0; }
  /// The largest output, 2^64 - 1.
  static constexpr result_type max() noexcept { return std::numeric_limits<result_type>::max(); }

  /// The next output (the reference next() of xoshiro256plusplus.c).
  constexpr result_type operator()() noexcept {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Advances the state as 2^128 calls of operator() would (the reference jump()).
  constexpr void jump() noexcept {
    constexpr std::uint64_t kJump[4] = {0x180ec6d33cfd0abaULL, 0xd5a61266f0c9392cULL,
                                        0xa9582618e03fc9aaULL, 0x39abdc4529b1661cULL};
    apply_jump(kJump);
  }
  /// Advances the state as 2^192 calls of operator() would (the reference long_jump()).
  constexpr void long_jump() noexcept {
    constexpr std::uint64_t kLongJump[4] = {0x76e15d3efefdcbbfULL, 0xc5004e441c522fb3ULL,
                                            0x77710069854ee241ULL, 0x39109bb02acbe635ULL};
    apply_jump(kLongJump);
  }
  /// The state words s0..s3 (for tests and checkpoints).
  constexpr std::uint64_t state(int i) const noexcept { return s_[i & 3]; }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept {
    return (x << k) | (x >> (64 - k));
  }
  constexpr void apply_jump(const std::uint64_t (&table)[4]) noexcept {
    std::uint64_t t[4] = {0, 0, 0, 0};
    for (const std::uint64_t word : table) {
      for (int b = 0; b < 64; ++b) {
        if (word & (std::uint64_t{1} << b)) {
          for (int i = 0; i < 4; ++i) t[i] ^= s_[i];
        }
        static_cast<void>((*this)());
      }
    }
    for (int i = 0; i < 4; ++i) s_[i] = t[i];
  }

  std::uint64_t s_[4];
};

namespace random_detail {
/// Number of terms of the atanh series of deterministic_log for Real: the first omitted term
/// z^(2N+1)/(2N+1) with |z| <= 3 - 2 sqrt(2) = 0.1716 is below eps/4.
template <typename Real>
constexpr int log_terms() noexcept {
  return std::numeric_limits<Real>::digits > 30 ? 11 : 5;
}
/// The series' coefficients 1 / (2k + 1), k < N, rounded to Real once at compile time (a
/// division in the loop would cost a division per term: ten of them per double logarithm).
template <typename Real, int N>
struct OddReciprocals {
  Real c[static_cast<unsigned>(N)];
  constexpr OddReciprocals() noexcept : c{} {
    for (int k = 0; k < N; ++k) c[k] = Real(1) / Real(2 * k + 1);
  }
};
template <typename Real>
inline constexpr OddReciprocals<Real, log_terms<Real>()> kLogSeries{};
/// c[n-1] + z2 (c[n-2] + ... ) by Horner's rule, innermost first: sum = c[n-1], then
/// sum = c[n-2-k] + z2 sum for k = 0, 1, ..., n-2 (a fold, so no loop is left to unroll).
template <typename Real, int... K>
Real horner(const Real& z2, std::integer_sequence<int, K...>) noexcept {
  constexpr int n = log_terms<Real>();
  const Real* const c = kLogSeries<Real>.c;
  Real sum = c[n - 1];
  ((sum = c[n - 2 - K] + z2 * sum), ...);
  return sum;
}
}  // namespace random_detail

/// ln(x) for finite x > 0 from +, -, *, / only (no libm call): the same bits on every IEEE 754
/// platform (without FMA contraction). x = m 2^e with m in [sqrt(1/2), sqrt(2)) by exact
/// scaling with powers of two, ln m = 2 atanh(z), z = (m - 1)/(m + 1), |z| <= 0.1716, summed
/// by Horner's rule in z^2; e ln 2 with ln 2 split in a high part (exact in Real) and a low
/// part. Accurate to a few ulp (tested against std::log); not for x <= 0, inf or NaN (the
/// callers never pass them).
template <typename Real>
Real deterministic_log(Real x) noexcept {
  static_assert(std::is_floating_point_v<Real>, "deterministic_log: float or double");
  // x = m 2^e with m in [sqrt(1/2), sqrt(2)): the representation is unique (the interval spans
  // one factor of 2), so reading e from the exponent field and scaling by a power of two (exact)
  // gives the same m and e as halving or doubling x until it lies there, without the loop and
  // its data-dependent branches. Subnormal x (not reached by the callers, which pass s >= 2^-106)
  // and non-IEEE formats take that loop.
  int e = 0;
  const Real kSqrtHalf = Real(0.70710678118654752440);
  const Real kSqrt2 = Real(1.41421356237309504880);
  bool scaled = false;
  if constexpr (FloatBits<Real>::kAvailable) {
    constexpr int kBias = FloatBits<Real>::kBias;
    const int biased = FloatBits<Real>::biased_exponent(x);
    if (biased >= 1 && biased <= 2 * kBias) {
      // m0 = x 2^-(biased - bias) in [1, 2), then m = m0 / 2 where m0 >= sqrt(2).
      x = FloatBits<Real>::with_biased_exponent(x, kBias);
      e = biased - kBias;
      if (x >= kSqrt2) {
        x *= Real(0.5);
        ++e;
      }
      scaled = true;
    }
  }
  if (!scaled) {
    while (x >= kSqrt2) {
      x *= Real(0.5);
      ++e;
    }
    while (x < kSqrtHalf) {
      x *= Real(2);
      --e;
    }
  }
  const Real z = (x - Real(1)) / (x + Real(1));
  const Real z2 = z * z;
  constexpr int n = random_detail::log_terms<Real>();
  // Horner's rule in z^2, c[n-1] first (1 / (2k + 1): the same roundings as dividing here),
  // unrolled at compile time: the same operations in the same order as the loop
  // for (k = n - 2; k >= 0; --k) sum = c[k] + z2 sum.
  const Real sum = random_detail::horner(z2, std::make_integer_sequence<int, n - 1>{});
  // ln 2 = kLn2Hi + kLn2Lo with kLn2Hi = 22713 / 2^15 (15 significant bits), so e * kLn2Hi is
  // exact in float for |e| < 2^9 and in double for |e| < 2^38 (here |e| <= 106).
  const Real kLn2Hi = Real(0.693145751953125);
  const Real kLn2Lo = Real(1.42860682030941723212e-06);  // ln 2 - kLn2Hi
  const Real fe = Real(e);
  return (fe * kLn2Hi + Real(2) * z * sum) + fe * kLn2Lo;
}

/// A uniform deviate in [0, 1) from one 64-bit output: 53 bits for double, 24 for float
/// (integer shift and exact power-of-two scale: identical bits on every platform).
template <typename Real>
Real uniform01(std::uint64_t r) noexcept {
  static_assert(std::is_floating_point_v<Real>, "uniform01: float or double");
  if constexpr (std::numeric_limits<Real>::digits > 30) {
    return static_cast<Real>(r >> 11) * Real(1.0 / 9007199254740992.0);  // 2^-53
  } else {
    return static_cast<Real>(static_cast<std::uint32_t>(r >> 40)) * Real(1.0f / 16777216.0f);
  }
}

/// One independent random stream: a Xoshiro256pp generator, uniform and normal deviates in Real
/// (float or double). RandomStream(seed, k) for k = 0, 1, 2, ... are non-overlapping streams of
/// the same seed (k jumps of 2^128). Copyable (a copy replays the same numbers).
template <typename Real>
class RandomStream {
  static_assert(std::is_floating_point_v<Real>, "RandomStream<Real>: float or double");

 public:
  /// Stream 0 of seed 0.
  RandomStream() noexcept : RandomStream(0, 0) {}
  /// Stream `stream` of `seed`: Xoshiro256pp(seed), then `stream` calls of jump() (each
  /// 256 generator steps: keep stream indices small, one per sensor; use the seed for flights).
  RandomStream(std::uint64_t seed, std::uint32_t stream) noexcept : gen_(seed) {
    for (std::uint32_t k = 0; k < stream; ++k) gen_.jump();
  }

  /// The next raw 64-bit output.
  std::uint64_t bits() noexcept { return gen_(); }
  /// A uniform deviate in [0, 1).
  Real uniform() noexcept { return uniform01<Real>(gen_()); }
  /// A standard normal deviate N(0, 1) (Marsaglia's polar method; every second call returns
  /// the spare of the previous pair).
  Real normal() noexcept {
    using std::sqrt;
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    Real u;
    Real v;
    Real s;
    do {
      u = Real(2) * uniform() - Real(1);
      v = Real(2) * uniform() - Real(1);
      s = u * u + v * v;
    } while (!(s < Real(1)) || !(s > Real(0)));
    const Real f = sqrt(Real(-2) * deterministic_log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }
  /// The generator (for jump/long_jump or raw access).
  Xoshiro256pp& generator() noexcept { return gen_; }

 private:
  Xoshiro256pp gen_;
  Real spare_ = Real(0);
  bool has_spare_ = false;
};

}  // namespace liedyn
