/// \file
/// liedyn/models/airship_aero.hpp: the quasi-steady viscous aerodynamic loads of an airship, the
/// b(g, xi) of eq. 19 (docs/theory.md), from the AIR-RELATIVE twist xi_a = (omega, v_a) of
/// the centre of volume O and the ambient density rho. Body axes FRD; wrench (torque about O,
/// force). The potential-flow (ideal-fluid) loads - the Munk moment and the added-mass Coriolis
/// terms - are NOT here: they come out of ad* with the added mass folded into the inertia
/// (docs/theory.md#munk-moment, error E13). Three terms:
///
/// 1. Hull axial drag:  X = -1/2 rho C_D0 V^(2/3) |u_a| u_a   (C_D0 on the volumetric area
///    V^(2/3); |u|u = |v_a|^2 cos(alpha)|cos(alpha)|: the axial force of a drag
///    C_D0 q V^(2/3) cos^2(alpha)).
/// 2. Viscous cross-flow on the hull (the slender-body cross-flow model of Allen & Perkins, used
///    for airships by Jones & DeLaurier and Li & Nahon; those papers were not consulted, and no
///    coefficient is taken from them). The section at axial station x (O at the hull's centre,
///    hull an ellipsoid of semi-axes a, b: local diameter D(x) = 2b sqrt(1 - x^2/a^2)) moves
///    across the flow with v_c(x) = (v + r x, w - q x) and feels, per unit length,
///      f(x) = -1/2 rho C_dc D(x) |v_c(x)| v_c(x)           (normal to the axis; y, z parts)
///    The force is its integral over x in [-a, a] and the moment about O is
///    (0, -integral x f_z dx, integral x f_y dx). Written x = a t the weight D(x) is
///    2b sqrt(1-t^2), so the integral is taken by n-point Gauss-Chebyshev quadrature of the
///    second kind,
///      integral_{-1}^{1} sqrt(1 - t^2) F(t) dt
///        ~ sum_i pi/(n+1) sin^2(i pi/(n+1)) F(cos(i pi/(n+1)))
///    (Abramowitz & Stegun, Handbook of Mathematical Functions, §25.4), exact for pure
///    translation (F constant: the planform area pi a b) and for polynomial F of degree <= 2n-1.
/// 3. Fins: two horizontal fins at (x_h, +-d_h, 0) carrying the elevator and two vertical fins at
///    (x_v, 0, -+d_v) carrying the rudder. A fin sees the local air velocity v_l = v_a + omega x s
///    at its centre of pressure s; its lift acts in its own plane (x-z for a horizontal fin, x-y
///    for a vertical one), perpendicular to the in-plane velocity (u_x, u_n), V^2 = u_x^2 + u_n^2,
///    alpha = atan2(u_n, u_x):
///      C_L = eta a_f sin(alpha + phi) cos(alpha + phi)   (slope eta a_f at small angles, zero at
///                                                          90 deg, pi-periodic: no branch cut)
///      C_D = C_D0f + k_i C_L^2,      q S = 1/2 rho V^2 S
///      F_x = qS/V (C_L u_n - C_D u_x),   F_n = qS/V (-C_L u_x - C_D u_n)
///    with phi = tau delta_e on the horizontal fins (elevator, trailing edge down positive: the
///    tail is pushed up, the nose pitches DOWN) and phi = -tau delta_r on the vertical fins
///    (rudder, trailing edge left positive: the nose yaws LEFT), the aircraft convention.
///    eta is the hull-interference efficiency factor, tau the control effectiveness
///    d(alpha_eff)/d(delta), k_i the induced-drag factor (1/(pi AR) from lifting-line theory).
///
/// Every term dissipates: lift is perpendicular to the local velocity and every drag opposes it,
/// so <xi_a, b> = sum over forces of F . v_local <= 0 for any deflection (tested). Not modelled:
/// stall (the sin cos form is a smooth stand-in beyond ~15 deg), fin-hull interference beyond the
/// factor eta, gondola and rigging drag, propeller wash on the fins, compressibility.
///
/// Coefficients are parameters; the presets (airship_presets.hpp) say where each default comes
/// from and which have no published source (docs/differences.md#defaults-without-a-source).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/lie/se3.hpp"

