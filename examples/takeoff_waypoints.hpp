// examples/takeoff_waypoints.hpp: a whole flight from the pad, shared by
// examples/takeoff_waypoints.cpp (the program, CSV and figures) and
// tests/examples/takeoff_waypoints_test.cpp (the scenario tests a user can copy)
// (docs/simulation.md#take-off-waypoints-and-landing).
//
// The Lee 2010 vehicle (thrust level, airframe drag, rotor thrusts limited to [0, 2 m g / 4])
// stands on four landing-gear feet (GroundContact) in moderate Dryden turbulence (MIL-F-8785C,
// W20 = 30 kt) on a 3 m/s mean wind. liedyn's geometric controller (250 Hz, one plant step of
// command delay) flies it from the estimate of a sensor-fed estimator written here (Estimator:
// a Mahony complementary filter for the attitude and gyro bias, three Kalman filters for
// position and velocity), fed by a BMI088-class IMU (1 kHz), a GPS receiver (10 Hz), a
// barometer (50 Hz) and a magnetometer (100 Hz), each with its own random stream. The mission
// sequencer (Mission): on the pad with the motors idle -> take-off to 5 m -> four waypoints
// (SmoothTransfer legs) -> descent to 1.5 m -> landing at 0.5 m/s -> motors off on touchdown.
// Plant: RK4 at 1 kHz through ClosedLoop. Everything is noexcept and allocation-free.
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "liedyn/control/geometric_controller.hpp"
#include "liedyn/control/mixer.hpp"
#include "liedyn/control/trajectory.hpp"
#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/lie/so3.hpp"
#include "liedyn/models/dryden.hpp"
#include "liedyn/models/ground_contact.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"
#include "liedyn/sensors/barometer.hpp"
#include "liedyn/sensors/gps.hpp"
#include "liedyn/sensors/imu.hpp"
#include "liedyn/sensors/imu_presets.hpp"
#include "liedyn/sensors/magnetometer.hpp"
#include "liedyn/sim/closed_loop.hpp"

namespace takeoff_waypoints {

// ---------------------------------------------------------------------------------------------
// The estimator.
// ---------------------------------------------------------------------------------------------

/// The tuning and the sensor model an Estimator assumes. The defaults are the scenario's.
template <typename Scalar>
struct EstimatorParams {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector
  Scalar gravity = Scalar(9.80665);             ///< g [m/s^2] along +z (NED)
  /// Mahony proportional gain on the accelerometer's gravity direction [rad/s] (>= 0).
  Scalar k_accel = Scalar(1);
  /// Mahony proportional gain on the magnetometer's horizontal direction [rad/s] (>= 0).
  Scalar k_mag = Scalar(1);
  /// Gyro-bias integral gain [rad/s^2] (>= 0).
  Scalar k_bias = Scalar(0.3);
  /// The accelerometer correction is skipped when |f| differs from |g e3 - a| by more than this
  /// fraction of g ([-], > 0): a shock (touchdown) or free fall.
  Scalar accel_gate = Scalar(0.2);
  /// Without a GPS velocity for this long [s] (> 0) the accelerometer correction assumes a = 0
  /// (plain Mahony, sample by sample).
  Scalar gps_timeout = Scalar(0.5);
  /// The Earth field in NED the magnetometer measures (only its horizontal direction is used:
  /// nonzero horizontal part).
  Vector3 mag_reference = Vector3::UnitX();
  /// White acceleration noise driving the velocity [m/s^2/sqrt(Hz)] (> 0): accelerometer noise
  /// plus what the attitude error does to it.
  Scalar accel_noise = Scalar(0.2);
  /// Random walk of the accelerometer bias states [m/s^3/sqrt(Hz)] (> 0).
  Scalar accel_bias_walk = Scalar(0.02);
  /// Random walk of the barometer's offset [m/sqrt(s)] (> 0).
  Scalar baro_walk = Scalar(0.02);
  Scalar gps_horizontal_std = Scalar(2);        ///< GPS position noise, N and E [m] (> 0)
  Scalar gps_vertical_std = Scalar(4);          ///< GPS position noise, down [m] (> 0)
  Scalar gps_velocity_std = Scalar(0.05);       ///< GPS horizontal velocity noise [m/s] (> 0)
  Scalar gps_vertical_velocity_std = Scalar(0.1);  ///< GPS vertical velocity noise [m/s] (> 0)
  Scalar baro_std = Scalar(0.2);                ///< barometric altitude noise [m] (> 0)
  /// Geometric altitude of the NED origin above mean sea level [m], for the barometer.
  Scalar origin_altitude = Scalar(0);
  Scalar initial_position_std = Scalar(5);  ///< initial position uncertainty [m] (> 0)
  Scalar initial_velocity_std = Scalar(1);  ///< initial velocity uncertainty [m/s] (> 0)
  Scalar initial_bias_std = Scalar(0.2);    ///< initial accelerometer bias uncertainty [m/s^2]
  Scalar initial_baro_std = Scalar(1);      ///< initial barometer offset uncertainty [m] (> 0)

  /// kNotFinite for a non-finite value; kInvalidArgument for a negative gain, a non-positive
  /// gravity, gate, time constant or standard deviation, or a vertical mag_reference.
  liedyn::Status validate() const noexcept {
    using liedyn::is_finite_scalar;
    const Scalar positive[] = {gravity, accel_gate, gps_timeout, accel_noise, accel_bias_walk,
                               baro_walk, gps_horizontal_std, gps_vertical_std, gps_velocity_std,
                               gps_vertical_velocity_std, baro_std, initial_position_std,
                               initial_velocity_std, initial_bias_std, initial_baro_std};
    const Scalar gains[] = {k_accel, k_mag, k_bias};
    for (const Scalar& v : positive) {
      if (!is_finite_scalar(v)) return liedyn::Status::kNotFinite;
    }
    for (const Scalar& v : gains) {
      if (!is_finite_scalar(v)) return liedyn::Status::kNotFinite;
    }
    if (!liedyn::is_finite(mag_reference) || !is_finite_scalar(origin_altitude)) {
      return liedyn::Status::kNotFinite;
    }
    for (const Scalar& v : positive) {
      if (!(v > Scalar(0))) return liedyn::Status::kInvalidArgument;
    }
    for (const Scalar& v : gains) {
      if (!(v >= Scalar(0))) return liedyn::Status::kInvalidArgument;
    }
    if (!(mag_reference.template head<2>().norm() > Scalar(0))) {
      return liedyn::Status::kInvalidArgument;
    }
    return liedyn::Status::kOk;
  }
};

/// A linear Kalman filter of one NED axis: x = (p, v, b_a[, b_baro]), the accelerometer bias
/// b_a and, on the vertical axis (N = 4), the barometer's offset b_baro.
///   predict:  p += v dt + (a - b_a) dt^2 / 2,  v += (a - b_a) dt   (b_a, b_baro random walks)
///   update:   z = h x + noise of variance r (one scalar measurement at a time)
template <typename Scalar, int N>
struct AxisFilter {
  using Vector = Eigen::Matrix<Scalar, N, 1>;  ///< the state
  using Matrix = Eigen::Matrix<Scalar, N, N>;  ///< its covariance
  Vector x = Vector::Zero();                   ///< the estimate
  Matrix P = Matrix::Identity();               ///< its covariance

