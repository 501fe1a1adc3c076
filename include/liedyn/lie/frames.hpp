/// \file
/// liedyn/lie/frames.hpp: named world and body frames and the exact conversions between them.
/// World frames: NED (x north, y east, z down; liedyn's own, PX4's), ENU (x east, y north, z up;
/// ROS REP-103, Gazebo) and NWU (x north/forward, y west/left, z up: the z-up world of the
/// Crazyflie firmware and RotorPy). Body frames: FRD (x forward, y right, z down; liedyn's own,
/// PX4's) and FLU (x forward, y left, z up; ROS, Crazyflie, RotorPy).
///
/// Every map between two of these frames is a signed permutation with determinant +1 (a proper
/// rotation by a multiple of 90 degrees), so vectors and pseudo-vectors (angular rates, torques)
/// transform alike, and each map is applied by copying and negating coordinates: no
/// multiplication, no rounding. A round trip returns the same bits (NaN payloads and signed zeros
/// included), in float, double and any scalar with an exact unary minus.
///
/// Conventions (docs/flight-stack.md#frames):
///   v_to = C_{to,from} v_from for a world vector (position, world velocity, world force) or a
///   body vector (omega_B, v_B, torque, body force, specific force, angular rate);
///   R_{W'B'} = C_{W'W} R_{WB} C_{BB'}  (C_{BB'} = C_{B'B}^T);  X_{W'B'} = (R_{W'B'}, C_{W'W} p);
///   twists and wrenches (angular first, body axes) map block-wise with C_{B'B}.
///
/// Euler angles ZYX (yaw psi, pitch theta, roll phi; R = Rz(psi) Ry(theta) Rx(phi), see
/// lie/attitude.hpp) under a change of convention:
///   NED/FRD -> NWU/FLU (Crazyflie, RotorPy):   roll phi,  pitch -theta,  yaw -psi;
///   NED/FRD -> ENU/FLU (ROS, Gazebo):          roll phi,  pitch -theta,  yaw pi/2 - psi;
///   (so a z-up firmware's "positive pitch" is nose DOWN, and its yaw turns counter-clockwise
///   seen from above). Roll never changes sign. Derivation: C_{NWU,NED} = C_{FLU,FRD} = Rx(pi),
///   Rx(pi) Rz(a) Rx(pi) = Rz(-a), Rx(pi) Ry(a) Rx(pi) = Ry(-a); C_{ENU,NED} = Rz(pi/2) Rx(pi).
///   Mixed pairs (an FRD body in a z-up world) do not have a ZYX form with the same roll axis and
///   are converted through R, not through angles.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "liedyn/lie/se3.hpp"

namespace liedyn {

/// A named world (inertial) frame.
enum class WorldFrame : std::uint8_t {
  kNED,  ///< x north, y east, z down (liedyn, PX4, ArduPilot)
  kENU,  ///< x east, y north, z up (ROS REP-103, Gazebo)
  kNWU,  ///< x north (forward), y west (left), z up (Crazyflie firmware, RotorPy)
};

/// A named body frame.
enum class BodyFrame : std::uint8_t {
  kFRD,  ///< x forward, y right, z down (liedyn, PX4, ArduPilot)
  kFLU,  ///< x forward, y left, z up (ROS REP-103, Crazyflie firmware, RotorPy)
};

/// A flight stack's pair of frames.
struct FrameConvention {
  WorldFrame world;  ///< its world frame
  BodyFrame body;    ///< its body frame
};

/// liedyn's own convention (and PX4's, ArduPilot's): NED world, FRD body.
inline constexpr FrameConvention kNedFrd{WorldFrame::kNED, BodyFrame::kFRD};
/// ROS REP-103 and Gazebo: ENU world, FLU body.
inline constexpr FrameConvention kEnuFlu{WorldFrame::kENU, BodyFrame::kFLU};
/// Crazyflie firmware and RotorPy: z-up "x forward, y left" world, FLU body.
inline constexpr FrameConvention kNwuFlu{WorldFrame::kNWU, BodyFrame::kFLU};

/// A signed permutation of 3 coordinates: (P v)(i) = (negate[i] ? -1 : 1) v(source[i]).
/// Applied by copy and negation only, so exact for every scalar.
struct SignedPermutation {
  std::array<std::uint8_t, 3> source{{0, 1, 2}};     ///< which input coordinate lands in i
  std::array<bool, 3> negate{{false, false, false}};  ///< whether it is negated