namespace liedyn {

/// A pair of identical fins (the horizontal pair or the vertical pair), placed symmetrically
/// about the hull axis at (station, +-radial_offset, 0) (horizontal) or (station, 0,
/// -+radial_offset) (vertical), FRD from the CV. Lift C_L = eta a_f sin(alpha + phi)
/// cos(alpha + phi), drag C_D = C_D0f + k_i C_L^2, with phi = tau delta_e (horizontal) or
/// phi = -tau delta_r (vertical).
template <typename Scalar>
struct FinPairParameters {
  Scalar area = Scalar(0);                   ///< planform area of ONE fin [m^2] (0: no fins)
  Scalar station = Scalar(0);                ///< x of the CoP from the CV [m], < 0 aft
  Scalar radial_offset = Scalar(0);          ///< distance of the CoP from the axis [m], >= 0
  Scalar lift_slope = Scalar(0);             ///< a_f, dC_L/dalpha of one fin [1/rad]
  Scalar efficiency = Scalar(1);             ///< eta, hull-interference factor (0, 1]
  Scalar control_effectiveness = Scalar(0);  ///< tau = d(alpha_eff)/d(delta) [-]
  Scalar drag_coefficient = Scalar(0);       ///< C_D0f on the fin area [-]
  Scalar induced_drag_factor = Scalar(0);    ///< k_i in C_D = C_D0f + k_i C_L^2 [-]

  /// kNotFinite, or kInvalidArgument for a negative area, slope, drag or factor, an efficiency
  /// outside [0, 1] or a negative radial offset.
  Status validate() const noexcept {
    const Scalar v[] = {area,
                        station,
                        radial_offset,
                        lift_slope,
                        efficiency,
                        control_effectiveness,
                        drag_coefficient,
                        induced_drag_factor};
    for (const Scalar& x : v) {
      if (!is_finite_scalar(x)) return Status::kNotFinite;
    }
    if (area < Scalar(0) || radial_offset < Scalar(0) || lift_slope < Scalar(0) ||
        efficiency < Scalar(0) || efficiency > Scalar(1) || drag_coefficient < Scalar(0) ||
        induced_drag_factor < Scalar(0)) {
      return Status::kInvalidArgument;
    }
    return Status::kOk;
  }
};

/// The aerodynamic coefficients. All zero: an ideal fluid (no viscous loads at all). The
/// presets (airship_presets.hpp) say where each default comes from (docs/parameters.md).
template <typename Scalar>
struct AirshipAeroParameters {
  Scalar hull_drag_coefficient = Scalar(0);        ///< C_D0 on V^(2/3) [-]
  Scalar cross_flow_drag_coefficient = Scalar(0);  ///< C_dc of a hull section [-]
  FinPairParameters<Scalar> horizontal_fins;       ///< elevator pair
  FinPairParameters<Scalar> vertical_fins;         ///< rudder pair

  /// kNotFinite, or kInvalidArgument for a negative hull coefficient; else the first failing
  /// FinPairParameters::validate() (horizontal, then vertical).
  Status validate() const noexcept {
    if (!is_finite_scalar(hull_drag_coefficient) ||
        !is_finite_scalar(cross_flow_drag_coefficient)) {
      return Status::kNotFinite;
    }
    if (hull_drag_coefficient < Scalar(0) || cross_flow_drag_coefficient < Scalar(0)) {
      return Status::kInvalidArgument;
    }
    const Status h = horizontal_fins.validate();
    if (!ok(h)) return h;
    return vertical_fins.validate();
  }
  /// No viscous loads (the ideal-fluid tests, the Munk test).
  static AirshipAeroParameters ideal_fluid() noexcept { return AirshipAeroParameters{}; }
};

/// The quasi-steady viscous aerodynamic loads b of an airship (eq. 19, docs/theory.md) from the
/// AIR-RELATIVE twist xi_a = (omega, v_a) of the centre of volume (CV) and the density rho:
/// hull axial drag, hull viscous cross-flow (Gauss-Chebyshev quadrature over the ellipsoidal
/// hull) and the four fins. Body axes FRD; wrench (torque about the CV [N m], force [N]). The
/// potential-flow loads (Munk moment, added-mass Coriolis terms) are not here: they come from
/// the added mass in the inertia. Every term dissipates (xi_a . b <= 0). Built once from the
/// coefficients and the hull geometry with make(); the queries are infallible.
template <typename Scalar>
class AirshipAerodynamics {
 public:
  using Group = SE3<Scalar>;                    ///< the group of the twist and wrench
  using Tangent = typename Group::Tangent;      ///< twist or wrench, angular first, FRD
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector, FRD
  using Real = RealOf<Scalar>;                  ///< the real type of Scalar
  /// Gauss-Chebyshev nodes of the cross-flow integral.
  static constexpr int kNodes = 16;

