// tests/examples/auv_test.cpp: the REMUS 100 of examples/auv (docs/tutorial-auv.md).
//   * its acceleration equals an independent Fossen-form model written out here
//     (linear first: M nu' + C_RB(nu) nu + C_A(nu) nu + D(nu) nu + g(eta) = tau, docs/theory.md
//     with D added) on 1000 seeded random states, to 1e-10 relative;
//   * the Kirchhoff term ad*_xi (I_A xi) reproduces Prestero's tabulated added-mass cross terms;
//   * ideal fluid, no input, neutral buoyancy: the total energy (added mass included) is
//     conserved to the integrator's order (CG4 and RK4: error ratio ~16 on halving dt);
//   * with the hull damping on, the energy never increases (rate <= 0 at random states, and step
//     by step along a trajectory);
//   * the depth-and-heading autopilot settles a 10 m depth step and a 90-degree heading step;
//   * float agrees with double, bad parameters give a Status, a step does not allocate.
// Every tolerance derives from Tolerance<Scalar> or is a stated requirement of the example (docs/tutorial-auv.md).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Core>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "../../examples/auv/autopilot.hpp"
#include "../../examples/auv/remus100.hpp"
#include "../../examples/auv/scenario.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"

namespace {

using Matrix3d = Eigen::Matrix3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector3d = Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using SE3d = liedyn::SE3<double>;
using SO3d = liedyn::SO3<double>;
using Model = auv::Remus100<double>;
using State = Model::State;
using Params = auv::Remus100Parameters<double>;

constexpr std::uint32_t kSeed = 20010501u;  // the engine is specified; its output is used raw
constexpr int kSamples = 1000;
constexpr double kEps = liedyn::Tolerance<double>::kEps;

double uniform(std::mt19937& rng, double lo, double hi) {
  const double unit = static_cast<double>(rng()) / static_cast<double>(std::mt19937::max());
  return lo + (hi - lo) * unit;
}

Matrix3d S(const Vector3d& a) { return SO3d::hat(a); }  // Fossen's S(.) = hat(.)

// ---- Fossen's form, linear first, from [Fos21] and Prestero, independently of the model ----

/// C(nu) of a symmetric 6x6 M [Fos21 Thm 3.2]; docs/theory.md#fossen-form.
Matrix6d coriolis(const Matrix6d& M, const Vector6d& nu) {
  const Vector3d nu1 = nu.head<3>(), nu2 = nu.tail<3>();
  const Vector3d a = M.topLeftCorner<3, 3>() * nu1 + M.topRightCorner<3, 3>() * nu2;
  const Vector3d b = M.bottomLeftCorner<3, 3>() * nu1 + M.bottomRightCorner<3, 3>() * nu2;
  Matrix6d C = Matrix6d::Zero();
  C.topRightCorner<3, 3>() = -S(a);
  C.bottomLeftCorner<3, 3>() = -S(a);
  C.bottomRightCorner<3, 3>() = -S(b);
  return C;
}

struct Fossen {
  Matrix6d M_RB, M_A, M;
  Vector6d d_lin;  // linear damping diagonal before the speed fade
  Params p;

