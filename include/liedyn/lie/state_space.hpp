/// \file
/// liedyn/lie/state_space.hpp: the product space G x R^N that every integrator steps, and the
/// integrators' only door to the group (docs/integrators.md#the-state-space).
/// A state is (g, x): g on the group, x a plain vector (the twist xi followed by actuator
/// states). Its derivative is ONE Eigen vector k = (k_g, k_x) of size Group::dim + N:
/// k_g is the body velocity (g' = g hat(k_g)), k_x the time derivative of x. So the linear
/// combinations of CF4, RKMK4 and RK4 are plain vector arithmetic.
///   retract(y, k, h)        = (g exp(h k_g), x + h k_x)        (the frozen flow)
///   retract_in_place(g, u)  : g <- g exp(u)
///   bracket(a, b)           = ([a_g, b_g], 0)                   (group part only)
///   dexp_inverse(u, k)      = (Jr(u_g)^-1 k_g, k_x)             (exact)
///   dexp_inverse_apply(u, K) = Jr(u)^-1 K                        (group part, no matrix)
///   is_valid, is_finite, project, and the embedding of RK4 (embedded_velocity, embedded_add).
/// A group provides the definitions (compose, exp, right_jacobian_inverse, is_valid, project,
/// embedded_velocity, embedded_add); where it also provides a fused form (right_multiply_exp,
/// apply_right_jacobian_inverse, Coefficients shared by both, is_finite, embedded_axpy,
/// embedded_velocity_to), StateSpace uses it.
/// So a new group steps with every method by implementing the group alone, and is fast where
/// it implements the fused members (SO3 and SE3 do). At float and double the group operations
/// below run flattened (core/flatten.hpp): the group's kernel and its coefficient series are
/// compiled as one body in the step.
#pragma once

#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/flatten.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/lie/group_concept.hpp"

