/// \file
/// liedyn/core/float_bits.hpp: the exponent field of an IEEE 754 float or double, read and
/// written through its bits (std::frexp and std::ldexp are library calls). Used where a power
/// of two is taken from a value's binade without rounding: the exponent reduction of
/// deterministic_log (core/random.hpp) and the geometric controller's scale of n before |n|
/// (control/geometric_controller.hpp).
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace liedyn {

/// The layout of Real's bits: kAvailable for IEEE 754 float and double, where a normal x > 0
/// with biased exponent E (1 <= E <= 2 kBias) is 1.f 2^(E - kBias).
template <typename Real>
struct FloatBits {
  /// True where the members below describe Real (IEEE 754 binary32 or binary64).
  static constexpr bool kAvailable =
      (std::is_same_v<Real, float> || std::is_same_v<Real, double>) &&
      std::numeric_limits<Real>::is_iec559;
  /// An unsigned integer of Real's size.
  using Bits = std::conditional_t<sizeof(Real) == 8, std::uint64_t, std::uint32_t>;
  static constexpr int kMantissaBits = std::numeric_limits<Real>::digits - 1;  ///< stored bits
  static constexpr int kBias = std::numeric_limits<Real>::max_exponent - 1;     ///< 127, 1023
  /// Width of the exponent field (8, 11) and the field's largest value (all ones).
  static constexpr int kExponentBits = static_cast<int>(8 * sizeof(Real)) - 1 - kMantissaBits;
  static constexpr Bits kExponentField = (Bits{1} << kExponentBits) - 1;  ///< 255, 2047

  /// The biased exponent field of x (0 for zero and subnormals, 2 kBias + 1 for inf and NaN),
  /// without the sign.
  static int biased_exponent(const Real& x) noexcept {
    static_assert(kAvailable, "FloatBits: IEEE 754 float or double");
    Bits bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    return static_cast<int>((bits >> kMantissaBits) & kExponentField);
  }
  /// x with its exponent field replaced by `biased` (1 <= biased <= 2 kBias: a normal number),
  /// its sign and stored mantissa kept: exactly x 2^(biased - E) for a normal x of exponent E.
  static Real with_biased_exponent(const Real& x, int biased) noexcept {
    static_assert(kAvailable, "FloatBits: IEEE 754 float or double");
    Bits bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    bits = (bits & ~(kExponentField << kMantissaBits)) |
           (static_cast<Bits>(biased) << kMantissaBits);
    Real out = Real(0);
    std::memcpy(&out, &bits, sizeof out);
    return out;
  }
};

}  // namespace liedyn