  /// All coefficients zero (no loads) on a unit placeholder hull; build a real one with make().
  AirshipAerodynamics() noexcept { set_nodes(); }

  /// length, diameter [m] of the (equivalent ellipsoidal) hull, volume [m^3].
  /// The Status of params.validate(), or kNotFinite / kInvalidArgument for the geometry
  /// (each must be > 0); `out` is written only on kOk.
  static Status make(const AirshipAeroParameters<Scalar>& params,
                     const Scalar& length,
                     const Scalar& diameter,
                     const Scalar& volume,
                     AirshipAerodynamics& out) noexcept {
    const Status s = params.validate();
    if (!ok(s)) return s;
    if (!is_finite_scalar(length) || !is_finite_scalar(diameter) || !is_finite_scalar(volume)) {
      return Status::kNotFinite;
    }
    if (!(length > Scalar(0)) || !(diameter > Scalar(0)) || !(volume > Scalar(0))) {
      return Status::kInvalidArgument;
    }
    using std::pow;
    out.params_ = params;
    out.a_ = Scalar(0.5) * length;
    out.b_ = Scalar(0.5) * diameter;
    out.area_ = pow(volume, Real(2) / Real(3));  // V^(2/3)
    out.set_nodes();
    return Status::kOk;
  }

  /// b: the sum of the three terms at air-relative twist xi_a, density rho [kg/m^3], elevator
  /// and rudder deflections [rad] (already limited by the caller).
  Tangent wrench(const Tangent& xi_a,
                 const Scalar& rho,
                 const Scalar& elevator,
                 const Scalar& rudder) const noexcept {
    return hull_axial_drag(xi_a, rho) + hull_cross_flow(xi_a, rho) +
           fins(xi_a, rho, elevator, rudder);
  }

  /// Term 1, hull axial drag: (0, X e1), X = -1/2 rho C_D0 V^(2/3) |u_a| u_a [N].
  Tangent hull_axial_drag(const Tangent& xi_a, const Scalar& rho) const noexcept {
    using std::abs;
    const Scalar u = xi_a(3);
    Tangent w = Tangent::Zero();
    w(3) = -Scalar(0.5) * rho * params_.hull_drag_coefficient * area_ * abs(u) * u;
    return w;
  }

  /// Term 2: the viscous cross-flow force on the hull and its moment about the CV.
  Tangent hull_cross_flow(const Tangent& xi_a, const Scalar& rho) const noexcept {
    using std::sqrt;
    Tangent w = Tangent::Zero();
    if (!(params_.cross_flow_drag_coefficient > Scalar(0))) return w;
    const Scalar q = xi_a(1);
    const Scalar r = xi_a(2);
    const Scalar v = xi_a(4);
    const Scalar wz = xi_a(5);
    Scalar Fy = Scalar(0), Fz = Scalar(0), My = Scalar(0), Mz = Scalar(0);
    for (int i = 0; i < kNodes; ++i) {
      const Scalar x = a_ * node_(i);
      const Scalar vy = v + r * x;
      const Scalar vz = wz - q * x;
      const Scalar n2 = vy * vy + vz * vz;
      if (!(n2 > Scalar(0))) continue;  // no cross flow here (and no sqrt(0) for autodiff)
      const Scalar n = sqrt(n2);
      const Scalar fy = weight_(i) * n * vy;
      const Scalar fz = weight_(i) * n * vz;
      Fy += fy;
      Fz += fz;
      My -= x * fz;
      Mz += x * fy;
    }
    // f = -1/2 rho C_dc D |v_c| v_c and integral D(x) F dx = 2 a b integral sqrt(1-t^2) F dt.
    const Scalar k = -Scalar(0.5) * rho * params_.cross_flow_drag_coefficient * Scalar(2) * a_ * b_;
    w(1) = k * My;
    w(2) = k * Mz;
    w(4) = k * Fy;
    w(5) = k * Fz;
    return w;
  }

