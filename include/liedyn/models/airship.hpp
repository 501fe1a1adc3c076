/// \file
/// liedyn/models/airship.hpp: the airship of the seed's Sec. 5.2 (docs/theory.md) as a System: an
/// EulerPoincare on SE3 with the body origin O at the CENTRE OF VOLUME (CV), frames NED / FRD,
/// composed with two first-order control-surface servos. The state is StateSpace<SE3, 8>:
///   g = (R, p): attitude and position of the CV;  x = (xi, delta_e, delta_r), xi = (omega, v) the
///   GROUND twist of the CV in body axes, delta_e / delta_r the elevator / rudder positions [rad].
///
/// Mass convention (docs/theory.md#mass-convention): `mass` is all moving with the hull: structure,
/// payload, ballast, the lifting gas and the ballonet air - and J_c includes the gas (moving
/// rigidly). Buoyancy is then the full displaced-air weight rho(H) V g0 at the CV, and neutral
/// buoyancy is mass = rho V (neutral_mass()). The "gross lift" bookkeeping (rho - rho_gas) V g
/// with the gas left out of the mass gives the same static force but loses the gas's inertia; it
/// is not offered. The displaced-air mass m_f = rho V of the added mass is a different quantity.
///
/// Equation (docs/theory.md#airship-equation-of-motion), air-relative xi_a = (omega, v - R^T w):
///   (I_RB + I_A) xi_a' = ad*_{xi_a} (I_RB + I_A) xi_a + (m g0 r x Gamma, m g0 Gamma) +
///                        (0, -rho(H) V g0 Gamma) + b(xi_a, delta) + f(u)
///   xi' = xi_a' + (0, R^T w x omega),   g' = g hat(xi),   delta' = (sat(delta_cmd) - delta)/T_s
///
/// * I_RB = [[J_O, m hat(r)], [-m hat(r), m I3]], J_O = J_c + m (r^T r I3 - r r^T)
///   (docs/theory.md, error E1; mechanics/inertia.hpp), r the centre of mass seen from the CV.
/// * I_A: Lamb's prolate-spheroid added mass for the hull's length and diameter (docs/theory.md,
///   models/added_mass.hpp) at the density of `added_mass_altitude`, held constant (it is part of
///   the constant inertia of eq. 19; 300 m of climb change rho, hence I_A, by ~3 %). Folded into
///   the inertia, so the Munk moment (k2 - k1) rho V U^2 sin(alpha) cos(alpha) and the added-mass
///   Coriolis terms come out of ad* with no extra term (docs/theory.md#munk-moment, error E13).
/// * Gravity m g0 at the centre of mass (mechanics/gravity.hpp) and buoyancy rho(H) V g0 at the
///   CV with the atmosphere's density at the CV's geopotential altitude H = H0 - p_z, whose
///   potential V (p(H) - p(H0)) keeps energy conserved (models/atmospheric_buoyancy.hpp).
/// * b: hull axial drag, hull cross-flow, fins (models/airship_aero.hpp), from xi_a.
/// * f(u): the vectored propellers at the gondola, thrust T in [0, T_max] at tilt mu in
///   [mu_min, mu_max]: force T (cos mu, 0, -sin mu) (mu = 0 forward, mu = pi/2 straight up) at the
///   body point s_p, torque s_p x F. The two propellers act as one (no differential thrust).
/// * Servos: first-order lags with time constant T_s towards the command clipped to +-limit; the
///   aerodynamics use the servo position clipped to the same limit.
/// * Composition (mechanics/state_views.hpp, as the quadrotor): b + f(u) are the mechanics'
///   Forces (AirshipLoads), driven by load_input(y, f_p) (clipped servo positions, propeller
///   wrench); derivative() is Layout::derivative(xi, xi', servo rates); the energies and momenta
///   are EulerPoincare's own, evaluated at xi_a.
///
/// Commands beyond their limits are clipped (saturate() reports kSaturated); check_input() only
/// rejects non-finite commands (kNotFinite).
///
/// Wind (docs/differences.md). A CONSTANT wind w (NED) is exact: eq. 19 holds in the
/// air-mass frame, which moves uniformly at w, with xi_a; the ground twist follows from
/// d/dt(R^T w) = R^T w x omega. For a wind that varies in space or time (WindField) the same
/// equations are used with w sampled at the CV at the current time: that neglects the loads of the
/// air's acceleration Dw/Dt - the displaced air's inertial force rho V Dw/Dt and the added-mass
/// reaction M_A R^T Dw/Dt - and the wind's variation along the hull (except through xi_a at the
/// CV). It is a quasi-steady approximation, fair for gusts slow compared with the hull's transit
/// time L/U.
///
/// Energies (eq. 9): K = 1/2 xi_a^T (I_RB + I_A) xi_a (the air-mass frame; with no wind the ground
/// frame), Pi = -m g0 e3.(p + R r) + V (p(H) - p(H0)), E = K + Pi. With no viscous loads and no
/// thrust E is conserved (tested), also in a constant horizontal wind.
///
/// Model assumptions: the CV is the centre of the equivalent ellipsoidal hull (for the added mass
/// and the cross-flow stations); V constant; flat Earth with uniform g0.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/state_space.hpp"
#include "liedyn/mechanics/euler_poincare.hpp"
#include "liedyn/mechanics/forces.hpp"
#include "liedyn/mechanics/gravity.hpp"
#include "liedyn/mechanics/inertia.hpp"
#include "liedyn/mechanics/potential.hpp"
#include "liedyn/mechanics/state_views.hpp"
#include "liedyn/models/added_mass.hpp"
#include "liedyn/models/airship_aero.hpp"
#include "liedyn/models/atmosphere.hpp"
#include "liedyn/models/atmospheric_buoyancy.hpp"
#include "liedyn/models/ideal_imu.hpp"
#include "liedyn/models/wind.hpp"