  /// One prediction over dt [s] with the measured acceleration a [m/s^2] along the axis, the
  /// acceleration noise q_a [m/s^2/sqrt(Hz)], the bias walk q_b and (N = 4) the baro walk q_o.
  void predict(const Scalar& a, const Scalar& dt, const Scalar& q_a, const Scalar& q_b,
               const Scalar& q_o) noexcept {
    const Scalar acc = a - x(2);
    x(0) += x(1) * dt + Scalar(0.5) * acc * dt * dt;
    x(1) += acc * dt;
    Matrix F = Matrix::Identity();
    F(0, 1) = dt;
    F(0, 2) = Scalar(-0.5) * dt * dt;
    F(1, 2) = -dt;
    Matrix Q = Matrix::Zero();
    const Scalar qa = q_a * q_a;
    Q(0, 0) = qa * dt * dt * dt / Scalar(3);
    Q(0, 1) = qa * dt * dt / Scalar(2);
    Q(1, 0) = Q(0, 1);
    Q(1, 1) = qa * dt;
    Q(2, 2) = q_b * q_b * dt;
    if constexpr (N == 4) Q(3, 3) = q_o * q_o * dt;
    P = F * P * F.transpose() + Q;
  }
  /// The update with z = h x + noise of variance r.
  void update(const Vector& h, const Scalar& z, const Scalar& r) noexcept {
    const Vector Ph = P * h;
    const Scalar s = h.dot(Ph) + r;
    const Vector k = Ph / s;
    x += k * (z - h.dot(x));
    P -= k * Ph.transpose();
    P = Scalar(0.5) * (P + P.transpose()).eval();
  }
};

/// The estimator of the example: attitude by Mahony's passive complementary filter with gyro
/// bias (R. Mahony, T. Hamel, J.-M. Pflimlin, "Nonlinear complementary filters on the special
/// orthogonal group", IEEE Trans. Automatic Control 53(5), 1203-1218, 2008):
///   w_mes = k_a (R^ v_a) x v_a0 + k_m (R^ m)_h x (m_0)_h      (world axes; to body by R^T)
///   R^' = R^ hat(w_gyro - b^ + R^T w_mes),   b^' = -k_b R^T w_mes / k    (k the gains' sum)
/// where the accelerometer term compares, over each interval between two GPS readings, the
/// specific force integrated in world axes, v_a = -int R^ f dt, with what the GPS velocity
/// says it was, v_a0 = g e3 dt - (v_k - v_k-1) (both normalised; the correction is held until
/// the next reading): the manoeuvre compensation of W. Premerlani, P. Bizard, "Direction
/// Cosine Matrix IMU: Theory", 2009, as ArduPilot's DCM does it, without the lag of a
/// differentiated GPS velocity (a multirotor's accelerometer alone reads the thrust axis, not
/// the vertical, while it accelerates). Without GPS for gps_timeout, v_a = -f/|f| and v_a0 = e3
/// sample by sample. The magnetometer's horizontal direction corrects the heading only. Position and velocity: one
/// AxisFilter per NED axis, predicted at the IMU rate with a = R^ f + g e3, updated with the
/// GPS position and velocity and, on the vertical axis, the barometric altitude z = p_z +
/// b_baro. Every entry point is noexcept, allocation-free and returns a Status: kNotFinite
/// for a non-finite sample, kInvalidArgument for a bad step or parameter; the estimator is
/// untouched unless kOk.
template <typename Scalar>
class Estimator {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;  ///< 3x3 matrix
  using Params = EstimatorParams<Scalar>;       ///< its tuning

  /// Validates p and starts from attitude R0 (R_WB) and NED position p0 [m] at rest.
  /// \return p.validate()'s Status, kNotFinite for a non-finite start, kNotOnManifold for an
  ///         R0 off SO(3); out untouched unless kOk.
  static liedyn::Status make(const Params& p, const Matrix3& R0, const Vector3& p0,
                             Estimator& out) noexcept {
    const liedyn::Status s = p.validate();
    if (!liedyn::ok(s)) return s;
    if (!liedyn::is_finite(R0) || !liedyn::is_finite(p0)) return liedyn::Status::kNotFinite;
    if (!liedyn::SO3<Scalar>::is_valid(R0, liedyn::Tolerance<Scalar>::kOnGroup)) {
      return liedyn::Status::kNotOnManifold;
    }
    Estimator e;
    e.params_ = p;
    e.R_ = R0;
    const Scalar sp = p.initial_position_std * p.initial_position_std;
    const Scalar sv = p.initial_velocity_std * p.initial_velocity_std;
    const Scalar sb = p.initial_bias_std * p.initial_bias_std;
    for (int i = 0; i < 2; ++i) {
      e.horizontal_[i].x << p0(i), Scalar(0), Scalar(0);
      e.horizontal_[i].P = Eigen::Matrix<Scalar, 3, 1>(sp, sv, sb).asDiagonal();
    }
    e.vertical_.x << p0(2), Scalar(0), Scalar(0), Scalar(0);
    e.vertical_.P =
        Eigen::Matrix<Scalar, 4, 1>(sp, sv, sb, p.initial_baro_std * p.initial_baro_std)
            .asDiagonal();
    out = e;
    return liedyn::Status::kOk;
  }