  explicit Fossen(const Params& q) : p(q) {
    const Vector3d r_g(q.x_g, q.y_g, q.z_g);
    const Matrix3d I_o = Vector3d(q.I_xx, q.I_yy, q.I_zz).asDiagonal();  // about CO [Pre01]
    M_RB.setZero();
    M_RB.topLeftCorner<3, 3>() = q.m * Matrix3d::Identity();
    M_RB.topRightCorner<3, 3>() = -q.m * S(r_g);
    M_RB.bottomLeftCorner<3, 3>() = q.m * S(r_g);
    M_RB.bottomRightCorner<3, 3>() = I_o;
    // M_A = -[hydrodynamic derivatives]; rows X Y Z K M N, columns u v w p q r.
    M_A.setZero();
    M_A(0, 0) = -q.X_udot;
    M_A(1, 1) = -q.Y_vdot;
    M_A(1, 5) = -q.Y_rdot;
    M_A(2, 2) = -q.Z_wdot;
    M_A(2, 4) = -q.Z_qdot;
    M_A(3, 3) = -q.K_pdot;
    M_A(4, 2) = -q.M_wdot;
    M_A(4, 4) = -q.M_qdot;
    M_A(5, 1) = -q.N_vdot;
    M_A(5, 5) = -q.N_rdot;
    M = M_RB + M_A;
    // Fossen's low-speed linear damping (PythonVehicleSimulator remus100.py).
    const double W = q.m * 9.80665;
    const double w_roll = std::sqrt(W * q.z_g / M(3, 3));
    const double w_pitch = std::sqrt(W * q.z_g / M(4, 4));
    d_lin << M(0, 0) / q.T_surge, M(1, 1) / q.T_sway, M(2, 2) / q.T_heave,
        2.0 * q.zeta_roll * w_roll * M(3, 3), 2.0 * q.zeta_pitch * w_pitch * M(4, 4),
        M(5, 5) / q.T_yaw;
    d_lin *= q.linear_scale;
  }

  /// D(nu) nu: minus the damping, cross-flow and lift forces of Prestero's model. His lift
  /// coefficients are totals that include added-mass cross terms (his Tables C.6, C.8); here
  /// those parts live in C_A(nu) nu, so they are taken out of the totals.
  Vector6d damping_times_nu(const Vector6d& nu) const {
    const double u = nu(0), v = nu(1), w = nu(2), pp = nu(3), q = nu(4), r = nu(5);
    const double U = std::sqrt(u * u + v * v + w * w);
    const double fade = std::exp(-p.linear_fade * U);
    Vector6d F;  // X Y Z K M N: the hydrodynamic loads
    F(0) = p.X_uu * u * std::abs(u) - fade * d_lin(0) * u;
    F(1) = p.Y_vv * v * std::abs(v) - fade * d_lin(1) * v + p.Y_rr * r * std::abs(r) +
           p.Y_uv * u * v + (p.Y_ur - p.X_udot) * u * r;
    F(2) = p.Z_ww * w * std::abs(w) - d_lin(2) * w + p.Z_qq * q * std::abs(q) +
           p.Z_uw * u * w + (p.Z_uq + p.X_udot) * u * q;
    F(3) = p.K_pp * pp * std::abs(pp) - d_lin(3) * pp;
    F(4) = p.M_qq * q * std::abs(q) - d_lin(4) * q + p.M_ww * w * std::abs(w) +
           (p.M_uw + (p.Z_wdot - p.X_udot)) * u * w + (p.M_uq + p.Z_qdot) * u * q;
    F(5) = p.N_rr * r * std::abs(r) - fade * d_lin(5) * r + p.N_vv * v * std::abs(v) +
           (p.N_uv + (p.X_udot - p.Y_vdot)) * u * v + (p.N_ur - p.Y_rdot) * u * r;
    return -F;
  }

  /// g(eta) = -[f_g + f_b; r_g x f_g + r_b x f_b] [Fos21 §4.1], r_b = 0 (origin at the CB).
  Vector6d restoring(const Matrix3d& R) const {
    const double W = p.m * 9.80665;
    const Vector3d f_g = R.transpose() * Vector3d(0, 0, W);
    const Vector3d f_b = -(R.transpose() * Vector3d(0, 0, p.buoyancy));
    Vector6d g;
    g.head<3>() = -(f_g + f_b);
    g.tail<3>() = -Vector3d(p.x_g, p.y_g, p.z_g).cross(f_g);
    return g;
  }

  /// tau: propeller and fins (Prestero's u^2 delta fin model).
  Vector6d control(const Vector6d& nu, const Vector3d& cmd) const {
    const double uu = nu(0) * nu(0);
    Vector6d tau;
    tau << cmd(0), p.Y_uudr * uu * cmd(2), p.Z_uuds * uu * cmd(1), p.K_prop / p.X_prop * cmd(0),
        p.M_uuds * uu * cmd(1), p.N_uudr * uu * cmd(2);
    return tau;
  }

