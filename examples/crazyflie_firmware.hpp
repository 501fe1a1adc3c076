// examples/crazyflie_firmware.hpp: a flight stack in a firmware's own conventions flies liedyn's
// vehicle-true Crazyflie with no glue of its own. The Crazyflie 2.x firmware's PID cascade and
// legacy mixer (bitcraze/crazyflie-firmware) are re-implemented here as that firmware writes
// them, and flown on crazyflie2_sysid() (models/quadrotor_presets.hpp); every conversion between
// the two sides is a library call. Used by examples/crazyflie_firmware.cpp (which prints the
// figures) and tests/examples/crazyflie_firmware_test.cpp (which asserts them);
// docs/flight-stack.md#worked-example-the-crazyflie-firmwares-controller has the figures.
//
// The firmware side (namespace crazyflie_firmware, types named after stabilizer_types.h):
//   conventions  world "x forward, y left, z up" (NWU), body FLU; attitude in degrees, rates in
//                deg/s. The firmware's roll and yaw are right-handed Euler ZYX angles of the FLU
//                body in the NWU world, but its pitch is the legacy one, positive NOSE UP: the
//                estimators externalise `.pitch = -pitch*RAD_TO_DEG` (kalman_core.c, "legacy CF2
//                body coordinate system"), controller_pid.c feeds the rate loop `-gyro.y`, the
//                velocity loop sets `pitch = -PID(vx)` (position_controller_pid.c) and the legacy
//                mixer adds the pitch command to the front motors M1, M4. So the whole pitch
//                channel is nose-up positive, the negative of the FLU right-handed pitch
//                (docs/flight-stack.md#frames: a right-handed z-up pitch is nose down). This
//                file reproduces that, at the one place the firmware does it (externalize()).
//   loops        controller_pid.c at the stabilizer's 1 kHz tick (stabilizer_types.h
//                RATE_MAIN_LOOP): position and velocity PIDs at 100 Hz (POSITION_RATE), attitude
//                and rate PIDs at 500 Hz (ATTITUDE_RATE), RATE_DO_EXECUTE(rate, tick) =
//                tick % (1000 / rate) == 0; outputs held between their updates, as the firmware's
//                static variables hold them.
//   output       power_distribution_quadrotor.c powerDistributionLegacy and powerDistributionCap:
//                four 16-bit PWM commands M1..M4 (M1 front-right CCW, M2 rear-right CW, M3
//                rear-left CCW, M4 front-left CW: kCrazyflieQuadX, models/rotor_layouts.hpp).
//   PID          pid.c pidUpdate: P on the error, D on the measurement (no derivative kick), I
//                clamped to iLimit, feed-forward kff * desired, output clamped to outputLimit
//                (0 = none); pidReset(actual) zeroes the state and sets the previous measurement.
//   not modelled the state estimator (the controller reads the true state, converted), sensor
//                noise, battery compensation of the PWM (motors.c), the 16-bit to timer-bit
//                conversion of the motor driver, the supervisor; setpoints by quaternion.
//                The lpf2p filters of pid.c are configured (PID_*_FILT_ENABLE) but act on the
//                derivative only unless CONFIG_CONTROLLER_PID_FILTER_ALL is set: that option is
//                taken as off (its Kconfig default was not found; chosen here), so they act on
//                the position and velocity PIDs' D terms, whose gains are 0: no filter is run.
//                The attitude and rate filters are off (ATTITUDE_LPF_ENABLE,
//                ATTITUDE_RATE_LPF_ENABLE false, platform_defaults.h).
// Gains and limits: the cf2 platform defaults, platform_defaults_cf2.h (cited per number below;
// bitcraze/crazyflie-firmware, src/platform/interface/); the controller files are under
// src/modules/src/controller/, pid.c and power_distribution_quadrotor.c under src/modules/src/.
//
// The plant side (fly()), library calls only:
//   state -> firmware   convert_state(kNwuFlu, kNedFrd, y) (position, FLU body rates),
//                       vehicle_world_velocity(y, kNWU), vehicle_euler_zyx(y, kNwuFlu);
//   PWM -> vehicle      ForsterPwmMap::thrust_for_command (PWM -> thrust per rotor, the 2.0
//                       system identification's fit, as the preset), MotorOrder::to_liedyn from
//                       match_layout(kCrazyflieQuadX, params.rotors) (firmware motor -> liedyn
//                       rotor), speed_for_thrust (thrust -> commanded rotor speed); the preset's
//                       first-order motors (tau 0.0647 s) then lag the command inside the model;
//   start               make_vehicle_state(kNwuFlu, ...) with the rotor speeds of hover_trim;
//   integration         FixedStep<RK4, Quadrotor<double>> at h = 1 ms, one plant step per
//                       firmware tick.
// Every Status is checked; a run that diverges (tilt beyond 90 deg or 3 m from the reference)
// stops early with kOk, Summary::diverged set and every figure finite.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "liedyn/core/status.hpp"
#include "liedyn/integrate/fixed_step.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/lie/attitude.hpp"
#include "liedyn/lie/frames.hpp"
#include "liedyn/models/command_maps.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"
#include "liedyn/models/rotor_layouts.hpp"
#include "liedyn/models/vehicle_state.hpp"