  /// One IMU sample: angular rate w [rad/s] and specific force f [m/s^2] (body FRD) held over
  /// dt [s]. kNotFinite for a non-finite sample or dt, kInvalidArgument for dt <= 0.
  liedyn::Status imu(const Vector3& w, const Vector3& f, const Scalar& dt) noexcept {
    using std::abs;
    if (!liedyn::is_finite(w) || !liedyn::is_finite(f) || !liedyn::is_finite_scalar(dt)) {
      return liedyn::Status::kNotFinite;
    }
    if (!(dt > Scalar(0))) return liedyn::Status::kInvalidArgument;
    const Params& p = params_;
    const Vector3 e3 = Vector3::UnitZ();
    Vector3 w_mes = Vector3::Zero();  // world axes
    const Scalar fn = f.norm();
    const bool gps_fresh = have_gps_ && since_gps_ < p.gps_timeout;
    if (gps_fresh) {
      w_mes += w_accel_;
    } else if (fn > Scalar(0) && abs(fn - p.gravity) <= p.accel_gate * p.gravity) {
      w_mes += p.k_accel * (-(R_ * f) / fn).cross(e3);
    }
    if (have_mag_) {
      Vector3 m = R_ * mag_;
      m.z() = Scalar(0);
      Vector3 m0 = p.mag_reference;
      m0.z() = Scalar(0);
      const Scalar mn = m.norm();
      if (mn > Scalar(0)) w_mes += p.k_mag * (m / mn).cross(m0 / m0.norm());
    }
    const Vector3 w_body = R_.transpose() * w_mes;
    const Scalar k_sum = p.k_accel + p.k_mag;
    Vector3 bias = bias_;
    if (k_sum > Scalar(0)) bias -= (p.k_bias / k_sum) * dt * w_body;
    Matrix3 R = R_;
    liedyn::SO3<Scalar>::right_multiply_exp(R, Vector3((w - bias_ + w_body) * dt));
    R = liedyn::SO3<Scalar>::project(R);
    if (!liedyn::is_finite(R) || !liedyn::is_finite(bias)) return liedyn::Status::kDiverged;
    const Vector3 a = R * f + p.gravity * e3;
    AxisFilter<Scalar, 3> h0 = horizontal_[0];
    AxisFilter<Scalar, 3> h1 = horizontal_[1];
    AxisFilter<Scalar, 4> v = vertical_;
    h0.predict(a(0), dt, p.accel_noise, p.accel_bias_walk, Scalar(0));
    h1.predict(a(1), dt, p.accel_noise, p.accel_bias_walk, Scalar(0));
    v.predict(a(2), dt, p.accel_noise, p.accel_bias_walk, p.baro_walk);
    if (!h0.x.allFinite() || !h1.x.allFinite() || !v.x.allFinite()) {
      return liedyn::Status::kDiverged;
    }
    dv_imu_ += R_ * f * dt;
    dt_imu_ += dt;
    since_gps_ += dt;
    R_ = R;
    bias_ = bias;
    rate_ = w - bias;
    horizontal_[0] = h0;
    horizontal_[1] = h1;
    vertical_ = v;
    return liedyn::Status::kOk;
  }

  /// One GPS reading (NED position [m] and velocity [m/s] at time t [s]); a reading without
  /// fix is ignored (kOk). kNotFinite for a non-finite reading.
  liedyn::Status gps(const liedyn::GpsReading<Scalar>& r) noexcept {
    if (!liedyn::is_finite(r.position) || !liedyn::is_finite(r.velocity) ||
        !liedyn::is_finite_scalar(r.t)) {
      return liedyn::Status::kNotFinite;
    }
    if (!r.fix) return liedyn::Status::kOk;
    const Params& p = params_;
    const Eigen::Matrix<Scalar, 3, 1> hp(Scalar(1), Scalar(0), Scalar(0));
    const Eigen::Matrix<Scalar, 3, 1> hv(Scalar(0), Scalar(1), Scalar(0));
    const Scalar rp = p.gps_horizontal_std * p.gps_horizontal_std;
    const Scalar rv = p.gps_velocity_std * p.gps_velocity_std;
    for (int i = 0; i < 2; ++i) {
      horizontal_[i].update(hp, r.position(i), rp);
      horizontal_[i].update(hv, r.velocity(i), rv);
    }
    const Eigen::Matrix<Scalar, 4, 1> hz(Scalar(1), Scalar(0), Scalar(0), Scalar(0));
    const Eigen::Matrix<Scalar, 4, 1> hw(Scalar(0), Scalar(1), Scalar(0), Scalar(0));
    vertical_.update(hz, r.position(2), p.gps_vertical_std * p.gps_vertical_std);
    vertical_.update(hw, r.velocity(2), p.gps_vertical_velocity_std * p.gps_vertical_velocity_std);
    w_accel_.setZero();
    if (have_gps_ && dt_imu_ > Scalar(0)) {
      using std::abs;
      const Vector3 meas = -dv_imu_;
      const Vector3 expected = p.gravity * dt_imu_ * Vector3::UnitZ() - (r.velocity - gps_v_);
      const Scalar mn = meas.norm();
      const Scalar en = expected.norm();
      if (mn > Scalar(0) && en > Scalar(0) && abs(mn - en) <= p.accel_gate * p.gravity * dt_imu_) {
        w_accel_ = p.k_accel * (meas / mn).cross(expected / en);
      }
    }
    dv_imu_.setZero();
    dt_imu_ = Scalar(0);
    since_gps_ = Scalar(0);
    have_gps_ = true;
    gps_t_ = r.t;
    gps_v_ = r.velocity;
    return liedyn::Status::kOk;
  }

  /// One barometer reading: static pressure [Pa] (through the ISA pressure altitude).
  /// kNotFinite / kInvalidArgument for a non-finite or non-positive pressure.
  liedyn::Status baro(const Scalar& pressure) noexcept {
    Scalar altitude(0);
    const liedyn::Status s = liedyn::Barometer<Scalar>::pressure_altitude(pressure, altitude);
    if (!liedyn::ok(s)) return s;
    const Eigen::Matrix<Scalar, 4, 1> h(Scalar(1), Scalar(0), Scalar(0), Scalar(1));
    vertical_.update(h, params_.origin_altitude - altitude, params_.baro_std * params_.baro_std);
    return liedyn::Status::kOk;
  }

  /// One magnetometer reading (body FRD, the unit of mag_reference), used from the next IMU
  /// sample on. kNotFinite for a non-finite field.
  liedyn::Status mag(const Vector3& field) noexcept {
    if (!liedyn::is_finite(field)) return liedyn::Status::kNotFinite;
    mag_ = field;
    have_mag_ = true;
    return liedyn::Status::kOk;
  }

