/// \file
/// liedyn/sensors/quantiser.hpp: a sensor's output stage (docs/sensors.md#imu): the clip to
/// [-range, range] and the rounding to a multiple of the resolution (an ADC's LSB),
///   Q(sat(x)) = clamp(round(x / lsb), -q_max, q_max) lsb,   q_max = floor(range / lsb),
/// so every output is an exact multiple of lsb inside the range (q_max = +inf for an infinite
/// range); with resolution 0 the clip alone. round is to nearest, halves away from zero (as
/// std::round), computed inline rather than by a libm call on every sample; q_max is computed
/// once, at construction. Used by the IMU's triads, the magnetometer and the barometer.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace liedyn {

/// round(v) to nearest, halves away from zero, the sign of v kept (round(-0.3) = -0): the same
/// value as std::round for every float or double, NaN and infinities included. Below 2^(p-1)
/// (p the significand's bits) the truncation t is exact through a 64-bit integer and so is
/// v - t (Sterbenz: t and v share their sign and t >= v / 2 where |v| >= 1); from 2^(p-1) on
/// every finite value is an integer and is returned unchanged.
template <typename Real>
Real round_half_away(const Real& v) noexcept {
  static_assert(std::is_floating_point_v<Real>, "round_half_away: float or double");
  using std::copysign;
  using std::fabs;
  constexpr Real kIntegral = Real(1) / std::numeric_limits<Real>::epsilon();  // 2^(p-1)
  if (!(fabs(v) < kIntegral)) return v;  // an integer, an infinity or NaN
  const Real t = static_cast<Real>(static_cast<std::int64_t>(v));  // toward zero, exact
  const Real d = v - t;                                           // exact, |d| < 1
  Real r = t;
  if (d >= Real(0.5)) {
    r = t + Real(1);
  } else if (d <= Real(-0.5)) {
    r = t - Real(1);
  }
  return copysign(r, v);
}

/// The output stage of a sensor axis: clip to [-range, range], round to the resolution. The
/// arguments are the sensor parameters' (range > 0, +inf allowed; resolution >= 0), which the
/// sensor's validate() checked.
template <typename Scalar>
class Quantiser {
  static_assert(std::is_floating_point_v<Scalar>, "Quantiser<Scalar>: float or double");

 public:
  /// No clip, no rounding.
  Quantiser() noexcept = default;
  /// range [u] (> 0, may be +inf) and resolution [u] (>= 0; 0: no rounding).
  Quantiser(const Scalar& range, const Scalar& resolution) noexcept
      : range_(range), lsb_(resolution) {
    using std::floor;
    if (lsb_ > Scalar(0)) q_max_ = floor(range_ / lsb_);  // +inf for an infinite range
  }
  /// Q(sat(x)).
  Scalar operator()(const Scalar& x) const noexcept {
    if (lsb_ > Scalar(0)) {
      Scalar q = round_half_away(x / lsb_);
      if (q > q_max_) q = q_max_;
      if (q < -q_max_) q = -q_max_;
      return q * lsb_;
    }
    if (x > range_) return range_;
    if (x < -range_) return -range_;
    return x;
  }

 private:
  Scalar range_ = std::numeric_limits<Scalar>::infinity();
  Scalar lsb_ = Scalar(0);
  Scalar q_max_ = std::numeric_limits<Scalar>::infinity();
};

}  // namespace liedyn
