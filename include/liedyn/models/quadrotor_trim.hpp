/// \file
/// liedyn/models/quadrotor_trim.hpp: the trims of models/quadrotor.hpp (rotor-speed actuation).
///   hover: Quadrotor::hover_trim (the quadrotor's own, reused: least-norm thrusts giving m g and
///     no moment, motor state = command), re-exported as quadrotor_hover_trim.
///   steady level flight at ground speed V [m/s] and heading psi [rad], no wind: a TrimMap for the
///     generic solver of analysis/trim.hpp (which this header does not include: models/ depends
///     on mechanics/ only, docs/design.md), in the style of models/airship_trim.hpp. Use:
///
/// \code
///       QuadrotorLevelFlight<double> level(quad, V, psi, altitude);
///       Eigen::Matrix<double, 6, 1> z = level.initial_guess();
///       TrimOptions<double> options; TrimReport<double> report;
///       Status s = trim(quad, level, 0.0, z, options, report);
///       QuadrotorTrim<double> result;
///       if (ok(s)) s = level.result(z, result);   // kNoSolution beyond the rotor-speed limits
/// \endcode
///
/// Unknowns z = (phi, theta, W_1..W_4): roll and pitch (R = Rz(psi) Ry(theta) Rx(phi), yaw held at
/// the heading) and the rotor speeds, commanded = motor state (so the motor rates vanish). The
/// operating point: omega = 0, body velocity R^T (V cos psi, V sin psi, 0). Residuals: the twist
/// rate xi' (6): thrust and tilt balance gravity and the body and rotor drag; the differential
/// speeds balance the drag moments. result() returns kNoSolution when a speed is outside
/// [speed_min, speed_max] (no trim within the thrust limits); the solver returns kNoSolution when
/// it finds no root from the guess.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"
#include "liedyn/models/quadrotor.hpp"

namespace liedyn {

/// A trimmed level-flight point of a 4-rotor rotor-speed Quadrotor, written by
/// QuadrotorLevelFlight::result().
template <typename Scalar>
struct QuadrotorTrim {
  typename StateSpace<SE3<Scalar>, 10>::State state;  ///< the steady state (motor state = command)
  /// The commanded rotor speeds [rad/s].
  Eigen::Matrix<Scalar, 4, 1> input = Eigen::Matrix<Scalar, 4, 1>::Zero();
  Scalar roll = Scalar(0);   ///< phi [rad]
  Scalar pitch = Scalar(0);  ///< theta [rad]
};

/// Hover trim at NED position p [m] with yaw psi [rad]: Quadrotor::hover_trim(), with its
/// Status (kNoSolution beyond the actuator limits, kNotFinite, kNearSingular; y and u untouched
/// unless kOk).
template <typename Quad>
Status quadrotor_hover_trim(const Quad& q, const typename Quad::Vector3& p,
                            const typename Quad::Scalar& psi, typename Quad::State& y,
                            typename Quad::Input& u) noexcept {
  return q.hover_trim(p, psi, y, u);
}

/// Steady level flight of a 4-rotor rotor-speed Quadrotor at ground speed V [m/s] and heading
/// psi [rad], as a TrimMap for trim() of analysis/trim.hpp.
///
/// Unknowns z = (phi, theta, W_1..W_4): roll and pitch [rad] (R_WB = Rz(psi) Ry(theta) Rx(phi),
/// yaw held at the heading) and the rotor speeds [rad/s], commanded = motor state (so the motor
/// rates vanish). Operating point: omega = 0, body velocity R^T (V cos psi, V sin psi, 0) (NED).
/// Residuals: the twist rate xi' (6). Holds a reference: the vehicle must outlive it.
template <typename Scalar, typename WindT = ConstantWind<Scalar>>
class QuadrotorLevelFlight {
 public:
  /// The vehicle type.
  using Quad = Quadrotor<Scalar, Actuation::kRotorSpeed, WindT, 4>;
  using State = typename Quad::State;           ///< the vehicle's state
  using Input = typename Quad::Input;           ///< commanded rotor speeds [rad/s]
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector
  static constexpr int kUnknowns = 6;           ///< size of z
  static constexpr int kResiduals = 6;          ///< size of residual()

