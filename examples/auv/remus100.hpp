// examples/auv/remus100.hpp: the REMUS 100 autonomous underwater vehicle as an EulerPoincare
// system, built with liedyn's public API only (the tutorial: docs/tutorial-auv.md).
//
//   (I_RB + I_A) xi' = ad*_xi (I_RB + I_A) xi - g^*dPi(g) + b_damp + b_lift + f(u),  g' = g xi
//
// Frames: NED inertial, FRD body; origin O at the centre of buoyancy (CB), as in Prestero's
// model. Twists xi = (p, q, r, u, v, w) and wrenches (K, M, N, X, Y, Z): ANGULAR FIRST. Every
// coefficient below is in Fossen's and Prestero's linear-first notation (X_udot, Y_v|v| ...);
// the conversion to liedyn's order is SE3::from_linear_first (P = [[0,I],[I,0]], docs/theory.md).
//
// Sources (the tutorial's parameter table gives each value its source and confidence):
//   [Pre01] T. Prestero, "Verification of a six-degree of freedom simulation model for the
//           REMUS autonomous underwater vehicle", MSc thesis, MIT/WHOI, 2001. The thesis itself
//           was not reachable; its tables are read in public transcriptions of its remus.m
//           (tables A.3-C.10), ArizaWilmerUTAS/Path-Following
//           REMUS.m, and Hall & Anstee, DSTO-TR-2576 (Sgarioto's coefficient file).
//   [Fos21] T. I. Fossen, "Handbook of Marine Craft Hydrodynamics and Motion Control", 2nd ed.,
//           Wiley 2021: C(nu) from M (Thm 3.2), restoring g(eta), and the low-speed linear
//           damping recipe of cybergalactic/PythonVehicleSimulator vehicles/remus100.py@25b1e15
//           (time constants 20/20/20 s, yaw 5 s, roll/pitch damping ratios 0.3/0.8, exp(-3 U)
//           fade in surge, sway and yaw); fin limit 20 deg from cybergalactic/MSS
//           VESSELS/models/remus100.m@248e0e6 (delta_max = deg2rad(20)).
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"
#include "liedyn/mechanics/buoyancy.hpp"
#include "liedyn/mechanics/euler_poincare.hpp"
#include "liedyn/mechanics/forces.hpp"
#include "liedyn/mechanics/gravity.hpp"
#include "liedyn/mechanics/inertia.hpp"
#include "liedyn/mechanics/potential.hpp"

