/// \file
/// liedyn/models/quadrotor_presets.hpp: quadrotor parameter sets with their sources
/// (docs/parameters.md, docs/differences.md). Every number cites the file and line it comes from.
/// Frames: the sources' z-up body frames (RotorPy, RotorS: FLU) are converted to FRD by negating
/// y and z of every position; a rotor's spin seen from above is unchanged (docs/parameters.md).
///
///   crazyflie2()   Bitcraze Crazyflie 2.x as in RotorPy, quad X, motors.
///                  [RotorPy] `spencerfolk/rotorpy@9b760b8`, rotorpy/vehicles/crazyflie_params.py
///                  (tau_m = 0.072 s is the value at RotorPy HEAD; it was 0.005 s before commit
///                  2499cab, 2026-03-10).
///   crazyflie2_rotorpy()  crazyflie2() with RotorPy's gravity (9.81) and hub constants as
///                  written: RotorPy exactly.
///   crazyflie2_sysid()  Bitcraze Crazyflie 2.0 from its own system identification and
///                  firmware (not from a simulator), quad X, motors:
///                  [Foe15] J. Foerster, "System Identification of the Crazyflie 2.0 Nano
///                  Quadrocopter", BSc thesis, ETH Zurich, 2015, doi:10.3929/ethz-b-000214143
///                  (numbers as quoted from it in public Crazyflie code and notes: second-hand);
///                  [CFW] bitcraze/crazyflie-firmware@2c31107
///                  src/platform/interface/platform_defaults_cf2.h (ARM_LENGTH, CF_MASS).
///   hummingbird()  AscTec Hummingbird as in RotorS, quad +, motors.
///                  [RotorS] `ethz-asl/rotors_simulator@cd813b7`,
///                  rotors_description/urdf/hummingbird.xacro (HB below).
///   firefly()      AscTec Firefly hexacopter as in RotorS, 6 rotors, motors.
///                  [RotorS] `ethz-asl/rotors_simulator@0d5209d`,
///                  rotors_description/urdf/firefly.xacro (FF below).
///   lee2010()      Lee, Leok, McClamroch, "Geometric tracking control of a quadrotor UAV on
///                  SE(3)", CDC 2010, pp. 5420-5425, Sec. IV (p. 5424): thrust-level (no motor
///                  data published), ideal thrusts of either sign. The moment/thrust ratio is the
///                  CDC value 8.004e-4 m (arXiv:1003.2005v4 prints 8.004e-3 m).
#pragma once

#include <Eigen/Core>

#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/rotor.hpp"

