// tests/examples/crazyflie_firmware_test.cpp: the Crazyflie firmware's PID cascade and legacy
// mixer, written in the firmware's conventions (examples/crazyflie_firmware.hpp), fly liedyn's
// vehicle-true crazyflie2_sysid() through library conversions only:
//   * hover at 1 m from 5 cm off the set point: within 1 cm from 3 s to 6 s;
//   * a 30-degree roll at 1 m (zDistance set point: roll and pitch 0, altitude held): level
//     (|roll|, |pitch| < 2 deg) within 0.5 s and level to the end;
//   * a 0.5 m circle at 0.5 m/s from position set points: radial error below 3 cm and altitude
//     error below 1 cm after 4 s; the position error is the lag of a cascade without velocity
//     feed-forward, at least the position loop's own lag atan(omega / k_p);
//   * the firmware's signs: a positive legacy pitch set point raises the nose and moves the
//     vehicle backwards, a positive roll moves it right; the mixer raises the motors it should;
//   * negative control: M1..M4 unpermuted, or two motors swapped, fail the hover and the roll
//     recovery (the vehicle flips), and the run still ends with finite figures and a Status.
// No heap allocation in any flight. The figures are printed for docs/flight-stack.md.
#include "../../examples/crazyflie_firmware.hpp"

#include <cmath>
#include <cstdio>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "liedyn/core/status.hpp"

