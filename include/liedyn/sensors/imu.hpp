/// \file
/// liedyn/sensors/imu.hpp: a MEMS IMU (3-axis gyroscope and 3-axis accelerometer) sampled at its
/// own rate from the true angular rate omega_B [rad/s] and specific force f_B [m/s^2] (body FRD
/// axes at the centre of mass: Quadrotor::imu() gives both; f_B = (0, 0, -g) in hover).
///
/// Model of one triad (docs/sensors.md#imu), sample k at t_k = t0 + k dt, dt = 1 / rate:
///   y_k = Q( sat( T x(t_k) + b_on + b_k + (N / sqrt(dt)) n_k ) ),   n_k ~ N(0, I3)
///   b_{k+1} = b_k + K sqrt(dt) w_k,   w_k ~ N(0, I3),   b_0 = 0
/// with N the white-noise density [u/sqrt(Hz)] (angle / velocity random walk, in the Allan
/// sense sigma(tau) = N / sqrt(tau) at short tau: a datasheet's one-sided density d is, strictly,
/// N = d / sqrt(2); the presets use d as N, as simulators commonly do: docs/sensors.md#imu),
/// K the bias random walk [u/(s sqrt(Hz))] = [u/sqrt(s)], b_on the turn-on bias (a fixed part
/// plus a draw of standard deviation turn_on_bias_sigma per axis, once at make()), T = transform +
/// diag(scale errors) + off-diagonal misalignments (drawn once at make() with the given
/// standard deviations), sat the clip to [-range, range] and Q the rounding to a multiple of
/// the resolution (an ADC's LSB): Q(sat(x)) = clamp(round(x / lsb), -floor(range / lsb),
/// floor(range / lsb)) lsb, so every output is an exact multiple of lsb inside the range.
/// This discretisation is exact for white noise averaged over dt and a Wiener bias: the Allan
/// deviation of the output is sigma(tau)^2 = N^2 / tau + K^2 tau / 3 [IEEE 952-1997, Annex C;
/// El-Sheimy, Hou, Niu 2008, IEEE Trans. Instrum. Meas. 57(1), Table I], which the tests check.
///
/// Randomness comes from one RandomStream (core/random.hpp) per IMU: make() takes a seed and a
/// stream index. Draw order is fixed (turn-on draws, then per sample: gyro white, gyro walk,
/// accel white, accel walk; all draws are made even for zero parameters), so zeroing one term
/// does not change the others' numbers, and a seed gives the same bits on every platform.
/// Not modelled: lever arm (the IMU is at the centre of mass), g-sensitivity, temperature,
/// anti-alias filtering and vibration rectification.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/flatten.hpp"
#include "liedyn/core/random.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/sensors/quantiser.hpp"
#include "liedyn/sensors/sample_clock.hpp"

namespace liedyn {

/// The error model of one sensor triad (gyroscope: u = rad/s; accelerometer: u = m/s^2).
/// The default is an ideal triad: no noise, no bias, identity transform, infinite range, no
/// quantisation.
template <typename Scalar>
struct InertialTriadParams {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector, sensor axes = body FRD
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;  ///< 3x3 matrix
  /// White-noise density N [u/sqrt(Hz)] (>= 0): per-sample standard deviation N / sqrt(dt).
  Scalar noise_density = Scalar(0);
  /// Bias random walk K [u/(s sqrt(Hz))] (>= 0): the bias moves by K sqrt(dt) per sample.
  Scalar bias_random_walk = Scalar(0);
  /// Fixed part of the turn-on bias [u].
  Vector3 bias = Vector3::Zero();
  /// Standard deviation of the random turn-on bias, per axis, drawn once at make() [u] (>= 0).
  Scalar turn_on_bias_sigma = Scalar(0);
  /// Fixed scale-and-misalignment matrix T: measured = T * true (before the random parts).
  Matrix3 transform = Matrix3::Identity();
  /// Standard deviation of the random scale-factor error of each axis (diagonal of T) [-].
  Scalar scale_factor_sigma = Scalar(0);
  /// Standard deviation of each random cross-axis term (off-diagonal of T) [-].
  Scalar misalignment_sigma = Scalar(0);
  /// Full-scale range [u] (> 0, may be +infinity): outputs are clipped to [-range, range].
  Scalar range = Scalar(Eigen::NumTraits<Scalar>::infinity());
  /// Resolution (LSB) [u] (>= 0; 0: no quantisation).
  Scalar resolution = Scalar(0);