namespace liedyn {
namespace state_space_detail {

template <typename G, typename = void>
struct HasRightMultiplyExp : std::false_type {};
template <typename G>
struct HasRightMultiplyExp<G, std::void_t<decltype(G::right_multiply_exp(
                                  std::declval<typename G::Element&>(),
                                  std::declval<const typename G::Tangent&>()))>>
    : std::true_type {};

template <typename G, typename = void>
struct HasApplyJrInverse : std::false_type {};
template <typename G>
struct HasApplyJrInverse<G, std::void_t<decltype(G::apply_right_jacobian_inverse(
                                std::declval<const typename G::Tangent&>(),
                                std::declval<const typename G::Tangent&>()))>>
    : std::true_type {};

// Coefficients shared by right_multiply_exp and apply_right_jacobian_inverse at one u.
template <typename G, typename = void>
struct HasCoefficients : std::false_type {};
template <typename G>
struct HasCoefficients<
    G, std::void_t<typename G::Coefficients,
                   decltype(G::coefficients(std::declval<const typename G::Tangent&>())),
                   decltype(G::right_multiply_exp(std::declval<typename G::Element&>(),
                                                  std::declval<const typename G::Tangent&>(),
                                                  std::declval<const typename G::Coefficients&>())),
                   decltype(G::apply_right_jacobian_inverse(
                       std::declval<const typename G::Tangent&>(),
                       std::declval<const typename G::Tangent&>(),
                       std::declval<const typename G::Coefficients&>()))>> : std::true_type {};

template <typename G, typename = void>
struct HasIsFinite : std::false_type {};
template <typename G>
struct HasIsFinite<
    G, std::void_t<decltype(G::is_finite(std::declval<const typename G::Element&>()))>>
    : std::true_type {};

// The embedding's fused forms (RK4): out = g + h d and out = g hat(u) written in place.
template <typename G, typename = void>
struct HasEmbeddedAxpy : std::false_type {};
template <typename G>
struct HasEmbeddedAxpy<G, std::void_t<decltype(G::embedded_axpy(
                              std::declval<const typename G::Element&>(),
                              std::declval<const typename G::Element&>(),
                              std::declval<const typename G::Scalar&>(),
                              std::declval<typename G::Element&>()))>> : std::true_type {};
template <typename G, typename = void>
struct HasEmbeddedVelocityTo : std::false_type {};
template <typename G>
struct HasEmbeddedVelocityTo<G, std::void_t<decltype(G::embedded_velocity_to(
                                    std::declval<const typename G::Element&>(),
                                    std::declval<const typename G::Tangent&>(),
                                    std::declval<typename G::Element&>()))>> : std::true_type {};

struct NoCoefficients {};

template <typename G, bool = HasCoefficients<G>::value>
struct CoefficientsOf {
  using type = NoCoefficients;
};
template <typename G>
struct CoefficientsOf<G, true> {
  using type = typename G::Coefficients;
};

}  // namespace state_space_detail

/// The product space G x R^N that every integrator steps, as a traits struct of static,
/// noexcept, allocation-free functions (Group: any group traits struct, e.g. SO3 or SE3).
///
/// A State is (g, x): g on the group, x a plain vector (for a mechanical system the body twist
/// xi followed by any actuator states). A derivative is ONE vector k = (k_g, k_x) of size
/// Group::dim + N: k_g is the body velocity (g' = g hat(k_g), right-trivialised, in body axes;
/// for SE3 angular first), k_x the time derivative of x. Nothing is checked except by
/// is_valid(); a non-finite argument propagates.
template <typename Group_, int N>
struct StateSpace {
  static_assert(is_group_v<Group_>,
                "liedyn::StateSpace<Group, N>: Group is not a group traits struct. It needs Scalar, "
                "dim, Element, Tangent and noexcept static identity, compose, exp, ad, "
                "right_jacobian_inverse, is_valid, project, embedded_velocity, embedded_add "
                "(lie/group_concept.hpp)");
  using Group = Group_;  ///< The group G of the g part.
  using Scalar = typename Group::Scalar;  ///< The scalar type of the group.
  using Real = RealOf<Scalar>;  ///< The underlying real type (tolerances).
  static constexpr int group_dim = Group::dim;  ///< Group::dim, the size of k_g.
  static constexpr int vector_dim = N;  ///< N, the size of x and of k_x.
  static constexpr int dim = Group::dim + N;  ///< Group::dim + N, the size of a Tangent.
  using Vector = Eigen::Matrix<Scalar, N, 1>;  ///< The vector part x (or k_x).
  /// A derivative (k_g, k_x): the body velocity of g followed by dx/dt.
  using Tangent = Eigen::Matrix<Scalar, dim, 1>;  // (k_g, k_x)
  using GroupTangent = typename Group::Tangent;  ///< The group part k_g (a Group::Tangent).
  using Element = typename Group::Element;  ///< A group element g.
  /// A point (g, x) of G x R^N.
  struct State {
    typename Group::Element g;  ///< The group part (for a rigid body: R_WB, or the pose X_WB).
    Vector x;  ///< The vector part (for a mechanical system: the body twist, then actuators).
  };
  /// What coefficients(u) returns: the group's Coefficients (the functions of u's angle shared
  /// by exp(u) and Jr(u)^-1), or an empty type for a group without fused members.
  using Coefficients = typename state_space_detail::CoefficientsOf<Group>::type;

  /// The group part k_g of a derivative (a copy).
  static GroupTangent group_part(const Tangent& k) noexcept {
    return k.template head<Group::dim>();
  }
  /// The vector part k_x of a derivative (a copy).
  static Vector vector_part(const Tangent& k) noexcept { return k.template tail<N>(); }
  /// A read-only view of the group part k_g of k (no copy; k must outlive it).
  static Eigen::VectorBlock<const Tangent, Group::dim> group_block(const Tangent& k) noexcept {
    return k.template head<Group::dim>();
  }
  /// A read-only view of the vector part k_x of k (no copy; k must outlive it).
  static Eigen::VectorBlock<const Tangent, N> vector_block(const Tangent& k) noexcept {
    return k.template tail<N>();
  }
  /// (k_g, k_x) as one derivative.
  static Tangent join(const GroupTangent& k_g, const Vector& k_x) noexcept {
    Tangent k;
    k.template head<Group::dim>() = k_g;
    k.template tail<N>() = k_x;
    return k;
  }