  /// The attitude estimate R_WB (on SO(3)).
  const Matrix3& rotation() const noexcept { return R_; }
  /// The NED position estimate [m].
  Vector3 position() const noexcept {
    return Vector3(horizontal_[0].x(0), horizontal_[1].x(0), vertical_.x(0));
  }
  /// The NED velocity estimate [m/s].
  Vector3 velocity() const noexcept {
    return Vector3(horizontal_[0].x(1), horizontal_[1].x(1), vertical_.x(1));
  }
  /// The latest bias-corrected body rate [rad/s].
  const Vector3& body_rate() const noexcept { return rate_; }
  /// The gyro-bias estimate [rad/s].
  const Vector3& gyro_bias() const noexcept { return bias_; }
  /// The barometer-offset estimate [m].
  Scalar baro_offset() const noexcept { return vertical_.x(3); }
  /// The tuning.
  const Params& params() const noexcept { return params_; }

 private:
  Params params_{};
  Matrix3 R_ = Matrix3::Identity();
  Vector3 bias_ = Vector3::Zero();
  Vector3 rate_ = Vector3::Zero();
  Vector3 mag_ = Vector3::Zero();
  bool have_mag_ = false;
  AxisFilter<Scalar, 3> horizontal_[2];
  AxisFilter<Scalar, 4> vertical_;
  bool have_gps_ = false;
  Scalar gps_t_ = Scalar(0);
  Vector3 gps_v_ = Vector3::Zero();
  Vector3 w_accel_ = Vector3::Zero();   // the accelerometer correction, world axes
  Vector3 dv_imu_ = Vector3::Zero();    // int R^ f dt since the last GPS reading
  Scalar dt_imu_ = Scalar(0);           // its interval [s]
  Scalar since_gps_ = Scalar(0);        // time since the last GPS reading [s]
};

// ---------------------------------------------------------------------------------------------
// The landing reference and the mission.
// ---------------------------------------------------------------------------------------------

/// A descent from rest at `start` reaching the constant vertical speed `speed` [m/s, > 0 down]
/// over `ramp` [s] with the SmoothTransfer polynomial s(u) as the speed profile:
///   v(t) = speed s(u),  u = (t - t0) / ramp,  z(t) = z0 + speed ramp S(u) (+ speed (t - t0 -
///   ramp) after the ramp),  S(u) = 21u^6 - 60u^7 + 67.5u^8 - 35u^9 + 7u^10 = int_0^u s,
/// so its acceleration, jerk and snap are continuous (those of SmoothTransfer scaled by 1/ramp).
struct LandingDescent {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< where it starts at rest, NED [m]
  double t0 = 0;                                     ///< start time [s]
  double ramp = 1;                                   ///< the speed ramp [s] (> 0)
  double speed = 0.5;                                ///< the final descent speed [m/s] (> 0)

  /// The reference at t [s], heading north.
  liedyn::TrajectoryPoint<double> operator()(double t) const noexcept {
    liedyn::SmoothTransfer<double> s;  // s(u) e3 speed ramp, and its derivatives
    s.start.setZero();
    s.end = Eigen::Vector3d(0, 0, speed * ramp);
    s.t0 = t0;
    s.duration = ramp;
    const liedyn::TrajectoryPoint<double> q = s.unchecked(t);
    liedyn::TrajectoryPoint<double> r;
    const double u = (t - t0) / ramp;
    double z = 0;
    if (u >= 1) {
      z = 0.5 * speed * ramp + speed * (t - t0 - ramp);
    } else if (u > 0) {
      const double u2 = u * u;
      const double u6 = u2 * u2 * u2;
      z = speed * ramp * u6 * (21 + u * (-60 + u * (67.5 + u * (-35 + u * 7))));
    }
    r.position = start + Eigen::Vector3d(0, 0, z);
    r.velocity = q.position / ramp;
    r.acceleration = q.velocity / ramp;
    r.jerk = q.acceleration / ramp;
    r.snap = q.jerk / ramp;
    return r;
  }
};

/// The phases of the flight.
enum class Phase : int {
  kPad = 0,        ///< on the pad, motors idle, the estimator converging
  kTakeoff = 1,    ///< climb to the take-off altitude
  kWaypoints = 2,  ///< the legs between the waypoints
  kDescend = 3,    ///< down to the landing gate above the pad
  kLand = 4,       ///< constant-speed descent until touchdown is detected
  kLanded = 5,     ///< motors off, on the ground
  kStep = 6,       ///< the position-step scenario (no mission)
};

inline constexpr int kWaypointCount = 4;

/// The mission plan (NED, the pad at the origin).
struct MissionPlan {
  double pad_time = 4.0;          ///< on the pad before take-off [s]
  double takeoff_altitude = 5.0;  ///< above the pad [m]
  double takeoff_time = 5.0;      ///< duration of the climb [s]
  double hold_time = 2.0;         ///< hover at each waypoint and after the climb [s]
  double max_speed = 2.5;         ///< peak speed of a leg [m/s]: its duration 2.46 d / v_max
  /// The waypoints, NED [m] (the last one above the pad).
  Eigen::Vector3d waypoints[kWaypointCount] = {
      Eigen::Vector3d(8, 0, -5), Eigen::Vector3d(8, 6, -6), Eigen::Vector3d(0, 6, -5),
      Eigen::Vector3d(0, 0, -5)};
  double gate_height = 1.5;   ///< the landing gate above the pad [m]
  double land_speed = 0.5;    ///< descent speed of the landing [m/s] (touchdown <= 1 m/s)
  double land_ramp = 1.0;     ///< the ramp to land_speed [s]
  /// Touchdown is declared when the estimated vertical speed stays below this [m/s] with the
  /// reference more than touchdown_lead below the estimate, for touchdown_hold seconds.
  double touchdown_speed = 0.2;
  double touchdown_lead = 0.3;   ///< [m]
  double touchdown_hold = 0.5;   ///< [s]
  double idle_thrust = 0.02;     ///< rotor thrust while idle, a fraction of the hover thrust
};

/// The mission sequencer: the phase and the reference at each controller tick, from the
/// estimate only.
class Mission {
 public:
  explicit Mission(const MissionPlan& plan = MissionPlan()) noexcept : plan_(plan) {}