namespace auv {

/// The REMUS 100 data of [Pre01] (origin at the CB, FRD axes, SI units), in Prestero's
/// linear-first hydrodynamic-derivative notation. Defaults are the published values; where the
/// transcriptions disagree the choice is stated (docs/tutorial-auv.md, "Parameters").
template <typename Scalar>
struct Remus100Parameters {
  // [snippet:parameters]
  // Mass properties [Pre01 Tables A.3, A.4]: origin O = CB, CG below it.
  Scalar m = Scalar(30.48);                    // mass [kg] (weight 299 N)
  Scalar buoyancy = Scalar(308);               // rho V g [N], measured: 9 N positively buoyant
  Scalar rho = Scalar(1030);                   // sea water [kg/m^3]
  Scalar x_g = Scalar(0), y_g = Scalar(0), z_g = Scalar(0.0196);  // CG from O [m]
  Scalar I_xx = Scalar(0.177), I_yy = Scalar(3.45), I_zz = Scalar(3.45);  // about O [kg m^2]
  // Added mass [Pre01 Table C.5] (kg, kg m/rad, kg m^2/rad).
  Scalar X_udot = Scalar(-0.93), Y_vdot = Scalar(-35.5), Z_wdot = Scalar(-35.5);
  Scalar K_pdot = Scalar(-0.0704), M_qdot = Scalar(-4.88), N_rdot = Scalar(-4.88);
  Scalar Y_rdot = Scalar(1.93), Z_qdot = Scalar(-1.93), M_wdot = Scalar(-1.93);
  Scalar N_vdot = Scalar(1.93);
  // Quadratic damping: axial drag, cross-flow drag, rolling resistance [Pre01 C.1-C.3].
  Scalar X_uu = Scalar(-1.62), Y_vv = Scalar(-131), Z_ww = Scalar(-131);  // kg/m
  Scalar K_pp = Scalar(-0.130), M_qq = Scalar(-188), N_rr = Scalar(-94.0);  // kg m^2/rad^2
  // Cross-flow coupling [Pre01 C.2]: Y_r|r|, Z_q|q| [kg m/rad^2], M_w|w|, N_v|v| [kg].
  Scalar Y_rr = Scalar(0.632), Z_qq = Scalar(-0.632), M_ww = Scalar(3.18), N_vv = Scalar(-3.18);
  // Body and fin lift, TOTAL coefficients of [Pre01] (added-mass, body-lift and fin parts).
  Scalar Y_uv = Scalar(-28.6), Z_uw = Scalar(-28.6);    // kg/m
  Scalar Y_ur = Scalar(5.22), Z_uq = Scalar(-5.22);     // kg/rad
  Scalar M_uw = Scalar(24.0), N_uv = Scalar(-24.0);     // kg
  Scalar M_uq = Scalar(-2.0), N_ur = Scalar(-2.0);      // kg m/rad
  // Control fins [Pre01 C.10] and propeller at its nominal setting [Pre01 C.9].
  Scalar Y_uudr = Scalar(9.64), Z_uuds = Scalar(-9.64);   // kg/(m rad)
  Scalar M_uuds = Scalar(-6.15), N_uudr = Scalar(-6.15);  // kg/rad
  Scalar X_prop = Scalar(3.86), K_prop = Scalar(-0.543);  // N, N m
  Scalar fin_limit = Scalar(0.3490658503988659);          // 20 deg [Fos21 remus100.m]
  // Low-speed linear damping, Fossen's recipe [Fos21 remus100.py].
  Scalar T_surge = Scalar(20), T_sway = Scalar(20), T_heave = Scalar(20), T_yaw = Scalar(5);
  Scalar zeta_roll = Scalar(0.3), zeta_pitch = Scalar(0.8);
  Scalar linear_fade = Scalar(3);   // D_11, D_22, D_66 scaled by exp(-3 U) [s/m]
  Scalar linear_scale = Scalar(1);  // 1: Fossen's linear damping on; 0: off
  // [/snippet]

  /// kNotFinite for a non-finite value, kInvalidArgument for m <= 0, rho <= 0, buoyancy < 0,
  /// non-positive time constants or negative damping ratios.
  liedyn::Status validate() const noexcept {
    const Scalar all[] = {m, buoyancy, rho, x_g, y_g, z_g, I_xx, I_yy, I_zz, X_udot, Y_vdot,
                          Z_wdot, K_pdot, M_qdot, N_rdot, Y_rdot, Z_qdot, M_wdot, N_vdot, X_uu,
                          Y_vv, Z_ww, K_pp, M_qq, N_rr, Y_rr, Z_qq, M_ww, N_vv, Y_uv, Z_uw, Y_ur,
                          Z_uq, M_uw, N_uv, M_uq, N_ur, Y_uudr, Z_uuds, M_uuds, N_uudr, X_prop,
                          K_prop, fin_limit, T_surge, T_sway, T_heave, T_yaw, zeta_roll,
                          zeta_pitch, linear_fade, linear_scale};
    for (const Scalar& a : all) {
      if (!liedyn::is_finite_scalar(a)) return liedyn::Status::kNotFinite;
    }
    if (!(m > Scalar(0)) || !(rho > Scalar(0)) || buoyancy < Scalar(0)) {
      return liedyn::Status::kInvalidArgument;
    }
    if (!(T_surge > Scalar(0)) || !(T_sway > Scalar(0)) || !(T_heave > Scalar(0)) ||
        !(T_yaw > Scalar(0)) || zeta_roll < Scalar(0) || zeta_pitch < Scalar(0) ||
        linear_fade < Scalar(0) || linear_scale < Scalar(0)) {
      return liedyn::Status::kInvalidArgument;
    }
    return liedyn::Status::kOk;
  }