namespace liedyn {

/// The envelope: length and maximum diameter of the (equivalent ellipsoidal) hull [m], and the
/// displaced volume V [m^3] used for buoyancy and the added mass's m_f = rho V.
template <typename Scalar>
struct AirshipHullParameters {
  Scalar length = Scalar(0);    ///< L: hull length [m], >= diameter
  Scalar diameter = Scalar(0);  ///< D: maximum hull diameter [m], > 0
  Scalar volume = Scalar(0);    ///< V: displaced volume [m^3], > 0
  /// kNotFinite, or kInvalidArgument unless length >= diameter > 0 and volume > 0.
  Status validate() const noexcept {
    if (!is_finite_scalar(length) || !is_finite_scalar(diameter) || !is_finite_scalar(volume)) {
      return Status::kNotFinite;
    }
    if (!(diameter > Scalar(0)) || length < diameter || !(volume > Scalar(0))) {
      return Status::kInvalidArgument;
    }
    return Status::kOk;
  }
};

/// Mass properties, with the lifting gas INCLUDED: `mass` is everything that moves with the
/// hull (structure, payload, ballast, lifting gas, ballonet air) and J_c includes the gas
/// (docs/theory.md#mass-convention), so buoyancy is the full displaced-air weight rho(H) V g0.
template <typename Scalar>
struct AirshipMassParameters {
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;  ///< 3x3 matrix (inertia)
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector (FRD body point)
  Scalar mass = Scalar(0);                      ///< m [kg], gas included, > 0
  Matrix3 inertia_cm = Matrix3::Identity();     ///< J_c about the centre of mass, FRD [kg m^2]
  Vector3 center_of_mass = Vector3::Zero();     ///< r: CoM seen from the CV, FRD [m]
  /// kNotFinite, kInvalidArgument for mass <= 0; J_c is checked when the inertia is built.
  Status validate() const noexcept {
    if (!is_finite_scalar(mass) || !is_finite(inertia_cm) || !is_finite(center_of_mass)) {
      return Status::kNotFinite;
    }
    if (!(mass > Scalar(0))) return Status::kInvalidArgument;
    return Status::kOk;
  }
};

/// Control surfaces and propellers: the limits that commands and servo positions are clipped
/// to, the servos' first-order time constant and where the (vectored, paired) thrust acts.
template <typename Scalar>
struct AirshipActuatorParameters {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;   ///< 3-vector (FRD body point)
  Scalar elevator_limit = Scalar(0);             ///< |delta_e| <= limit [rad]
  Scalar rudder_limit = Scalar(0);               ///< |delta_r| <= limit [rad]
  Scalar servo_time_constant = Scalar(1);        ///< T_s [s] of both servos, > 0
  Scalar thrust_max = Scalar(0);                 ///< T_max [N], both propellers together
  Scalar tilt_min = Scalar(0);                   ///< mu_min [rad], mu = 0 forward, +pi/2 up
  Scalar tilt_max = Scalar(0);                   ///< mu_max [rad], >= tilt_min
  Vector3 propeller_position = Vector3::Zero();  ///< s_p: thrust point seen from the CV, FRD [m]
  /// kNotFinite, or kInvalidArgument for a negative limit or thrust, T_s <= 0, tilt_min >
  /// tilt_max.
  Status validate() const noexcept {
    const Scalar v[] = {elevator_limit, rudder_limit, servo_time_constant,
                        thrust_max,     tilt_min,     tilt_max};
    for (const Scalar& x : v) {
      if (!is_finite_scalar(x)) return Status::kNotFinite;
    }
    if (!is_finite(propeller_position)) return Status::kNotFinite;
    if (elevator_limit < Scalar(0) || rudder_limit < Scalar(0) ||
        !(servo_time_constant > Scalar(0)) || thrust_max < Scalar(0) || tilt_min > tilt_max) {
      return Status::kInvalidArgument;
    }
    return Status::kOk;
  }
};

/// Everything an Airship is built from.
template <typename Scalar>
struct AirshipParameters {
  AirshipHullParameters<Scalar> hull;           ///< envelope geometry
  AirshipMassParameters<Scalar> mass;           ///< mass, inertia, centre of mass
  AirshipAeroParameters<Scalar> aero;           ///< hull and fin aerodynamics
  AirshipActuatorParameters<Scalar> actuators;  ///< control surfaces and propellers
  AtmosphereParameters<Scalar> atmosphere;      ///< air density model
  Scalar origin_altitude = Scalar(0);      ///< H0: geopotential altitude of the NED origin [m']
  Scalar added_mass_altitude = Scalar(0);  ///< geopotential altitude whose density sets I_A [m']

