// tests/models/command_maps_test.cpp: models/command_maps.hpp — PX4's THR_MDL_FAC model against
// the textbook quadratic root, the Crazyflie voltage map against the firmware's own Cardano
// inverse (motors.c, typed here), Foerster's fit, round trips, the firmware's "about 0.2 N at
// 3.8 V" figure, and the NaN / out-of-range / bad-parameter contracts.
#include "liedyn/models/command_maps.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "liedyn/models/motor.hpp"
#include "liedyn/models/rotor.hpp"
#include "support/bytes.hpp"
#include "support/tolerances.hpp"

namespace liedyn {
namespace test {
namespace {

template <typename Scalar>
class CommandMapsTest : public ::testing::Test {};
using CommandScalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CommandMapsTest, CommandScalars, );

TYPED_TEST(CommandMapsTest, Px4ModelRoundTripsAndMatchesQuadraticRoot) {
  using S = TypeParam;
  for (double f : {0.0, 1e-6, 0.3, 0.8, 1.0}) {
    Px4ThrustModel<S> m;
    m.factor = S(f);
    m.thrust_max = S(7.5);
    for (int i = 0; i <= 20; ++i) {
      const S u = S(i) / S(20);
      S T(-1), u2(-1);
      ASSERT_EQ(m.thrust_for_command(u, T), Status::kOk);
      // PX4: thrust = (1 - f) u + f u^2, normalised.
      EXPECT_NEAR(double(T), 7.5 * ((1.0 - f) * double(u) + f * double(u) * double(u)), 8.0 * Tol<S>::kIdentity);
      ASSERT_EQ(m.command_for_thrust(T, u2), Status::kOk);
      EXPECT_NEAR(double(u2), double(u), 8.0 * Tol<S>::kIdentity) << f << " " << i;
      if (f > 0.1) {  // the textbook root, fine away from f = 0
        const double t = double(T) / 7.5;
        const double root = (-(1.0 - f) + std::sqrt((1.0 - f) * (1.0 - f) + 4.0 * f * t)) / (2.0 * f);
        EXPECT_NEAR(double(u2), root, 8.0 * Tol<S>::kIdentity);
      }
    }
  }
}

TYPED_TEST(CommandMapsTest, Px4ModelSaturatesAndRejects) {
  using S = TypeParam;
  Px4ThrustModel<S> m;
  m.factor = S(0.5);
  m.thrust_max = S(2);
  S T(-7);
  EXPECT_EQ(m.thrust_for_command(S(1.5), T), Status::kSaturated);
  EXPECT_NEAR(double(T), 2.0, 0.0);
  EXPECT_EQ(m.thrust_for_command(S(-0.5), T), Status::kSaturated);
  EXPECT_NEAR(double(T), 0.0, 0.0);
  S u(-7);
  EXPECT_EQ(m.command_for_thrust(S(3), u), Status::kSaturated);
  EXPECT_NEAR(double(u), 1.0, 4.0 * Tol<S>::kEps);
  T = S(-7);
  u = S(-7);
  EXPECT_EQ(m.thrust_for_command(std::numeric_limits<S>::quiet_NaN(), T), Status::kNotFinite);
  EXPECT_EQ(m.command_for_thrust(std::numeric_limits<S>::infinity(), u), Status::kNotFinite);
  m.factor = S(1.5);
  EXPECT_EQ(m.thrust_for_command(S(0.5), T), Status::kInvalidArgument);
  EXPECT_TRUE(same_bytes(T, S(-7)));
  EXPECT_TRUE(same_bytes(u, S(-7)));
}

// The firmware's inverse, motorsCompensateBatteryVoltage (crazyflie-firmware src/drivers/src/
// motors.c): Cardano on the cubic, in double here.
double firmware_command_for_thrust(double thrust, double v_bat) {
  const double k0 = -0.02476537915958403, k1 = 0.06523793527519485;
  const double k2 = -0.026792504967750107, k3 = 0.006776789303971145;
  const double p = -k2 / (3 * k3);
  const double q = p * p * p + (k2 * k1 - 3 * k3 * (k0 - thrust)) / (6 * k3 * k3);
  const double r = k1 / (3 * k3);
  const double qrp = std::sqrt(q * q + (r - p * p) * (r - p * p) * (r - p * p));
  const double v = std::cbrt(q + qrp) + std::cbrt(q - qrp) + p;
  return 65535.0 * v / v_bat;
}

TEST(CommandMapsCrazyflie, VoltageMapMatchesFirmwareInverseAndItsFullScaleFigure) {
  const CrazyflieVoltageMap<double> m = CrazyflieVoltageMap<double>::cf21_plus();
  ASSERT_EQ(m.validate(), Status::kOk);
  double T = 0.0;
  ASSERT_EQ(m.thrust_for_command(65535.0, 3.8, T), Status::kOk);
  EXPECT_GT(T, 0.19);  // "about 0.2 N a rotor at 3.8 V"
  EXPECT_LT(T, 0.22);
  for (double v_bat : {3.3, 3.8, 4.2}) {
    for (int i = 1; i <= 10; ++i) {
      SCOPED_TRACE(i);
      const double thrust = 0.02 * i;
      double c = -1.0;
      const Status s = m.command_for_thrust(thrust, v_bat, c);
      double T_max = 0.0;
      ASSERT_EQ(m.thrust_for_command(65535.0, v_bat, T_max), Status::kOk);
      if (thrust > T_max) {
        EXPECT_EQ(s, Status::kSaturated);
        EXPECT_NEAR(c, 65535.0, 1e-9);
        continue;
      }
      ASSERT_EQ(s, Status::kOk);
      EXPECT_NEAR(c, firmware_command_for_thrust(thrust, v_bat), 1e-6);
      double back = 0.0;
      ASSERT_EQ(m.thrust_for_command(c, v_bat, back), Status::kOk);
      EXPECT_NEAR(back, thrust, 16.0 * Tol<double>::kIdentity);
    }
  }
  // The same command gives less thrust on a tired battery.
  double T_low = 0.0, T_high = 0.0;
  ASSERT_EQ(m.thrust_for_command(40000.0, 3.5, T_low), Status::kOk);
  ASSERT_EQ(m.thrust_for_command(40000.0, 4.1, T_high), Status::kOk);
  EXPECT_LT(T_low, T_high);
}

TYPED_TEST(CommandMapsTest, CrazyflieVoltageMapContracts) {
  using S = TypeParam;
  const CrazyflieVoltageMap<S> m = CrazyflieVoltageMap<S>::cf21_plus();
  S T(-7);
  EXPECT_EQ(m.thrust_for_command(S(70000), S(3.7), T), Status::kSaturated);  // above 16 bits
  S T_full(0);
  ASSERT_EQ(m.thrust_for_command(S(65535), S(3.7), T_full), Status::kOk);
  EXPECT_TRUE(same_bytes(T, T_full));
  EXPECT_EQ(m.thrust_for_command(S(100), S(3.7), T), Status::kSaturated);  // the fit is < 0 there
  EXPECT_TRUE(same_bytes(T, S(0)));
  T = S(-7);
  S c(-7);
  EXPECT_EQ(m.thrust_for_command(std::numeric_limits<S>::quiet_NaN(), S(3.7), T), Status::kNotFinite);
  EXPECT_EQ(m.thrust_for_command(S(30000), S(0), T), Status::kInvalidArgument);
  EXPECT_EQ(m.thrust_for_command(S(30000), S(9), T), Status::kInvalidArgument);
  EXPECT_EQ(m.command_for_thrust(std::numeric_limits<S>::quiet_NaN(), S(3.7), c), Status::kNotFinite);
  CrazyflieVoltageMap<S> decreasing = m;
  decreasing.k(1) = S(-1);
  EXPECT_EQ(decreasing.command_for_thrust(S(0.1), S(3.7), c), Status::kInvalidArgument);
  EXPECT_TRUE(same_bytes(T, S(-7)));
  EXPECT_TRUE(same_bytes(c, S(-7)));
  // Zero thrust asks for the lowest command that the fit allows, reported as a clip.
  EXPECT_EQ(m.command_for_thrust(S(-1), S(3.7), c), Status::kSaturated);
  S T0(1);
  ASSERT_EQ(m.thrust_for_command(c, S(3.7), T0), Status::kOk);
  EXPECT_NEAR(double(T0), 0.0, 1e3 * Tol<S>::kIdentity);
}

TYPED_TEST(CommandMapsTest, ForsterFitRoundTripsAndSaturates) {
  using S = TypeParam;
  const ForsterPwmMap<S> m;
  S T(0);
  ASSERT_EQ(m.thrust_for_command(S(65535), T), Status::kOk);
  // 2.130295e-11 65535^2 + 1.032633e-6 65535 + 5.484560e-4 = 0.15972 N (computed here).
  EXPECT_NEAR(double(T), 2.130295e-11 * 65535.0 * 65535.0 + 1.032633e-6 * 65535.0 + 5.484560e-4,
              8.0 * Tol<S>::kIdentity);
  for (int i = 0; i <= 16; ++i) {
    const S c = S(4096 * i) > S(65535) ? S(65535) : S(4096 * i);
    S Ti(0), ci(0);
    ASSERT_EQ(m.thrust_for_command(c, Ti), Status::kOk);
    ASSERT_EQ(m.command_for_thrust(Ti, ci), Status::kOk);
    EXPECT_NEAR(double(ci), double(c), 64.0 * 65535.0 * Tol<S>::kEps) << i;
  }
  S c(-7);
  EXPECT_EQ(m.command_for_thrust(S(0), c), Status::kSaturated);  // below the 5.5e-4 N offset
  EXPECT_TRUE(same_bytes(c, S(0)));
  S W(0);
  ASSERT_EQ(m.speed_for_command(S(0), W), Status::kOk);
  EXPECT_NEAR(double(W), 380.8359, 8.0 * Tol<S>::kIdentity * 400.0);  // rad/s
  W = S(-7);
  EXPECT_EQ(m.speed_for_command(std::numeric_limits<S>::quiet_NaN(), W), Status::kNotFinite);
  EXPECT_TRUE(same_bytes(W, S(-7)));
}

// The speed fit is in rad/s (Foerster 2015, Sec. 3.3.2): full command gives 3,052 rad/s (29,100
// rpm), and the thrust and speed fits together imply a thrust coefficient T / W^2 inside the
// range published for the Crazyflie (1.28e-8 in CrazyS, 2.3e-8 in RotorPy, N/(rad/s)^2). Read
// as rpm, as it once was here, the speed is 320 rad/s and T / W^2 is 90 times too large.
TYPED_TEST(CommandMapsTest, ForsterSpeedFitIsInRadiansPerSecond) {
  using S = TypeParam;
  const ForsterPwmMap<S> m;
  S W(0), T(0);
  ASSERT_EQ(m.speed_for_command(S(65535), W), Status::kOk);
  ASSERT_EQ(m.thrust_for_command(S(65535), T), Status::kOk);
  EXPECT_NEAR(double(W), 0.04076521 * 65535.0 + 380.8359, 1e-6 * 3052.0 + 3052.0 * Tol<S>::kIdentity);
  const double k = double(T) / (double(W) * double(W));
  EXPECT_GT(k, 1.2e-8) << k;
  EXPECT_LT(k, 2.4e-8) << k;
}

TYPED_TEST(CommandMapsTest, SpeedForThrustInvertsRotorThrust) {
  using S = TypeParam;
  Rotor<S> r;
  r.k_f = S(2.3e-8);
  S W(0);
  ASSERT_EQ(speed_for_thrust(r, S(0.07), W), Status::kOk);
  EXPECT_NEAR(double(r.k_f * W * W), 0.07, 0.07 * 4.0 * Tol<S>::kIdentity);
  EXPECT_EQ(speed_for_thrust(r, S(-0.01), W), Status::kSaturated);
  EXPECT_TRUE(same_bytes(W, S(0)));
  W = S(-7);
  EXPECT_EQ(speed_for_thrust(r, std::numeric_limits<S>::quiet_NaN(), W), Status::kNotFinite);
  r.k_f = S(0);
  EXPECT_EQ(speed_for_thrust(r, S(0.07), W), Status::kInvalidArgument);
  EXPECT_TRUE(same_bytes(W, S(-7)));
}

// Thrust commands through first-order motors: in range, W_c = sqrt(T / k_f) per rotor (its own
// k_f); the thrust then follows the motor's lag, k_f W(t)^2 with W(t) the exact first-order
// response, so at t = tau it has covered 1 - 1/e of the speed step, not the whole thrust step.
// Out of range: the clipped speeds and kSaturated; NaN or a bad motor: W untouched.
TYPED_TEST(CommandMapsTest, ThrustCommandsDriveFirstOrderMotors) {
  using S = TypeParam;
  using V4 = Eigen::Matrix<S, 4, 1>;
  RotorArray<S, 4> rotors{};
  const double k_f[4] = {1.8e-8, 1.9e-8, 2.0e-8, 2.1e-8};
  for (std::size_t i = 0; i < 4; ++i) rotors[i].k_f = S(k_f[i]);
  MotorParams<S> motor;
  motor.tau_up = S(0.05);
  motor.tau_down = S(0.05);
  motor.speed_min = S(100);
  motor.speed_max = S(3000);
  const V4 T(S(0.06), S(0.07), S(0.08), S(0.09));
  V4 W = V4::Constant(S(-1));
  ASSERT_EQ((speed_commands_for_thrusts<S, 4>(rotors, motor, T, W)), Status::kOk);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(double(W(i)), std::sqrt(double(T(i)) / k_f[i]), 4.0 * 2000.0 * Tol<S>::kIdentity);
  }
  // The lag: from the 0.06 N speed, command 0.09 N on rotor 0; after one tau the thrust is
  // k_f (W0 + (1 - 1/e) (W_c - W0))^2: 63 % of the way in speed, 61 % in thrust, not 100 %.
  const S W0 = W(0);
  V4 W_step;
  ASSERT_EQ((speed_commands_for_thrusts<S, 4>(rotors, motor, V4::Constant(S(0.09)), W_step)),
            Status::kOk);
  const double W_tau = double(motor.step_response(W0, W_step(0), motor.tau_up));
  const double expected = double(W0) + (1.0 - std::exp(-1.0)) * (double(W_step(0)) - double(W0));
  EXPECT_NEAR(W_tau, expected, 1e-6 * expected + 4e3 * Tol<S>::kIdentity);
  const double thrust_fraction = (k_f[0] * W_tau * W_tau - 0.06) / (0.09 - 0.06);
  EXPECT_NEAR(thrust_fraction, 0.6086, 1e-3);

