/// \file
/// liedyn/lie/state_space.hpp: the product space G x R^N that every integrator steps.
/// A state is (g, x): g on the group, x a plain vector (the twist xi followed by actuator
/// states). Its derivative is ONE Eigen vector k = (k_g, k_x) of size Group::dim + N:
/// k_g is the body velocity (g' = g hat(k_g)), k_x the time derivative of x. So the linear
/// combinations of CF4, RKMK4 and RK4 are plain vector arithmetic (DESIGN.md, state space).
///   retract(y, k, h)   = (g exp(h k_g), x + h k_x)           (the frozen flow, INTEGRATORS.md §0)
///   bracket(a, b)      = ([a_g, b_g], 0)                      (group part only)
///   dexp_inverse(u, k) = (Jr(u_g)^-1 k_g, k_x)                (exact, INTEGRATORS.md §2.5)
#pragma once

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/tolerance.hpp"

namespace liedyn {

/// The product space G x R^N that every integrator steps, as a traits struct of static,
/// noexcept, allocation-free functions (Group: SO3 or SE3 at some scalar).
///
/// A State is (g, x): g on the group, x a plain vector (for a mechanical system the body twist
/// xi followed by any actuator states). A derivative is ONE vector k = (k_g, k_x) of size
/// Group::dim + N: k_g is the body velocity (g' = g hat(k_g), right-trivialised, in body axes;
/// for SE3 angular first), k_x the time derivative of x. Nothing is checked except by
/// is_valid(); a non-finite argument propagates.
template <typename Group_, int N>
struct StateSpace {
  using Group = Group_;  ///< The group G of the g part (SO3 or SE3).
  using Scalar = typename Group::Scalar;  ///< The scalar type of the group.
  using Real = RealOf<Scalar>;  ///< The underlying real type (tolerances).
  static constexpr int group_dim = Group::dim;  ///< Group::dim, the size of k_g.
  static constexpr int vector_dim = N;  ///< N, the size of x and of k_x.
  static constexpr int dim = Group::dim + N;  ///< Group::dim + N, the size of a Tangent.
  using Vector = Eigen::Matrix<Scalar, N, 1>;  ///< The vector part x (or k_x).
  /// A derivative (k_g, k_x): the body velocity of g followed by dx/dt.
  using Tangent = Eigen::Matrix<Scalar, dim, 1>;  // (k_g, k_x)
  using GroupTangent = typename Group::Tangent;  ///< The group part k_g (a Group::Tangent).
  /// A point (g, x) of G x R^N.
  struct State {
    typename Group::Element g;  ///< The group part (for a rigid body: R_WB, or the pose X_WB).
    Vector x;  ///< The vector part (for a mechanical system: the body twist, then actuators).
  };

  /// The group part k_g of a derivative.
  static GroupTangent group_part(const Tangent& k) noexcept {
    return k.template head<Group::dim>();
  }
  /// The vector part k_x of a derivative.
  static Vector vector_part(const Tangent& k) noexcept { return k.template tail<N>(); }
  /// (k_g, k_x) as one derivative.
  static Tangent join(const GroupTangent& k_g, const Vector& k_x) noexcept {
    Tangent k;
    k.template head<Group::dim>() = k_g;
    k.template tail<N>() = k_x;
    return k;
  }

  /// (g exp(h k_g), x + h k_x): the flow of the frozen derivative k for a time h.
  static State retract(const State& y, const Tangent& k, const Scalar& h) noexcept {
    const GroupTangent k_g = h * k.template head<Group::dim>();
    return State{Group::compose(y.g, Group::exp(k_g)), y.x + h * k.template tail<N>()};
  }
  /// ([a_g, b_g], 0): the Lie bracket on the group part, zero on R^N.
  static Tangent bracket(const Tangent& a, const Tangent& b) noexcept {
    const GroupTangent a_g = a.template head<Group::dim>();
    const GroupTangent b_g = b.template head<Group::dim>();
    Tangent out = Tangent::Zero();
    out.template head<Group::dim>() = Group::ad(a_g) * b_g;
    return out;
  }
  /// (Jr(u_g)^-1 k_g, k_x): the exact inverse right-trivialised dexp (RKMK in body form).
  static Tangent dexp_inverse(const Tangent& u, const Tangent& k) noexcept {
    const GroupTangent u_g = u.template head<Group::dim>();
    const GroupTangent k_g = k.template head<Group::dim>();
    Tangent out;
    out.template head<Group::dim>() = Group::right_jacobian_inverse(u_g) * k_g;
    out.template tail<N>() = k.template tail<N>();
    return out;
  }
  /// True when x is finite and g is on the group within `tol` (Group::is_valid). A typical
  /// tol is Tolerance<Scalar>::kOnGroup.
  static bool is_valid(const State& y, const Real& tol) noexcept {
    return is_finite(y.x) && Group::is_valid(y.g, tol);
  }
};

}  // namespace liedyn