  Vector6d nu_dot(const Matrix3d& R, const Vector6d& nu, const Vector3d& cmd) const {
    const Vector6d rhs = control(nu, cmd) - coriolis(M_RB, nu) * nu - coriolis(M_A, nu) * nu -
                         damping_times_nu(nu) - restoring(R);
    return M.fullPivLu().solve(rhs);
  }
};

State random_state(std::mt19937& rng) {
  State y{SE3d::identity(), Vector6d::Zero()};
  const Vector3d phi(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
  y.g.R = SO3d::exp(phi);
  y.g.p = Vector3d(uniform(rng, -50, 50), uniform(rng, -50, 50), uniform(rng, 0, 100));
  // (p, q, r, u, v, w): rates to 1 rad/s, surge -0.5..2.5 m/s, sway/heave to 1 m/s.
  y.x << uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -0.5, 2.5),
      uniform(rng, -1, 1), uniform(rng, -1, 1);
  return y;
}

Model build(const Params& p) {
  Model model;
  EXPECT_EQ(auv::make_remus100(p, model), liedyn::Status::kOk);
  return model;
}

// ---------------------------------------------------------------------------------------------

TEST(Remus100Test, AccelerationEqualsFossenForm) {
  const Params p;
  const Model model = build(p);
  const Fossen fossen(p);
  std::mt19937 rng{kSeed};
  double worst = 0;
  for (int i = 0; i < kSamples; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << " sample " << i);
    const State y = random_state(rng);
    const Vector3d cmd(uniform(rng, 0, 10), uniform(rng, -0.35, 0.35), uniform(rng, -0.35, 0.35));
    const Vector6d nu = SE3d::to_linear_first(y.x);
    const Vector6d expected = fossen.nu_dot(y.g.R, nu, cmd);
    const Vector6d got = SE3d::to_linear_first(model.acceleration(y, cmd, 0.0));
    const double err = (got - expected).norm() / expected.norm();
    worst = std::max(worst, err);
    ASSERT_LE(err, 1e-10);  // the tutorial's agreement bound (docs/tutorial-auv.md)
  }
  std::printf("[ worst ] REMUS 100 vs Fossen form, %d states: %.3g relative\n", kSamples, worst);
}

TEST(Remus100Test, FossenCrossCheckCatchesAWrongAddedMassOrder) {
  // Negative control: the same added mass left in linear-first order (no P M_A P) must fail.
  const Params p;
  Model wrong;
  {
    liedyn::Inertia<SE3d> rigid, total;
    const Vector3d r_g = p.r_g();
    const Matrix3d J_O = Vector3d(p.I_xx, p.I_yy, p.I_zz).asDiagonal();
    const Matrix3d J_c =
        J_O - p.m * (r_g.squaredNorm() * Matrix3d::Identity() - r_g * r_g.transpose());
    ASSERT_EQ(liedyn::rigid_body_inertia(p.m, J_c, r_g, rigid), liedyn::Status::kOk);
    ASSERT_EQ(rigid.with_added(auv::added_mass_linear_first(p), total), liedyn::Status::kOk);
    const Model right = build(p);
    wrong = Model(total, right.potential(), right.forces());
  }
  const Fossen fossen(p);
  std::mt19937 rng{kSeed};
  const State y = random_state(rng);
  const Vector3d cmd(4, 0.1, -0.1);
  const Vector6d expected = fossen.nu_dot(y.g.R, SE3d::to_linear_first(y.x), cmd);
  const Vector6d got = SE3d::to_linear_first(wrong.acceleration(y, cmd, 0.0));
  EXPECT_GT((got - expected).norm() / expected.norm(), 1e-3);
}