  /// The first failing sub-check; kInvalidArgument for a standard-atmosphere altitude outside
  /// the implemented layers.
  Status validate() const noexcept {
    Status s = hull.validate();
    if (ok(s)) s = mass.validate();
    if (ok(s)) s = aero.validate();
    if (ok(s)) s = actuators.validate();
    if (ok(s)) s = atmosphere.validate();
    if (!ok(s)) return s;
    if (!is_finite_scalar(origin_altitude) || !is_finite_scalar(added_mass_altitude)) {
      return Status::kNotFinite;
    }
    if (atmosphere.model == AtmosphereModel::kStandard1976) {
      using C = StandardAtmosphereConstants<Scalar>;
      const Scalar lo = Scalar(C::kMinAltitude), hi = Scalar(C::kMaxAltitude);
      if (origin_altitude < lo || origin_altitude > hi || added_mass_altitude < lo ||
          added_mass_altitude > hi) {
        return Status::kInvalidArgument;
      }
    }
    return Status::kOk;
  }
};

/// The mass that makes the airship neutrally buoyant at geopotential altitude H [m']:
/// `mass` = rho(H) V [kg], rho from `p.atmosphere`.
/// \return the Status of Atmosphere::make() for `p.atmosphere`, or kNotFinite for a non-finite
///   H or hull volume; `mass` is written only on kOk.
template <typename Scalar>
Status neutral_mass(const AirshipParameters<Scalar>& p, const Scalar& H, Scalar& mass) noexcept {
  Atmosphere<Scalar> atm;
  const Status s = Atmosphere<Scalar>::make(p.atmosphere, atm);
  if (!ok(s)) return s;
  if (!is_finite_scalar(H) || !is_finite_scalar(p.hull.volume)) return Status::kNotFinite;
  mass = atm.density(H) * p.hull.volume;
  return Status::kOk;
}

/// What the airship's loads (AirshipLoads) are driven by: the servo positions, already clipped
/// to their limits, and the propeller wrench.
template <typename Scalar>
struct AirshipLoadInput {
  Scalar elevator = Scalar(0);  ///< delta_e [rad], within its limit
  Scalar rudder = Scalar(0);    ///< delta_r [rad], within its limit
  /// f(u): the propeller wrench (torque about the CV, force), body axes [N m, N].
  typename SE3<Scalar>::Tangent propulsion = SE3<Scalar>::Tangent::Zero();
};

/// b + f of the airship as a Forces (mechanics/forces.hpp): the hull and fin aerodynamics at
/// the twist the mechanics are evaluated at (the air-relative xi_a), with the air density at
/// the CV's altitude, plus the propeller wrench of the input.
template <typename Scalar>
class AirshipLoads {
 public:
  using Group = SE3<Scalar>;                ///< the group: SE3
  using Tangent = typename Group::Tangent;  ///< a twist or a wrench, angular first, body axes
  using Input = AirshipLoadInput<Scalar>;   ///< servo positions and propeller wrench
  /// Default-constructed aerodynamics and atmosphere (a placeholder; Airship::make builds it).
  AirshipLoads() = default;
  /// Copies of the aerodynamics and of the buoyancy potential (for its density at g).
  AirshipLoads(const AirshipAerodynamics<Scalar>& aero,
               const AtmosphericBuoyancy<Scalar>& buoyancy) noexcept
      : aero_(aero), buoyancy_(buoyancy) {}
  /// The body wrench [N m, N]: aerodynamics at (xi_a, rho(H), delta_e, delta_r) plus f_p.
  Tangent wrench(const typename Group::Element& g, const Tangent& xi_a, const Input& in,
                 const Scalar& /*t*/) const noexcept {
    return aero_.wrench(xi_a, buoyancy_.density(g), in.elevator, in.rudder) + in.propulsion;
  }
  /// The hull and fin aerodynamics.
  const AirshipAerodynamics<Scalar>& aerodynamics() const noexcept { return aero_; }