  /// P v, exact.
  template <typename Derived>
  Eigen::Matrix<typename Derived::Scalar, 3, 1> apply(
      const Eigen::MatrixBase<Derived>& v) const noexcept {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3)
    using Scalar = typename Derived::Scalar;
    Eigen::Matrix<Scalar, 3, 1> out;
    for (int i = 0; i < 3; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const Scalar& x = v.coeff(static_cast<Eigen::Index>(source[k]));
      out(i) = negate[k] ? Scalar(-x) : Scalar(x);
    }
    return out;
  }

  /// P^-1 = P^T.
  constexpr SignedPermutation inverse() const noexcept {
    SignedPermutation r{};
    for (std::size_t i = 0; i < 3; ++i) {
      r.source[source[i]] = static_cast<std::uint8_t>(i);
      r.negate[source[i]] = negate[i];
    }
    return r;
  }

  /// (this * other) v = this(other(v)).
  constexpr SignedPermutation compose(const SignedPermutation& other) const noexcept {
    SignedPermutation r{};
    for (std::size_t i = 0; i < 3; ++i) {
      r.source[i] = other.source[source[i]];
      r.negate[i] = negate[i] != other.negate[source[i]];
    }
    return r;
  }

  /// P as a matrix (for tests and documentation; applying it by product is not exact for
  /// infinities, use apply()).
  template <typename Scalar>
  Eigen::Matrix<Scalar, 3, 3> matrix() const noexcept {
    Eigen::Matrix<Scalar, 3, 3> M = Eigen::Matrix<Scalar, 3, 3>::Zero();
    for (int i = 0; i < 3; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      M(i, static_cast<Eigen::Index>(source[k])) = negate[k] ? Scalar(-1) : Scalar(1);
    }
    return M;
  }
};

namespace frames_detail {
// C_{NED,W}: NED coordinates of a vector given in W.
constexpr SignedPermutation ned_from(WorldFrame w) noexcept {
  switch (w) {
    case WorldFrame::kNED: return SignedPermutation{{{0, 1, 2}}, {{false, false, false}}};
    // N = y_ENU, E = x_ENU, D = -z_ENU.
    case WorldFrame::kENU: return SignedPermutation{{{1, 0, 2}}, {{false, false, true}}};
    // N = x_NWU, E = -y_NWU, D = -z_NWU.
    case WorldFrame::kNWU: return SignedPermutation{{{0, 1, 2}}, {{false, true, true}}};
  }
  return SignedPermutation{};
}
// C_{FRD,B}: FRD coordinates of a vector given in B.
constexpr SignedPermutation frd_from(BodyFrame b) noexcept {
  switch (b) {
    case BodyFrame::kFRD: return SignedPermutation{{{0, 1, 2}}, {{false, false, false}}};
    case BodyFrame::kFLU: return SignedPermutation{{{0, 1, 2}}, {{false, true, true}}};
  }
  return SignedPermutation{};
}
}  // namespace frames_detail

/// C_{to,from} between world frames: v_to = C v_from.
constexpr SignedPermutation world_map(WorldFrame to, WorldFrame from) noexcept {
  return frames_detail::ned_from(to).inverse().compose(frames_detail::ned_from(from));
}

/// C_{to,from} between body frames: v_to = C v_from.
constexpr SignedPermutation body_map(BodyFrame to, BodyFrame from) noexcept {
  return frames_detail::frd_from(to).inverse().compose(frames_detail::frd_from(from));
}

/// A world vector (position [m], world velocity [m/s], world force [N]) from `from` to `to`.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 1> convert_world_vector(
    WorldFrame to, WorldFrame from, const Eigen::MatrixBase<Derived>& v) noexcept {
  return world_map(to, from).apply(v);
}

