// tests/models/airship_dynamics_test.cpp: models/airship.hpp in time - neutral hover stays at rest
// for 60 s; the pitch pendulum of docs/theory.md#pitch-and-roll-pendulum in the linearisation (and
// the roll mode) and in simulation, per preset; a constant wind is Galilean.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "liedyn/analysis/linearize.hpp"
#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/integrate/fixed_step.hpp"
#include "liedyn/models/airship.hpp"
#include "liedyn/models/airship_presets.hpp"

#include "models/airship_support.hpp"
#include "support/eigenvalues.hpp"

namespace liedyn {
namespace {

using namespace airship_test;  // NOLINT(build/namespaces): test helpers

TEST(AirshipDynamicsTest, NeutralHoverStaysAtRestFor60Seconds) {
  // m = rho V, CoM straight below the CV: every acceleration is zero to rounding, and stays so.
  for (const Preset& preset : presets()) {
    SCOPED_TRACE(preset.name);
    const Ship s = build(neutral_and_below(preset.params));
    FixedStep<CG4, Ship> loop(s);
    const Ship::State y0 = at_rest(SE3d::identity());
    ASSERT_EQ(loop.reset(y0, 0.0, 0.01), Status::kOk);
    ASSERT_EQ(loop.run(6000, Ship::Input{}), Status::kOk);
    const Ship::State& y = loop.state();
    const double drift =
        std::max({(y.g.p - y0.g.p).norm(), (y.g.R - y0.g.R).norm(), (y.x - y0.x).norm()});
    RecordProperty(std::string("hover_drift_") + preset.name, std::to_string(drift));
    std::printf("[hover] %s: drift after 60 s = %.3e\n", preset.name, drift);
    EXPECT_LT(drift, 1e-9);
  }
}

TEST(AirshipDynamicsTest, PitchPendulumInTheLinearisation) {
  // Eigenvalues of the 14-state Jacobian in local coordinates at neutral hover, ideal fluid.
  for (const Preset& preset : presets()) {
    SCOPED_TRACE(preset.name);
    AirshipParameters<double> p = neutral_and_below(preset.params);
    p.aero = AirshipAeroParameters<double>::ideal_fluid();
    const Ship s = build(p);
    Eigen::Matrix<double, 14, 14> A;
    ASSERT_EQ(linearize(s, at_rest(SE3d::identity()), Ship::Input{}, 0.0, A), Status::kOk);
    const double w = pitch_omega(s);
    const PendulumMode mode = pendulum_mode(A, w);
    const double best = mode.omega, max_real = mode.max_real;
    std::printf(
        "[pendulum/lin] %s: omega = %.6f rad/s (formula %.6f), period %.4f s (formula "
        "%.4f), oscillatory modes max |Re| = %.1e\n",
        preset.name, best, w, 2 * kPi / best, 2 * kPi / w, max_real);
    EXPECT_NEAR(best / w, 1.0, 0.005);
    EXPECT_NEAR(best / w, 1.0, 1e-6);  // far inside the required 0.5 %: FD error only
    EXPECT_LT(max_real, 1e-6);  // ideal fluid: the oscillations are undamped (docs/theory.md)
  }
}

TEST(AirshipDynamicsTest, TheoryHullRollFrequencyInTheLinearisation) {
  // docs/theory.md#pitch-and-roll-pendulum: omega_roll^2 = m g r_z / (J_O,xx - (m r_z)^2 / (m +
  // m_Ay)) (I_A,xx = 0, the sway added mass instead): 1.062098 rad/s there, with J_c,xx = 1.2 m 2
  // b^2/5 = 2234.55 kg m^2 unrounded; the preset's printed 2234.6 moves it by 1.1e-5.
  const Ship s = build(theory_test_hull<double>());
  const AirshipParameters<double>& p = s.parameters();
  const double m = p.mass.mass, rz = p.mass.center_of_mass(2);
  const double formula = std::sqrt(
      m * kG0 * rz /
      ((p.mass.inertia_cm(0, 0) + m * rz * rz) - (m * rz) * (m * rz) / (m + s.added_mass()(4, 4))));
  Eigen::Matrix<double, 14, 14> A;
  ASSERT_EQ(linearize(s, at_rest(SE3d::identity()), Ship::Input{}, 0.0, A), Status::kOk);
  const Eigen::VectorXcd ev = test::eigenvalues(A);
  ASSERT_EQ(ev.size(), 14);
  double best = 0.0;
  for (int i = 0; i < 14; ++i) {
    const double im = std::fabs(ev(i).imag());
    if (std::fabs(im - formula) < std::fabs(best - formula)) best = im;
  }
  EXPECT_NEAR(best / formula, 1.0, 1e-6);
  EXPECT_NEAR(best, 1.062098, 2e-5);
}

TEST(AirshipDynamicsTest, PitchPendulumInSimulation) {
  // 1 deg pitch from rest, CG4 at dt = 0.01 s, period from the up-crossings of theta.
  for (const Preset& preset : presets()) {
    SCOPED_TRACE(preset.name);
    AirshipParameters<double> p = neutral_and_below(preset.params);
    p.aero = AirshipAeroParameters<double>::ideal_fluid();
    const Ship s = build(p);
    const double w = pitch_omega(s), T = 2 * kPi / w;
    const double dt = std::min(0.01, T / 400.0);
    FixedStep<CG4, Ship> loop(s);
    const SE3d::Element g0{SO3d::exp(Eigen::Vector3d(0, kPi / 180.0, 0)), Eigen::Vector3d::Zero()};
    ASSERT_EQ(loop.reset(at_rest(g0), 0.0, dt), Status::kOk);
    std::vector<double> crossings;
    double prev = pitch_of(g0), t_prev = 0.0;
    const auto n = static_cast<std::int64_t>(std::ceil(6.0 * T / dt));
    ASSERT_EQ(loop.run(n, Ship::Input{},
                       [&](const Ship::State& y, double t, std::int64_t) noexcept {
                         const double th = pitch_of(y.g);
                         if (prev < 0.0 && th >= 0.0) {
                           crossings.push_back(t_prev + (t - t_prev) * (-prev) / (th - prev));
                         }
                         prev = th;
                         t_prev = t;
                       }),
              Status::kOk);
    ASSERT_GE(crossings.size(), 4u);
    const double period =
        (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    std::printf("[pendulum/sim] %s: period %.4f s (formula %.4f s), dt = %.4f\n", preset.name,
                period, T, dt);
    EXPECT_NEAR(period / T, 1.0, 0.005);
  }
}

// Ship A in still air and ship B in a constant wind w, from the same air-relative start, over
// 20 s with CG4 at step dt: the largest difference of B's path from A's shifted by w t, of the
// attitudes and of the air-relative twists.
double galilean_gap(double dt, double* shift) {
  const AirshipParameters<double> p = mpi_is_blimp<double>();
  Ship a;
  EXPECT_EQ(Ship::make(p, a), Status::kOk);
  ConstantWind<double> wind;
  wind.velocity = Eigen::Vector3d(2.0, -1.5, 0.0);
  Ship b;
  EXPECT_EQ(Ship::make(p, wind, b), Status::kOk);
  const SE3d::Element g0{SO3d::exp(Eigen::Vector3d(0.05, 0.1, 0.7)), Eigen::Vector3d(0, 0, -5)};
  SE3d::Tangent xi_a;
  xi_a << 0.02, -0.03, 0.05, 2.5, 0.3, -0.1;
  SE3d::Tangent xi_b = xi_a;
  xi_b.tail<3>() += g0.R.transpose() * wind.velocity;
  Ship::Input u;
  u.elevator = 0.1;
  u.rudder = -0.2;
  u.thrust = 1.5;
  u.tilt = 0.3;
  FixedStep<CG4, Ship> la(a), lb(b);
  EXPECT_EQ(la.reset(Ship::make_state(g0, xi_a), 0.0, dt), Status::kOk);
  EXPECT_EQ(lb.reset(Ship::make_state(g0, xi_b), 0.0, dt), Status::kOk);
  const auto n = static_cast<std::int64_t>(std::lround(20.0 / dt));
  EXPECT_EQ(la.run(n, u), Status::kOk);
  EXPECT_EQ(lb.run(n, u), Status::kOk);
  const double t = lb.time();
  *shift = (lb.state().g.p - la.state().g.p).norm();
  return std::max({(lb.state().g.p - (la.state().g.p + wind.velocity * t)).norm(),
                   (lb.state().g.R - la.state().g.R).norm(),
                   (b.air_twist(lb.state(), t) - a.air_twist(la.state(), t)).norm()});
}

TEST(AirshipDynamicsTest, ConstantWindIsGalilean) {
  // Exact in the air-mass frame: the gap is the integrators' own error on two different
  // problems, so it is small and falls like dt^4 (aerodynamics and controls on).
  double shift = 0.0;
  const double coarse = galilean_gap(0.02, &shift);
  const double fine = galilean_gap(0.01, &shift);
  std::printf("[wind] Galilean gap %.2e (dt 0.02), %.2e (dt 0.01), ratio %.1f\n", coarse, fine,
              coarse / fine);
  EXPECT_LT(fine, 1e-8);
  EXPECT_GT(coarse / fine, 8.0);
  EXPECT_GT(shift, 1.0);  // negative control: the wind does move B
}

}  // namespace
}  // namespace liedyn
