/// \file
/// liedyn/sensors/magnetometer.hpp: a 3-axis magnetometer sampled at its own rate from the true
/// attitude R_WB (NED world, FRD body), with hard and soft iron (docs/sensors.md#magnetometer).
///   m_N = F (cos I cos D, cos I sin D, sin I)         Earth field in NED
///   y_k = Q( sat( A R_WB^T m_N + b + sigma n_k ) ),   n_k ~ N(0, I3)
/// D the declination (east of true north positive), I the inclination (dip, positive down:
/// northern hemisphere), F the total intensity (in any unit: the output has the same unit);
/// A the soft-iron matrix (identity: none), b the hard-iron offset; sat and Q as in
/// sensors/imu.hpp (clip to the range, round to the resolution). X = H cos D, Y = H sin D,
/// Z = F sin I with H = F cos I are the relations between the magnetic elements of the World
/// Magnetic Model (A. Chulliat et al., "The US/UK World Magnetic Model for 2020-2025:
/// Technical Report", NOAA NCEI, 2020, section "Magnetic elements"): take D, I, F of the
/// flying site from a WMM calculator. Uniform field (no variation with position or time), no
/// motor-current interference.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/random.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/sensors/quantiser.hpp"
#include "liedyn/sensors/sample_clock.hpp"

namespace liedyn {

/// The Earth field in NED from declination D [rad], inclination I [rad] and intensity F:
/// F (cos I cos D, cos I sin D, sin I).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> earth_field_ned(const Scalar& declination, const Scalar& inclination,
                                            const Scalar& intensity) noexcept {
  using std::cos;
  using std::sin;
  const Scalar h = intensity * cos(inclination);
  return Eigen::Matrix<Scalar, 3, 1>(h * cos(declination), h * sin(declination),
                                     intensity * sin(inclination));
}

/// Magnetometer parameters (the default: an ideal 100 Hz sensor in a unit field pointing north).
template <typename Scalar>
struct MagnetometerParams {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;  ///< 3x3 matrix
  Scalar declination = Scalar(0);  ///< D [rad], east positive (|D| <= pi)
  Scalar inclination = Scalar(0);  ///< I [rad], down positive (|I| <= pi/2)
  Scalar intensity = Scalar(1);    ///< F (>= 0), in the unit the output is wanted in
  Matrix3 soft_iron = Matrix3::Identity();  ///< A (measured = A m_B + b)
  Vector3 hard_iron = Vector3::Zero();      ///< b [unit of F]
  Scalar noise_std = Scalar(0);  ///< white noise, one standard deviation per sample and axis
  Scalar range = Scalar(Eigen::NumTraits<Scalar>::infinity());  ///< full scale (> 0)
  Scalar resolution = Scalar(0);  ///< LSB (>= 0; 0: no quantisation)
  Scalar rate_hz = Scalar(100);   ///< sample rate [Hz] (> 0)
  Scalar t0 = Scalar(0);          ///< time of the first sample [s]

  /// kNotFinite for a NaN (or an infinity other than the range); kInvalidArgument for
  /// |D| > pi, |I| > pi/2, F < 0, a negative noise or resolution, range <= 0 or rate_hz <= 0.
  Status validate() const noexcept {
    using std::abs;
    using std::isnan;
    using Real = RealOf<Scalar>;
    if (!is_finite_scalar(declination) || !is_finite_scalar(inclination) ||
        !is_finite_scalar(intensity) || !is_finite(soft_iron) || !is_finite(hard_iron) ||
        !is_finite_scalar(noise_std) || isnan(range) || !is_finite_scalar(resolution) ||
        !is_finite_scalar(rate_hz) || !is_finite_scalar(t0)) {
      return Status::kNotFinite;
    }
    const Scalar pi = Scalar(Real(3.14159265358979323846));
    if (!(abs(declination) <= pi) || !(abs(inclination) <= Scalar(0.5) * pi) ||
        !(intensity >= Scalar(0)) || !(noise_std >= Scalar(0)) || !(resolution >= Scalar(0)) ||
        !(range > Scalar(0)) || !(rate_hz > Scalar(0))) {
      return Status::kInvalidArgument;
    }
    return Status::kOk;
  }
};

/// One magnetometer sample.
template <typename Scalar>
struct MagnetometerReading {
  Scalar t = Scalar(0);                                        ///< sample time [s]
  Eigen::Matrix<Scalar, 3, 1> field = Eigen::Matrix<Scalar, 3, 1>::Zero();  ///< body FRD
};

/// A magnetometer sampled at its own rate (see the file comment).
template <typename Scalar>
class Magnetometer {
  static_assert(std::is_floating_point_v<Scalar>, "Magnetometer<Scalar>: float or double");

 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;  ///< 3x3 matrix
  using Params = MagnetometerParams<Scalar>;    ///< its parameters

  /// An ideal 100 Hz magnetometer (build a real one with make()).
  Magnetometer() noexcept { static_cast<void>(make(Params(), 0, 0, *this)); }
  /// Validates p and builds the sensor into out with random stream (seed, stream).
  /// \return the Status of p.validate(); out untouched unless kOk.
  static Status make(const Params& p, std::uint64_t seed, std::uint32_t stream,
                     Magnetometer& out) noexcept {
    const Status s = p.validate();
    if (!ok(s)) return s;
    SampleClock<Scalar> clock;
    const Status c = SampleClock<Scalar>::make(p.rate_hz, p.t0, clock);
    if (!ok(c)) return c;
    out.params_ = p;
    out.clock_ = clock;
    out.rng_ = RandomStream<Scalar>(seed, stream);
    out.m_n_ = earth_field_ned(p.declination, p.inclination, p.intensity);
    out.quantiser_ = Quantiser<Scalar>(p.range, p.resolution);
    return Status::kOk;
  }

  /// True when the next sample is due at plant time t [s].
  bool due(const Scalar& t) const noexcept { return clock_.due(t); }
  /// The time of the next sample [s].
  Scalar next_time() const noexcept { return clock_.next_time(); }
  /// Samples the field at the true attitude R_WB (body FRD to NED) and moves to the next
  /// sample time. \return kNotFinite for a non-finite R_WB (out and the sensor untouched).
  Status measure(const Matrix3& R_WB, MagnetometerReading<Scalar>& out) noexcept {
    if (!is_finite(R_WB)) return Status::kNotFinite;
    Vector3 y = params_.soft_iron * (R_WB.transpose() * m_n_) + params_.hard_iron;
    for (int i = 0; i < 3; ++i) y(i) = quantiser_(y(i) + params_.noise_std * rng_.normal());
    out.t = clock_.next_time();
    out.field = y;
    clock_.advance();
    return Status::kOk;
  }

  /// The Earth field in NED it measures [unit of F].
  const Vector3& field_ned() const noexcept { return m_n_; }
  /// The parameters it was built from.
  const Params& params() const noexcept { return params_; }

 private:
  Params params_{};
  SampleClock<Scalar> clock_{};
  RandomStream<Scalar> rng_{};
  Vector3 m_n_ = Vector3::UnitX();
  Quantiser<Scalar> quantiser_{};  // from params_.range and params_.resolution
};

}  // namespace liedyn