namespace crazyflie_firmware {

using Vec3 = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kDegToRad = kPi / 180.0;

// ================================ the firmware side ===========================================

// stabilizer_types.h: RATE_MAIN_LOOP = RATE_1000_HZ, ATTITUDE_RATE = RATE_500_HZ,
// POSITION_RATE = RATE_100_HZ.
constexpr std::uint32_t kMainLoopRate = 1000;  ///< stabilizer tick [Hz]
constexpr std::uint32_t kAttitudeRate = 500;   ///< attitude and rate PIDs [Hz]
constexpr std::uint32_t kPositionRate = 100;   ///< position and velocity PIDs [Hz]

/// stabilizer_types.h RATE_DO_EXECUTE(RATE_HZ, TICK).
constexpr bool rate_do_execute(std::uint32_t rate_hz, std::uint32_t tick) noexcept {
  return tick % (kMainLoopRate / rate_hz) == 0;
}

/// num.h constrain(val, min, max).
constexpr double constrain(double v, double lo, double hi) noexcept {
  return v < lo ? lo : (v > hi ? hi : v);
}

/// attitude_t [deg]: roll right-handed about x forward; pitch the legacy one, positive nose UP;
/// yaw counter-clockwise seen from above (header comment).
struct Attitude {
  double roll = 0;   ///< [deg] (or [deg/s] as a rate)
  double pitch = 0;  ///< [deg], nose up positive
  double yaw = 0;    ///< [deg]
};

/// state_t: the estimator's output, world NWU.
struct State {
  Vec3 position = Vec3::Zero();  ///< [m]
  Vec3 velocity = Vec3::Zero();  ///< world velocity [m/s]
  Attitude attitude;             ///< [deg], legacy pitch
};

/// sensorData_t, the part the PID controller reads: the gyro, body FLU [deg/s].
struct SensorData {
  Vec3 gyro = Vec3::Zero();
};

/// stab_mode_t.
enum class StabMode : std::uint8_t { kDisable = 0, kAbs, kVelocity };

/// setpoint_t's modes (zero-initialised: all disabled).
struct SetpointModes {
  StabMode x = StabMode::kDisable, y = StabMode::kDisable, z = StabMode::kDisable;
  StabMode roll = StabMode::kDisable, pitch = StabMode::kDisable, yaw = StabMode::kDisable;
  bool operator==(const SetpointModes& o) const noexcept {
    return x == o.x && y == o.y && z == o.z && roll == o.roll && pitch == o.pitch && yaw == o.yaw;
  }
};

/// setpoint_t, the fields controller_pid.c reads (world NWU).
struct Setpoint {
  Attitude attitude;       ///< [deg] (roll, pitch when x or y are disabled; yaw in kAbs)
  Attitude attitude_rate;  ///< [deg/s] (roll, pitch, yaw in kVelocity)
  double thrust = 0;       ///< PWM (when z is disabled)
  Vec3 position = Vec3::Zero();  ///< [m]
  /// [m/s]. In kAbs the position PIDs overwrite it (position_controller_pid.c): the cascade has
  /// no velocity feed-forward in position mode.
  Vec3 velocity = Vec3::Zero();
  bool velocity_body = false;  ///< velocity given in the body-yaw frame
  SetpointModes mode;
};

/// control_t in controlModeLegacy: roll, pitch, yaw commands (int16) and thrust (PWM).
struct Control {
  std::int16_t roll = 0;   ///< positive raises the left side
  std::int16_t pitch = 0;  ///< positive raises the nose
  std::int16_t yaw = 0;    ///< positive turns clockwise seen from above (after the negation)
  double thrust = 0;       ///< [PWM]
};

/// motors_thrust_pwm_t: M1..M4.
using MotorPwm = std::array<std::uint16_t, 4>;

/// pid.h PidObject and pid.c's functions.
struct Pid {
  double kp = 0, ki = 0, kd = 0, kff = 0;
  double dt = 0;             ///< [s]
  double i_limit = 5000.0;   ///< pid.h DEFAULT_PID_INTEGRATION_LIMIT (pidInit sets it)
  double output_limit = 0;   ///< pid.h DEFAULT_PID_OUTPUT_LIMIT: 0, no limit
  double desired = 0, error = 0, prev_measured = 0, integ = 0, deriv = 0;