  /// speed V [m/s] >= 0 along heading psi [rad] at NED altitude h (p = (0, 0, -h)).
  QuadrotorLevelFlight(const Quad& q, const Scalar& speed, const Scalar& heading,
                       const Scalar& altitude = Scalar(0)) noexcept
      : q_(q), speed_(speed), heading_(heading), altitude_(altitude) {}

  /// Level attitude and the hover speeds.
  Eigen::Matrix<Scalar, 6, 1> initial_guess() const noexcept {
    Eigen::Matrix<Scalar, 6, 1> z = Eigen::Matrix<Scalar, 6, 1>::Zero();
    State y;
    Input u;
    if (ok(q_.hover_trim(Vector3::Zero(), heading_, y, u))) z.template tail<4>() = u;
    return z;
  }

  /// The operating point (state y, rotor-speed commands u) of unknowns z.
  /// \return kNotFinite for a non-finite z, speed, heading or altitude, kInvalidArgument for a
  ///   negative speed, else kOk; y and u are written only on kOk.
  Status point(const Eigen::Matrix<Scalar, 6, 1>& z, State& y, Input& u) const noexcept {
    using std::cos;
    using std::sin;
    if (!is_finite(z) || !is_finite_scalar(speed_) || !is_finite_scalar(heading_) ||
        !is_finite_scalar(altitude_)) {
      return Status::kNotFinite;
    }
    if (!(speed_ >= Scalar(0))) return Status::kInvalidArgument;
    typename SE3<Scalar>::Element g;
    g.R = elementary_rotation(2, heading_) * elementary_rotation(1, z(1)) *
          elementary_rotation(0, z(0));
    g.p = Vector3(Scalar(0), Scalar(0), -altitude_);
    const Vector3 v_ned(speed_ * cos(heading_), speed_ * sin(heading_), Scalar(0));
    typename SE3<Scalar>::Tangent xi;
    xi.template head<3>().setZero();
    xi.template tail<3>() = g.R.transpose() * v_ned;
    u = z.template tail<4>();
    y = Quad::make_state(g, xi, u);
    return Status::kOk;
  }

  /// The residuals: the twist rate xi' = (omega', v') [rad/s^2, m/s^2] taken from the state
  /// derivative f (y and u unused).
  Eigen::Matrix<Scalar, 6, 1> residual(const State& y, const Input& u,
                                       const typename Quad::Space::Tangent& f) const noexcept {
    static_cast<void>(y);
    static_cast<void>(u);
    typename Quad::Space::Tangent k = f;
    return Quad::Layout::twist_rate(k);
  }

  /// The trim of a solved z; the Status of point(), or kNoSolution when a rotor speed is
  /// outside the motor's [speed_min, speed_max]; `out` is written only on kOk.
  Status result(const Eigen::Matrix<Scalar, 6, 1>& z, QuadrotorTrim<Scalar>& out) const noexcept {
    QuadrotorTrim<Scalar> r;
    const Status s = point(z, r.state, r.input);
    if (!ok(s)) return s;
    const MotorParams<Scalar>& m = q_.params().actuator;
    for (int i = 0; i < 4; ++i) {
      if (r.input(i) < m.speed_min || r.input(i) > m.speed_max) return Status::kNoSolution;
    }
    r.roll = z(0);
    r.pitch = z(1);
    out = r;
    return Status::kOk;
  }

 private:
  // The rotation by `angle` [rad] about body axis `axis` (0 x, 1 y, 2 z), from cos and sin of the
  // angle itself: finite for every finite angle (the exponential of a huge finite angle squares
  // it and overflowed to NaN).
  static Eigen::Matrix<Scalar, 3, 3> elementary_rotation(int axis, const Scalar& angle) noexcept {
    using std::cos;
    using std::sin;
    const Scalar c = cos(angle);
    const Scalar s = sin(angle);
    const int i = (axis + 1) % 3;
    const int j = (axis + 2) % 3;
    Eigen::Matrix<Scalar, 3, 3> R = Eigen::Matrix<Scalar, 3, 3>::Identity();
    R(i, i) = c;
    R(j, j) = c;
    R(i, j) = -s;
    R(j, i) = s;
    return R;
  }

  const Quad& q_;
  Scalar speed_;
  Scalar heading_;
  Scalar altitude_;
};

}  // namespace liedyn