 private:
  AirshipAerodynamics<Scalar> aero_;
  AtmosphericBuoyancy<Scalar> buoyancy_;
};

/// The commands. Angles in radians; beyond their limits they are clipped.
template <typename Scalar>
struct AirshipInput {
  Scalar elevator = Scalar(0);  ///< delta_e command [rad], trailing edge down > 0 (nose down)
  Scalar rudder = Scalar(0);    ///< delta_r command [rad], trailing edge left > 0 (nose left)
  Scalar thrust = Scalar(0);    ///< T [N] of the propeller pair, clipped to [0, T_max]
  Scalar tilt = Scalar(0);      ///< mu [rad]: 0 forward, +pi/2 up (-z body), clipped to limits
};

/// The airship (docs/theory.md) as a System: an EulerPoincare on SE3 with the body origin at the
/// centre of volume (CV), world frame NED, body frame FRD, composed with two first-order
/// control-surface servos.
///
/// State StateSpace<SE3, 8>: g = (R_WB, p) the attitude and NED position [m] of the CV, and
/// x = (xi, delta_e, delta_r) with xi = (omega_B, v_B) the GROUND twist of the CV in body axes
/// (angular first, [rad/s, m/s]) and the elevator / rudder positions [rad]. Loads: gravity at
/// the centre of mass, buoyancy rho(H) V g0 at the CV (H = H0 - p_z), Lamb's added mass folded
/// into the inertia, hull and fin aerodynamics from the air-relative twist
/// xi_a = (omega, v - R^T w), and the vectored propeller pair. A constant wind is exact; a
/// varying WindField is sampled at the CV (quasi-steady). Commands beyond their limits are
/// clipped, never rejected; only non-finite commands fail (check_input()).
/// \tparam Scalar_ float, double or an autodiff scalar.
/// \tparam WindT a wind model (models/wind.hpp): ConstantWind or WindField.
template <typename Scalar_, typename WindT = ConstantWind<Scalar_>>
class Airship {
 public:
  using Scalar = Scalar_;                 ///< the scalar type
  using Wind = WindT;                     ///< the wind model
  using Group = SE3<Scalar>;              ///< the configuration group, pose of the CV
  using Real = RealOf<Scalar>;            ///< the underlying real type of Scalar (for constants)
  static constexpr int kServoStates = 2;  ///< elevator and rudder servo positions
  /// Views of the state (twist, rates, servo block) and of its derivative.
  using Layout = MechanicalLayout<Group, kServoStates>;
  using Space = typename Layout::Space;   ///< (g, x) with x in R^8
  using State = typename Space::State;          ///< (g, x), x = (xi, delta_e, delta_r)
  using Input = AirshipInput<Scalar>;           ///< the commands
  using Element = typename Group::Element;      ///< pose (R_WB, p) of the CV, NED [m]
  using Tangent = typename Group::Tangent;      ///< twist or wrench, angular first, body axes
  using Matrix = typename Group::Matrix;        ///< 6x6 (inertia, Ad, ad)
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector
  /// Gravity at the centre of mass plus buoyancy at the CV.
  using Potential = PotentialSum<Group, UniformGravity<Group>, AtmosphericBuoyancy<Scalar>>;
  /// The loads b + f: aerodynamics and propellers, driven by load_input().
  using Loads = AirshipLoads<Scalar>;
  /// The Euler-Poincare mechanics with I_RB + I_A, gravity and buoyancy, and the loads.
  using Mechanics = EulerPoincare<Group, Inertia<Group>, Potential, Loads>;
  using Params = AirshipParameters<Scalar>;  ///< the build parameters
  using Servos = typename Layout::Actuators;  ///< (delta_e, delta_r) [rad], or their rates
  /// Index of the elevator position delta_e in the servo block Layout::actuators(y).
  static constexpr int kElevator = 0;
  static constexpr int kRudder = 1;  ///< index of delta_r in the servo block