TEST(Remus100Test, KirchhoffTermReproducesPresteroAddedMassCrossTerms) {
  // ad*_xi (I_A xi) for xi with only two nonzero components isolates one cross term. Prestero's
  // Tables C.6 and C.8 print them to 3 significant figures: the computed value must round to
  // the printed one (half a unit of the last printed digit).
  const Params p;
  const Matrix6d I_A = SE3d::from_linear_first(auv::added_mass_linear_first(p));
  auto load = [&](const Vector6d& nu) {  // linear-first load (X..N) of the added mass
    const Vector6d xi = SE3d::from_linear_first(nu);
    return Vector6d(SE3d::to_linear_first(SE3d::coad_apply(xi, I_A * xi)));
  };
  auto nu_of = [](int i, int j) {
    Vector6d nu = Vector6d::Zero();
    nu(i) = 1;
    nu(j) = 1;
    return nu;
  };
  struct Entry {
    const char* name;
    int row, i, j;  // load row; velocity components (u v w p q r = 0..5)
    double printed, half_unit;
  };
  const Entry table[] = {
      {"Y_ura", 1, 0, 5, -0.930, 0.0005},  {"Z_uqa", 2, 0, 4, 0.930, 0.0005},
      {"M_uwa", 4, 0, 2, 34.6, 0.05},      {"N_uva", 5, 0, 1, -34.6, 0.05},
      {"M_uqa", 4, 0, 4, 1.93, 0.005},     {"N_ura", 5, 0, 5, 1.93, 0.005},
      {"X_wq", 0, 2, 4, -35.5, 0.05},      {"X_vr", 0, 1, 5, 35.5, 0.05},
      {"Y_wp", 1, 2, 3, 35.5, 0.05},       {"Z_vp", 2, 1, 3, -35.5, 0.05},
  };
  for (const Entry& e : table) {
    SCOPED_TRACE(e.name);
    // The product term of (i, j): F(e_i + e_j) - F(e_i) - F(e_j).
    Vector6d ei = Vector6d::Zero(), ej = Vector6d::Zero();
    ei(e.i) = 1;
    ej(e.j) = 1;
    const double coefficient = (load(nu_of(e.i, e.j)) - load(ei) - load(ej))(e.row);
    EXPECT_NEAR(coefficient, e.printed, e.half_unit);
  }
}

/// max over the trajectory of |E(t) - E(0)| for n steps of Method over [0, T], no input.
template <template <typename> class Method>
double worst_energy_error(const Model& model, const State& y0, double T, int n) {
  const double h = T / n, E0 = model.energy(y0);
  const Vector3d zero = Vector3d::Zero();
  State y = y0;
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    State next;
    EXPECT_EQ(Method<Model>::step(model, y, zero, k * h, h, next), liedyn::Status::kOk);
    y = next;
    worst = std::max(worst, std::abs(model.energy(y) - E0));
  }
  return worst;
}

State disturbed_state() {
  State y{SE3d::identity(), Vector6d::Zero()};
  y.g.R = SO3d::exp(Vector3d(0.3, 0.2, 0.1));
  y.g.p = Vector3d(0, 0, 10);
  y.x << 0.3, -0.2, 0.25, 1.5, 0.2, -0.1;  // (p, q, r, u, v, w)
  return y;
}

template <template <typename> class Method>
void expect_fourth_order_energy(const char* name) {
  const Params p = auv::ideal_fluid(Params());
  const Model model = build(p);
  const State y0 = disturbed_state();
  const double E_rest = -p.weight() * p.z_g;  // upright, at rest (B = W: no depth dependence)
  const double scale = model.energy(y0) - E_rest;  // relative to the disturbance energy
  // 5 s (about 4 roll periods of the CG-below-CB pendulum, 2 pi/4.9 s); dt 12.5/6.25/3.125 ms,
  // where the error is asymptotic (at 50 ms the ratios are still 11-23).
  const double T = 5;
  const int n[3] = {400, 800, 1600};
  double err[3];
  for (int k = 0; k < 3; ++k) err[k] = worst_energy_error<Method>(model, y0, T, n[k]) / scale;
  const double r1 = err[0] / err[1], r2 = err[1] / err[2];
  std::printf("[ energy ] %s, T = %g s: dt %.4g/%.4g/%.4g s -> max |dE|/(E0 - E_rest) "
              "%.3e/%.3e/%.3e, ratios %.2f %.2f\n",
              name, T, T / n[0], T / n[1], T / n[2], err[0], err[1], err[2], r1, r2);
  EXPECT_GT(err[2], 1e4 * kEps);  // the finest error is still truncation, not rounding
  EXPECT_NEAR(r1, 16.0, 3.0);     // order 4: 2^4
  EXPECT_NEAR(r2, 16.0, 2.0);
}

