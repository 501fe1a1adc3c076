/// \file
/// liedyn/models/airship_trim.hpp: the trim problems of models/airship.hpp - steady level flight
/// at a given airspeed and altitude, and hover (airspeed 0; "neutral hover" when m = rho V) - as
/// TrimMaps for the generic solver of analysis/trim.hpp (which this header does not include:
/// models/ depends on mechanics/ only, docs/design.md). Use:
///
/// \code
///   AirshipLevelFlight<double> level(ship, request);
///   Eigen::Vector3d z = level.initial_guess();
///   TrimReport<double> report;
///   TrimOptions<double> options;
///   options.residual_tolerance = level.residual_tolerance();
///   Status s = trim(level.system(), level, request.time, z, options, report);
///   AirshipTrim<double> result;
///   if (ok(s)) s = level.result(z, result);      // kNoSolution if a limit is exceeded
/// \endcode
///
/// Unknowns z = (F_x, F_z, theta) - the body-axis propeller force (F_y = 0) and the pitch angle
/// (kPitchFree: the elevator is held at request.elevator) or (F_x, F_z, delta_e) (kElevatorFree:
/// the pitch is held at request.pitch). Working with the force, not (T, mu), keeps the problem
/// smooth and regular at T = 0 (neutral hover). The operating point: R = Rz(psi) Ry(theta), the CV
/// at altitude H (p = (0, 0, H0 - H)), air-relative velocity (U cos psi, U sin psi, 0) in NED
/// (level), ground velocity = that + the wind at p, omega = 0, servos at their commands.
/// Residuals (u', w', q') of the twist rate: the longitudinal wrench balance. The lateral rates
/// (p', r', v') vanish at this wings-level point only for a laterally symmetric ship (CoM with
/// r_y = 0; the hull and fins are symmetric): result() checks them and returns kNoSolution
/// otherwise (a lateral CoM offset needs a rolled trim, which this map does not solve for). The
/// vehicle is driven by AirshipForceInput (below), the airship with an unlimited propeller force;
/// result() converts the force to thrust T = |F| and tilt mu = atan2(-F_z, F_x) and returns
/// kNoSolution when T > T_max, mu outside [mu_min, mu_max] (for T > 0) or |delta_e| > its limit: no
/// trim exists within the actuators' authority. The solver itself returns kNoSolution when it finds
/// no root (e.g. a hull without pitch stiffness).
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"
#include "liedyn/mechanics/gravity.hpp"
#include "liedyn/models/airship.hpp"
#include "liedyn/models/wind.hpp"

namespace liedyn {

/// The airship driven by a free propeller force (body axes, at the propeller point, no limits):
/// the System the trim solver iterates on. It holds a reference: `ship` must outlive it.
/// \tparam Ship an Airship.
template <typename Ship>
class AirshipForceInput {
 public:
  using Scalar = typename Ship::Scalar;         ///< the scalar type
  using Space = typename Ship::Space;           ///< the airship's state space
  using State = typename Space::State;          ///< the airship's state
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector
  /// The commands: the servo commands and the propeller force in place of (thrust, tilt).
  struct Input {
    Scalar elevator = Scalar(0);      ///< delta_e command [rad] (clipped by the airship)
    Scalar rudder = Scalar(0);        ///< delta_r command [rad] (clipped by the airship)
    Vector3 force = Vector3::Zero();  ///< propeller force at s_p, FRD body axes [N], unlimited
  };
  /// Drives `ship` (kept by reference).
  explicit AirshipForceInput(const Ship& ship) noexcept : ship_(ship) {}
  /// Airship::derivative_with_propulsion() with the wrench (s_p x force, force).
  typename Space::Tangent derivative(const State& y, const Input& u, const Scalar& t) const noexcept {
    typename Ship::Input c;
    c.elevator = u.elevator;
    c.rudder = u.rudder;
    const Vector3 s = ship_.parameters().actuators.propeller_position;
    typename Ship::Tangent w;
    Ship::Group::angular(w) = s.cross(u.force);
    Ship::Group::linear(w) = u.force;
    return ship_.derivative_with_propulsion(y, c, w, t);
  }
  /// kNotFinite for a non-finite command or force, else kOk.
  Status check_input(const Input& u) const noexcept {
    return is_finite_scalar(u.elevator) && is_finite_scalar(u.rudder) && is_finite(u.force)
               ? Status::kOk
               : Status::kNotFinite;
  }
  /// The driven airship.
  const Ship& ship() const noexcept { return ship_; }