  /// The reference at t [s] from the estimated position p and velocity v (NED); `motors` is
  /// false while the motors are to idle (pad) or be off (landed).
  liedyn::TrajectoryPoint<double> update(double t, const Eigen::Vector3d& p,
                                         const Eigen::Vector3d& v, bool& motors) noexcept {
    motors = true;
    switch (phase_) {
      case Phase::kPad:
        if (t + 1e-9 < plan_.pad_time) {
          motors = false;
          return liedyn::hold<double>(p, 0.0);
        }
        pad_ = p;
        begin_leg(t, p, Eigen::Vector3d(p.x(), p.y(), p.z() - plan_.takeoff_altitude),
                  plan_.takeoff_time);
        phase_ = Phase::kTakeoff;
        takeoff_start_ = t;
        break;
      case Phase::kTakeoff:
      case Phase::kWaypoints:
        if (t >= leg_.t0 + leg_.duration + plan_.hold_time) {
          if (leg_index_ < kWaypointCount) {
            begin_leg(t, leg_.end, plan_.waypoints[leg_index_], 0);
            ++leg_index_;
            phase_ = Phase::kWaypoints;
          } else {
            const Eigen::Vector3d gate(pad_.x(), pad_.y(), pad_.z() - plan_.gate_height);
            begin_leg(t, leg_.end, gate, 0);
            phase_ = Phase::kDescend;
          }
        }
        break;
      case Phase::kDescend:
        if (t >= leg_.t0 + leg_.duration + 0.5 * plan_.hold_time) {
          land_.start = leg_.end;
          land_.t0 = t;
          land_.ramp = plan_.land_ramp;
          land_.speed = plan_.land_speed;
          phase_ = Phase::kLand;
        }
        break;
      case Phase::kLand: {
        const liedyn::TrajectoryPoint<double> r = land_(t);
        const bool still = std::fabs(v.z()) < plan_.touchdown_speed &&
                           r.position.z() - p.z() > plan_.touchdown_lead;
        if (!still) quiet_since_ = t;
        if (t - quiet_since_ >= plan_.touchdown_hold) {
          phase_ = Phase::kLanded;
          landed_at_ = t;
          motors = false;
          return liedyn::hold<double>(p, 0.0);
        }
        return r;
      }
      case Phase::kLanded:
      case Phase::kStep:
        motors = phase_ == Phase::kStep;
        return liedyn::hold<double>(p, 0.0);
    }
    return leg_.unchecked(t);
  }

  Phase phase() const noexcept { return phase_; }                  ///< the current phase
  double takeoff_start() const noexcept { return takeoff_start_; }  ///< arming time [s]
  double landed_at() const noexcept { return landed_at_; }  ///< motors-off time [s] (-1: not)
  const Eigen::Vector3d& pad() const noexcept { return pad_; }  ///< estimated pad [m]
  const MissionPlan& plan() const noexcept { return plan_; }    ///< the plan

 private:
  // A SmoothTransfer leg from a to b starting at t; duration T, or (T = 0) 2.46 d / v_max (the
  // polynomial's peak speed is 630 / 256 = 2.46 times d / T), at least 3 s.
  void begin_leg(double t, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 double T) noexcept {
    leg_.start = a;
    leg_.end = b;
    leg_.t0 = t;
    leg_.yaw = 0;
    if (!(T > 0)) {
      T = 2.4609375 * (b - a).norm() / plan_.max_speed;
      if (T < 3) T = 3;
    }
    leg_.duration = T;
  }