  /// pid.c pidInit (the filter arguments are not modelled: header comment).
  static Pid make(double kp, double ki, double kd, double kff, double dt) noexcept {
    Pid p;
    p.kp = kp;
    p.ki = ki;
    p.kd = kd;
    p.kff = kff;
    p.dt = dt;
    return p;
  }
  /// pid.c pidUpdate(pid, measured, isYawAngle).
  double update(double measured, bool is_yaw_angle) noexcept {
    error = desired - measured;
    if (is_yaw_angle) {
      if (error > 180.0) {
        error -= 360.0;
      } else if (error < -180.0) {
        error += 360.0;
      }
    }
    double output = kp * error;
    double delta = -(measured - prev_measured);  // derivative on the measurement
    if (is_yaw_angle) {
      if (delta > 180.0) {
        delta -= 360.0;
      } else if (delta < -180.0) {
        delta += 360.0;
      }
    }
    deriv = delta / dt;
    if (std::isnan(deriv)) deriv = 0;
    output += kd * deriv;
    integ += error * dt;
    if (i_limit > 0) integ = constrain(integ, -i_limit, i_limit);
    output += ki * integ;
    output += kff * desired;
    if (output_limit > 0) output = constrain(output, -output_limit, output_limit);
    prev_measured = measured;
    return output;
  }
  /// pid.c pidReset(pid, actual).
  void reset(double actual) noexcept {
    error = 0;
    prev_measured = actual;
    integ = 0;
    deriv = 0;
  }
};

/// attitude_pid_controller.c saturateSignedInt16: clamp to +-INT16_MAX, truncate toward zero
/// (a NaN, undefined in C, gives 0 here).
inline std::int16_t saturate_signed_int16(double in) noexcept {
  if (in > 32767.0) return 32767;
  if (in < -32767.0) return -32767;
  if (!(in >= -32767.0 && in <= 32767.0)) return 0;
  return static_cast<std::int16_t>(in);
}

/// capAngle of controller_pid.c: into [-180, 180] deg.
inline double cap_angle(double angle) noexcept {
  double r = angle;
  while (r > 180.0) r -= 360.0;
  while (r < -180.0) r += 360.0;
  return r;
}

/// The PID controller: controller_pid.c controllerPid with the position and velocity PIDs of
/// position_controller_pid.c and the attitude and rate PIDs of attitude_pid_controller.c.
class ControllerPid {
 public:
  /// controllerPidInit: attitudeControllerInit(1 / ATTITUDE_RATE), positionControllerInit().
  ControllerPid() noexcept {
    const double dt_att = 1.0 / static_cast<double>(kAttitudeRate);  // ATTITUDE_UPDATE_DT
    const double dt_pos = 1.0 / static_cast<double>(kPositionRate);  // DT, position controller
    // Rate PIDs, platform_defaults_cf2.h: PID_ROLL_RATE_KP 250, _KI 500, _KD 2.5, _KFF 0,
    // _INTEGRATION_LIMIT 33.3; PID_PITCH_RATE_* the same; PID_YAW_RATE_KP 120, _KI 16.7, _KD 0,
    // _KFF 0, _INTEGRATION_LIMIT 166.7 (set by attitudeControllerInit, attitude_pid_controller.c).
    roll_rate_ = Pid::make(250.0, 500.0, 2.5, 0.0, dt_att);
    roll_rate_.i_limit = 33.3;
    pitch_rate_ = Pid::make(250.0, 500.0, 2.5, 0.0, dt_att);
    pitch_rate_.i_limit = 33.3;
    yaw_rate_ = Pid::make(120.0, 16.7, 0.0, 0.0, dt_att);
    yaw_rate_.i_limit = 166.7;
    // Attitude PIDs, platform_defaults_cf2.h: PID_ROLL_KP 6, _KI 3, _KD 0, _KFF 0,
    // _INTEGRATION_LIMIT 20; PID_PITCH_* the same; PID_YAW_KP 6, _KI 1, _KD 0.35, _KFF 0,
    // _INTEGRATION_LIMIT 360.
    roll_ = Pid::make(6.0, 3.0, 0.0, 0.0, dt_att);
    roll_.i_limit = 20.0;
    pitch_ = Pid::make(6.0, 3.0, 0.0, 0.0, dt_att);
    pitch_.i_limit = 20.0;
    yaw_ = Pid::make(6.0, 1.0, 0.35, 0.0, dt_att);
    yaw_.i_limit = 360.0;
    // Velocity PIDs, platform_defaults_cf2.h: PID_VEL_X_KP 25, _KI 1, _KD 0, _KFF 0; PID_VEL_Y_*
    // the same; PID_VEL_Z_KP 25, _KI 15, _KD 0, _KFF 0 (the default path: not
    // CONFIG_CONTROLLER_PID_IMPROVED_BARO_Z_HOLD). Integral limit: pidInit's default (the
    // position controller sets none).
    vx_ = Pid::make(25.0, 1.0, 0.0, 0.0, dt_pos);
    vy_ = Pid::make(25.0, 1.0, 0.0, 0.0, dt_pos);
    vz_ = Pid::make(25.0, 15.0, 0.0, 0.0, dt_pos);
    // Position PIDs, platform_defaults_cf2.h: PID_POS_X_KP 2, _KI 0, _KD 0, _KFF 0;
    // PID_POS_Y_* the same; PID_POS_Z_KP 2, _KI 0.5, _KD 0, _KFF 0.
    x_ = Pid::make(2.0, 0.0, 0.0, 0.0, dt_pos);
    y_ = Pid::make(2.0, 0.0, 0.0, 0.0, dt_pos);
    z_ = Pid::make(2.0, 0.5, 0.0, 0.0, dt_pos);
  }