 private:
  const Ship& ship_;
};

/// What to trim for.
template <typename Scalar>
struct AirshipTrimRequest {
  /// Which of pitch and elevator is solved for (the other is held).
  enum class Mode : std::uint8_t {
    kPitchFree,     ///< unknowns (F_x, F_z, theta); elevator held at `elevator`
    kElevatorFree   ///< unknowns (F_x, F_z, delta_e); pitch held at `pitch`
  };
  Mode mode = Mode::kPitchFree;  ///< which unknown is free
  Scalar airspeed = Scalar(0);   ///< U [m/s] >= 0 (0: hover)
  Scalar altitude = Scalar(0);   ///< geopotential altitude of the CV [m']
  Scalar heading = Scalar(0);    ///< psi [rad]
  Scalar elevator = Scalar(0);   ///< kPitchFree: the held elevator [rad]
  Scalar pitch = Scalar(0);      ///< kElevatorFree: the held pitch [rad]
  Scalar time = Scalar(0);       ///< t [s] at which the wind is sampled
  /// kNotFinite, kInvalidArgument for a negative airspeed or an unknown mode.
  Status validate() const noexcept {
    const Scalar v[] = {airspeed, altitude, heading, elevator, pitch, time};
    for (const Scalar& x : v) {
      if (!is_finite_scalar(x)) return Status::kNotFinite;
    }
    if (airspeed < Scalar(0)) return Status::kInvalidArgument;
    if (mode != Mode::kPitchFree && mode != Mode::kElevatorFree) return Status::kInvalidArgument;
    return Status::kOk;
  }
};

/// A trimmed operating point, written by AirshipLevelFlight::result().
template <typename Scalar, typename WindT = ConstantWind<Scalar>>
struct AirshipTrim {
  using Ship = Airship<Scalar, WindT>;  ///< the trimmed airship type
  typename Ship::State state;  ///< the steady state (its g moves at the steady ground velocity)
  typename Ship::Input input;  ///< the trim commands (within the actuator limits)
  Scalar pitch;                ///< theta [rad]
  Scalar thrust;               ///< T [N]
  Scalar tilt;                 ///< mu [rad]
  Scalar elevator;             ///< delta_e [rad]
};

/// Steady level flight (or hover, airspeed 0) of an Airship as a TrimMap for trim() of
/// analysis/trim.hpp.
///
/// Unknowns z = (F_x, F_z, theta) in kPitchFree mode or (F_x, F_z, delta_e) in kElevatorFree
/// mode, (F_x, F_z) the body-axis propeller force [N] (F_y = 0), theta the pitch [rad].
/// Operating point: R_WB = Rz(psi) Ry(theta), the CV at altitude H (p = (0, 0, H0 - H), NED),
/// air-relative velocity (U cos psi, U sin psi, 0) in NED, ground velocity that plus the wind,
/// omega = 0, servos at their commands. Residuals: (u', w', q') of the twist rate. result()
/// converts the force to thrust and tilt and returns kNoSolution if no trim exists within the
/// actuator limits or for a laterally asymmetric ship. Holds a reference: `ship` must outlive it.
template <typename Scalar, typename WindT = ConstantWind<Scalar>>
class AirshipLevelFlight {
 public:
  using Ship = Airship<Scalar, WindT>;          ///< the airship type
  using Driven = AirshipForceInput<Ship>;       ///< the System trim() iterates on
  using Space = typename Ship::Space;           ///< the airship's state space
  using State = typename Space::State;          ///< the airship's state
  using Input = typename Driven::Input;         ///< (elevator, rudder, propeller force)
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< the unknowns z, or a residual
  using Real = RealOf<Scalar>;                  ///< the underlying real type of Scalar
  using Request = AirshipTrimRequest<Scalar>;   ///< what to trim for
  static constexpr int kUnknowns = 3;           ///< size of z
  static constexpr int kResiduals = 3;          ///< size of residual()

  /// `ship` must outlive this object. An invalid request makes every point() fail with its
  /// Status (validate it first to find out early).
  AirshipLevelFlight(const Ship& ship, const Request& request) noexcept
      : ship_(ship), driven_(ship), request_(request) {}

  /// The System to hand to trim().
  const Driven& system() const noexcept { return driven_; }
  /// The trim request.
  const Request& request() const noexcept { return request_; }

  /// A residual tolerance fit for the accelerations: 1024 eps g0 (2.2e-12 m/s^2 in double).
  static Real residual_tolerance() noexcept {
    return Real(1024) * Tolerance<Scalar>::kEps * kStandardGravity<Scalar>;
  }

  /// (F_x, F_z, theta or delta_e) to start from: thrust balancing the hull drag and the
  /// heaviness, level pitch, the held elevator.
  Vector3 initial_guess() const noexcept {
    const typename Ship::Params& p = ship_.parameters();
    const Scalar rho = ship_.atmosphere().density(request_.altitude);
    const Scalar heavy = (p.mass.mass - rho * p.hull.volume) * Scalar(kStandardGravity<Scalar>);
    using std::pow;
    const Scalar U = request_.airspeed;
    const Scalar drag = Scalar(0.5) * rho * U * U * p.aero.hull_drag_coefficient *
                        pow(p.hull.volume, Real(2) / Real(3));
    return Vector3(drag, -heavy,
                   request_.mode == Request::Mode::kPitchFree ? Scalar(0) : request_.elevator);
  }