  /// kNotFinite for a NaN anywhere or an infinite value other than `range`; kInvalidArgument
  /// for a negative density, walk, sigma or resolution, or range <= 0.
  Status validate() const noexcept {
    using std::isnan;
    if (!is_finite_scalar(noise_density) || !is_finite_scalar(bias_random_walk) ||
        !is_finite(bias) || !is_finite_scalar(turn_on_bias_sigma) || !is_finite(transform) ||
        !is_finite_scalar(scale_factor_sigma) || !is_finite_scalar(misalignment_sigma) ||
        isnan(range) || !is_finite_scalar(resolution)) {
      return Status::kNotFinite;
    }
    if (!(noise_density >= Scalar(0)) || !(bias_random_walk >= Scalar(0)) ||
        !(turn_on_bias_sigma >= Scalar(0)) || !(scale_factor_sigma >= Scalar(0)) ||
        !(misalignment_sigma >= Scalar(0)) || !(resolution >= Scalar(0)) || !(range > Scalar(0))) {
      return Status::kInvalidArgument;
    }
    return Status::kOk;
  }
};

/// An IMU: gyroscope and accelerometer triads sampled together at `rate_hz`.
template <typename Scalar>
struct ImuParams {
  InertialTriadParams<Scalar> gyro;   ///< gyroscope triad (u = rad/s)
  InertialTriadParams<Scalar> accel;  ///< accelerometer triad (u = m/s^2)
  Scalar rate_hz = Scalar(1000);      ///< sample rate [Hz] (> 0)
  Scalar t0 = Scalar(0);              ///< time of the first sample [s]

  /// The first failing Status of gyro, accel, the rate (kInvalidArgument unless > 0) and t0.
  Status validate() const noexcept {
    Status s = gyro.validate();
    if (!ok(s)) return s;
    s = accel.validate();
    if (!ok(s)) return s;
    if (!is_finite_scalar(rate_hz) || !is_finite_scalar(t0)) return Status::kNotFinite;
    if (!(rate_hz > Scalar(0))) return Status::kInvalidArgument;
    return Status::kOk;
  }
};

/// One IMU sample (body FRD axes).
template <typename Scalar>
struct ImuReading {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;    ///< 3-vector, body FRD
  Scalar t = Scalar(0);                           ///< sample time [s]
  Vector3 angular_rate = Vector3::Zero();         ///< measured omega_B [rad/s]
  Vector3 specific_force = Vector3::Zero();       ///< measured f_B [m/s^2]
};

/// The state of one triad: its drawn transform and turn-on bias, and its walking bias.
template <typename Scalar>
class InertialTriad {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;  ///< 3x3 matrix
  using Params = InertialTriadParams<Scalar>;   ///< its parameters

  /// Draws the turn-on errors (scale, misalignment, bias: in that order) from rng; p must be
  /// valid (Imu::make checks it).
  void start(const Params& p, RandomStream<Scalar>& rng) noexcept {
    p_ = p;
    T_ = p.transform;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const Scalar sigma = i == j ? p.scale_factor_sigma : p.misalignment_sigma;
        T_(i, j) += sigma * rng.normal();
      }
    }
    b0_ = p.bias;
    for (int i = 0; i < 3; ++i) b0_(i) += p.turn_on_bias_sigma * rng.normal();
    walk_.setZero();
    quantiser_ = Quantiser<Scalar>(p.range, p.resolution);
  }
  /// One sample of the true value x [u] at sample period dt [s] (draws 6 normals).
  /// Flattened at float and double (core/flatten.hpp).
  Vector3 sample(const Vector3& x, const Scalar& dt, RandomStream<Scalar>& rng) noexcept {
    return flatten_for<Scalar>([&]() noexcept -> Vector3 {
      using std::sqrt;
      const Scalar sdt = sqrt(dt);
      Vector3 y = T_ * x + b0_ + walk_;
      for (int i = 0; i < 3; ++i) y(i) += p_.noise_density / sdt * rng.normal();
      for (int i = 0; i < 3; ++i) walk_(i) += p_.bias_random_walk * sdt * rng.normal();
      for (int i = 0; i < 3; ++i) y(i) = quantise(y(i));
      return y;
    });
  }
  /// The output stage alone: clip to the range, round to the resolution (see the file comment).
  Scalar quantise(const Scalar& x) const noexcept { return quantiser_(x); }
  /// The total bias b_on + b_k of the next sample [u] (the truth an estimator should find).
  Vector3 bias() const noexcept { return b0_ + walk_; }
  /// The drawn scale-and-misalignment matrix T.
  const Matrix3& transform() const noexcept { return T_; }
  /// Its parameters.
  const Params& params() const noexcept { return p_; }

 private:
  Params p_{};
  Matrix3 T_ = Matrix3::Identity();
  Vector3 b0_ = Vector3::Zero();
  Vector3 walk_ = Vector3::Zero();
  Quantiser<Scalar> quantiser_{};
};

