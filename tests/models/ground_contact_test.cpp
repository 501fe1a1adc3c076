// tests/models/ground_contact_test.cpp: models/ground_contact.hpp on the Crazyflie 2 quadrotor
// with four landing-gear feet. At rest with zero thrust it stays put for 60 s (drift < 1 mm,
// no jitter); it takes off from the pad and lands at 1 m/s without rebounding more than
// 1 mm; friction stops a sliding vehicle at the Coulomb distance; the stated step limit holds
// (40 % beyond it the contact chatters); no contact sequence gives a NaN; bad input is rejected;
// the wrapper's imu() includes the ground's push.
#include "liedyn/models/ground_contact.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "liedyn/core/random.hpp"
#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/models/airship.hpp"
#include "liedyn/models/airship_presets.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"

namespace liedyn {
namespace ground_contact_test {
namespace {

using Quad = Quadrotor<double>;
using Landed = GroundContact<Quad, 4>;
using Integrator = CG4<Landed>;

// Feet 2 cm below the centre of mass at (+-3, +-3) cm; k = 100 N/m per foot: resting
// penetration m g / (4 k) = 0.74 mm.
GroundContactParams<double, 4> feet() {
  GroundContactParams<double, 4> p;
  // clang-format off
  p.points << 0.03,  0.03, -0.03, -0.03,
              0.03, -0.03,  0.03, -0.03,
              0.02,  0.02,  0.02,  0.02;
  // clang-format on
  p.stiffness = 100.0;
  p.damping = 20.0;
  p.friction = 0.5;
  p.slip_velocity = 0.01;
  return p;
}

Landed make_landed() {
  Quad quad;
  EXPECT_EQ(Quad::make(crazyflie2<double>(), quad), Status::kOk);
  Landed landed;
  EXPECT_EQ(Landed::make(quad, feet(), landed), Status::kOk);
  return landed;
}

Quad::State resting_state(double z, const Eigen::Vector3d& v_B = Eigen::Vector3d::Zero()) {
  SE3<double>::Element g;
  g.R.setIdentity();
  g.p = Eigen::Vector3d(1.0, 2.0, z);
  SE3<double>::Tangent xi = SE3<double>::Tangent::Zero();
  xi.tail<3>() = v_B;
  return Quad::make_state(g, xi);
}

TEST(GroundContactTest, AtRestWithZeroThrustStaysPut) {
  const Landed landed = make_landed();
  const double h = 1e-3;
  ASSERT_LE(h, landed.max_step());
  const double delta0 = 0.03 * 9.80665 / (4 * 100.0);
  // Released 1 mm above its resting height: settles, then holds still.
  Quad::State y = resting_state(-0.02 + delta0 - 1e-3);
  const Quad::Input u = Quad::Input::Zero();
  double z_min = 1e9;
  double z_max = -1e9;
  double speed_max = 0;
  for (int n = 0; n < 60000; ++n) {
    Quad::State next = y;
    ASSERT_EQ(Integrator::step(landed, y, u, n * h, h, next), Status::kOk) << n;
    y = next;
    if (n >= 2000) {  // after 2 s
      z_min = std::min(z_min, y.g.p.z());
      z_max = std::max(z_max, y.g.p.z());
      speed_max = std::max(speed_max, y.x.head<6>().norm());
    }
  }
  const double drift = (y.g.p.head<2>() - Eigen::Vector2d(1.0, 2.0)).norm();
  std::printf("rest 60 s: horizontal drift %.3g m, height %.6f..%.6f m (rest %.6f), "
              "max |xi| %.3g after 2 s\n",
              drift, z_min, z_max, -0.02 + delta0, speed_max);
  EXPECT_LT(drift, 1e-3);
  EXPECT_NEAR(y.g.p.z(), -0.02 + delta0, 1e-6);  // static penetration m g / (4 k)
  EXPECT_LT(z_max - z_min, 1e-6);                // no jitter
  EXPECT_LT(speed_max, 1e-4);
}

// Take-off from the pad: 1.3 x hover thrust lifts it clear (all feet out of contact) and it
// climbs; landing: feet 1 mm above the pad at 1 m/s down, rotors off, it stops without
// rebounding more than 1 mm above its resting height.
TEST(GroundContactTest, TakeOffAndLandingAtOneMeterPerSecond) {
  const Landed landed = make_landed();
  const double h = 1e-3;
  const double delta0 = 0.03 * 9.80665 / (4 * 100.0);
  const double z_rest = -0.02 + delta0;
  Quad::State hover;
  Quad::Input u_hover;
  ASSERT_EQ(landed.vehicle().hover_trim(Eigen::Vector3d(1, 2, z_rest), 0.0, hover, u_hover),
            Status::kOk);
  const Quad::Input u_up = u_hover * std::sqrt(1.3);
  Quad::State y = hover;
  int contacts = 4;
  for (int n = 0; n < 1000; ++n) {
    Quad::State next = y;
    ASSERT_EQ(Integrator::step(landed, y, u_up, n * h, h, next), Status::kOk) << n;
    y = next;
  }
  static_cast<void>(landed.contact_wrench(y, &contacts));
  EXPECT_EQ(contacts, 0);
  EXPECT_LT(y.g.p.z(), z_rest - 0.3);  // climbed more than 30 cm in 1 s
  EXPECT_TRUE(y.x.allFinite());

  // Landing.
  y = resting_state(-0.02 - 1e-3, Eigen::Vector3d(0, 0, 1.0));
  const Quad::Input off = Quad::Input::Zero();
  double v_touch = 0;
  bool touched = false;
  double z_deepest = -1e9;
  double rebound = -1e9;  // highest point after the deepest
  for (int n = 0; n < 3000; ++n) {
    int c = 0;
    static_cast<void>(landed.contact_wrench(y, &c));
    if (c > 0 && !touched) {
      touched = true;
      v_touch = y.x(5);
    }
    Quad::State next = y;
    ASSERT_EQ(Integrator::step(landed, y, off, n * h, h, next), Status::kOk) << n;
    y = next;
    ASSERT_TRUE(y.x.allFinite());
    if (y.g.p.z() > z_deepest) {
      z_deepest = y.g.p.z();
      rebound = -1e9;
    }
    rebound = std::max(rebound, z_rest - y.g.p.z());
  }
  std::printf("landing: touch-down at %.3f m/s, deepest %.2f mm below rest, rebound %.3g mm "
              "above rest, final %.6f m\n",
              v_touch, 1e3 * (z_deepest - z_rest), 1e3 * rebound, y.g.p.z());
  EXPECT_NEAR(v_touch, 1.0, 0.02);
  EXPECT_LT(rebound, 1e-3);
  EXPECT_NEAR(y.g.p.z(), z_rest, 1e-5);
}

// The IMU on the ground (docs/sensors.md#ground-contact): settled on its feet with the rotors
// off, the wrapper's imu() reads (0, 0, -g) like a hovering vehicle, while the vehicle's own
// imu() reads free fall; and at a state where the feet slide and the body rotates and climbs,
// the wrapper's specific force is v' + omega x v - g R^T e3 with v' from the wrapper's own
// derivative (the contact included), its rate omega_B.
TEST(GroundContactTest, ImuReadsTheGroundsPush) {
  const Landed landed = make_landed();
  const double h = 1e-3;
  const double delta0 = 0.03 * 9.80665 / (4 * 100.0);
  Quad::State y = resting_state(-0.02 + delta0 - 1e-3);
  const Quad::Input off = Quad::Input::Zero();
  for (int n = 0; n < 3000; ++n) {
    Quad::State next = y;
    ASSERT_EQ(Integrator::step(landed, y, off, n * h, h, next), Status::kOk) << n;
    y = next;
  }
  const ImuSample<double> on_ground = landed.imu(y, off, 3.0);
  const ImuSample<double> alone = landed.vehicle().imu(y, off, 3.0);
  EXPECT_LT((on_ground.specific_force - Eigen::Vector3d(0, 0, -9.80665)).norm(), 1e-4);
  EXPECT_LT(alone.specific_force.norm(), 1e-9);
  EXPECT_EQ(on_ground.angular_rate, alone.angular_rate);

  // Tilted 0.1 rad, sliding at (0.4, -0.2) m/s, rotating and pressing down at 0.3 m/s, rotors
  // spinning: two feet in contact.
  SE3<double>::Element g;
  g.R = SO3<double>::exp(Eigen::Vector3d(0.1, 0.0, 0.0));
  g.p = Eigen::Vector3d(0.5, -1.0, -0.02);
  SE3<double>::Tangent xi;
  xi << 0.3, -0.2, 0.5, 0.4, -0.2, 0.3;
  Quad::State s = Quad::make_state(g, xi);
  Quad::State hover;
  Quad::Input u_hover;
  ASSERT_EQ(landed.vehicle().hover_trim(g.p, 0.0, hover, u_hover), Status::kOk);
  s.x.tail<4>() = 0.8 * hover.x.tail<4>();
  int contacts = 0;
  static_cast<void>(landed.contact_wrench(s, &contacts));
  ASSERT_GT(contacts, 0);
  ASSERT_LT(contacts, 4);
  const Quad::Space::Tangent k = landed.derivative(s, u_hover, 0.0);
  const Eigen::Vector3d v_dot = Quad::Layout::twist_rate(k).tail<3>();
  const Eigen::Vector3d omega = xi.head<3>();
  const Eigen::Vector3d expected =
      v_dot + omega.cross(xi.tail<3>()) - 9.80665 * g.R.row(2).transpose();
  const ImuSample<double> sample = landed.imu(s, u_hover, 0.0);
  EXPECT_LE((sample.specific_force - expected).norm(), 1e-12 * expected.norm());
  EXPECT_EQ(sample.angular_rate, omega);
  // The contact's part is not small here: the vehicle's own reading differs.
  EXPECT_GT((landed.vehicle().imu(s, u_hover, 0.0).specific_force - expected).norm(), 1.0);
}

// Sliding at 0.5 m/s on the pad with rotors off: Coulomb friction mu g decelerates it; it
// stops within 5 % of v^2 / (2 mu g) (the regularisation creeps the last v_s-scale bit).
TEST(GroundContactTest, FrictionStopsAtTheCoulombDistance) {
  const Landed landed = make_landed();
  const double h = 1e-3;
  const double delta0 = 0.03 * 9.80665 / (4 * 100.0);
  Quad::State y = resting_state(-0.02 + delta0, Eigen::Vector3d(0.5, 0, 0));
  const Quad::Input off = Quad::Input::Zero();
  for (int n = 0; n < 1000; ++n) {
    Quad::State next = y;
    ASSERT_EQ(Integrator::step(landed, y, off, n * h, h, next), Status::kOk) << n;
    y = next;
  }
  const double distance = y.g.p.x() - 1.0;
  const double expected = 0.25 / (2 * 0.5 * 9.80665);
  std::printf("friction: slid %.4f m (Coulomb %.4f m), speed after 1 s %.2g m/s\n", distance,
              expected, y.x(3));
  EXPECT_NEAR(distance / expected, 1.0, 0.05);
  EXPECT_LT(std::abs(y.x(3)), 0.01);
}

// The stated limit: check_step_size rejects steps above max_step() = 2 / lambda_max. Here the
// fastest mode is real (friction below the slip velocity and Hunt-Crossley damping through the
// feet's lever arm), and CG4a is stable on the negative real axis up to h lambda = 2.33: after
// a slide, at 0.9 max_step() the vehicle comes to rest (|xi| < 1e-9), at 1.4 max_step()
// (h lambda = 2.8) it keeps chattering at the slip scale (|xi| > 1e-4) - without the check.
TEST(GroundContactTest, StepLimitIsWhereItSays) {
  const Landed landed = make_landed();
  const double h_max = landed.max_step();
  std::printf("contact step limit: %.4g s\n", h_max);
  EXPECT_EQ(landed.check_step_size(0.9 * h_max), Status::kOk);
  EXPECT_EQ(landed.check_step_size(1.1 * h_max), Status::kInvalidArgument);
  EXPECT_EQ(landed.check_step_size(std::numeric_limits<double>::quiet_NaN()), Status::kNotFinite);
  Quad::State out;
  const double delta0 = 0.03 * 9.80665 / (4 * 100.0);
  const Quad::State y0 = resting_state(-0.02 + delta0, Eigen::Vector3d(0.3, 0, 0));
  EXPECT_EQ(Integrator::step(landed, y0, Quad::Input::Zero(), 0.0, 1.1 * h_max, out),
            Status::kInvalidArgument);
  // The same system without the check (a plain wrapper).
  struct Unchecked {
    using Scalar = double;
    using Space = Landed::Space;
    using Input = Landed::Input;
    const Landed* s;
    Space::Tangent derivative(const Space::State& y, const Input& u, const double& t) const
        noexcept {
      return s->derivative(y, u, t);
    }
  };
  const Unchecked plain{&landed};
  for (const double factor : {0.9, 1.4}) {
    Quad::State y = y0;
    const double h = factor * h_max;
    double late = 0;
    for (int n = 0; n < 3000; ++n) {
      Quad::State next = y;
      ASSERT_EQ(CG4<Unchecked>::step(plain, y, Quad::Input::Zero(), n * h, h, next), Status::kOk);
      y = next;
      if (n >= 2500) late = std::max(late, y.x.head<6>().norm());
    }
    std::printf("step %.2f x limit: max |xi| over the last 500 steps %.3g\n", factor, late);
    if (factor < 1.0) {
      EXPECT_LT(late, 1e-9);
    } else {
      EXPECT_GT(late, 1e-4);
    }
  }
}

// Random states (deep penetration, fast motion, any attitude), contacts and separations: the
// derivative is always finite and the normal force never pulls (the contact force on the body,
// in NED, never points down).
TEST(GroundContactTest, NoNanAndNoPullOnAnyContactSequence) {
  const Landed landed = make_landed();
  RandomStream<double> rng(31, 0);
  for (int i = 0; i < 20000; ++i) {
    SE3<double>::Element g;
    g.R = SO3<double>::exp(Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()));
    g.p = Eigen::Vector3d(rng.normal(), rng.normal(), 0.1 * rng.normal());
    SE3<double>::Tangent xi;
    for (int j = 0; j < 6; ++j) xi(j) = 20.0 * rng.normal();
    const Quad::State y = Quad::make_state(g, xi);
    const auto k = landed.derivative(y, Quad::Input::Zero(), 0.0);
    ASSERT_TRUE(k.allFinite()) << i;
    const Eigen::Matrix<double, 6, 1> w = landed.contact_wrench(y);
    const Eigen::Vector3d F_n = g.R * w.tail<3>();
    ASSERT_LE(F_n.z(), 0.0) << i;
  }
}

TEST(GroundContactTest, BadParametersRejectedOutputUntouched) {
  Landed landed = make_landed();
  const double before = landed.max_step();
  GroundContactParams<double, 4> p = feet();
  p.stiffness = 0;
  EXPECT_EQ(Landed::make(landed.vehicle(), p, landed), Status::kInvalidArgument);
  p = feet();
  p.damping = -1;
  EXPECT_EQ(Landed::make(landed.vehicle(), p, landed), Status::kInvalidArgument);
  p = feet();
  p.slip_velocity = 0;
  EXPECT_EQ(Landed::make(landed.vehicle(), p, landed), Status::kInvalidArgument);
  p = feet();
  p.points(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Landed::make(landed.vehicle(), p, landed), Status::kNotFinite);
  EXPECT_EQ(landed.max_step(), before);
  EXPECT_EQ(landed.params().stiffness, 100.0);
}

// The airship on four hull points (the MPI-IS blimp ballasted to 10 N heavier than air, so
// that it rests): it settles and stays put with its controls at zero (horizontal drift < 1 mm
// in 20 s).
TEST(GroundContactAirshipTest, AirshipRestsOnHullPoints) {
  using Ship = Airship<double>;
  using Moored = GroundContact<Ship, 4>;
  AirshipParameters<double> ap = mpi_is_blimp<double>();
  Ship ship;
  ASSERT_EQ(Ship::make(ap, ship), Status::kOk);
  {
    // Net lift L from the free vertical acceleration at rest: m_eff a_z = m g - L.
    const Ship::State rest =
        Ship::make_state(SE3<double>::identity(), SE3<double>::Tangent::Zero(), 0.0, 0.0);
    const double a_z = ship.derivative(rest, Ship::Input(), 0.0)(11);
    const double m_eff = 1.0 / ship.inertia().inverse()(5, 5);
    const double lift = ap.mass.mass * 9.80665 - m_eff * a_z;
    ap.mass.mass = (lift + 10.0) / 9.80665;
    ASSERT_EQ(Ship::make(ap, ship), Status::kOk);
  }
  GroundContactParams<double, 4> p;
  // clang-format off
  p.points << 1.0,  1.0, -1.0, -1.0,
              0.4, -0.4,  0.4, -0.4,
              0.6,  0.6,  0.6,  0.6;
  // clang-format on
  p.stiffness = 2000.0;
  p.damping = 5.0;
  Moored moored;
  ASSERT_EQ(Moored::make(ship, p, moored), Status::kOk);
  const double h = std::min(5e-3, 0.9 * moored.max_step());
  Ship::State y = Ship::make_state(SE3<double>::identity(), SE3<double>::Tangent::Zero(), 0.0, 0.0);
  y.g.p = Eigen::Vector3d(0.0, 0.0, -0.6 - 0.005);  // points 5 mm above the ground
  const Ship::Input u;
  const int steps = static_cast<int>(20.0 / h);
  for (int n = 0; n < steps; ++n) {
    Ship::State next = y;
    ASSERT_EQ(CG4<Moored>::step(moored, y, u, n * h, h, next), Status::kOk) << n;
    y = next;
  }
  int contacts = 0;
  static_cast<void>(moored.contact_wrench(y, &contacts));
  std::printf("airship: step %.3g s (limit %.3g s), drift %.3g m, height %.5f m, |xi| %.2g, "
              "%d points in contact\n",
              h, moored.max_step(), y.g.p.head<2>().norm(), y.g.p.z(), y.x.head<6>().norm(),
              contacts);
  EXPECT_EQ(contacts, 4);
  EXPECT_LT(y.g.p.head<2>().norm(), 1e-3);
  EXPECT_GT(y.g.p.z(), -0.6);  // resting on (in) the ground, not floating off
  EXPECT_LT(y.x.head<6>().norm(), 1e-6);
  // The IMU on the ground (docs/sensors.md#ground-contact): moored at rest, the wrapper reads
  // -R^T g0 e3 (the points hold it pitched by about 1 mrad); the airship's own imu() adds the
  // free sink of its 10 N of excess weight.
  const Eigen::Vector3d rest_reading = -(y.g.R.transpose() * Eigen::Vector3d(0, 0, 9.80665));
  const ImuSample<double> on_ground = moored.imu(y, u, 20.0);
  const ImuSample<double> alone = moored.vehicle().imu(y, u, 20.0);
  const double sink = moored.vehicle().derivative(y, u, 20.0)(11);
  EXPECT_LT((on_ground.specific_force - rest_reading).norm(), 1e-6);
  EXPECT_NEAR(alone.specific_force.z(), sink + rest_reading.z(), 1e-9);
  EXPECT_GT(sink, 1e-3);
}

}  // namespace
}  // namespace ground_contact_test
}  // namespace liedyn