  /// The CG from O [m].
  Eigen::Matrix<Scalar, 3, 1> r_g() const noexcept {
    return Eigen::Matrix<Scalar, 3, 1>(x_g, y_g, z_g);
  }
  /// The weight m g0 [N].
  Scalar weight() const noexcept { return m * Scalar(liedyn::kStandardGravity<Scalar>); }
};

/// The 6x6 added-mass matrix in Fossen's linear-first order (nu = (u, v, w, p, q, r)):
/// M_A = -[X_udot ... N_rdot] with the couplings Y_rdot, Z_qdot, M_wdot, N_vdot [Fos21 §6.3].
// [snippet:added_mass_linear_first]
template <typename Scalar>
Eigen::Matrix<Scalar, 6, 6> added_mass_linear_first(const Remus100Parameters<Scalar>& p) noexcept {
  Eigen::Matrix<Scalar, 6, 6> M_A = Eigen::Matrix<Scalar, 6, 6>::Zero();
  M_A(0, 0) = -p.X_udot;
  M_A(1, 1) = -p.Y_vdot;
  M_A(2, 2) = -p.Z_wdot;
  M_A(3, 3) = -p.K_pdot;
  M_A(4, 4) = -p.M_qdot;
  M_A(5, 5) = -p.N_rdot;
  M_A(1, 5) = -p.Y_rdot;  // sway force from yaw acceleration
  M_A(5, 1) = -p.N_vdot;  // yaw moment from sway acceleration
  M_A(2, 4) = -p.Z_qdot;  // heave force from pitch acceleration
  M_A(4, 2) = -p.M_wdot;  // pitch moment from heave acceleration
  return M_A;
}
// [/snippet]

/// b_damp(xi): linear (Fossen's low-speed recipe) plus quadratic (Prestero's axial, cross-flow
/// and rolling drag) damping, one coefficient per axis, so xi . b_damp <= 0: it only dissipates.
/// A Forces term (mechanics/forces.hpp) with no input.
template <typename Scalar>
class HullDamping {
 public:
  using Group = liedyn::SE3<Scalar>;
  using Input = liedyn::NoInput;
  using Tangent = typename Group::Tangent;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;

  HullDamping() noexcept : linear_(Vector6::Zero()), quadratic_(Vector6::Zero()), fade_(0) {}
  /// linear: (D_11 ... D_66) >= 0 [N s/m, N m s], quadratic: (X_uu ... N_rr) <= 0, in
  /// Fossen's (u, v, w, p, q, r) order; fade: D_11, D_22, D_66 scale by exp(-fade U).
  HullDamping(const Vector6& linear, const Vector6& quadratic, const Scalar& fade) noexcept
      : linear_(linear), quadratic_(quadratic), fade_(fade) {}

  // [snippet:damping]
  Tangent wrench(const typename Group::Element& /*g*/, const Tangent& xi, const Input& /*u*/,
                 const Scalar& /*t*/) const noexcept {
    using std::abs;
    using std::exp;
    using std::sqrt;
    // Fossen's nu = (u, v, w, p, q, r) is liedyn's xi = (p, q, r, u, v, w) reordered:
    // nu(i) = xi(kFromNu[i]); the same index map takes the load (X..N) to (K, M, N, X, Y, Z).
    constexpr int kFromNu[6] = {3, 4, 5, 0, 1, 2};
    const Scalar speed = sqrt(xi(3) * xi(3) + xi(4) * xi(4) + xi(5) * xi(5));
    const Scalar fade = exp(-fade_ * speed);  // Fossen: these linear terms vanish at speed
    const Scalar scale[6] = {fade, fade, Scalar(1), Scalar(1), Scalar(1), fade};
    Tangent load;  // X = -D_11 u + X_uu u|u|, ..., N = -D_66 r + N_rr r|r|
    for (int i = 0; i < 6; ++i) {
      const Scalar nu_i = xi(kFromNu[i]);
      load(kFromNu[i]) = -scale[i] * linear_(i) * nu_i + quadratic_(i) * nu_i * abs(nu_i);
    }
    return load;  // (K, M, N, X, Y, Z)
  }
  // [/snippet]

  const Vector6& linear() const noexcept { return linear_; }
  const Vector6& quadratic() const noexcept { return quadratic_; }

