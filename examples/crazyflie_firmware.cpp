// examples/crazyflie_firmware.cpp: the Crazyflie 2.x firmware's PID cascade and legacy mixer, in
// the firmware's own conventions (NWU/FLU, degrees, legacy pitch, PWM M1..M4), fly liedyn's
// vehicle-true crazyflie2_sysid() through library conversions only: the controller, the mixer
// and the closed loop are in examples/crazyflie_firmware.hpp (shared with
// tests/examples/crazyflie_firmware_test.cpp, which asserts these figures). Prints, for a hover
// at 1 m, a 30-degree roll recovery, a 0.5 m circle at 0.5 m/s and the wrong-motor-order negative
// control, the figures of docs/flight-stack.md#worked-example-the-crazyflie-firmwares-controller.
// Exit code 1 unless the acceptance holds (and the negative control fails it), 2 on a failure.
#include "crazyflie_firmware.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "liedyn/core/status.hpp"

namespace {

namespace cf = crazyflie_firmware;

bool failed(const char* what, const cf::Summary& r) noexcept {
  if (liedyn::ok(r.status)) return false;
  std::fprintf(stderr, "crazyflie_firmware: %s: %s: %s\n", what, r.failed,
               liedyn::message(r.status));
  return true;
}

}  // namespace

int main() {
  const auto wall0 = std::chrono::steady_clock::now();

  cf::Scenario hover;  // 5 cm off the set point on each axis, window [3, 6] s
  hover.start = cf::Vec3(0.05, -0.05, 0.95);
  const cf::Summary h = cf::fly(hover);

  cf::Scenario roll;  // zDistance set point: roll = pitch = 0 deg, z = 1 m
  roll.reference = cf::Reference::kAltitude;
  roll.start_roll_deg = 30.0;
  roll.duration = 3.0;
  roll.window_from = 0.0;
  const cf::Summary r = cf::fly(roll);
  cf::Scenario roll_held = roll;  // the same with the position held
  roll_held.reference = cf::Reference::kHover;
  const cf::Summary rh = cf::fly(roll_held);

  cf::Scenario circle;
  circle.reference = cf::Reference::kCircle;
  circle.start = circle.target + cf::Vec3(circle.radius, 0.0, 0.0);
  circle.window_from = 4.0;
  circle.duration = circle.window_from + 2.0 * cf::kPi * circle.radius / circle.speed;
  const cf::Summary c = cf::fly(circle);

  cf::Scenario wrong_hover = hover, wrong_roll = roll;
  wrong_hover.wiring = wrong_roll.wiring = cf::Wiring::kIdentity;
  const cf::Summary nh = cf::fly(wrong_hover);
  const cf::Summary nr = cf::fly(wrong_roll);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  if (failed("hover", h) || failed("roll", r) || failed("roll, position held", rh) ||
      failed("circle", c) || failed("wrong order, hover", nh) || failed("wrong order, roll", nr)) {
    return 2;
  }
  const long ticks = h.ticks + r.ticks + rh.ticks + c.ticks + nh.ticks + nr.ticks;
  std::printf("Crazyflie firmware PID cascade + legacy mixer on crazyflie2_sysid() "
              "(RK4, h = 1 ms; %ld ticks in %.3f s wall)\n", ticks, wall);
  std::printf("  hover at 1 m from (5, -5, -5) cm: max |p - p_ref| over [3, 6] s %.2f mm "
              "(RMS %.2f mm)\n", 1e3 * h.max_error, 1e3 * h.rms_error);
  std::printf("  30 deg roll (zDistance set point): |roll|, |pitch| < %.0f deg from %.3f s on; "
              "with the position held: from %.3f s\n",
              roll.level_deg, r.level_time, rh.level_time);
  std::printf("  circle r = %.1f m at %.1f m/s, after %.0f s: radial error max %.1f mm, altitude "
              "max %.1f mm, |p - p_ref| max %.1f mm, mean lag %.1f deg\n",
              circle.radius, circle.speed, circle.window_from, 1e3 * c.max_radial,
              1e3 * c.max_altitude, 1e3 * c.max_error, c.mean_lag_deg);
  std::printf("  M1..M4 unpermuted: hover %s at %.3f s, roll recovery %s at %.3f s "
              "(tilt %.0f / %.0f deg)\n",
              nh.diverged ? "flipped" : "ended", nh.end_time, nr.diverged ? "flipped" : "ended",
              nr.end_time, nh.max_tilt_deg, nr.max_tilt_deg);

  const bool accepted = !h.diverged && h.max_error < 0.01 && !r.diverged && r.level_time <= 0.5 &&
                        !c.diverged && c.max_radial < 0.03;
  const bool control_fails = nh.diverged && nr.diverged;
  std::printf("  acceptance %s; negative control %s\n", accepted ? "holds" : "FAILS",
              control_fails ? "fails it, as it must" : "PASSES (wrong)");
  return accepted && control_fails ? 0 : 1;
}