TEST(Remus100Test, IdealFluidEnergyConservedToFourthOrderCG4) {
  expect_fourth_order_energy<liedyn::CG4>("CG4");
}

TEST(Remus100Test, IdealFluidEnergyConservedToFourthOrderRK4) {
  // RK4 in the embedding, projected after every step (unprojected, its drift off SO(3) trips
  // the step's on-group check at 50 ms steps).
  expect_fourth_order_energy<liedyn::RK4Projected>("RK4Projected");
}

TEST(Remus100Test, DampingOnlyRemovesEnergyAtRandomStates) {
  // dE/dt = xi . (I xi') + <g^*dPi, xi> = xi . b (docs/theory.md#conservation-laws): with damping
  // only, <= 0.
  const Model model = build(auv::damped_only(Params()));
  std::mt19937 rng{kSeed + 1};
  for (int i = 0; i < kSamples; ++i) {
    SCOPED_TRACE(::testing::Message() << "sample " << i);
    const State y = random_state(rng);
    const Vector6d a = model.acceleration(y, Vector3d::Zero(), 0.0);
    const double K_dot = y.x.dot(model.inertia().apply(a));
    const double Pi_dot = model.potential().differential(y.g).dot(y.x);
    const double scale = y.x.dot(model.inertia().apply(y.x));  // 2 K
    EXPECT_LE(K_dot + Pi_dot, 64 * kEps * scale);
  }
}

TEST(Remus100Test, DampingOnlyEnergyNeverIncreasesAlongATrajectory) {
  const Params p = auv::damped_only(Params());
  const Model model = build(p);
  State y = disturbed_state();
  const double h = 0.02;
  const double E_rest = -p.weight() * p.z_g;
  const double E0 = model.energy(y);
  double E = E0;
  for (int k = 0; k < 3000; ++k) {  // 60 s
    State next;
    ASSERT_EQ(liedyn::CG4<Model>::step(model, y, Vector3d::Zero(), k * h, h, next),
              liedyn::Status::kOk);
    y = next;
    const double E_next = model.energy(y);
    ASSERT_LE(E_next, E + 64 * kEps * (E0 - E_rest)) << "step " << k;
    E = E_next;
  }
  std::printf("[ energy ] damped, 60 s: (E - E_rest) from %.4f J to %.3e J\n", E0 - E_rest,
              E - E_rest);
  EXPECT_LT(E - E_rest, 1e-3 * (E0 - E_rest));  // and it really dissipates
}

struct StepResponse {
  double settling = -1, overshoot = 0;
};