namespace liedyn {

/// Crazyflie 2.x (RotorPy). Motor numbering: PX4 quad X (models/rotor.hpp). RotorPy's rotors
/// r1..r4 (CF l.31-34: front-left CW, front-right CCW, rear-right CW, rear-left CCW in FRD,
/// spins from rotor_directions [+1,-1,+1,-1] of CF l.37) are PX4 motors 3, 1, 4, 2.
template <typename Scalar>
QuadrotorParams<Scalar, Actuation::kRotorSpeed, 4> crazyflie2() noexcept {
  QuadrotorParams<Scalar, Actuation::kRotorSpeed, 4> p;
  p.mass = Scalar(0.03);  // [RotorPy] CF l.20 "mass": 0.03 kg
  // [RotorPy] CF l.21-26: Ixx = Iyy = 1.43e-5, Izz = 2.89e-5 kg m^2, products 0.
  p.inertia = Eigen::Matrix<Scalar, 3, 1>(Scalar(1.43e-5), Scalar(1.43e-5), Scalar(2.89e-5))
                  .asDiagonal();
  // [RotorPy] CF l.15 arm_length 0.043 m; l.48 k_eta 2.3e-8 N/(rad/s)^2; l.49 k_m
  // 7.8e-10 N m/(rad/s)^2. RotorPy places the hubs at 0.043 (+-0.70710678118, ..., 0) (CF l.31-34);
  // here at 0.043 (+-1/sqrt 2, +-1/sqrt 2, 0): the same to 9e-12 relative (RotorPy's g is 9.81).
  p.rotors = quad_x_rotors<Scalar>(Scalar(0.043), Scalar(2.3e-8), Scalar(7.8e-10));
  p.actuator.tau_up = Scalar(0.072);    // [RotorPy] CF l.56 tau_m (one constant both ways)
  p.actuator.tau_down = Scalar(0.072);  // [RotorPy] CF l.56
  p.actuator.speed_min = Scalar(0);     // [RotorPy] CF l.57 rotor_speed_min
  p.actuator.speed_max = Scalar(2500);  // [RotorPy] CF l.58 rotor_speed_max
  // [RotorPy] CF l.50 k_d = 10.2506e-07 (in-plane), l.51 k_z = 7.553e-07 (axial) kg/rad,
  // multiplying rotor speed times hub air-relative velocity (multirotor.py l.348).
  p.rotor_drag.k_d = Scalar(1.02506e-6);
  p.rotor_drag.k_z = Scalar(7.553e-7);
  // [RotorPy] CF l.42-44: c_Dx = c_Dy = c_Dz = 0 at HEAD (0.5e-2, 0.5e-2, 1e-2 before commit
  // 7e74ea7, 2025-03-31).
  p.body_drag.coefficients.setZero();
  // Rotor inertia: not in RotorPy (no gyroscopic term there); no source found, so 0.
  p.rotor_inertia = Scalar(0);
  return p;
}

/// crazyflie2() exactly as RotorPy writes it, to reproduce RotorPy: its gravity 9.81 m/s^2
/// ([RotorPy] rotorpy/vehicles/multirotor.py, self.g = 9.81) and its hub positions
/// 0.043 (+-0.70710678118, +-0.70710678118, 0) as the file writes them (CF l.31-34; FLU there,
/// FRD here), where crazyflie2() keeps the standard gravity and d/sqrt(2)
/// (docs/differences.md#crazyflie-hub-positions-and-gravity).
template <typename Scalar>
QuadrotorParams<Scalar, Actuation::kRotorSpeed, 4> crazyflie2_rotorpy() noexcept {
  QuadrotorParams<Scalar, Actuation::kRotorSpeed, 4> p = crazyflie2<Scalar>();
  p.gravity = Scalar(9.81);
  const Scalar c = Scalar(0.043) * Scalar(0.70710678118);
  for (Rotor<Scalar>& r : p.rotors) {
    r.position(0) = r.position(0) > Scalar(0) ? c : -c;
    r.position(1) = r.position(1) > Scalar(0) ? c : -c;
  }
  return p;
}

/// Crazyflie 2.0 from its system identification [Foe15] and firmware [CFW] (file comment): the
/// vehicle-true set for flight-software work; crazyflie2() is RotorPy's set, for cross-checks
/// against RotorPy (docs/parameters.md#crazyflie-the-vehicles-own-numbers compares the two).
/// Motor numbering: PX4 quad X, whose spins are the Crazyflie's (M1 front-right CCW, M2
/// rear-right CW, M3 rear-left CCW, M4 front-left CW: kCrazyflieQuadX, models/rotor_layouts.hpp).
template <typename Scalar>
QuadrotorParams<Scalar, Actuation::kRotorSpeed, 4> crazyflie2_sysid() noexcept {
  QuadrotorParams<Scalar, Actuation::kRotorSpeed, 4> p;
  p.mass = Scalar(0.028);  // [Foe15] the identified vehicle: 28.0 g ([CFW] CF_MASS is 0.027 kg)
  // [Foe15] inertia about the centre of mass, body x forward, y left, z up [kg m^2]:
  // diag 16.571710e-6, 16.655602e-6, 29.261652e-6; products Ixy 0.830806e-6, Ixz 0.718277e-6,
  // Iyz 1.800197e-6 (as quoted with the thesis in crazyflie-firmware's controller_lee.c). FRD
  // negates y and z, so Ixy and Ixz change sign and Iyz does not.
  Eigen::Matrix<Scalar, 3, 3> J;
  J << Scalar(16.571710e-6), Scalar(-0.830806e-6), Scalar(-0.718277e-6),  //
      Scalar(-0.830806e-6), Scalar(16.655602e-6), Scalar(1.800197e-6),    //
      Scalar(-0.718277e-6), Scalar(1.800197e-6), Scalar(29.261652e-6);
  p.inertia = J;
  // Thrust coefficient: [Foe15] gives thrust per motor T(c) = 2.130295e-11 c^2 + 1.032633e-6 c
  // + 5.484560e-4 N (Sec. 3.3.1) and rotor speed W(c) = 0.04076521 c + 380.8359 rad/s (Sec.
  // 3.3.2) of the PWM command c, not one k_f: k_f = 1.816631e-8 N/(rad/s)^2 is the least-squares
  // fit of T = k_f W^2 to the two over c = 10,000, 11,000, ..., 60,000 (computed here; the test
  // recomputes it). Yaw torque: [Foe15] tau = 0.005964552 T + 1.563383e-5 N m (Sec. 3.3.3; the
  // firmware's thrust-to-torque constant), so k_m = 0.005964552 k_f (offset dropped).
  // [CFW] ARM_LENGTH 0.046 m.
  const Scalar k_f = Scalar(1.816631e-8);
  p.rotors = quad_x_rotors<Scalar>(Scalar(0.046), k_f, Scalar(0.005964552) * k_f);
  // [Foe15] command-to-thrust transfer function H2(z) = 7.2345374e-8 / (1 - 0.9695404 z^-1) at
  // Ts = 0.002 s (Sec. 3.4.4): pole -Ts / ln(0.9695404) = 0.0647 s, an upper bound on the motor
  // lag (it includes everything from the radio command to the load cell). One constant both ways.
  p.actuator.tau_up = Scalar(0.0647);
  p.actuator.tau_down = Scalar(0.0647);
  p.actuator.speed_min = Scalar(0);
  p.actuator.speed_max = Scalar(3052.384);  // [Foe15] W(65535) = 0.04076521 * 65535 + 380.8359
  // [Foe15] aerodynamic drag: F_a = K_aero (sum of the rotor speeds) v_body with K_aero =
  // -diag(9.1785e-7, 9.1785e-7, 10.311e-7) kg/rad (as quoted), i.e. per rotor -W_i diag(k_d,
  // k_d, k_z) v: liedyn's rotor-drag form (models/rotor_drag.hpp) at the hub velocity.
  p.rotor_drag.k_d = Scalar(9.1785e-7);
  p.rotor_drag.k_z = Scalar(10.311e-7);
  p.body_drag.coefficients.setZero();
  // Rotor inertia: not identified in [Foe15]; 0 (no gyroscopic term), as crazyflie2().
  p.rotor_inertia = Scalar(0);
  return p;
}

/// AscTec Hummingbird (RotorS). Motor numbering as RotorS: 0 front CW, 1 left CCW, 2 back CW,
/// 3 right CCW (HB l.69-155, yaml directions -1/+1/-1/+1 with CCW = +1).
template <typename Scalar>
QuadrotorParams<Scalar, Actuation::kRotorSpeed, 4> hummingbird() noexcept {
  QuadrotorParams<Scalar, Actuation::kRotorSpeed, 4> p;
  // HB l.29 body 0.68 kg + HB l.32 4 rotors x 0.009 kg = 0.716 kg
  // (rotors_gazebo/resource/hummingbird.yaml); the Gazebo model's 0.015 kg IMU link is not
  // included.
  p.mass = Scalar(0.68) + Scalar(4) * Scalar(0.009);
  p.inertia = Eigen::Matrix<Scalar, 3, 1>(Scalar(0.007), Scalar(0.007), Scalar(0.012))
                  .asDiagonal();  // HB l.46 body inertia [kg m^2]
  // HB l.33 arm_length 0.17 m; HB l.34 rotor_offset_top 0.01 m above the base (FLU +z) = FRD
  // z = -0.01 m; HB l.36 motor_constant 8.54858e-06 N/(rad/s)^2; HB l.37 moment_constant
  // 0.016 m, so k_m = 0.016 k_f.
  const Scalar k_f = Scalar(8.54858e-6);
  p.rotors = quad_plus_rotors<Scalar>(Scalar(0.17), k_f, Scalar(0.016) * k_f, Scalar(-0.01));
  p.actuator.tau_up = Scalar(0.0125);   // HB l.38 time_constant_up [s]
  p.actuator.tau_down = Scalar(0.025);  // HB l.39 time_constant_down [s]
  p.actuator.speed_min = Scalar(0);
  p.actuator.speed_max = Scalar(838);   // HB l.40 max_rot_velocity [rad/s]
  // HB l.41 rotor_drag_coefficient 8.06428e-05 N/((rad/s)(m/s)), in the rotor plane only
  // (gazebo_motor_model.cpp l.440-451: the axial component is removed): k_z = 0.
  p.rotor_drag.k_d = Scalar(8.06428e-5);
  p.rotor_drag.k_z = Scalar(0);
  // RotorS has no airframe drag.
  p.body_drag.coefficients.setZero();
  // Rotor inertia about the spin axis, computed from the rotor box of HB l.51 (0.1 x 0.015 x
  // 0.003 m) with the physical rotor mass 0.009 kg: 0.009 (0.1^2 + 0.015^2) / 12 =
  // 7.66875e-6 kg m^2 (RotorS multiplies mass and inertia by rotor_velocity_slowdown_sim = 10
  // and spins the joint 10x slower, which leaves the angular momentum unchanged).
  p.rotor_inertia = Scalar(7.66875e-6);
  return p;
}

/// AscTec Firefly hexacopter (RotorS), the same standard as hummingbird(): the ASL's vehicle
/// file, frame converted FLU -> FRD. Motor numbering as RotorS's motor_number (FF rotor blocks):
/// 0 front-left CCW, 1 left CW, 2 rear-left CCW, 3 rear-right CW, 4 right CCW, 5 front-right CW
/// (FRD azimuths -30, -90, -150, 150, 90, 30 deg). Its spins are the mirror of PX4's and
/// ArduPilot's hexa X (kPx4HexaX has front-left CW), so match_layout(kPx4HexaX, ...) refuses
/// this vehicle: flown by a PX4 mixer it would need its propellers reversed.
template <typename Scalar>
QuadrotorParams<Scalar, Actuation::kRotorSpeed, 6> firefly() noexcept {
  QuadrotorParams<Scalar, Actuation::kRotorSpeed, 6> p;
  // FF mass 1.5 kg (body) + 6 rotors x FF mass_rotor 0.005 kg = 1.53 kg.
  p.mass = Scalar(1.5) + Scalar(6) * Scalar(0.005);
  p.inertia = Eigen::Matrix<Scalar, 3, 1>(Scalar(0.0347563), Scalar(0.0458929), Scalar(0.0977))
                  .asDiagonal();  // FF body_inertia [kg m^2] (diagonal: unchanged FLU -> FRD)
  // FF arm_length 0.215 m, hubs at (cos30 arm, sin30 arm) with FF's cos30 = 0.866025403784,
  // sin30 = 0.5; rotor_offset_top 0.037 m above the base (FLU +z) = FRD z = -0.037 m; FLU y -> FRD
  // -y. FF motor_constant 8.54858e-06 N/(rad/s)^2, moment_constant 0.016 m (k_m = 0.016 k_f).
  const Scalar arm = Scalar(0.215);
  const Scalar c30 = Scalar(0.866025403784);
  const Scalar s30 = Scalar(0.5);
  const Scalar z = Scalar(-0.037);
  const Scalar k_f = Scalar(8.54858e-6);
  const Scalar k_m = Scalar(0.016) * k_f;
  using V = typename Rotor<Scalar>::Vector3;
  const Scalar cw = Scalar(1), ccw = Scalar(-1), o = Scalar(0);
  p.rotors[0] = Rotor<Scalar>{V(c30 * arm, -s30 * arm, z), ccw, k_f, k_m};   // front_left ccw
  p.rotors[1] = Rotor<Scalar>{V(o, -arm, z), cw, k_f, k_m};                  // left cw
  p.rotors[2] = Rotor<Scalar>{V(-c30 * arm, -s30 * arm, z), ccw, k_f, k_m};  // back_left ccw
  p.rotors[3] = Rotor<Scalar>{V(-c30 * arm, s30 * arm, z), cw, k_f, k_m};    // back_right cw
  p.rotors[4] = Rotor<Scalar>{V(o, arm, z), ccw, k_f, k_m};                  // right ccw
  p.rotors[5] = Rotor<Scalar>{V(c30 * arm, s30 * arm, z), cw, k_f, k_m};     // front_right cw
  p.actuator.tau_up = Scalar(0.0125);   // FF time_constant_up [s]
  p.actuator.tau_down = Scalar(0.025);  // FF time_constant_down [s]
  p.actuator.speed_min = Scalar(0);
  p.actuator.speed_max = Scalar(838);   // FF max_rot_velocity [rad/s]
  // FF rotor_drag_coefficient 8.06428e-05 N/((rad/s)(m/s)), in the rotor plane only (as
  // hummingbird()): k_z = 0. RotorS has no airframe drag.
  p.rotor_drag.k_d = Scalar(8.06428e-5);
  p.rotor_drag.k_z = Scalar(0);
  p.body_drag.coefficients.setZero();
  // Rotor inertia about the spin axis from FF's rotor cuboid, izz = m (4 r^2 + 0.015^2) / 12
  // with radius_rotor 0.1 m, without RotorS's rotor_velocity_slowdown_sim factor (as
  // hummingbird()): 0.005 (0.04 + 0.000225) / 12 = 1.67604e-5 kg m^2.
  p.rotor_inertia = Scalar(0.005) * (Scalar(0.04) + Scalar(0.000225)) / Scalar(12);
  return p;
}

/// Lee, Leok, McClamroch, CDC 2010 (Sec. IV, p. 5424), thrust-level. Numbering as the paper's
/// eq. (1): 0 front CW, 1 right CCW, 2 back CW, 3 left CCW (rotors 1, 3 CW; 2, 4 CCW), i.e.
///   [f; M] = [[1,1,1,1],[0,-d,0,d],[d,0,-d,0],[-c,c,-c,c]] (f_1..f_4).
/// k_f is a unit placeholder (the input is thrust); k_m = c_tau_f. Rotor thrusts are ideal
/// (unbounded, either sign), as the paper's simulation assumes.
template <typename Scalar>
QuadrotorParams<Scalar, Actuation::kRotorThrust, 4> lee2010() noexcept {
  QuadrotorParams<Scalar, Actuation::kRotorThrust, 4> p;
  p.mass = Scalar(4.34);  // Sec. IV: m = 4.34 kg
  p.inertia = Eigen::Matrix<Scalar, 3, 1>(Scalar(0.0820), Scalar(0.0845), Scalar(0.1377))
                  .asDiagonal();  // Sec. IV: J = diag(0.0820, 0.0845, 0.1377) kg m^2
  const Scalar d = Scalar(0.315);     // Sec. IV: d = 0.315 m
  const Scalar c = Scalar(8.004e-4);  // Sec. IV (CDC): c_tau_f = 8.004e-4 m (docs/differences.md)
  using V = typename Rotor<Scalar>::Vector3;
  const Scalar o(0);
  p.rotors[0] = Rotor<Scalar>{V(d, o, o), Scalar(1), Scalar(1), c};   // rotor 1: front, CW
  p.rotors[1] = Rotor<Scalar>{V(o, d, o), Scalar(-1), Scalar(1), c};  // rotor 2: right, CCW
  p.rotors[2] = Rotor<Scalar>{V(-d, o, o), Scalar(1), Scalar(1), c};  // rotor 3: back, CW
  p.rotors[3] = Rotor<Scalar>{V(o, -d, o), Scalar(-1), Scalar(1), c}; // rotor 4: left, CCW
  p.actuator.min = -Scalar(Eigen::NumTraits<Scalar>::infinity());
  p.actuator.max = Scalar(Eigen::NumTraits<Scalar>::infinity());
  return p;
}

}  // namespace liedyn