/// A MEMS IMU sampled at its own rate (see the file comment for the model).
///   Imu<double> imu;  Imu<double>::make(bmi088<double>(1000.0), seed, 0, imu);
///   if (imu.due(t)) { const ImuSample<double> s = quad.imu(y, u, t);
///                     Status st = imu.measure(s.angular_rate, s.specific_force, reading); }
template <typename Scalar>
class Imu {
  static_assert(std::is_floating_point_v<Scalar>, "Imu<Scalar>: float or double");

 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector, body FRD
  using Params = ImuParams<Scalar>;             ///< its parameters

  /// An ideal 1 kHz IMU (build a real one with make()).
  Imu() noexcept {
    static_cast<void>(make(Params(), 0, 0, *this));
  }
  /// Validates p and builds the IMU into out with random stream (seed, stream), drawing the
  /// turn-on errors (gyro, then accel). \return the Status of p.validate(); out untouched
  /// unless kOk.
  static Status make(const Params& p, std::uint64_t seed, std::uint32_t stream, Imu& out) noexcept {
    const Status s = p.validate();
    if (!ok(s)) return s;
    SampleClock<Scalar> clock;
    const Status c = SampleClock<Scalar>::make(p.rate_hz, p.t0, clock);
    if (!ok(c)) return c;
    out.params_ = p;
    out.clock_ = clock;
    out.rng_ = RandomStream<Scalar>(seed, stream);
    out.gyro_.start(p.gyro, out.rng_);
    out.accel_.start(p.accel, out.rng_);
    return Status::kOk;
  }

  /// True when the next sample is due at plant time t [s].
  bool due(const Scalar& t) const noexcept { return clock_.due(t); }
  /// The time of the next sample [s].
  Scalar next_time() const noexcept { return clock_.next_time(); }
  /// Takes the next sample from the true angular rate omega_B [rad/s] and specific force f_B
  /// [m/s^2] (body FRD) and moves to the next sample time. \return kNotFinite for a
  /// non-finite input (out and the IMU's state untouched), else kOk.
  Status measure(const Vector3& omega_B, const Vector3& f_B, ImuReading<Scalar>& out) noexcept {
    if (!all_finite(omega_B, f_B)) return Status::kNotFinite;
    const Scalar dt = clock_.period();
    out.t = clock_.next_time();
    out.angular_rate = gyro_.sample(omega_B, dt, rng_);
    out.specific_force = accel_.sample(f_B, dt, rng_);
    clock_.advance();
    return Status::kOk;
  }

  /// The gyroscope triad (its current bias and drawn transform).
  const InertialTriad<Scalar>& gyro() const noexcept { return gyro_; }
  /// The accelerometer triad (its current bias and drawn transform).
  const InertialTriad<Scalar>& accel() const noexcept { return accel_; }
  /// The parameters it was built from.
  const Params& params() const noexcept { return params_; }

 private:
  Params params_{};
  SampleClock<Scalar> clock_{};
  RandomStream<Scalar> rng_{};
  InertialTriad<Scalar> gyro_{};
  InertialTriad<Scalar> accel_{};
};

}  // namespace liedyn