  MissionPlan plan_;
  Phase phase_ = Phase::kPad;
  liedyn::SmoothTransfer<double> leg_{};
  LandingDescent land_{};
  int leg_index_ = 0;
  Eigen::Vector3d pad_ = Eigen::Vector3d::Zero();
  double takeoff_start_ = -1;
  double landed_at_ = -1;
  double quiet_since_ = 0;
};

// ---------------------------------------------------------------------------------------------
// The scenario.
// ---------------------------------------------------------------------------------------------

using Quad = liedyn::ThrustQuadrotor<double, liedyn::DrydenWind<double>>;
using Plant = liedyn::GroundContact<Quad, 4>;

/// What the scenario is.
struct Options {
  bool step = false;        ///< false: the mission from the pad; true: a step from hover
  bool turbulence = true;   ///< moderate Dryden turbulence on the mean wind (else calm air)
  double step_size = 1.0;   ///< the step in x of the step scenario [m]
  double step_at = 1.0;     ///< its time [s]
  double duration = 50.0;   ///< flight time [s] (the step scenario: 8 s is plenty)
  /// An RTK-grade GPS (the step scenario: the loop's own response, not the GPS noise's).
  bool rtk = false;
  /// The estimator's initial error: position [m] (NED) and attitude (roll, pitch, yaw) [rad].
  Eigen::Vector3d position_error = Eigen::Vector3d(3, -2, 0.5);
  Eigen::Vector3d attitude_error = Eigen::Vector3d(0.05, -0.05, 0.35);
};

/// The step-response scenario: a 1 m step in x from hover at 5 m, calm air, RTK GPS, the
/// estimator started at the truth, 8 s (the example and its test fly this one).
inline Options step_response_options() noexcept {
  Options o;
  o.step = true;
  o.turbulence = false;
  o.rtk = true;
  o.duration = 8.0;
  o.position_error.setZero();
  o.attitude_error.setZero();
  return o;
}

/// The vehicle, its controller, its sensors and the start of one seeded flight.
struct Setup {
  Options options;
  Plant plant;
  liedyn::Mixer<double, 4> mixer;
  liedyn::GeometricGains<double> gains;
  liedyn::GeometricControllerParams<double> cp;
  liedyn::Imu<double> imu;
  liedyn::Gps<double> gps;
  liedyn::Barometer<double> baro;
  liedyn::Magnetometer<double> mag;
  EstimatorParams<double> ep;
  Estimator<double> estimator;
  MissionPlan plan;
  Quad::State y0;
  Quad::Input u0;
  double z_rest = 0;  ///< the resting height of the body origin on the pad, NED [m]
};

inline constexpr double kStep = 1e-3;           ///< plant step [s]
inline constexpr double kControlPeriod = 4e-3;  ///< controller period (250 Hz) [s]

/// The landing gear: four feet 25 cm below the centre of mass at (+-0.2, +-0.2) m (our
/// choice; Lee et al. give no gear), k = 2000 N/m per foot (resting penetration m g / (4 k) =
/// 5.3 mm), Hunt-Crossley c = 5 s/m (no rebound above 1.5 / c = 0.3 m/s,
/// docs/sensors.md#ground-contact), mu = 0.6, v_s = 0.02 m/s (a resting load creeps at v_s F_t / (mu f_n) under
/// the wind's drag F_t; a smaller v_s needs a smaller step: 5 mm/s gives a 0.39 ms limit).
inline liedyn::GroundContactParams<double, 4> landing_gear() noexcept {
  liedyn::GroundContactParams<double, 4> g;
  // clang-format off
  g.points << 0.2,  0.2, -0.2, -0.2,
              0.2, -0.2,  0.2, -0.2,
              0.25, 0.25, 0.25, 0.25;
  // clang-format on
  g.stiffness = 2000;
  g.damping = 5;
  g.friction = 0.6;
  g.slip_velocity = 0.02;
  return g;
}

/// Builds the scenario for `seed` (turbulence stream 0, IMU 1, GPS 2, barometer 3,
/// magnetometer 4); the first failing Status, `out` then partly written.
inline liedyn::Status make(std::uint64_t seed, const Options& o, Setup& out) noexcept {
  using namespace liedyn;  // NOLINT(build/namespaces): example
  out.options = o;
  QuadrotorParams<double, Actuation::kRotorThrust, 4> p = lee2010<double>();
  p.body_drag.coefficients = Eigen::Vector3d(0.1, 0.1, 0.15);  // as examples/turbulent_hover.hpp
  // Rotor thrusts in [0, m g / 2]: a thrust-to-weight ratio of 2 and no reverse thrust (our
  // choice: Lee et al. simulate ideal rotors).
  p.actuator.min = 0;
  p.actuator.max = 0.5 * p.mass * p.gravity;
  // Moderate turbulence (MIL-F-8785C W20 = 30 kt: dryden_low_altitude) at 5 m (below 10 ft the
  // 10 ft scales are used, docs/sensors.md#dryden-turbulence) carried by a 3 m/s wind blowing
  // east (our choice).
  DrydenParams<double> dp = dryden_low_altitude(
      o.turbulence ? TurbulenceSeverity::kModerate : TurbulenceSeverity::kLight, 5.0, 3.0, kStep);
  dp.mean_wind = o.turbulence ? Eigen::Vector3d(0, 3, 0) : Eigen::Vector3d::Zero();
  DrydenWind<double> wind;
  Status st = DrydenWind<double>::make(dp, seed, 0, wind);
  if (!ok(st)) return st;
  Quad quad;
  st = Quad::make(p, wind, quad);
  if (!ok(st)) return st;
  const GroundContactParams<double, 4> gear = landing_gear();
  st = Plant::make(quad, gear, out.plant);
  if (!ok(st)) return st;
  st = make_mixer(p, out.mixer);
  if (!ok(st)) return st;
  // Position loop at w = 2 rad/s, zeta = 0.9 (softer than Lee's 4 rad/s: the estimate carries
  // GPS noise); Lee et al.'s attitude gains k_R = 8.81, k_W = 2.54 (Sec. IV).
  out.gains = pole_placement_gains<double>(p.mass, p.inertia, 2.0, 0.9, 10.0, 0.7);
  const GeometricGains<double> lee = lee2010_gains(p.mass);
  out.gains.k_R = lee.k_R;
  out.gains.k_Omega = lee.k_Omega;
  out.gains.max_position_error = 2.0;  // a far set point is approached at this pull [m]
  out.cp = controller_params(p);

  // Sensors. IMU: the BMI088 preset (BST-BMI088-DS001 numbers, sensors/imu_presets.hpp) at
  // 1 kHz.
  st = Imu<double>::make(bmi088<double>(1000.0), seed, 1, out.imu);
  if (!ok(st)) return st;
  // GPS at 10 Hz: 2.5 m CEP horizontal and 0.05 m/s velocity accuracy, the u-blox M8 engine's
  // GPS figures (NEO-M8 data sheet, u-blox UBX-15031086, "Performance"; the MAX-M8 modules of
  // the same engine list the same two figures), the CEP as sigma = CEP / 1.1774 = 2.1 m per
  // axis, white (Gps models no correlated error, so this is optimistic in spectrum and
  // pessimistic sample to sample); vertical 4 m and 0.1 m/s (our choice: the data sheet gives
  // no vertical figure), no latency (not modelled by the estimator).
  GpsParams<double> gp;
  gp.rate_hz = 10;
  gp.horizontal_std = 2.5 / 1.1774;
  gp.vertical_std = 4;
  gp.horizontal_velocity_std = 0.05;
  gp.vertical_velocity_std = 0.1;
  if (o.rtk) {
    // RTK: 0.01 m CEP horizontal (u-blox ZED-F9P data sheet, UBX-17051259, RTK convergence:
    // 0.01 m + 1 ppm of the baseline, the ppm neglected) as sigma = 0.0085 m; vertical 0.02 m (our choice).
    gp.horizontal_std = 0.01 / 1.1774;
    gp.vertical_std = 0.02;
  }
  st = Gps<double>::make(gp, seed, 2, out.gps);
  if (!ok(st)) return st;
  // Barometer at 50 Hz, the pad 400 m above sea level: 2 Pa white noise (about 0.17 m),
  // drift 0.2 Pa/sqrt(s) (the values of the barometer test, our choice); no turn-on offset:
  // the barometer is taken as zeroed on the pad at power-up, the estimator's offset state
  // follows the drift.
  BarometerParams<double> bp;
  bp.origin_altitude = 400;
  bp.noise_std = 2;
  bp.drift_random_walk = 0.2;
  bp.rate_hz = 50;
  st = Barometer<double>::make(bp, seed, 3, out.baro);
  if (!ok(st)) return st;
  // Magnetometer at 100 Hz in a unit field of declination 3 deg E, inclination 64 deg down
  // (an illustrative mid-latitude field, not a site's WMM value), noise 1 % of the field.
  MagnetometerParams<double> mp;
  mp.declination = 3 * 0.017453292519943295;
  mp.inclination = 64 * 0.017453292519943295;
  mp.intensity = 1;
  mp.noise_std = 0.01;
  mp.rate_hz = 100;
  st = Magnetometer<double>::make(mp, seed, 4, out.mag);
  if (!ok(st)) return st;

  // The estimator: the sensors' noise as above (GPS, barometer 2 Pa ~ 0.17 m at 400 m), the
  // site's field and altitude known.
  EstimatorParams<double> ep;
  ep.gravity = p.gravity;
  ep.mag_reference = out.mag.field_ned();
  ep.gps_horizontal_std = gp.horizontal_std;
  ep.gps_vertical_std = gp.vertical_std;
  ep.gps_velocity_std = gp.horizontal_velocity_std;
  ep.gps_vertical_velocity_std = gp.vertical_velocity_std;
  ep.baro_std = 0.2;
  ep.origin_altitude = bp.origin_altitude;
  ep.initial_baro_std = 0.3;
  out.ep = ep;

  // Start: on the pad at rest (or trimmed in hover at 5 m for the step).
  out.z_rest = -gear.points(2, 0) + p.mass * p.gravity / (4 * gear.stiffness);
  out.plan = MissionPlan();
  if (o.step) {
    st = quad.hover_trim(Eigen::Vector3d(0, 0, -5), 0.0, out.y0, out.u0);
    if (!ok(st)) return st;
  } else {
    SE3<double>::Element g = SE3<double>::identity();
    g.p = Eigen::Vector3d(0, 0, out.z_rest);
    out.y0 = Quad::make_state(g, SE3<double>::Tangent::Zero());
    out.u0 = Quad::Input::Constant(out.plan.idle_thrust * p.mass * p.gravity / 4);
  }
  const Eigen::Matrix3d dR = SO3<double>::exp(Eigen::Vector3d(o.attitude_error(0), 0, 0)) *
                             SO3<double>::exp(Eigen::Vector3d(0, o.attitude_error(1), 0));
  const Eigen::Matrix3d R0 =
      SO3<double>::exp(Eigen::Vector3d(0, 0, o.attitude_error(2))) * out.y0.g.R * dR;
  return Estimator<double>::make(ep, R0, out.y0.g.p + o.position_error, out.estimator);
}

/// What the sensor hook hands the controller: the estimator (it runs at the IMU rate in the
/// sensor hook; the step scenario holds its start, then steps x at step_at).
struct Measurements {
  Estimator<double> est;
};
using Loop = liedyn::ClosedLoop<liedyn::RK4, Plant, Measurements, 2>;

/// One logged instant (every 10 ms).
struct Sample {
  double t = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< true, NED [m]
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();   ///< estimated, NED [m]
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();  ///< reference, NED [m]
  double attitude_error = 0;  ///< angle of R^T R_true [rad]
  double speed = 0;           ///< true |v| [m/s]
  int phase = 0;              ///< Phase
  int contacts = 0;           ///< feet on the ground
  double thrust = 0;          ///< applied collective thrust [N]
};

/// The figures of one flight (NaN where not reached).
struct Figures {
  liedyn::Status status = liedyn::Status::kOk;  ///< the loop's Status
  double takeoff_time = NAN;       ///< arming to 95 % of the take-off altitude [s]
  double liftoff_time = NAN;       ///< arming to all feet off the ground [s]
  double max_tracking_error = NAN;  ///< max |p - p_ref| over the waypoint legs [m]
  double rms_tracking_error = NAN;  ///< RMS of the same [m]
  double est_position_rms = NAN;   ///< RMS |p^ - p| from the arming on [m]
  double est_attitude_rms = NAN;   ///< RMS attitude error from the arming on [rad]
  double est_position_max = NAN;   ///< max |p^ - p| from the arming on [m]
  double est_attitude_max = NAN;   ///< max attitude error from the arming on [rad]
  double touchdown_time = NAN;     ///< first contact in the landing [s]
  double touchdown_speed = NAN;    ///< true vertical speed then [m/s] (down positive)
  double max_bounce = NAN;         ///< highest clearance of the lowest foot after it [m]
  double motors_off_time = NAN;    ///< touchdown declared by the sequencer [s]
  double ground_drift = NAN;       ///< horizontal motion from motors-off to the end [m]
  double final_speed = NAN;        ///< |twist| at the end
  double ground_creep = NAN;       ///< horizontal motion over the last 5 s [m]
  double landing_offset = NAN;     ///< horizontal distance of the final position from the pad [m]
  double final_height_error = NAN;  ///< final z - resting z [m]
  int final_phase = 0;             ///< Phase at the end
  // The step scenario (x, after the step): 10-90 % rise time, overshoot, settling to 10 %.
  double rise_time = NAN;          ///< [s]
  double overshoot = NAN;          ///< [fraction of the step]
  double settling_time = NAN;      ///< last exit from the +-10 % band [s after the step]
  double final_x = NAN;            ///< x at the end [m]
};

/// Flies the scenario of `s` (consumed: its sensors' streams advance), calling log(sample)
/// every 10 ms. The figures carry the loop's Status.
template <typename Log>
Figures run(Setup& s, Log&& log) noexcept {
  using namespace liedyn;  // NOLINT(build/namespaces): example
  Figures fig;
  ClosedLoopConfig<double> c;
  c.step = kStep;
  c.control_period = kControlPeriod;
  c.delay_steps = 1;
  Loop loop;
  Status st = Loop::make(s.plant, c, s.y0, s.u0, loop);
  if (!ok(st)) {
    fig.status = st;
    return fig;
  }
  // The loop's measurements start from the default: the first sense call hands it the
  // initial estimator.
  Measurements m0;
  m0.est = s.estimator;
  bool first = true;
  const double mass = s.cp.mass;
  const double dt_imu = 1.0 / s.imu.params().rate_hz;
  const auto sense = [&](const Quad::State& y, const Quad::Input& u, const double& t,
                         Measurements& m) noexcept {
    if (first) m = m0;
    first = false;
    const Plant& plant = loop.system();
    if (s.imu.due(t)) {
      const ImuSample<double> is = plant.imu(y, u, t);  // the ground's push included
      ImuReading<double> r;
      Status si = s.imu.measure(is.angular_rate, is.specific_force, r);
      if (!ok(si)) return si;
      si = m.est.imu(r.angular_rate, r.specific_force, dt_imu);
      if (!ok(si)) return si;
    }
    if (s.gps.due(t)) {
      const Status sg = s.gps.measure(y.g.p, y.g.R * Quad::twist(y).tail<3>());
      if (!ok(sg)) return sg;
    }
    GpsReading<double> fix;
    while (s.gps.pop(t, fix)) {
      const Status sg = m.est.gps(fix);
      if (!ok(sg)) return sg;
    }
    if (s.baro.due(t)) {
      BarometerReading<double> b;
      Status sb = s.baro.measure(y.g.p, b);
      if (!ok(sb)) return sb;
      sb = m.est.baro(b.pressure);
      if (!ok(sb)) return sb;
    }
    if (s.mag.due(t)) {
      MagnetometerReading<double> r;
      Status sm = s.mag.measure(y.g.R, r);
      if (!ok(sm)) return sm;
      sm = m.est.mag(r.field);
      if (!ok(sm)) return sm;
    }
    return Status::kOk;
  };

  Mission mission(s.plan);
  TrajectoryPoint<double> ref = hold<double>(s.y0.g.p, 0.0);
  const double hover_rotor = mass * s.cp.gravity / 4;
  const auto control = [&](const double& t, const Measurements& m, Quad::Input& u) noexcept {
    const Estimator<double>& e = m.est;
    bool motors = true;
    if (s.options.step) {
      ref = hold<double>(s.y0.g.p, 0.0);
      if (t + 1e-9 >= s.options.step_at) ref.position.x() += s.options.step_size;
    } else {
      ref = mission.update(t, e.position(), e.velocity(), motors);
    }
    if (!motors) {
      const bool idle = mission.phase() == Phase::kPad;
      u = Quad::Input::Constant(idle ? s.plan.idle_thrust * hover_rotor : 0.0);
      return Status::kOk;
    }
    SE3<double>::Element g;
    g.R = e.rotation();
    g.p = e.position();
    SE3<double>::Tangent xi;
    xi << e.body_rate(), e.rotation().transpose() * e.velocity();
    GeometricControlOutput<double> out;
    Status sc = geometric_control<double>(g, xi, ref, s.gains, s.cp, out);
    if (!ok(sc)) return sc;
    MixerOutput<double, 4> mo;
    sc = s.mixer.mix(out.thrust, out.moment, mo);
    if (!ok(sc) && sc != Status::kSaturated) return sc;
    u = mo.thrusts;
    return Status::kOk;
  };

  // Figures, gathered by the observer.
  double track_sq = 0;
  double track_max = 0;
  std::int64_t track_n = 0;
  double est_p_sq = 0;
  double est_a_sq = 0;
  double est_p_max = 0;
  double est_a_max = 0;
  std::int64_t est_n = 0;
  double bounce = 0;
  bool touched = false;
  Eigen::Vector2d off_at = Eigen::Vector2d::Zero();
  bool off = false;
  Eigen::Vector2d creep_from = Eigen::Vector2d::Zero();
  bool creep_marked = false;
  const double creep_at = s.options.duration - 5.0;
  double x_max = -HUGE_VAL;
  double t10 = NAN;
  double t90 = NAN;
  double last_out = NAN;
  const double x_start = s.y0.g.p.x();
  const auto observe = [&](Loop& l) noexcept {
    l.system().vehicle().wind().step();
    const double t = l.time();
    const Quad::State& y = l.state();
    const Estimator<double>& e = l.measurements().est;
    const Phase ph = s.options.step ? Phase::kStep : mission.phase();
    int contacts = 0;
    static_cast<void>(l.system().contact_wrench(y, &contacts));
    const double alt = s.z_rest - y.g.p.z();
    const Eigen::Vector3d v_n = y.g.R * Quad::twist(y).tail<3>();
    const double ep = (e.position() - y.g.p).norm();
    const Eigen::Matrix3d dR = e.rotation().transpose() * y.g.R;
    const double ea = SO3<double>::log(dR).norm();
    if (s.options.step) {
      const double x = y.g.p.x() - x_start;
      const double a = s.options.step_size;
      if (t > s.options.step_at) {
        if (x > x_max) x_max = x;
        if (std::isnan(t10) && x >= 0.1 * a) t10 = t;
        if (std::isnan(t90) && x >= 0.9 * a) t90 = t;
        if (std::fabs(x - a) > 0.1 * a) last_out = t;
      }
    } else {
      if (ph != Phase::kPad) {
        est_p_sq += ep * ep;
        est_a_sq += ea * ea;
        if (ep > est_p_max) est_p_max = ep;
        if (ea > est_a_max) est_a_max = ea;
        ++est_n;
        const double since = t - mission.takeoff_start();
        if (std::isnan(fig.liftoff_time) && contacts == 0) fig.liftoff_time = since;
        if (std::isnan(fig.takeoff_time) && alt >= 0.95 * s.plan.takeoff_altitude) {
          fig.takeoff_time = since;
        }
      }
      if (ph == Phase::kWaypoints) {
        const double et = (y.g.p - ref.position).norm();
        track_sq += et * et;
        if (et > track_max) track_max = et;
        ++track_n;
      }
      if ((ph == Phase::kLand || ph == Phase::kLanded) && contacts > 0 && !touched) {
        touched = true;
        fig.touchdown_time = t;
        fig.touchdown_speed = v_n.z();
      }
      if (touched) {
        // Clearance of the lowest foot: ground_z - max_i z_i.
        const Eigen::Matrix<double, 3, 4> feet =
            (y.g.R * l.system().params().points).colwise() + y.g.p;
        const double clearance = l.system().params().ground_z - feet.row(2).maxCoeff();
        if (clearance > bounce) bounce = clearance;
      }
      if (!creep_marked && t >= creep_at) {
        creep_marked = true;
        creep_from = y.g.p.head<2>();
      }
      if (ph == Phase::kLanded && !off) {
        off = true;
        off_at = y.g.p.head<2>();
        fig.motors_off_time = t;
      }
    }
    if (l.steps() % 10 == 0) {
      Sample smp;
      smp.t = t;
      smp.position = y.g.p;
      smp.estimate = e.position();
      smp.reference = ref.position;
      smp.attitude_error = ea;
      smp.speed = v_n.norm();
      smp.phase = static_cast<int>(ph);
      smp.contacts = contacts;
      smp.thrust = l.applied_command().sum();
      log(smp);
    }
  };
  const auto steps = static_cast<std::int64_t>(s.options.duration / kStep + 0.5);
  st = loop.run(steps, sense, control, observe);
  fig.status = st;
  const Quad::State& y = loop.state();
  fig.final_phase = static_cast<int>(s.options.step ? Phase::kStep : mission.phase());
  fig.final_speed = Quad::twist(y).norm();
  if (s.options.step) {
    fig.rise_time = t90 - t10;
    fig.overshoot = (x_max - s.options.step_size) / s.options.step_size;
    fig.settling_time = last_out - s.options.step_at;
    fig.final_x = y.g.p.x() - x_start;
    return fig;
  }
  if (track_n > 0) {
    fig.max_tracking_error = track_max;
    fig.rms_tracking_error = std::sqrt(track_sq / static_cast<double>(track_n));
  }
  if (est_n > 0) {
    fig.est_position_rms = std::sqrt(est_p_sq / static_cast<double>(est_n));
    fig.est_attitude_rms = std::sqrt(est_a_sq / static_cast<double>(est_n));
    fig.est_position_max = est_p_max;
    fig.est_attitude_max = est_a_max;
  }
  if (touched) fig.max_bounce = bounce;
  if (off) fig.ground_drift = (y.g.p.head<2>() - off_at).norm();
  if (creep_marked) fig.ground_creep = (y.g.p.head<2>() - creep_from).norm();
  fig.landing_offset = y.g.p.head<2>().norm();
  fig.final_height_error = y.g.p.z() - s.z_rest;
  return fig;
}

/// run() without a log.
inline Figures run(Setup& s) noexcept {
  return run(s, [](const Sample&) noexcept {});
}

}  // namespace takeoff_waypoints
