/// \file
/// liedyn/models/ideal_imu.hpp: what an ideal IMU at a rigid body's origin reads, from the
/// body's twist, its rate and the gravity vector (docs/sensors.md#imu). With xi = (omega, v)
/// the body twist of the origin O (body axes) and xi' its time derivative from the vehicle's
/// dynamics, the acceleration of O in the inertial frame, in body axes, is v' + omega x v, and
/// an accelerometer measures it minus gravity (the specific force, the non-gravitational force
/// per unit mass):
///   f = v' + omega x v - R^T g_n,      gyro = omega.
/// The vehicles (models/quadrotor.hpp, models/airship.hpp) compute xi' with their own
/// mechanics, so added mass, an offset centre of mass and every load are in it; a wrapper that
/// adds a wrench (models/ground_contact.hpp) adds its share of xi' to f.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace liedyn {

/// An IMU sample: specific force (non-gravitational force / m) and angular rate, body axes.
template <typename Scalar>
struct ImuSample {
  Eigen::Matrix<Scalar, 3, 1> specific_force;  ///< FRD [m/s^2]; (0, 0, -g) in hover
  Eigen::Matrix<Scalar, 3, 1> angular_rate;    ///< omega_B, FRD [rad/s]
};

/// The ideal IMU sample at the body origin: f = v' + omega x v - R^T g_n, gyro omega, from the
/// twist xi = (omega, v), its rate xi_dot (angular first, body axes), the attitude R_WB and
/// the gravity vector g_n [m/s^2] in the inertial frame (NED: (0, 0, g)).
template <typename Scalar>
ImuSample<Scalar> ideal_imu_sample(const Eigen::Matrix<Scalar, 6, 1>& xi,
                                   const Eigen::Matrix<Scalar, 6, 1>& xi_dot,
                                   const Eigen::Matrix<Scalar, 3, 3>& R_WB,
                                   const Eigen::Matrix<Scalar, 3, 1>& g_n) noexcept {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  const Vector3 omega = xi.template head<3>();
  const Vector3 v = xi.template tail<3>();
  return ImuSample<Scalar>{
      Vector3(xi_dot.template tail<3>() + omega.cross(v) - R_WB.transpose() * g_n), omega};
}

}  // namespace liedyn
