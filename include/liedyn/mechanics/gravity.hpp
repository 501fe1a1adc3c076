/// \file
/// liedyn/mechanics/gravity.hpp: potentials of constant inertial forces, and uniform gravity on a
/// mass m with centre of mass at body point r (buoyancy, the same force reversed: buoyancy.hpp).
/// Frames: inertial NED (gravity acceleration +g e3), body FRD; R maps body to inertial.
/// A constant inertial force F_n at body point s has (docs/theory.md, potential table)
///   Pi = -F_n . (p + R s),   wrench -g^*dPi = (s x R^T F_n, R^T F_n)   (torque about O, force).
/// Gravity: F_n = m g_n at r (Pi = -m g e3.(p + R r), wrench (m g r x Gamma, m g Gamma)).
/// Buoyancy: F_n = -rho V g_n at s (Pi = +rho V g e3.(p + R s)).
/// On SO3 (a body on a fixed pivot at O: the heavy top) only the rotational part remains:
///   Pi = -F_n . (R s), wrench s x R^T F_n.
/// A force applied at the body origin O (ForcePoint::kOrigin; on SE3 only) is the special case
/// s = 0 known at compile time: Pi = -F_n . p, wrench (0, R^T F_n), no torque term computed.
/// CentroidalGravity is gravity on a body whose origin is its centre of mass (the quadrotor):
/// the pure force m R^T g_n.
/// Standard gravity g0 = 9.80665 m/s^2 (3rd CGPM, 1901; ISO 80000-3).
#pragma once

#include <cstdint>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"

namespace liedyn {

/// Standard acceleration of gravity [m/s^2] (3rd CGPM 1901).
template <typename Scalar>
constexpr RealOf<Scalar> kStandardGravity =
    RealOf<Scalar>(9.80665);

/// g0 e3: gravity in NED [m/s^2].
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> ned_gravity() noexcept {
  return Eigen::Matrix<Scalar, 3, 1>(Scalar(0), Scalar(0), Scalar(kStandardGravity<Scalar>));
}

/// Where a constant inertial force acts on the body.
enum class ForcePoint : std::uint8_t {
  kBodyPoint,  ///< at a body point s given when built (gravity at an offset centre of mass)
  kOrigin,     ///< at the body origin O (s = 0 at compile time: no torque; SE3 only)
};

/// A constant inertial force F_n [N] (NED) applied at body point s [m] (body axes, from O), or
/// at O itself for P = ForcePoint::kOrigin. The building block of gravity and buoyancy; itself a
/// Potential on SE3 and SO3.
template <typename Group, ForcePoint P = ForcePoint::kBodyPoint>
class ConstantForcePotential;

/// ConstantForcePotential on SE3 (a free body): Pi = -F_n . (p + R s) [J], and the wrench on
/// the body -g^*dPi = (s x R^T F_n, R^T F_n) (torque about O, force; body axes). For
/// P = ForcePoint::kOrigin, s = 0: Pi = -F_n . p and the wrench (0, R^T F_n).
template <typename Scalar, ForcePoint P>
class ConstantForcePotential<SE3<Scalar>, P> {
 public:
  using Group = SE3<Scalar>;  ///< The group: SE3.
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< A 3-vector (force, point).
  static constexpr ForcePoint kPoint = P;  ///< Where the force acts.
  /// F_n = 0 at s = 0 (no load).
  ConstantForcePotential() noexcept : F_n_(Vector3::Zero()), s_(Vector3::Zero()) {}
  /// Sets out's force F_n [N] (NED) and point s [m] (body axes, from O). Returns kOk, or
  /// kNotFinite for a non-finite force or point (out untouched). (kBodyPoint only.)
  template <ForcePoint Q = P, std::enable_if_t<Q == ForcePoint::kBodyPoint, int> = 0>
  static Status make(const Vector3& F_n, const Vector3& s, ConstantForcePotential& out) noexcept {
    if (!is_finite(F_n) || !is_finite(s)) return Status::kNotFinite;
    out.F_n_ = F_n;
    out.s_ = s;
    return Status::kOk;
  }
  /// Sets out's force F_n [N] (NED), acting at O. Returns kOk, or kNotFinite for a non-finite
  /// force (out untouched). (kOrigin only.)
  template <ForcePoint Q = P, std::enable_if_t<Q == ForcePoint::kOrigin, int> = 0>
  static Status make(const Vector3& F_n, ConstantForcePotential& out) noexcept {
    if (!is_finite(F_n)) return Status::kNotFinite;
    out.F_n_ = F_n;
    return Status::kOk;
  }
  /// Pi(g) = -F_n . (p + R s) [J], zero when the point of application is at the inertial
  /// origin.
  Scalar energy(const typename Group::Element& g) const noexcept {
    if constexpr (P == ForcePoint::kOrigin) {
      return -F_n_.dot(g.p);
    } else {
      return -F_n_.dot(g.p + g.R * s_);
    }
  }
  /// g^*dPi = (-s x F_b, -F_b) with F_b = R^T F_n [N m, N]: the negated body wrench ((0, -F_b)
  /// for kOrigin).
  typename Group::Tangent differential(const typename Group::Element& g) const noexcept {
    const Vector3 F_b = g.R.transpose() * F_n_;
    // Filled through the fixed-size views of the twist.
    typename Group::Tangent d;
    if constexpr (P == ForcePoint::kOrigin) {
      Group::angular(d).setZero();
    } else {
      Group::angular(d) = -s_.cross(F_b);
    }
    Group::linear(d) = -F_b;
    return d;
  }
  /// The force F_n [N], inertial (NED) axes.
  const Vector3& force() const noexcept { return F_n_; }
  /// The point of application s [m], body axes, from O (zero for kOrigin).
  const Vector3& point() const noexcept { return s_; }