  /// An airship with default-constructed parts holding the given wind, only a placeholder:
  /// build a usable one with make().
  explicit Airship(const WindT& wind = WindT()) noexcept : wind_(wind) {}

  /// Builds the airship; the first failing Status of the parameters, the wind, the inertia or
  /// the aerodynamics; `out` untouched unless kOk.
  static Status make(const Params& p, const WindT& wind, Airship& out) noexcept {
    Status s = p.validate();
    if (!ok(s)) return s;
    s = wind.validate();
    if (!ok(s)) return s;
    Atmosphere<Scalar> atm;
    s = Atmosphere<Scalar>::make(p.atmosphere, atm);
    if (!ok(s)) return s;
    AtmosphericBuoyancy<Scalar> buoyancy;
    s = AtmosphericBuoyancy<Scalar>::make(atm, p.hull.volume, p.origin_altitude, buoyancy);
    if (!ok(s)) return s;
    UniformGravity<Group> gravity;
    s = UniformGravity<Group>::make(p.mass.mass, p.mass.center_of_mass, gravity);
    if (!ok(s)) return s;
    Inertia<Group> rigid;
    s = rigid_body_inertia(p.mass.mass, p.mass.inertia_cm, p.mass.center_of_mass, rigid);
    if (!ok(s)) return s;
    Matrix I_A;
    s = spheroid_added_mass(atm.density(p.added_mass_altitude), p.hull.length, p.hull.diameter,
                            p.hull.volume, I_A);
    if (!ok(s)) return s;
    Inertia<Group> total;
    s = rigid.with_added(I_A, total);
    if (!ok(s)) return s;
    AirshipAerodynamics<Scalar> aero;
    s = AirshipAerodynamics<Scalar>::make(p.aero, p.hull.length, p.hull.diameter, p.hull.volume,
                                          aero);
    if (!ok(s)) return s;
    out.params_ = p;
    out.wind_ = wind;
    out.rigid_ = rigid.matrix();
    out.added_ = I_A;
    out.mechanics_ = Mechanics(total, Potential(gravity, buoyancy), Loads(aero, buoyancy));
    return Status::kOk;
  }
  /// make() with a default-constructed wind (no wind for ConstantWind).
  static Status make(const Params& p, Airship& out) noexcept { return make(p, WindT(), out); }