  // ---- the group operations of the integrators ----
  /// The coefficients of u shared by retract_in_place and dexp_inverse_apply at one u.
  static Coefficients coefficients(const GroupTangent& u) noexcept {
    if constexpr (state_space_detail::HasCoefficients<Group>::value) {
      return flatten_for<Scalar>([&]() noexcept { return Group::coefficients(u); });
    } else {
      static_cast<void>(u);
      return Coefficients{};
    }
  }
  /// g <- g exp(u) (Group::right_multiply_exp where the group has it, else compose and exp).
  static void retract_in_place(Element& g, const GroupTangent& u) noexcept {
    if constexpr (state_space_detail::HasRightMultiplyExp<Group>::value) {
      flatten_for<Scalar>([&]() noexcept { Group::right_multiply_exp(g, u); });
    } else {
      g = Group::compose(g, Group::exp(u));
    }
  }
  /// g <- g exp(u) with coefficients(u) already evaluated.
  static void retract_in_place(Element& g, const GroupTangent& u, const Coefficients& c) noexcept {
    if constexpr (state_space_detail::HasCoefficients<Group>::value) {
      flatten_for<Scalar>([&]() noexcept { Group::right_multiply_exp(g, u, c); });
    } else {
      static_cast<void>(c);
      retract_in_place(g, u);
    }
  }
  /// Jr(u)^-1 K, the group part of dexp_inverse (Group::apply_right_jacobian_inverse where the
  /// group has it, else the matrix times K).
  static GroupTangent dexp_inverse_apply(const GroupTangent& u, const GroupTangent& K) noexcept {
    if constexpr (state_space_detail::HasApplyJrInverse<Group>::value) {
      return flatten_for<Scalar>(
          [&]() noexcept { return Group::apply_right_jacobian_inverse(u, K); });
    } else {
      return Group::right_jacobian_inverse(u) * K;
    }
  }
  /// Jr(u)^-1 K with coefficients(u) already evaluated.
  static GroupTangent dexp_inverse_apply(const GroupTangent& u, const GroupTangent& K,
                                         const Coefficients& c) noexcept {
    if constexpr (state_space_detail::HasCoefficients<Group>::value) {
      return flatten_for<Scalar>(
          [&]() noexcept { return Group::apply_right_jacobian_inverse(u, K, c); });
    } else {
      static_cast<void>(c);
      return dexp_inverse_apply(u, K);
    }
  }

  /// (g exp(h k_g), x + h k_x): the flow of the frozen derivative k for a time h.
  static State retract(const State& y, const Tangent& k, const Scalar& h) noexcept {
    State out{y.g, y.x + h * k.template tail<N>()};
    retract_in_place(out.g, GroupTangent(h * k.template head<Group::dim>()));
    return out;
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
    Tangent out;
    out.template head<Group::dim>() = dexp_inverse_apply(
        GroupTangent(u.template head<Group::dim>()), GroupTangent(k.template head<Group::dim>()));
    out.template tail<N>() = k.template tail<N>();
    return out;
  }

  // ---- validity ----
  /// True when every entry of g is finite (Group::is_finite if present, else g is a matrix).
  static bool element_is_finite(const Element& g) noexcept {
    if constexpr (state_space_detail::HasIsFinite<Group>::value) {
      return Group::is_finite(g);
    } else {
      return liedyn::is_finite(g);
    }
  }
  /// True when g and x are finite.
  static bool is_finite(const State& y) noexcept {
    return element_is_finite(y.g) && liedyn::is_finite(y.x);
  }
  /// True when g is on the group within `tol` (Group::is_valid).
  static bool element_is_valid(const Element& g, const Real& tol) noexcept {
    return Group::is_valid(g, tol);
  }
  /// True when x is finite and g is on the group within `tol` (Group::is_valid). A typical
  /// tol is Tolerance<Scalar>::kOnGroup.
  static bool is_valid(const State& y, const Real& tol) noexcept {
    return liedyn::is_finite(y.x) && Group::is_valid(y.g, tol);
  }
  /// The group element nearest to a drifted g (Group::project).
  static Element project(const Element& g) noexcept { return Group::project(g); }

  // ---- the embedding, for methods that step g as a matrix (RK4) ----
  /// out = g + h d in the embedding, written in place (out may be g): Group::embedded_axpy
  /// where the group has it (no temporary element), else Group::embedded_add.
  static void embedded_add(const Element& g, const Element& d, const Scalar& h,
                           Element& out) noexcept {
    if constexpr (state_space_detail::HasEmbeddedAxpy<Group>::value) {
      Group::embedded_axpy(g, d, h, out);
    } else {
      out = Group::embedded_add(g, d, h);
    }
  }
  /// out = g hat(u), written in place (out must not be g): Group::embedded_velocity_to where
  /// the group has it, else Group::embedded_velocity.
  static void embedded_velocity(const Element& g, const GroupTangent& u, Element& out) noexcept {
    if constexpr (state_space_detail::HasEmbeddedVelocityTo<Group>::value) {
      Group::embedded_velocity_to(g, u, out);
    } else {
      out = Group::embedded_velocity(g, u);
    }
  }
};

}  // namespace liedyn