  /// Term 3: the four fins (lift and drag of each at its local air velocity), elevator and
  /// rudder deflections [rad] as given (not clipped here).
  Tangent fins(const Tangent& xi_a,
               const Scalar& rho,
               const Scalar& elevator,
               const Scalar& rudder) const noexcept {
    Tangent w = Tangent::Zero();
    const Vector3 omega = xi_a.template head<3>();
    const Vector3 v = xi_a.template tail<3>();
    const FinPairParameters<Scalar>& h = params_.horizontal_fins;
    const FinPairParameters<Scalar>& vf = params_.vertical_fins;
    if (h.area > Scalar(0)) {
      const Scalar phi = h.control_effectiveness * elevator;
      for (int side = -1; side <= 1; side += 2) {
        const Vector3 s(h.station, Scalar(Real(side)) * h.radial_offset, Scalar(0));
        const Vector3 vl = v + omega.cross(s);
        Scalar Fx, Fn;
        fin_force(h, rho, vl(0), vl(2), phi, Fx, Fn);
        add_point_force(s, Vector3(Fx, Scalar(0), Fn), w);
      }
    }
    if (vf.area > Scalar(0)) {
      const Scalar phi = -vf.control_effectiveness * rudder;
      for (int side = -1; side <= 1; side += 2) {
        const Vector3 s(vf.station, Scalar(0), Scalar(Real(side)) * vf.radial_offset);
        const Vector3 vl = v + omega.cross(s);
        Scalar Fx, Fn;
        fin_force(vf, rho, vl(0), vl(1), phi, Fx, Fn);
        add_point_force(s, Vector3(Fx, Fn, Scalar(0)), w);
      }
    }
    return w;
  }

  /// The coefficients it was built from.
  const AirshipAeroParameters<Scalar>& parameters() const noexcept { return params_; }

 private:
  static void add_point_force(const Vector3& s, const Vector3& F, Tangent& w) noexcept {
    w.template head<3>() += s.cross(F);
    w.template tail<3>() += F;
  }
  // Lift and drag of one fin from its in-plane velocity (ux, un) and angle offset phi.
  static void fin_force(const FinPairParameters<Scalar>& f,
                        const Scalar& rho,
                        const Scalar& ux,
                        const Scalar& un,
                        const Scalar& phi,
                        Scalar& Fx,
                        Scalar& Fn) noexcept {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const Scalar V2 = ux * ux + un * un;
    if (!(V2 > Scalar(0))) {
      Fx = Scalar(0);
      Fn = Scalar(0);
      return;
    }
    // sin(a + phi) cos(a + phi) = (sin 2a cos 2phi + cos 2a sin 2phi) / 2, with
    // sin 2a = 2 ux un / V^2, cos 2a = (ux^2 - un^2) / V^2: no atan2, smooth in (ux, un).
    const Scalar s2a = Scalar(2) * ux * un / V2;
    const Scalar c2a = (ux * ux - un * un) / V2;
    const Scalar CL = f.efficiency * f.lift_slope * Scalar(0.5) *
                      (s2a * cos(Scalar(2) * phi) + c2a * sin(Scalar(2) * phi));
    const Scalar CD = f.drag_coefficient + f.induced_drag_factor * CL * CL;
    const Scalar qS_over_V = Scalar(0.5) * rho * sqrt(V2) * f.area;  // (1/2 rho V^2 S) / V
    Fx = qS_over_V * (CL * un - CD * ux);
    Fn = qS_over_V * (-CL * ux - CD * un);
  }
  void set_nodes() noexcept {
    using std::cos;
    using std::sin;
    const Real kPi = Real(3.14159265358979323846);
    for (int i = 0; i < kNodes; ++i) {
      const Real theta = Real(i + 1) * kPi / Real(kNodes + 1);
      node_(i) = Scalar(cos(theta));
      const Real s = sin(theta);
      weight_(i) = Scalar(kPi / Real(kNodes + 1) * s * s);
    }
  }

  AirshipAeroParameters<Scalar> params_;
  Scalar a_ = Scalar(1);
  Scalar b_ = Scalar(1);
  Scalar area_ = Scalar(1);
  Eigen::Matrix<Scalar, kNodes, 1> node_;
  Eigen::Matrix<Scalar, kNodes, 1> weight_;
};

}  // namespace liedyn