  // ---- the System ----
  /// The state derivative at state y, commands u, time t [s]: the group part xi (g' = g hat(xi))
  /// and the vector part (xi', delta_e', delta_r'). Infallible; non-finite inputs give a
  /// non-finite result, which the integrators report.
  typename Space::Tangent derivative(const State& y, const Input& u, const Scalar& t) const noexcept {
    return derivative_with_propulsion(y, u, propulsion_wrench(u), t);
  }
  /// derivative() with the propeller wrench f_p given directly (u.thrust and u.tilt unused, no
  /// thrust limits): for trim solvers that work with the thrust vector (models/airship_trim.hpp).
  typename Space::Tangent derivative_with_propulsion(const State& y,
                                                     const Input& u,
                                                     const Tangent& f_p,
                                                     const Scalar& t) const noexcept {
    const Tangent xi = twist(y);
    const Vector3 w_b = y.g.R.transpose() * wind_(y.g.p, t);
    Tangent xi_a = xi;
    Group::linear(xi_a) -= w_b;
    Tangent xi_dot = mechanics_.acceleration(y.g, xi_a, load_input(y, f_p), t);
    Group::linear(xi_dot) += w_b.cross(Group::angular(xi));
    const Scalar Ts = params_.actuators.servo_time_constant;
    Servos servo_rate;
    servo_rate(kElevator) = (clip(u.elevator, params_.actuators.elevator_limit) - elevator(y)) / Ts;
    servo_rate(kRudder) = (clip(u.rudder, params_.actuators.rudder_limit) - rudder(y)) / Ts;
    return Layout::derivative(xi, xi_dot, servo_rate);
  }
  /// What an ideal IMU at the centre of volume (the body origin) reads: specific force
  /// v' + omega x v - R^T g0 e3 with v' from derivative() (added mass, the offset centre of
  /// mass, buoyancy, aerodynamics and wind all in it) and angular rate omega_B, body axes
  /// (models/ideal_imu.hpp). Floating at neutral buoyancy and at rest it reads (0, 0, -g0).
  ImuSample<Scalar> imu(const State& y, const Input& u, const Scalar& t) const noexcept {
    const Tangent xi = twist(y);
    const typename Space::Tangent k = derivative(y, u, t);
    const Tangent xi_dot = Layout::twist_rate(k);
    // The gravity make() gives the mechanics: standard gravity g0 e3 (NED).
    return ideal_imu_sample<Scalar>(xi, xi_dot, y.g.R, ned_gravity<Scalar>());
  }
  /// kNotFinite for a non-finite command, else kOk (limits are applied by clipping, not
  /// rejected).
  Status check_input(const Input& u) const noexcept {
    if (!is_finite_scalar(u.elevator) || !is_finite_scalar(u.rudder) ||
        !is_finite_scalar(u.thrust) || !is_finite_scalar(u.tilt)) {
      return Status::kNotFinite;
    }
    return Status::kOk;
  }
  /// The commands clipped to their limits: kOk if nothing was clipped, kSaturated if something
  /// was (out is written in both cases), kNotFinite for a non-finite command (out untouched).
  Status saturate(const Input& u, Input& out) const noexcept {
    const Status s = check_input(u);
    if (!ok(s)) return s;
    const AirshipActuatorParameters<Scalar>& a = params_.actuators;
    Input c;
    c.elevator = clip(u.elevator, a.elevator_limit);
    c.rudder = clip(u.rudder, a.rudder_limit);
    c.thrust = clamp(u.thrust, Scalar(0), a.thrust_max);
    c.tilt = clamp(u.tilt, a.tilt_min, a.tilt_max);
    const bool clipped = c.elevator < u.elevator || c.elevator > u.elevator ||
                         c.rudder < u.rudder || c.rudder > u.rudder || c.thrust < u.thrust ||
                         c.thrust > u.thrust || c.tilt < u.tilt || c.tilt > u.tilt;
    out = c;
    return clipped ? Status::kSaturated : Status::kOk;
  }