TEST(Remus100Test, AutopilotSettlesDepthAndHeadingSteps) {
  const Params p;
  const auv::AutopilotGains<double> gains;
  const auv::Mission<double> mission;
  StepResponse depth, heading;
  double z_max = -1e300, psi_max = -1e300, worst_roll = 0, depth_loss = 0;
  const double z_target = mission.z0 + mission.depth_step;
  const liedyn::Status s = auv::fly(p, gains, mission, [&](const auv::Sample<double>& x) {
    const Vector3d rpy = auv::euler_zyx<double>(x.y.g.R);
    const double z = x.y.g.p(2);
    worst_roll = std::max(worst_roll, std::abs(rpy(0)));
    if (x.t >= mission.depth_step_time) {
      if (std::abs(z - z_target) > 0.02 * mission.depth_step) depth.settling = x.t;
      z_max = std::max(z_max, z);
    }
    if (x.t >= mission.heading_step_time) {
      if (std::abs(rpy(2) - mission.heading_step) > 0.02 * mission.heading_step) {
        heading.settling = x.t;
      }
      psi_max = std::max(psi_max, rpy(2));
      depth_loss = std::max(depth_loss, std::abs(z - z_target));
    }
  });
  ASSERT_EQ(s, liedyn::Status::kOk);
  depth.settling -= mission.depth_step_time;
  heading.settling -= mission.heading_step_time;
  depth.overshoot = (z_max - z_target) / mission.depth_step;
  heading.overshoot = (psi_max - mission.heading_step) / mission.heading_step;
  std::printf(
      "[ autopilot ] depth 10 m: 2%% settling %.2f s, overshoot %.2f%%; heading 90 deg: 2%% "
      "settling %.2f s, overshoot %.2f%%; largest roll %.1f deg; depth excursion in the turn "
      "%.3f m\n",
      depth.settling, 100 * depth.overshoot, heading.settling, 100 * heading.overshoot,
      57.29577951308232 * worst_roll, depth_loss);
  // Bounds: the measured values (23.6 s, 1.5 %, 28.4 s, 3.7 %) with a margin for platform
  // rounding; a controller that rings or winds up fails them.
  EXPECT_LT(depth.settling, 30.0);
  EXPECT_LT(depth.overshoot, 0.03);
  EXPECT_LT(heading.settling, 35.0);
  EXPECT_LT(heading.overshoot, 0.06);
  EXPECT_GT(depth.settling, 10.0);  // 10 m at 20 deg and 1.5 m/s takes > 19 s: not a no-op
}

TEST(Remus100Test, FloatModelAgreesWithDouble) {
  auv::Remus100<float> model_f;
  ASSERT_EQ(auv::make_remus100(auv::Remus100Parameters<float>(), model_f), liedyn::Status::kOk);
  const Model model = build(Params());
  std::mt19937 rng{kSeed + 2};
  // A 6x6 solve with cond(I) ~ 270 (0.25 ... 66): the float error is a few hundred eps_f.
  const double tol = 4096.0 * static_cast<double>(liedyn::Tolerance<float>::kEps);
  for (int i = 0; i < 100; ++i) {
    const State y = random_state(rng);
    auv::Remus100<float>::State yf{{y.g.R.cast<float>(), y.g.p.cast<float>()}, y.x.cast<float>()};
    const Vector3d cmd(5, 0.1, -0.2);
    const Vector6d a = model.acceleration(y, cmd, 0.0);
    const Vector6d af = model_f.acceleration(yf, cmd.cast<float>(), 0.0f).cast<double>();
    EXPECT_LE((af - a).norm() / a.norm(), tol) << "sample " << i;
  }
}

TEST(Remus100Test, BadParametersGiveAStatus) {
  Model model;
  Params p;
  p.m = 0;
  EXPECT_EQ(auv::make_remus100(p, model), liedyn::Status::kInvalidArgument);
  p = Params();
  p.Y_vdot = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(auv::make_remus100(p, model), liedyn::Status::kNotFinite);
  p = Params();
  p.I_xx = -1;  // J_O not positive definite
  EXPECT_EQ(auv::make_remus100(p, model), liedyn::Status::kNotPositiveDefinite);
  p = Params();
  p.T_yaw = 0;
  EXPECT_EQ(auv::make_remus100(p, model), liedyn::Status::kInvalidArgument);
}

TEST(Remus100Test, StepDoesNotAllocate) {
  const Model model = build(Params());
  const State y = disturbed_state();
  State out;
  Eigen::internal::set_is_malloc_allowed(false);
  const liedyn::Status s =
      liedyn::CG4<Model>::step(model, y, Vector3d(4, 0.1, 0.1), 0.0, 0.02, out);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(s, liedyn::Status::kOk);
}

}  // namespace