  /// controllerPid(control, setpoint, sensors, state, stabilizerStep), called every tick.
  void update(Control& control, const Setpoint& setpoint, const SensorData& sensors,
              const State& state, std::uint32_t tick) noexcept {
    if (!(setpoint.mode == previous_mode_)) reinitialize(state);  // "to prevent control bump"
    previous_mode_ = setpoint.mode;
    const double dt_att = 1.0 / static_cast<double>(kAttitudeRate);

    if (rate_do_execute(kAttitudeRate, tick)) {
      if (setpoint.mode.yaw == StabMode::kVelocity) {
        // YAW_MAX_DELTA 0 (platform_defaults.h): the yaw set point is not tied to the yaw.
        attitude_desired_.yaw =
            cap_angle(attitude_desired_.yaw + setpoint.attitude_rate.yaw * dt_att);
      } else if (setpoint.mode.yaw == StabMode::kAbs) {
        attitude_desired_.yaw = setpoint.attitude.yaw;
      }
      attitude_desired_.yaw = cap_angle(attitude_desired_.yaw);
    }

    if (rate_do_execute(kPositionRate, tick)) position_controller(setpoint, state);

    if (rate_do_execute(kAttitudeRate, tick)) {
      if (setpoint.mode.z == StabMode::kDisable) actuator_thrust_ = setpoint.thrust;
      if (setpoint.mode.x == StabMode::kDisable || setpoint.mode.y == StabMode::kDisable) {
        attitude_desired_.roll = setpoint.attitude.roll;
        attitude_desired_.pitch = setpoint.attitude.pitch;
      }
      // attitudeControllerCorrectAttitudePID.
      roll_.desired = attitude_desired_.roll;
      rate_desired_.roll = roll_.update(state.attitude.roll, false);
      pitch_.desired = attitude_desired_.pitch;
      rate_desired_.pitch = pitch_.update(state.attitude.pitch, false);
      yaw_.desired = attitude_desired_.yaw;
      rate_desired_.yaw = yaw_.update(state.attitude.yaw, true);
      if (setpoint.mode.roll == StabMode::kVelocity) {
        rate_desired_.roll = setpoint.attitude_rate.roll;
      }
      if (setpoint.mode.pitch == StabMode::kVelocity) {
        rate_desired_.pitch = setpoint.attitude_rate.pitch;
      }
      // attitudeControllerCorrectRatePID(gyro.x, -gyro.y, gyro.z, ...): the legacy pitch rate.
      roll_rate_.desired = rate_desired_.roll;
      control.roll = saturate_signed_int16(roll_rate_.update(sensors.gyro.x(), false));
      pitch_rate_.desired = rate_desired_.pitch;
      control.pitch = saturate_signed_int16(pitch_rate_.update(-sensors.gyro.y(), false));
      yaw_rate_.desired = rate_desired_.yaw;
      const std::int16_t yaw_out = saturate_signed_int16(yaw_rate_.update(sensors.gyro.z(), false));
      control.yaw = static_cast<std::int16_t>(-yaw_out);  // "control->yaw = -control->yaw"
    }

    control.thrust = actuator_thrust_;
    if (!(control.thrust > 0.0)) {  // "if (control->thrust == 0)": motors off, reset
      control.thrust = 0;
      control.roll = 0;
      control.pitch = 0;
      control.yaw = 0;
      reinitialize(state);
      attitude_desired_.yaw = state.attitude.yaw;
    }
  }

  /// The attitude set point of the last update [deg] (legacy pitch).
  const Attitude& attitude_desired() const noexcept { return attitude_desired_; }