  // ---- the pieces (public so that tests and controllers can use them) ----
  /// b: the viscous aerodynamic wrench (torque first, body axes, [N m, N]) at air-relative
  /// twist xi_a, with the density at g's altitude and the surface deflections [rad] clipped to
  /// their limits.
  Tangent aerodynamic_wrench(const Element& g,
                             const Tangent& xi_a,
                             const Scalar& elevator_pos,
                             const Scalar& rudder_pos) const noexcept {
    return aerodynamics().wrench(xi_a, buoyancy().density(g),
                        clip(elevator_pos, params_.actuators.elevator_limit),
                        clip(rudder_pos, params_.actuators.rudder_limit));
  }
  /// f(u): the propeller wrench (torque first, body axes, [N m, N]): force T (cos mu, 0, -sin mu)
  /// at s_p, with thrust and tilt clipped to their limits.
  Tangent propulsion_wrench(const Input& u) const noexcept {
    using std::cos;
    using std::sin;
    const AirshipActuatorParameters<Scalar>& a = params_.actuators;
    const Scalar T = clamp(u.thrust, Scalar(0), a.thrust_max);
    const Scalar mu = clamp(u.tilt, a.tilt_min, a.tilt_max);
    const Vector3 F(T * cos(mu), Scalar(0), -T * sin(mu));
    // Filled through the fixed-size views of the twist.
    Tangent w;
    Group::angular(w) = a.propeller_position.cross(F);
    Group::linear(w) = F;
    return w;
  }
  /// What the loads see at state y with propeller wrench f_p: the servo positions clipped to
  /// their limits, and f_p.
  AirshipLoadInput<Scalar> load_input(const State& y, const Tangent& f_p) const noexcept {
    AirshipLoadInput<Scalar> in;
    in.elevator = clip(elevator(y), params_.actuators.elevator_limit);
    in.rudder = clip(rudder(y), params_.actuators.rudder_limit);
    in.propulsion = f_p;
    return in;
  }
  /// The air-relative twist xi_a = (omega, v - R^T w(p, t)) [rad/s, m/s], body axes.
  Tangent air_twist(const State& y, const Scalar& t) const noexcept {
    Tangent xi_a = twist(y);
    Group::linear(xi_a) -= y.g.R.transpose() * wind_(y.g.p, t);
    return xi_a;
  }
  /// The airspeed |v_a| [m/s] at time t [s].
  Scalar airspeed(const State& y, const Scalar& t) const noexcept {
    return Group::linear(air_twist(y, t)).norm();
  }
  /// H = H0 - p_z, the geopotential altitude of the CV [m'].
  Scalar altitude(const State& y) const noexcept { return buoyancy().altitude(y.g); }
  /// The air density rho(H) at the CV [kg/m^3].
  Scalar air_density(const State& y) const noexcept { return buoyancy().density(y.g); }