  // Clipping: 10 N is beyond speed_max, a negative thrust below speed_min.
  const V4 wild(S(10), S(-1), S(0.07), S(0));
  ASSERT_EQ((speed_commands_for_thrusts<S, 4>(rotors, motor, wild, W)), Status::kSaturated);
  EXPECT_TRUE(same_bytes(W(0), motor.speed_max));
  EXPECT_TRUE(same_bytes(W(1), motor.speed_min));
  EXPECT_TRUE(same_bytes(W(3), motor.speed_min));
  EXPECT_NEAR(double(W(2)), std::sqrt(0.07 / k_f[2]), 4.0 * 2000.0 * Tol<S>::kIdentity);

  // NaN, a bad motor, a bad rotor: the Status and W as it was.
  const V4 before = W;
  V4 nan_T = T;
  nan_T(2) = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ((speed_commands_for_thrusts<S, 4>(rotors, motor, nan_T, W)), Status::kNotFinite);
  MotorParams<S> bad = motor;
  bad.tau_up = S(0);
  EXPECT_EQ((speed_commands_for_thrusts<S, 4>(rotors, bad, T, W)), Status::kInvalidArgument);
  RotorArray<S, 4> bad_rotors = rotors;
  bad_rotors[3].k_f = S(0);
  EXPECT_EQ((speed_commands_for_thrusts<S, 4>(bad_rotors, motor, T, W)),
            Status::kInvalidArgument);
  EXPECT_TRUE(same_bytes(W, before));
}

}  // namespace
}  // namespace test
}  // namespace liedyn