namespace {

namespace cf = crazyflie_firmware;

/// fly() with the heap forbidden (EIGEN_RUNTIME_NO_MALLOC is set for the tests).
template <typename Observer>
cf::Summary fly_no_heap(const cf::Scenario& sc, Observer&& observe) noexcept {
  Eigen::internal::set_is_malloc_allowed(false);
  const cf::Summary r = cf::fly(sc, observe);
  Eigen::internal::set_is_malloc_allowed(true);
  return r;
}
cf::Summary fly_no_heap(const cf::Scenario& sc) noexcept {
  return fly_no_heap(sc, [](const cf::Sample&) noexcept {});
}

cf::Scenario hover_scenario() noexcept {
  cf::Scenario sc;
  sc.reference = cf::Reference::kHover;
  sc.target = cf::Vec3(0.0, 0.0, 1.0);
  sc.start = cf::Vec3(0.05, -0.05, 0.95);  // 5 cm off on each axis
  sc.duration = 6.0;
  sc.window_from = 3.0;
  return sc;
}

cf::Scenario roll_scenario() noexcept {
  cf::Scenario sc;
  sc.reference = cf::Reference::kAltitude;
  sc.target = cf::Vec3(0.0, 0.0, 1.0);
  sc.start = sc.target;
  sc.start_roll_deg = 30.0;
  sc.duration = 3.0;
  sc.window_from = 0.0;
  sc.level_deg = 2.0;
  return sc;
}

cf::Scenario circle_scenario() noexcept {
  cf::Scenario sc;
  sc.reference = cf::Reference::kCircle;
  sc.target = cf::Vec3(0.0, 0.0, 1.0);
  sc.radius = 0.5;
  sc.speed = 0.5;
  sc.start = sc.target + cf::Vec3(sc.radius, 0.0, 0.0);  // on the circle, at rest
  sc.window_from = 4.0;
  sc.duration = sc.window_from + 2.0 * cf::kPi * sc.radius / sc.speed;  // then one lap
  return sc;
}

void expect_finite(const cf::Summary& r) noexcept {
  EXPECT_TRUE(std::isfinite(r.end_time) && std::isfinite(r.max_error) &&
              std::isfinite(r.rms_error) && std::isfinite(r.max_altitude) &&
              std::isfinite(r.level_time) && std::isfinite(r.max_tilt_deg) &&
              std::isfinite(r.final_tilt_deg));
}

TEST(CrazyflieFirmwareExampleTest, HoversWithinOneCentimetreAfterThreeSeconds) {
  const cf::Scenario sc = hover_scenario();
  const cf::Summary r = fly_no_heap(sc);
  ASSERT_EQ(r.status, liedyn::Status::kOk) << r.failed << ": " << liedyn::message(r.status);
  ASSERT_FALSE(r.diverged);
  EXPECT_NEAR(r.end_time, sc.duration, 0.5 * cf::kStep);
  std::printf("[ crazyflie_firmware ] hover at 1 m from (5, -5, -5) cm off: max |p - p_ref| over "
              "[3, 6] s %.2f mm (RMS %.2f mm, altitude %.2f mm); PWM %d..%d\n",
              1e3 * r.max_error, 1e3 * r.rms_error, 1e3 * r.max_altitude, r.pwm_min, r.pwm_max);
  EXPECT_LT(r.max_error, 0.01);
  // The cascade ran from the first tick: thrust base 36000 on each motor, plus corrections.
  EXPECT_GT(r.first_pwm_sum, 0);
}

TEST(CrazyflieFirmwareExampleTest, LevelsFromThirtyDegreeRollWithinHalfASecond) {
  const cf::Scenario sc = roll_scenario();
  const cf::Summary r = fly_no_heap(sc);
  ASSERT_EQ(r.status, liedyn::Status::kOk) << r.failed << ": " << liedyn::message(r.status);
  ASSERT_FALSE(r.diverged);
  EXPECT_NEAR(r.max_tilt_deg, 30.0, 1e-6);  // the start
  std::printf("[ crazyflie_firmware ] 30 deg roll, zDistance set point: |roll|, |pitch| < %.0f deg "
              "from %.3f s to the end (%.0f s); altitude error max %.1f mm; final tilt %.3f deg\n",
              sc.level_deg, r.level_time, sc.duration, 1e3 * r.max_altitude, r.final_tilt_deg);
  EXPECT_GT(r.level_time, 0.0);
  EXPECT_LE(r.level_time, 0.5);
  EXPECT_LT(r.final_tilt_deg, sc.level_deg);

  // With the position held as well, the velocity loop tilts the vehicle to brake the drift the
  // roll started, so it levels later; it still levels well before the end.
  cf::Scenario held = sc;
  held.reference = cf::Reference::kHover;
  const cf::Summary h = fly_no_heap(held);
  ASSERT_EQ(h.status, liedyn::Status::kOk) << h.failed << ": " << liedyn::message(h.status);
  ASSERT_FALSE(h.diverged);
  std::printf("[ crazyflie_firmware ] 30 deg roll, position held: level from %.3f s, position "
              "error max %.1f mm\n",
              h.level_time, 1e3 * h.max_error);
  EXPECT_GT(h.level_time, r.level_time);
  EXPECT_LT(h.level_time, 0.75 * held.duration);
}

TEST(CrazyflieFirmwareExampleTest, TracksCircleWithinThreeCentimetresRadially) {
  const cf::Scenario sc = circle_scenario();
  const cf::Summary r = fly_no_heap(sc);
  ASSERT_EQ(r.status, liedyn::Status::kOk) << r.failed << ": " << liedyn::message(r.status);
  ASSERT_FALSE(r.diverged);
  // The position PIDs are P only (k_p = 2 /s, PID_POS_X_KP / PID_POS_Y_KP) and overwrite the
  // set point's velocity: the vehicle trails its set point by at least atan(omega / k_p).
  const double omega = sc.speed / sc.radius;
  const double lag_floor = std::atan(omega / 2.0) * 180.0 / cf::kPi;
  std::printf("[ crazyflie_firmware ] circle r = %.1f m at %.1f m/s, one lap after %.0f s: radial "
              "error max %.1f mm, altitude max %.1f mm, |p - p_ref| max %.1f mm (RMS %.1f mm), "
              "mean lag %.2f deg (position loop alone: %.2f deg)\n",
              sc.radius, sc.speed, sc.window_from, 1e3 * r.max_radial, 1e3 * r.max_altitude,
              1e3 * r.max_error, 1e3 * r.rms_error, r.mean_lag_deg, lag_floor);
  EXPECT_LT(r.max_radial, 0.03);
  EXPECT_LT(r.max_altitude, 0.01);
  EXPECT_LT(r.max_error, 0.30);
  EXPECT_GT(r.mean_lag_deg, lag_floor);
  EXPECT_LT(r.mean_lag_deg, lag_floor + 10.0);
  // The lag is the position error: the chord 2 r sin(lag / 2), to the radial error.
  const double chord = 2.0 * sc.radius * std::sin(0.5 * r.mean_lag_deg * cf::kPi / 180.0);
  EXPECT_NEAR(r.rms_error, chord, r.max_radial + r.max_altitude);
}

TEST(CrazyflieFirmwareExampleTest, LegacyPitchRaisesTheNoseAndRollIsRightHanded) {
  for (int axis = 0; axis < 2; ++axis) {
    SCOPED_TRACE(axis == 0 ? "pitch +5 deg" : "roll +5 deg");
    cf::Scenario sc = roll_scenario();
    sc.start_roll_deg = 0.0;
    sc.duration = 1.5;
    if (axis == 0) {
      sc.attitude.pitch = 5.0;
    } else {
      sc.attitude.roll = 5.0;
    }
    cf::Sample last;
    const cf::Summary r = fly_no_heap(sc, [&last](const cf::Sample& s) noexcept { last = s; });
    ASSERT_EQ(r.status, liedyn::Status::kOk) << r.failed << ": " << liedyn::message(r.status);
    ASSERT_FALSE(r.diverged);
    ASSERT_NEAR(last.t, sc.duration, 0.5 * cf::kStep);
    if (axis == 0) {
      // Nose up tilts the thrust backwards: the vehicle moves towards -x (NWU).
      EXPECT_NEAR(last.attitude.pitch, 5.0, 0.5);
      EXPECT_LT(last.position.x(), -0.1);
      EXPECT_LT(std::fabs(last.position.y()), 0.1 * std::fabs(last.position.x()));
    } else {
      // Right side down tilts it to the right: towards -y (NWU, y left).
      EXPECT_NEAR(last.attitude.roll, 5.0, 0.5);
      EXPECT_LT(last.position.y(), -0.1);
      EXPECT_LT(std::fabs(last.position.x()), 0.1 * std::fabs(last.position.y()));
    }
  }
}

TEST(CrazyflieFirmwareExampleTest, LegacyMixerRaisesTheMotorsOfEachAxisAndCapsTogether) {
  // power_distribution_quadrotor.c: roll raises M3, M4 (left); pitch M1, M4 (front); the
  // (negated) yaw command M1, M3 (the counter-clockwise rotors, whose reaction is clockwise).
  cf::Control c;
  c.thrust = 30000.0;
  c.roll = 1000;
  const cf::MotorPwm roll = cf::power_distribution_legacy(c);
  EXPECT_EQ(roll[0], 29500);
  EXPECT_EQ(roll[1], 29500);
  EXPECT_EQ(roll[2], 30500);
  EXPECT_EQ(roll[3], 30500);
  c.roll = 0;
  c.pitch = 1000;
  const cf::MotorPwm pitch = cf::power_distribution_legacy(c);
  EXPECT_EQ(pitch[0], 30500);
  EXPECT_EQ(pitch[1], 29500);
  EXPECT_EQ(pitch[2], 29500);
  EXPECT_EQ(pitch[3], 30500);
  c.pitch = 0;
  c.yaw = 1000;
  const cf::MotorPwm yaw = cf::power_distribution_legacy(c);
  EXPECT_EQ(yaw[0], 31000);
  EXPECT_EQ(yaw[1], 29000);
  EXPECT_EQ(yaw[2], 31000);
  EXPECT_EQ(yaw[3], 29000);
  // powerDistributionCap: the excess of the highest motor over 65535 comes off all four; a
  // motor below 0 is raised to 0 (idle thrust 0).
  c.thrust = 65000.0;
  c.yaw = 0;
  c.roll = 10000;
  const cf::MotorPwm capped = cf::power_distribution_legacy(c);
  EXPECT_EQ(capped[2], 65535);
  EXPECT_EQ(capped[3], 65535);
  EXPECT_EQ(capped[0], 65535 - 10000);
  EXPECT_EQ(capped[1], 65535 - 10000);
  c.thrust = 1000.0;
  const cf::MotorPwm floor = cf::power_distribution_legacy(c);
  EXPECT_EQ(floor[0], 0);
  EXPECT_EQ(floor[2], 6000);
}

TEST(CrazyflieFirmwareExampleTest, WrongMotorOrderFailsHoverAndRecovery) {
  const cf::Wiring wrong[2] = {cf::Wiring::kIdentity, cf::Wiring::kSwappedPair};
  for (const cf::Wiring w : wrong) {
    SCOPED_TRACE(w == cf::Wiring::kIdentity ? "M1..M4 unpermuted" : "M1 and M2 swapped");
    cf::Scenario hover = hover_scenario();
    hover.wiring = w;
    const cf::Summary h = fly_no_heap(hover);
    cf::Scenario roll = roll_scenario();
    roll.wiring = w;
    const cf::Summary r = fly_no_heap(roll);
    // Each run ends cleanly: a Status and finite figures, whatever the vehicle did.
    ASSERT_EQ(h.status, liedyn::Status::kOk) << h.failed << ": " << liedyn::message(h.status);
    ASSERT_EQ(r.status, liedyn::Status::kOk) << r.failed << ": " << liedyn::message(r.status);
    expect_finite(h);
    expect_finite(r);
    std::printf("[ crazyflie_firmware ] %s: hover %s at %.3f s (tilt %.0f deg); 30 deg roll %s at "
                "%.3f s (tilt %.0f deg)\n",
                w == cf::Wiring::kIdentity ? "M1..M4 unpermuted" : "M1, M2 swapped",
                h.diverged ? "diverged" : "ended", h.end_time, h.max_tilt_deg,
                r.diverged ? "diverged" : "ended", r.end_time, r.max_tilt_deg);
    // The acceptance fails: no 6 s hover within 1 cm, no level within 0.5 s.
    const bool hover_passes = !h.diverged && h.end_time >= hover.duration - cf::kStep &&
                              h.max_error < 0.01;
    const bool roll_passes = !r.diverged && r.level_time <= 0.5 &&
                             r.final_tilt_deg < roll.level_deg;
    EXPECT_FALSE(hover_passes);
    EXPECT_FALSE(roll_passes);
    // In fact the vehicle flips (tilt beyond 90 deg) within the first second.
    EXPECT_TRUE(h.diverged);
    EXPECT_TRUE(r.diverged);
    EXPECT_GE(h.max_tilt_deg, 90.0);
    EXPECT_LT(r.end_time, 1.0);
  }
}

}  // namespace