  /// K = 1/2 xi_a^T I xi_a [J] (air-mass frame), from the mechanics.
  Scalar kinetic_energy(const State& y, const Scalar& t) const noexcept {
    return mechanics_.kinetic_energy(air_twist(y, t));
  }
  /// The potential energy Pi(g) [J] of gravity and buoyancy, from the mechanics.
  Scalar potential_energy(const State& y) const noexcept {
    return mechanics_.potential_energy(y.g);
  }
  /// E = K + Pi [J] (air-mass frame), from the mechanics (EulerPoincare::energy).
  Scalar energy(const State& y, const Scalar& t) const noexcept {
    return mechanics_.energy(y.g, air_twist(y, t));
  }
  /// Body momentum (I_RB + I_A) xi_a (angular about the CV, linear), body axes, air-mass frame.
  Tangent body_momentum(const State& y, const Scalar& t) const noexcept {
    return mechanics_.body_momentum(air_twist(y, t));
  }
  /// Spatial momentum Ad*_{g^-1} (I_RB + I_A) xi_a, NED axes, air-mass frame.
  Tangent spatial_momentum(const State& y, const Scalar& t) const noexcept {
    return mechanics_.spatial_momentum(y.g, air_twist(y, t));
  }

  // ---- states ----
  /// The state (g, xi, delta_e, delta_r).
  static State make_state(const Element& g,
                          const Tangent& xi,
                          const Scalar& elevator_pos,
                          const Scalar& rudder_pos) noexcept {
    Servos servos;
    servos(kElevator) = elevator_pos;
    servos(kRudder) = rudder_pos;
    return Layout::make_state(g, xi, servos);
  }
  /// The state (g, xi) with both servos at 0.
  static State make_state(const Element& g, const Tangent& xi) noexcept {
    return make_state(g, xi, Scalar(0), Scalar(0));
  }
  /// The ground twist xi = (omega_B, v_B) of the CV in body axes [rad/s, m/s].
  static Tangent twist(const State& y) noexcept { return Layout::twist(y); }
  /// The elevator servo position delta_e [rad] (not clipped).
  static Scalar elevator(const State& y) noexcept { return Layout::actuators(y)(kElevator); }
  /// The rudder servo position delta_r [rad] (not clipped).
  static Scalar rudder(const State& y) noexcept { return Layout::actuators(y)(kRudder); }

  // ---- parts ----
  /// The parameters it was built from.
  const Params& parameters() const noexcept { return params_; }
  /// The Euler-Poincare mechanics (inertia I_RB + I_A and the potential).
  const Mechanics& mechanics() const noexcept { return mechanics_; }
  /// I_RB + I_A.
  const Inertia<Group>& inertia() const noexcept { return mechanics_.inertia(); }
  /// I_RB about the CV.
  const Matrix& rigid_body_inertia_matrix() const noexcept { return rigid_; }
  /// I_A about the CV.
  const Matrix& added_mass() const noexcept { return added_; }
  /// The hull and fin aerodynamics.
  const AirshipAerodynamics<Scalar>& aerodynamics() const noexcept {
    return mechanics_.forces().aerodynamics();
  }
  /// The buoyancy potential (density at the CV's altitude).
  const AtmosphericBuoyancy<Scalar>& buoyancy() const noexcept {
    return mechanics_.potential().template term<1>();
  }
  /// The gravity potential (m g0 at the centre of mass).
  const UniformGravity<Group>& gravity() const noexcept {
    return mechanics_.potential().template term<0>();
  }
  /// The atmosphere model.
  const Atmosphere<Scalar>& atmosphere() const noexcept { return buoyancy().atmosphere(); }
  /// The wind model.
  const WindT& wind() const noexcept { return wind_; }
  /// The wind model, mutable (e.g. to change a ConstantWind between steps; not re-validated).
  WindT& wind() noexcept { return wind_; }

 private:
  static Scalar clamp(const Scalar& x, const Scalar& lo, const Scalar& hi) noexcept {
    return x < lo ? lo : (x > hi ? hi : x);
  }
  static Scalar clip(const Scalar& x, const Scalar& limit) noexcept {
    return clamp(x, -limit, limit);
  }

  Params params_;
  WindT wind_;
  Matrix rigid_ = Matrix::Identity();
  Matrix added_ = Matrix::Zero();
  Mechanics mechanics_;
};

}  // namespace liedyn