/// A body vector (omega_B [rad/s], v_B [m/s], torque [N m], body force [N], specific force
/// [m/s^2]) from body frame `from` to `to`.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 1> convert_body_vector(
    BodyFrame to, BodyFrame from, const Eigen::MatrixBase<Derived>& v) noexcept {
  return body_map(to, from).apply(v);
}

/// R_{W'B'} = C_{W'W} R_{WB} C_{BB'}: an attitude from convention `from` to `to`, exact.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> convert_rotation(const FrameConvention& to, const FrameConvention& from,
                                             const Eigen::Matrix<Scalar, 3, 3>& R) noexcept {
  const SignedPermutation L = world_map(to.world, from.world);
  const SignedPermutation M = body_map(to.body, from.body);  // C_{B'B}; C_{BB'} = M^T
  // R'(i, j) = s_i t_j R(p_i, q_j) with L = (p, s), M = (q, t).
  Eigen::Matrix<Scalar, 3, 3> out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const std::size_t a = static_cast<std::size_t>(i);
      const std::size_t b = static_cast<std::size_t>(j);
      const Scalar& x = R(static_cast<Eigen::Index>(L.source[a]), static_cast<Eigen::Index>(M.source[b]));
      out(i, j) = (L.negate[a] != M.negate[b]) ? Scalar(-x) : Scalar(x);
    }
  }
  return out;
}

/// A pose X_WB = (R_WB, p_WB) from convention `from` to `to`, exact.
template <typename Scalar>
typename SE3<Scalar>::Element convert_pose(const FrameConvention& to, const FrameConvention& from,
                                           const typename SE3<Scalar>::Element& X) noexcept {
  typename SE3<Scalar>::Element out;
  out.R = convert_rotation<Scalar>(to, from, X.R);
  out.p = convert_world_vector(to.world, from.world, X.p);
  return out;
}

/// A body twist (omega_B, v_B) or a body wrench (torque, force), angular first, from body frame
/// `from` to `to`, exact.
template <typename Scalar>
typename SE3<Scalar>::Tangent convert_twist(BodyFrame to, BodyFrame from,
                                            const typename SE3<Scalar>::Tangent& xi) noexcept {
  const SignedPermutation M = body_map(to, from);
  typename SE3<Scalar>::Tangent out;
  out.template head<3>() = M.apply(xi.template head<3>());
  out.template tail<3>() = M.apply(xi.template tail<3>());
  return out;
}

/// A body wrench (torque about the origin, force), angular first: the same map as a twist.
template <typename Scalar>
typename SE3<Scalar>::Tangent convert_wrench(BodyFrame to, BodyFrame from,
                                             const typename SE3<Scalar>::Tangent& w) noexcept {
  return convert_twist<Scalar>(to, from, w);
}

/// An IMU sample (any struct with Vector3 members `specific_force` and `angular_rate`, such as
/// models/ideal_imu.hpp's ImuSample), from body frame `from` to `to`, exact.
template <typename Imu>
Imu convert_imu(BodyFrame to, BodyFrame from, const Imu& s) noexcept {
  Imu out = s;
  out.specific_force = convert_body_vector(to, from, s.specific_force);
  out.angular_rate = convert_body_vector(to, from, s.angular_rate);
  return out;
}

/// A rigid-body state of StateSpace<SE3, N> (the group part the pose X_WB, the first six entries
/// of the vector part the body twist (omega_B, v_B), as in models/quadrotor.hpp) from convention
/// `from` to `to`, exact. Entries 6.. of the vector part (rotor speeds, ...) are copied unchanged:
/// a rotor's speed does not depend on the frame.
template <typename State>
State convert_state(const FrameConvention& to, const FrameConvention& from,
                    const State& y) noexcept {
  using Scalar = typename decltype(y.x)::Scalar;
  State out = y;
  out.g = convert_pose<Scalar>(to, from, y.g);
  const typename SE3<Scalar>::Tangent xi = y.x.template head<6>();
  out.x.template head<6>() = convert_twist<Scalar>(to.body, from.body, xi);
  return out;
}

}  // namespace liedyn