 private:
  Vector6 linear_;
  Vector6 quadratic_;
  Scalar fade_;
};

/// b_lift(xi): Prestero's body and fin lift and the cross-flow coupling terms, which are not
/// sign-definite (they can feed energy in: a lifting body at an angle of attack). The added-mass
/// parts of his u-v, u-w, u-q, u-r coefficients are NOT included: the Kirchhoff term
/// ad*_xi (I_A xi) of eq. 19 produces them (Munk moment, docs/theory.md#munk-moment).
template <typename Scalar>
class HullLift {
 public:
  using Group = liedyn::SE3<Scalar>;
  using Input = liedyn::NoInput;
  using Tangent = typename Group::Tangent;

  HullLift() noexcept = default;
  explicit HullLift(const Remus100Parameters<Scalar>& p) noexcept
      : Y_uv_(p.Y_uv),
        Z_uw_(p.Z_uw),
        // [snippet:lift_minus_added_mass]
        // Prestero's totals minus the added-mass parts that ad*_xi (I_A xi) already gives
        // [Fos21 Thm 3.2]: Y_ur,a = X_udot, Z_uq,a = -X_udot, M_uw,a = -(Z_wdot - X_udot),
        // N_uv,a = -(X_udot - Y_vdot), M_uq,a = -Z_qdot, N_ur,a = Y_rdot.
        Y_ur_(p.Y_ur - p.X_udot),
        Z_uq_(p.Z_uq + p.X_udot),
        M_uw_(p.M_uw + (p.Z_wdot - p.X_udot)),
        N_uv_(p.N_uv + (p.X_udot - p.Y_vdot)),
        M_uq_(p.M_uq + p.Z_qdot),
        N_ur_(p.N_ur - p.Y_rdot),
        // [/snippet]
        Y_rr_(p.Y_rr),
        Z_qq_(p.Z_qq),
        M_ww_(p.M_ww),
        N_vv_(p.N_vv) {}

  Tangent wrench(const typename Group::Element& /*g*/, const Tangent& xi, const Input& /*u*/,
                 const Scalar& /*t*/) const noexcept {
    using std::abs;
    const Scalar q = xi(1), r = xi(2), u = xi(3), v = xi(4), w = xi(5);
    const Scalar Y = Y_uv_ * u * v + Y_ur_ * u * r + Y_rr_ * r * abs(r);
    const Scalar Z = Z_uw_ * u * w + Z_uq_ * u * q + Z_qq_ * q * abs(q);
    const Scalar M = M_uw_ * u * w + M_uq_ * u * q + M_ww_ * w * abs(w);
    const Scalar N = N_uv_ * u * v + N_ur_ * u * r + N_vv_ * v * abs(v);
    Tangent load;
    load << Scalar(0), M, N, Scalar(0), Y, Z;  // angular first: (K, M, N, X, Y, Z)
    return load;
  }

 private:
  Scalar Y_uv_{0}, Z_uw_{0}, Y_ur_{0}, Z_uq_{0}, M_uw_{0}, N_uv_{0}, M_uq_{0}, N_ur_{0};
  Scalar Y_rr_{0}, Z_qq_{0}, M_ww_{0}, N_vv_{0};
};

/// The command: (propeller thrust T [N], stern-plane angle delta_s [rad], rudder angle
/// delta_r [rad]). Positive delta_s pitches the nose down; positive delta_r yaws to port.
template <typename Scalar>
using Command = Eigen::Matrix<Scalar, 3, 1>;

/// f(u): the propeller (thrust along +x, its reaction torque K = (K_prop/X_prop) T about x)
/// and the fins (Prestero's u^2 delta lift force and moment). A Forces term with an input.
template <typename Scalar>
class Actuators {
 public:
  using Group = liedyn::SE3<Scalar>;
  using Input = Command<Scalar>;
  using Tangent = typename Group::Tangent;

  Actuators() noexcept = default;
  explicit Actuators(const Remus100Parameters<Scalar>& p) noexcept
      : torque_per_thrust_(p.K_prop / p.X_prop),
        Y_uudr_(p.Y_uudr),
        Z_uuds_(p.Z_uuds),
        M_uuds_(p.M_uuds),
        N_uudr_(p.N_uudr) {}