 private:
  // controllerPidReinitialize: positionControllerResetAllPID(x, y, z),
  // attitudeControllerResetAllPID(roll, pitch, yaw), attitude set point = state.
  void reinitialize(const State& state) noexcept {
    x_.reset(state.position.x());
    y_.reset(state.position.y());
    z_.reset(state.position.z());
    vx_.reset(0);
    vy_.reset(0);
    vz_.reset(0);
    roll_.reset(state.attitude.roll);
    pitch_.reset(state.attitude.pitch);
    yaw_.reset(state.attitude.yaw);
    roll_rate_.reset(0);
    pitch_rate_.reset(0);
    yaw_rate_.reset(0);
    attitude_desired_.roll = state.attitude.roll;
    attitude_desired_.pitch = state.attitude.pitch;
  }

  // position_controller_pid.c positionController: position PIDs in the body-yaw frame (x, y) and
  // the world (z), each output the velocity set point.
  void position_controller(const Setpoint& setpoint, const State& state) noexcept {
    // PID_POS_VEL_X_MAX = PID_POS_VEL_Y_MAX = PID_POS_VEL_Z_MAX = 1 m/s (platform_defaults_cf2.h),
    // times velMaxOverhead 1.10 (position_controller_pid.c); z at least 0.5 m/s.
    const double vel_max_overhead = 1.10;
    x_.output_limit = 1.0 * vel_max_overhead;
    y_.output_limit = 1.0 * vel_max_overhead;
    z_.output_limit = std::fmax(1.0, 0.5) * vel_max_overhead;
    const double c = std::cos(state.attitude.yaw * kDegToRad);
    const double s = std::sin(state.attitude.yaw * kDegToRad);
    const double setp_body_x = setpoint.position.x() * c + setpoint.position.y() * s;
    const double setp_body_y = -setpoint.position.x() * s + setpoint.position.y() * c;
    const double state_body_x = state.position.x() * c + state.position.y() * s;
    const double state_body_y = -state.position.x() * s + state.position.y() * c;
    const double gvx = setpoint.velocity.x(), gvy = setpoint.velocity.y();
    Vec3 v = setpoint.velocity;
    if (setpoint.mode.x == StabMode::kAbs) {
      x_.desired = setp_body_x;
      v.x() = x_.update(state_body_x, false);
    } else if (!setpoint.velocity_body) {
      v.x() = gvx * c + gvy * s;
    }
    if (setpoint.mode.y == StabMode::kAbs) {
      y_.desired = setp_body_y;
      v.y() = y_.update(state_body_y, false);
    } else if (!setpoint.velocity_body) {
      v.y() = gvy * c - gvx * s;
    }
    if (setpoint.mode.z == StabMode::kAbs) {
      z_.desired = setpoint.position.z();
      v.z() = z_.update(state.position.z(), false);
    }
    velocity_controller(v, state);
  }

  // position_controller_pid.c velocityController: velocity PIDs -> roll, pitch set points (legacy
  // pitch: "attitude->pitch = -runPid(vx)") and thrust = PID(vz) * thrustScale + thrustBase.
  void velocity_controller(const Vec3& v_set, const State& state) noexcept {
    // PID_VEL_ROLL_MAX = PID_VEL_PITCH_MAX = 20 deg (platform_defaults_cf2.h), times
    // rpLimitOverhead 1.10 for the PID output (position_controller_pid.c).
    const double r_limit = 20.0, p_limit = 20.0, rp_limit_overhead = 1.10;
    const double thrust_scale = 1000.0;  // position_controller_pid.c thrustScale
    vx_.output_limit = p_limit * rp_limit_overhead;
    vy_.output_limit = r_limit * rp_limit_overhead;
    vz_.output_limit = 65535.0 / 2.0 / thrust_scale;  // UINT16_MAX / 2 / thrustScale
    const double c = std::cos(state.attitude.yaw * kDegToRad);
    const double s = std::sin(state.attitude.yaw * kDegToRad);
    const double body_vx = state.velocity.x() * c + state.velocity.y() * s;
    const double body_vy = -state.velocity.x() * s + state.velocity.y() * c;
    vx_.desired = v_set.x();
    attitude_desired_.pitch = -vx_.update(body_vx, false);
    vy_.desired = v_set.y();
    attitude_desired_.roll = -vy_.update(body_vy, false);
    attitude_desired_.roll = constrain(attitude_desired_.roll, -r_limit, r_limit);
    attitude_desired_.pitch = constrain(attitude_desired_.pitch, -p_limit, p_limit);
    vz_.desired = v_set.z();
    const double thrust_raw = vz_.update(state.velocity.z(), false);
    // PID_VEL_THRUST_BASE 36000, PID_VEL_THRUST_MIN 20000 (platform_defaults_cf2.h; thrustBase
    // and thrustMin are uint16_t there, both exact).
    const double thrust_base = 36000.0, thrust_min = 20000.0;
    double thrust = thrust_raw * thrust_scale + thrust_base;
    if (thrust < thrust_min) thrust = thrust_min;
    actuator_thrust_ = constrain(thrust, 0.0, 65535.0);
  }