  /// The operating point (state y, commands u) of unknowns z (see the class comment).
  /// \return request().validate()'s failure, kNotFinite for a non-finite z, else kOk; y and u
  ///   are written only on kOk.
  Status point(const Vector3& z, State& y, Input& u) const noexcept {
    using std::cos;
    using std::sin;
    const Status s = request_.validate();
    if (!ok(s)) return s;
    if (!is_finite(z)) return Status::kNotFinite;
    const bool pitch_free = request_.mode == Request::Mode::kPitchFree;
    const Scalar theta = pitch_free ? z(2) : request_.pitch;
    const Scalar de = pitch_free ? request_.elevator : z(2);
    using SO3S = SO3<Scalar>;
    const typename SO3S::Matrix R = SO3S::exp(Vector3(Scalar(0), Scalar(0), request_.heading)) *
                                    SO3S::exp(Vector3(Scalar(0), theta, Scalar(0)));
    const Vector3 p(Scalar(0), Scalar(0), ship_.parameters().origin_altitude - request_.altitude);
    const Scalar U = request_.airspeed;
    const Vector3 v_air_n(U * cos(request_.heading), U * sin(request_.heading), Scalar(0));
    const Vector3 v_n = v_air_n + ship_.wind()(p, request_.time);
    typename Ship::Tangent xi = Ship::Tangent::Zero();
    Ship::Group::linear(xi) = R.transpose() * v_n;
    y = Ship::make_state(typename Ship::Element{R, p}, xi, de, Scalar(0));
    u.elevator = de;
    u.rudder = Scalar(0);
    u.force = Vector3(z(0), Scalar(0), z(1));
    return Status::kOk;
  }
  /// The residuals (u', w', q') [m/s^2, m/s^2, rad/s^2]: the body-axis rates of the twist
  /// taken from the state derivative f (y and u unused).
  Vector3 residual(const State& /*y*/,
                   const Input& /*u*/,
                   const typename Space::Tangent& f) const noexcept {
    const typename Ship::Tangent xi_dot = Ship::Layout::twist_rate(f);
    using G = typename Ship::Group;
    return Vector3(G::linear(xi_dot)(0), G::linear(xi_dot)(2), G::angular(xi_dot)(1));
  }

  /// The trim commands and state of a solution z: thrust T = |F|, tilt mu = atan2(-F_z, F_x).
  /// \return the Status of point(); kNoSolution when T > T_max, mu outside [mu_min, mu_max]
  ///   (for T > 0), |delta_e| > its limit, or the lateral rates do not vanish (asymmetric
  ///   ship); `out` is written only on kOk.
  Status result(const Vector3& z, AirshipTrim<Scalar, WindT>& out) const noexcept {
    using std::atan2;
    using std::sqrt;
    State y;
    Input u;
    const Status s = point(z, y, u);
    if (!ok(s)) return s;
    const AirshipActuatorParameters<Scalar>& a = ship_.parameters().actuators;
    const Scalar T = sqrt(z(0) * z(0) + z(1) * z(1));
    // Below this the thrust is zero to the solver's resolution and its direction meaningless.
    const Scalar zero_thrust = Scalar(Tolerance<Scalar>::kSqrtEps) * ship_.parameters().mass.mass *
                               Scalar(kStandardGravity<Scalar>);
    Scalar mu = Scalar(0);
    Scalar thrust = T;
    if (T > zero_thrust) {
      mu = atan2(-z(1), z(0));
      if (mu < a.tilt_min || mu > a.tilt_max) return Status::kNoSolution;
    } else {
      thrust = Scalar(0);
      mu = a.tilt_min > Scalar(0) ? a.tilt_min : (a.tilt_max < Scalar(0) ? a.tilt_max : Scalar(0));
    }
    const Scalar slack = Scalar(1) + Scalar(64) * Scalar(Tolerance<Scalar>::kEps);
    if (thrust > a.thrust_max * slack) return Status::kNoSolution;
    using std::abs;
    if (abs(u.elevator) > a.elevator_limit) return Status::kNoSolution;
    // The lateral rates must vanish too (they do for a laterally symmetric ship: r_y = 0).
    const typename Space::Tangent f = driven_.derivative(y, u, request_.time);
    constexpr int o = Space::group_dim;
    const Scalar lateral = abs(f(o + 0)) + abs(f(o + 2)) + abs(f(o + 4));
    if (!(lateral <= Scalar(residual_tolerance()))) return Status::kNoSolution;
    AirshipTrim<Scalar, WindT> r;
    r.state = y;
    r.input.elevator = u.elevator;
    r.input.rudder = Scalar(0);
    r.input.thrust = thrust > a.thrust_max ? a.thrust_max : thrust;
    r.input.tilt = mu;
    r.pitch = request_.mode == Request::Mode::kPitchFree ? z(2) : request_.pitch;
    r.thrust = r.input.thrust;
    r.tilt = mu;
    r.elevator = u.elevator;
    out = r;
    return Status::kOk;
  }

 private:
  const Ship& ship_;
  Driven driven_;
  Request request_;
};

}  // namespace liedyn