  // [snippet:actuators]
  Tangent wrench(const typename Group::Element& /*g*/, const Tangent& xi, const Input& cmd,
                 const Scalar& /*t*/) const noexcept {
    const Scalar thrust = cmd(0), delta_s = cmd(1), delta_r = cmd(2);
    const Scalar uu = xi(3) * xi(3);  // fin lift grows with the square of the surge speed
    Tangent load;  // angular first: (K, M, N, X, Y, Z)
    load << torque_per_thrust_ * thrust, M_uuds_ * uu * delta_s, N_uudr_ * uu * delta_r,  // torque
        thrust, Y_uudr_ * uu * delta_r, Z_uuds_ * uu * delta_s;                            // force
    return load;
  }
  // [/snippet]

 private:
  Scalar torque_per_thrust_{0}, Y_uudr_{0}, Z_uuds_{0}, M_uuds_{0}, N_uudr_{0};
};

template <typename Scalar>
using Group = liedyn::SE3<Scalar>;
template <typename Scalar>
using Restoring = liedyn::PotentialSum<Group<Scalar>, liedyn::UniformGravity<Group<Scalar>>,
                                       liedyn::Buoyancy<Group<Scalar>>>;
template <typename Scalar>
using Loads = liedyn::ForceSum<Group<Scalar>, HullDamping<Scalar>, HullLift<Scalar>,
                               Actuators<Scalar>>;
/// The REMUS 100: an EulerPoincare system on SE(3) (a liedyn System).
template <typename Scalar>
using Remus100 = liedyn::EulerPoincare<Group<Scalar>, liedyn::Inertia<Group<Scalar>>,
                                       Restoring<Scalar>, Loads<Scalar>>;

/// The linear damping diagonal (D_11 ... D_66) of Fossen's recipe, from the diagonal of the
/// total mass matrix M = M_RB + M_A (linear-first): D_ii = M_ii / T_i for surge, sway, heave and
/// yaw; D_44 = 2 zeta_roll w_roll M_44 and D_55 = 2 zeta_pitch w_pitch M_55 with the restoring
/// frequencies w^2 = W (z_g - z_b) / M_ii (z_b = 0: O is the CB).
template <typename Scalar>
Eigen::Matrix<Scalar, 6, 1> linear_damping(const Remus100Parameters<Scalar>& p,
                                           const Eigen::Matrix<Scalar, 6, 6>& M) noexcept {
  using std::sqrt;
  using std::abs;
  const Scalar W = p.weight();
  Eigen::Matrix<Scalar, 6, 1> d;
  d(0) = M(0, 0) / p.T_surge;
  d(1) = M(1, 1) / p.T_sway;
  d(2) = M(2, 2) / p.T_heave;
  d(3) = Scalar(2) * p.zeta_roll * sqrt(W * abs(p.z_g) / M(3, 3)) * M(3, 3);
  d(4) = Scalar(2) * p.zeta_pitch * sqrt(W * abs(p.z_g) / M(4, 4)) * M(4, 4);
  d(5) = M(5, 5) / p.T_yaw;
  return p.linear_scale * d;
}

/// Builds the REMUS 100 from its parameters. Status from validate() and from the library's
/// checked builders (inertia symmetric positive definite, finite potentials); `out` is written
/// only on kOk.
template <typename Scalar>
liedyn::Status make_remus100(const Remus100Parameters<Scalar>& p, Remus100<Scalar>& out) noexcept {
  using G = Group<Scalar>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  liedyn::Status s = p.validate();
  if (!liedyn::ok(s)) return s;

  // [snippet:inertia]
  // Rigid body about O: Prestero gives J about O, rigid_body_inertia takes J about the CG,
  // so undo the parallel-axis shift: Jc = J_O - m (r^T r I - r r^T) (docs/theory.md).
  const Eigen::Matrix<Scalar, 3, 1> r_g = p.r_g();
  const Matrix3 J_O = Eigen::Matrix<Scalar, 3, 1>(p.I_xx, p.I_yy, p.I_zz).asDiagonal();
  const Matrix3 J_c =
      J_O - p.m * (r_g.squaredNorm() * Matrix3::Identity() - r_g * r_g.transpose());
  liedyn::Inertia<G> rigid;
  s = liedyn::rigid_body_inertia(p.m, J_c, r_g, rigid);
  if (!liedyn::ok(s)) return s;
  // Added mass: Fossen's linear-first M_A, reordered angular-first (P M_A P).
  liedyn::Inertia<G> total;
  s = rigid.with_added(G::from_linear_first(added_mass_linear_first(p)), total);
  if (!liedyn::ok(s)) return s;
  // [/snippet]

  // [snippet:restoring]
  // Weight m g0 at the CG, buoyancy rho V g0 at the CB (= O): PotentialSum of the two.
  liedyn::UniformGravity<G> gravity;
  s = liedyn::UniformGravity<G>::make(p.m, r_g, gravity);
  if (!liedyn::ok(s)) return s;
  liedyn::Buoyancy<G> buoyancy;
  const Scalar volume = p.buoyancy / (p.rho * Scalar(liedyn::kStandardGravity<Scalar>));
  s = liedyn::Buoyancy<G>::make(p.rho, volume, G::Vector3::Zero().eval(), buoyancy);
  if (!liedyn::ok(s)) return s;
  // [/snippet]

  const Eigen::Matrix<Scalar, 6, 1> quadratic =
      (Eigen::Matrix<Scalar, 6, 1>() << p.X_uu, p.Y_vv, p.Z_ww, p.K_pp, p.M_qq, p.N_rr)
          .finished();
  const HullDamping<Scalar> damping(
      linear_damping(p, G::to_linear_first(total.matrix())), quadratic, p.linear_fade);
  out = Remus100<Scalar>(total, Restoring<Scalar>(gravity, buoyancy),
                         Loads<Scalar>(damping, HullLift<Scalar>(p), Actuators<Scalar>(p)));
  return liedyn::Status::kOk;
}

/// Prestero's vehicle in an ideal fluid: no damping, no lift, neutral buoyancy (B = W). With no
/// input its total energy (added mass included) is conserved.
template <typename Scalar>
Remus100Parameters<Scalar> ideal_fluid(Remus100Parameters<Scalar> p) noexcept {
  p.buoyancy = p.weight();
  p.X_uu = p.Y_vv = p.Z_ww = p.K_pp = p.M_qq = p.N_rr = Scalar(0);
  p.Y_rr = p.Z_qq = p.M_ww = p.N_vv = Scalar(0);
  p.linear_scale = Scalar(0);
  // Totals equal to the added-mass parts: the lift term is then exactly zero.
  p.Y_uv = p.Z_uw = Scalar(0);
  p.Y_ur = p.X_udot;
  p.Z_uq = -p.X_udot;
  p.M_uw = -(p.Z_wdot - p.X_udot);
  p.N_uv = -(p.X_udot - p.Y_vdot);
  p.M_uq = -p.Z_qdot;
  p.N_ur = p.Y_rdot;
  return p;
}

/// As ideal_fluid, but with the hull damping (linear and quadratic) kept: dissipative only.
template <typename Scalar>
Remus100Parameters<Scalar> damped_only(const Remus100Parameters<Scalar>& prestero) noexcept {
  Remus100Parameters<Scalar> p = ideal_fluid(prestero);
  p.X_uu = prestero.X_uu;
  p.Y_vv = prestero.Y_vv;
  p.Z_ww = prestero.Z_ww;
  p.K_pp = prestero.K_pp;
  p.M_qq = prestero.M_qq;
  p.N_rr = prestero.N_rr;
  p.linear_scale = prestero.linear_scale;
  return p;
}

/// ZYX Euler angles (roll phi, pitch theta, yaw psi) [rad] of R = Rz(psi) Ry(theta) Rx(phi)
/// (docs/theory.md#conventions), for logging and for the autopilot; theta in [-pi/2, pi/2].
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> euler_zyx(const Eigen::Matrix<Scalar, 3, 3>& R) noexcept {
  using std::asin;
  using std::atan2;
  using std::max;
  using std::min;
  const Scalar s = min(Scalar(1), max(Scalar(-1), -R(2, 0)));
  return Eigen::Matrix<Scalar, 3, 1>(atan2(R(2, 1), R(2, 2)), asin(s), atan2(R(1, 0), R(0, 0)));
}

}  // namespace auv