  Pid roll_rate_, pitch_rate_, yaw_rate_, roll_, pitch_, yaw_;
  Pid vx_, vy_, vz_, x_, y_, z_;
  Attitude attitude_desired_;
  Attitude rate_desired_;
  double actuator_thrust_ = 0;
  SetpointModes previous_mode_{};  // "zero-init triggers reset on first tick"
};

/// power_distribution_quadrotor.c powerDistributionLegacy, then powerDistributionCap with the
/// default idle thrust 0: r = roll / 2, p = pitch / 2 (int16), M1 = T - r + p + yaw,
/// M2 = T - r - p - yaw, M3 = T + r - p + yaw, M4 = T + r + p - yaw (int32); all lowered together
/// by the excess of the highest over UINT16_MAX, then each raised to at least 0.
inline MotorPwm power_distribution_legacy(const Control& control) noexcept {
  const auto r = static_cast<std::int16_t>(static_cast<double>(control.roll) / 2.0);
  const auto p = static_cast<std::int16_t>(static_cast<double>(control.pitch) / 2.0);
  const double y = static_cast<double>(control.yaw);
  const std::array<std::int32_t, 4> m{{
      static_cast<std::int32_t>(control.thrust - r + p + y),
      static_cast<std::int32_t>(control.thrust - r - p - y),
      static_cast<std::int32_t>(control.thrust + r - p + y),
      static_cast<std::int32_t>(control.thrust + r + p - y),
  }};
  std::int32_t highest = 0;
  for (std::int32_t v : m) highest = v > highest ? v : highest;
  const std::int32_t reduction = highest > 65535 ? highest - 65535 : 0;
  MotorPwm pwm{};
  for (std::size_t i = 0; i < 4; ++i) {
    const std::int32_t capped = m[i] - reduction;
    pwm[i] = static_cast<std::uint16_t>(capped < 0 ? 0 : capped);  // capMinThrust(.., 0)
  }
  return pwm;
}

// ================================ the plant side ==============================================

using Quad = liedyn::Quadrotor<double>;
constexpr double kStep = 1e-3;  ///< plant step = one firmware tick [s]
constexpr int kLogEvery = 10;   ///< samples handed to the observer every 10 ticks (100 Hz)

/// What the estimator would hand the controller: the liedyn state in the firmware's conventions
/// (NWU/FLU, degrees, legacy pitch) and the gyro (FLU body rates, deg/s).
inline void externalize(const Quad::State& y, State& state, SensorData& sensors) noexcept {
  const Quad::State nwu = liedyn::convert_state(liedyn::kNwuFlu, liedyn::kNedFrd, y);
  state.position = nwu.g.p;
  state.velocity = liedyn::vehicle_world_velocity(y, liedyn::WorldFrame::kNWU);
  const liedyn::EulerZYX<double> e = liedyn::vehicle_euler_zyx(y, liedyn::kNwuFlu);
  state.attitude.roll = e.roll * kRadToDeg;
  state.attitude.pitch = -e.pitch * kRadToDeg;  // kalman_core.c: `.pitch = -pitch*RAD_TO_DEG`
  state.attitude.yaw = e.yaw * kRadToDeg;
  sensors.gyro = nwu.x.head<3>() * kRadToDeg;
}

/// How the firmware's motor outputs reach liedyn's rotors.
enum class Wiring : std::uint8_t {
  kMatched,      ///< MotorOrder from match_layout(kCrazyflieQuadX, params.rotors)
  kIdentity,     ///< negative control: M1..M4 fed to liedyn rotors 0..3 unpermuted
  kSwappedPair,  ///< negative control: the matched order with M1 and M2 swapped (two plugs)
};

/// The reference and the setpoint type.
enum class Reference : std::uint8_t {
  kHover,      ///< full position set point (x, y, z in kAbs), held at `target`
  kCircle,     ///< position set points along a horizontal circle about `target`
  kAltitude,   ///< zDistance-style set point (crtp_commander_generic.c): roll and pitch
               ///< absolute (Scenario::attitude), z absolute at target.z(), yaw rate 0; x and
               ///< y disabled
};

/// One flight.
struct Scenario {
  Reference reference = Reference::kHover;
  Vec3 target = Vec3(0.0, 0.0, 1.0);  ///< hover point / circle centre, NWU [m]
  Vec3 start = Vec3(0.0, 0.0, 1.0);   ///< start position, NWU [m] (at rest, rotors at hover)
  double start_roll_deg = 0;          ///< start roll (right-handed, FLU) [deg], zero rates
  double radius = 0.5;                ///< circle radius [m]
  double speed = 0.5;                 ///< circle speed [m/s] (counter-clockwise from above)
  double duration = 6.0;              ///< [s]
  double window_from = 3.0;           ///< start of the error window [s]
  double level_deg = 2.0;             ///< "level": |roll| and |pitch| below this [deg]
  Attitude attitude;                  ///< kAltitude's roll and pitch set point [deg] (legacy)
  Wiring wiring = Wiring::kMatched;
};

/// The set point position and velocity of `sc` at time t (NWU).
inline void reference_at(const Scenario& sc, double t, Vec3& p, Vec3& v) noexcept {
  p = sc.target;
  v = Vec3::Zero();
  if (sc.reference == Reference::kCircle) {
    const double w = sc.speed / sc.radius;
    p += sc.radius * Vec3(std::cos(w * t), std::sin(w * t), 0.0);
    v = sc.speed * Vec3(-std::sin(w * t), std::cos(w * t), 0.0);
  }
}

/// A sample handed to the observer every kLogEvery ticks.
struct Sample {
  double t = 0;                  ///< [s]
  Vec3 position = Vec3::Zero();  ///< NWU [m]
  Vec3 reference = Vec3::Zero();  ///< NWU [m]
  Attitude attitude;             ///< firmware attitude [deg] (legacy pitch)
  MotorPwm pwm{};                ///< M1..M4
};

/// What a flight measured.
struct Summary {
  /// kOk, or the first failing Status (its stage in `failed`).
  liedyn::Status status = liedyn::Status::kOk;
  const char* failed = "";
  bool diverged = false;      ///< stopped early: tilt beyond 90 deg or 3 m from the reference
  double end_time = 0;        ///< time flown [s]
  long ticks = 0;             ///< plant steps = firmware ticks
  double max_error = 0;       ///< max |p - p_ref| over [window_from, end] [m]
  double rms_error = 0;       ///< RMS |p - p_ref| over the window [m]
  double max_radial = 0;      ///< max | |p_xy - c_xy| - radius | over the window [m] (circle)
  double max_altitude = 0;    ///< max |z - z_ref| over the window [m]
  /// Circle: mean over the window of the angle about the centre by which the vehicle trails its
  /// set point (counter-clockwise positive) [deg].
  double mean_lag_deg = 0;
  /// Time from which |roll| and |pitch| stay below level_deg to the end [s] (0: always level;
  /// later than end_time when not level at the end).
  double level_time = 0;
  double max_tilt_deg = 0;    ///< max over the flight of max(|roll|, |pitch|) [deg]
  double final_tilt_deg = 0;  ///< max(|roll|, |pitch|) at the end [deg]
  int pwm_min = 65535;        ///< lowest PWM commanded
  int pwm_max = 0;            ///< highest PWM commanded
  std::int64_t first_pwm_sum = 0;  ///< sum of M1..M4 at tick 0 (checks the controller ran)
};

/// Flies `sc`; calls observe(const Sample&) every kLogEvery ticks.
template <typename Observer>
Summary fly(const Scenario& sc, Observer&& observe) noexcept {
  using namespace liedyn;  // NOLINT(build/namespaces): example
  Summary out;
  const auto fail = [&out](const char* what, Status s) noexcept {
    out.status = s;
    out.failed = what;
    return out;
  };
  const QuadrotorParams<double> params = crazyflie2_sysid<double>();
  Quad quad;
  Status s = Quad::make(params, quad);
  if (!ok(s)) return fail("vehicle", s);
  MotorOrder<4> order;
  s = match_layout<double, 4>(kCrazyflieQuadX, params.rotors, order);
  if (!ok(s)) return fail("motor order", s);
  if (sc.wiring == Wiring::kIdentity) order.liedyn_of_motor = {{0, 1, 2, 3}};
  if (sc.wiring == Wiring::kSwappedPair) {
    const int m1 = order.liedyn_of_motor[0];
    order.liedyn_of_motor[0] = order.liedyn_of_motor[1];
    order.liedyn_of_motor[1] = m1;
  }
  const ForsterPwmMap<double> pwm_map;

  // Start: at rest at sc.start with roll sc.start_roll_deg (FLU), rotors at the hover speeds.
  Quad::State trim;
  Quad::Input u_trim;
  s = quad.hover_trim(Vec3::Zero(), 0.0, trim, u_trim);
  if (!ok(s)) return fail("trim", s);
  EulerZYX<double> e0;
  e0.roll = sc.start_roll_deg * kDegToRad;
  const Quad::State y0 = make_vehicle_state<Quad::State>(
      kNwuFlu, sc.start, rotation_from_euler_zyx(e0), Vec3::Zero(), Vec3::Zero(),
      Quad::rotor_speeds(trim));
  FixedStep<RK4, Quad> loop(quad);
  s = loop.reset(y0, 0.0, kStep);
  if (!ok(s)) return fail("reset", s);
  s = loop.set_projection_every(100);  // RK4 leaves the group by O(h^5) a step
  if (!ok(s)) return fail("projection", s);

  ControllerPid controller;
  Control control;
  Setpoint setpoint;
  if (sc.reference == Reference::kAltitude) {
    setpoint.mode.z = StabMode::kAbs;
    setpoint.mode.roll = StabMode::kAbs;
    setpoint.mode.pitch = StabMode::kAbs;
    setpoint.mode.yaw = StabMode::kVelocity;
    setpoint.attitude.roll = sc.attitude.roll;
    setpoint.attitude.pitch = sc.attitude.pitch;
  } else {
    setpoint.mode.x = StabMode::kAbs;
    setpoint.mode.y = StabMode::kAbs;
    setpoint.mode.z = StabMode::kAbs;
    setpoint.mode.yaw = StabMode::kAbs;  // yaw 0
  }

  const long n_ticks = std::lround(sc.duration / kStep);
  double sum_sq = 0;
  long in_window = 0;
  double lag_sum = 0;
  for (long i = 0; i <= n_ticks; ++i) {
    const double t = loop.time();
    const Quad::State& y = loop.state();
    if (!y.g.p.allFinite() || !y.g.R.allFinite() || !y.x.allFinite()) {
      return fail("state", Status::kNotFinite);
    }
    State state;
    SensorData sensors;
    externalize(y, state, sensors);
    Vec3 p_ref, v_ref;
    reference_at(sc, t, p_ref, v_ref);
    setpoint.position = p_ref;
    setpoint.velocity = v_ref;

    // Figures.
    const double tilt = std::fmax(std::fabs(state.attitude.roll), std::fabs(state.attitude.pitch));
    out.max_tilt_deg = std::fmax(out.max_tilt_deg, tilt);
    out.final_tilt_deg = tilt;
    if (!(tilt < sc.level_deg)) out.level_time = t + kStep;
    const double err = (state.position - p_ref).norm();
    if (t >= sc.window_from - 0.5 * kStep) {
      out.max_error = std::fmax(out.max_error, err);
      sum_sq += err * err;
      ++in_window;
      const Vec3 d = state.position - sc.target;
      if (sc.reference == Reference::kCircle) {
        out.max_radial = std::fmax(out.max_radial, std::fabs(d.head<2>().norm() - sc.radius));
        const Vec3 r = p_ref - sc.target;
        lag_sum += std::atan2(d.x() * r.y() - d.y() * r.x(), d.x() * r.x() + d.y() * r.y());
      }
      out.max_altitude = std::fmax(out.max_altitude, std::fabs(d.z()));
    }
    out.end_time = t;
    out.ticks = i;
    // A flip or a fly-away ends the run cleanly.
    const double up = y.g.R(2, 2);  // e3 . R e3: cosine of the tilt (frame-independent)
    if (!(up > 0.0) || !(err < 3.0)) {
      out.diverged = true;
      break;
    }

    // The firmware tick, then its motor outputs through the library maps.
    controller.update(control, setpoint, sensors, state, static_cast<std::uint32_t>(i));
    const MotorPwm pwm = power_distribution_legacy(control);
    Eigen::Vector4d thrust_fw;
    for (std::size_t m = 0; m < 4; ++m) {
      out.pwm_min = pwm[m] < out.pwm_min ? pwm[m] : out.pwm_min;
      out.pwm_max = pwm[m] > out.pwm_max ? pwm[m] : out.pwm_max;
      double T = 0;
      s = pwm_map.thrust_for_command(static_cast<double>(pwm[m]), T);
      if (!ok(s)) return fail("pwm map", s);
      thrust_fw(static_cast<Eigen::Index>(m)) = T;
    }
    if (i == 0) out.first_pwm_sum = std::int64_t{pwm[0]} + pwm[1] + pwm[2] + pwm[3];
    const Eigen::Vector4d thrust = order.to_liedyn(thrust_fw);
    Quad::Input u;
    for (int r = 0; r < 4; ++r) {
      double W = 0;
      s = speed_for_thrust(params.rotors[static_cast<std::size_t>(r)], thrust(r), W);
      if (!ok(s)) return fail("speed for thrust", s);
      u(r) = W;
    }
    if (i % kLogEvery == 0) {
      Sample row;
      row.t = t;
      row.position = state.position;
      row.reference = p_ref;
      row.attitude = state.attitude;
      row.pwm = pwm;
      observe(static_cast<const Sample&>(row));
    }
    if (i == n_ticks) break;
    s = loop.step(u);
    if (!ok(s)) return fail("step", s);
  }
  if (in_window > 0) {
    out.rms_error = std::sqrt(sum_sq / static_cast<double>(in_window));
    out.mean_lag_deg = lag_sum / static_cast<double>(in_window) * kRadToDeg;
  }
  return out;
}

/// fly() without an observer.
inline Summary fly(const Scenario& sc) noexcept {
  return fly(sc, [](const Sample&) noexcept {});
}

}  // namespace crazyflie_firmware