 private:
  Vector3 F_n_;
  Vector3 s_;  // stays zero for kOrigin
};

/// ConstantForcePotential on SO3 (a body on a fixed pivot at O, such as the heavy top):
/// Pi = -F_n . (R s) [J], and the torque on the body -g^*dPi = s x R^T F_n (body axes).
template <typename Scalar>
class ConstantForcePotential<SO3<Scalar>, ForcePoint::kBodyPoint> {
 public:
  using Group = SO3<Scalar>;  ///< The group: SO3.
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< A 3-vector (force, point).
  /// F_n = 0 at s = 0 (no load).
  ConstantForcePotential() noexcept : F_n_(Vector3::Zero()), s_(Vector3::Zero()) {}
  /// Sets out's force F_n [N] (NED) and point s [m] (body axes, from the pivot O). Returns kOk,
  /// or kNotFinite for a non-finite force or point (out untouched).
  static Status make(const Vector3& F_n, const Vector3& s, ConstantForcePotential& out) noexcept {
    if (!is_finite(F_n) || !is_finite(s)) return Status::kNotFinite;
    out.F_n_ = F_n;
    out.s_ = s;
    return Status::kOk;
  }
  /// Pi(R) = -F_n . (R s) [J].
  Scalar energy(const typename Group::Element& R) const noexcept { return -F_n_.dot(R * s_); }
  /// g^*dPi = -s x R^T F_n [N m]: the negated body torque.
  typename Group::Tangent differential(const typename Group::Element& R) const noexcept {
    return -s_.cross(R.transpose() * F_n_);
  }
  /// The force F_n [N], inertial (NED) axes.
  const Vector3& force() const noexcept { return F_n_; }
  /// The point of application s [m], body axes, from the pivot O.
  const Vector3& point() const noexcept { return s_; }

 private:
  Vector3 F_n_;
  Vector3 s_;
};

/// Uniform gravity on mass m [kg] with centre of mass at body point r [m]; gravity vector g_n
/// [m/s^2] in NED (default g0 e3). On SE3 or SO3 (heavy top about a fixed pivot). For
/// P = ForcePoint::kOrigin (SE3; see CentroidalGravity) the centre of mass is the body origin.
template <typename Group, ForcePoint P = ForcePoint::kBodyPoint>
class UniformGravity : public ConstantForcePotential<Group, P> {
 public:
  using Scalar = typename Group::Scalar;  ///< The scalar type of the group.
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< A 3-vector (r, g_n).
  /// The force F_n = m g_n at r. Returns kOk; kNotFinite for a non-finite m, r or g_n, else
  /// kInvalidArgument for m <= 0; out is untouched on failure.
  static Status make(const Scalar& m, const Vector3& r, const Vector3& g_n,
                     UniformGravity& out) noexcept {
    if (!is_finite_scalar(m) || !is_finite(r) || !is_finite(g_n)) return Status::kNotFinite;
    if (!(m > Scalar(0))) return Status::kInvalidArgument;
    return ConstantForcePotential<Group, P>::make(m * g_n, r, out);
  }
  /// With standard gravity g0 e3 (NED); the same Status values.
  static Status make(const Scalar& m, const Vector3& r, UniformGravity& out) noexcept {
    return make(m, r, ned_gravity<Scalar>(), out);
  }
};

/// Uniform gravity on a body whose origin O is its centre of mass: the pure force
/// m R^T g_n at O, Pi = -m g_n . p (no torque, none computed).
template <typename Group>
class UniformGravity<Group, ForcePoint::kOrigin>
    : public ConstantForcePotential<Group, ForcePoint::kOrigin> {
 public:
  using Scalar = typename Group::Scalar;  ///< The scalar type of the group.
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< A 3-vector (g_n).
  /// The force F_n = m g_n at O. Returns kOk; kNotFinite for a non-finite m or g_n, else
  /// kInvalidArgument for m <= 0; out is untouched on failure.
  static Status make(const Scalar& m, const Vector3& g_n, UniformGravity& out) noexcept {
    if (!is_finite_scalar(m) || !is_finite(g_n)) return Status::kNotFinite;
    if (!(m > Scalar(0))) return Status::kInvalidArgument;
    return ConstantForcePotential<Group, ForcePoint::kOrigin>::make(m * g_n, out);
  }
  /// With standard gravity g0 e3 (NED); the same Status values.
  static Status make(const Scalar& m, UniformGravity& out) noexcept {
    return make(m, ned_gravity<Scalar>(), out);
  }
};

/// Gravity on an SE3 body about its centre of mass (with CentroidalInertia): m R^T g_n at O.
template <typename Scalar>
using CentroidalGravity = UniformGravity<SE3<Scalar>, ForcePoint::kOrigin>;

}  // namespace liedyn
