/// \file
/// liedyn/mechanics/euler_poincare.hpp: the general mechanical control system of the seed
/// (its Definition 2, equation 19 with 18), generic over the group, the inertia, the potential and
/// the forces:
///   I xi' = ad*_xi (I xi) - g^* dPi(g) + b(g, xi, t) + f(u),     g' = g hat(xi)
/// (docs/theory.md#the-equation-of-motion; ad*_xi = Group::coad; g^*dPi = Potential::differential).
/// Valid for any body origin: with I = diag(J, m I3) at the centre of mass it is Proposition 1
/// (eq. 7, the Newton-Euler equations); with the coupled rigid-body inertia of an offset centre
/// of mass and an added mass it is the airship's (docs/theory.md#airship-at-the-centre-of-volume).
/// The state is {g, xi}: a StateSpace<Group, Group::dim> point whose vector part x is xi. It is
/// a System (integrate/system.hpp): derivative() = (xi, xi').
/// Energies: K = 1/2 xi^T I xi, E = K + Pi(g); momenta: body I xi, spatial Ad*_{g^-1} I xi =
/// Ad_{g^-1}^T I xi (on SE3 (R h + p x R l, R l) for I xi = (h, l); docs/theory.md).
/// Conservation (docs/theory.md#conservation-laws), test oracles from one acceleration() call:
///   K' = <xi, b + f - g^*dPi>,  E' = <xi, b + f>,
///   (Ad*_{g^-1} I xi)' = Ad*_{g^-1} (b + f - g^*dPi).
/// Cost (benchmarks/mechanics_bench.cpp, docs/benchmarks.md#one-acceleration-call): the
/// structure of the inertia and of the potential sets it. With the dense Inertia (offset centre
/// of mass, added mass) one acceleration() is two dim x dim products plus the coadjoint and the
/// potential; with CentroidalInertia and CentroidalGravity (a body about its centre of mass) it
/// is the Newton-Euler equations written blockwise (Inertia::coadjoint, ForcePoint::kOrigin).
/// Every member is noexcept and allocation-free (tests/mechanics/euler_poincare_test.cpp runs
/// them with Eigen's allocation forbidden).
#pragma once

#include "liedyn/core/flatten.hpp"
#include "liedyn/lie/state_space.hpp"
#include "liedyn/mechanics/concepts.hpp"
#include "liedyn/mechanics/forces.hpp"
#include "liedyn/mechanics/inertia.hpp"
#include "liedyn/mechanics/potential.hpp"
#include "liedyn/mechanics/state_views.hpp"

namespace liedyn {

/// The Euler-Poincare equations of a body on Group (SO3 or SE3) with a constant inertia
/// (any model of the Inertia concept, mechanics/inertia.hpp: Inertia<Group>, or on SE3 about the
/// centre of mass CentroidalInertia / DiagonalInertia), a Potential and a Forces, as a System
/// (integrate/system.hpp).
///
///   I xi' = ad*_xi (I xi) - g^*dPi(g) + b(g, xi, t) + f(u),     g' = g hat(xi)
///
/// (seed eq. 19, docs/theory.md). The state is {g, xi}: xi is the body twist (omega, v), angular
/// first, in body axes [rad/s, m/s] (on SO3 the body rate omega); wrenches are (torque about
/// the body origin O, force) in body axes [N m, N]. Valid for any body origin O: the inertia
/// carries the centre-of-mass offset and any added mass.
/// Nothing here fails or checks its arguments (every member is noexcept, allocation-free and
/// returns a value): the inertia, potential and forces are validated when they are built, and
/// the integrators check the state and input of each step.
template <typename Group_, typename InertiaT, typename PotentialT, typename ForcesT>
class EulerPoincare {
  static_assert(is_inertia_v<InertiaT, Group_>,
                "liedyn::EulerPoincare: the Inertia type needs Tangent apply(const Tangent&) (I xi), "
                "Tangent solve(const Tangent&) (I^-1 w), Tangent coadjoint(const Tangent&) (ad*_xi "
                "I xi) and Tangent acceleration(xi, b, d), const noexcept (mechanics/concepts.hpp)");
  static_assert(is_potential_v<PotentialT, Group_>,
                "liedyn::EulerPoincare: the Potential type needs Scalar energy(const Element&) and "
                "Tangent differential(const Element&), const noexcept (mechanics/concepts.hpp)");
  static_assert(is_forces_v<ForcesT, Group_>,
                "liedyn::EulerPoincare: the Forces type needs `using Input` and Tangent "
                "wrench(const Element& g, const Tangent& xi, const Input& u, const Scalar& t) const "
                "noexcept (mechanics/concepts.hpp)");

 public:
  using Group = Group_;  ///< The configuration group (SO3 or SE3).
  using Scalar = typename Group::Scalar;  ///< The scalar type of the group.
  /// The state layout (x = xi, no actuator states; mechanics/state_views.hpp).
  using Layout = MechanicalLayout<Group, 0>;
  using Space = typename Layout::Space;  ///< The state space G x R^dim of {g, xi}.
  using State = typename Space::State;  ///< A state {g, x = xi}.
  using Tangent = typename Group::Tangent;  ///< A twist xi, or a wrench (torque, force).
  using Element = typename Group::Element;  ///< A configuration g (R_WB, or the pose X_WB).
  using Input = typename ForcesT::Input;  ///< The input u of the forces.
  using InertiaType = InertiaT;  ///< The inertia type (an Inertia concept model).
  using PotentialType = PotentialT;  ///< The potential type.
  using ForcesType = ForcesT;  ///< The forces type.

  /// Default-constructed inertia, potential and forces (Inertia's default is the identity).
  EulerPoincare() = default;
  /// Copies of the inertia, the potential and the forces.
  EulerPoincare(const InertiaT& inertia, const PotentialT& potential,
                const ForcesT& forces) noexcept
      : inertia_(inertia), potential_(potential), forces_(forces) {}

  /// The right side of equation 19, d/dt (I xi) = ad*_xi (I xi) - g^*dPi(g) + b(g, xi, t) + f(u):
  /// the body momentum's rate (torque about O, force; body axes). With no loads it is the
  /// gyroscopic term alone, e.g. the Munk moment of an added mass (docs/theory.md#munk-moment).
  Tangent momentum_rate(const Element& g, const Tangent& xi, const Input& u,
                        const Scalar& t) const noexcept {
    const Tangent wrench = forces_.wrench(g, xi, u, t) - potential_.differential(g);  // W
    return inertia_.coadjoint(xi) + wrench;
  }
  /// xi' from equation 19, with an extra body wrench (say from actuator states of a model that
  /// composes this class) added to b + f.
  Tangent acceleration(const Element& g, const Tangent& xi, const Input& u, const Scalar& t,
                       const Tangent& extra_wrench) const noexcept {
    return inertia_.solve(momentum_rate(g, xi, u, t) + extra_wrench);
  }
  /// xi' from equation 19 at (g, xi): I^-1 momentum_rate(g, xi, u, t), through
  /// Inertia::acceleration (the structured inertias' fast path). (Not the overload above with a
  /// zero extra wrench, which would add one more 6-vector addition.)
  Tangent acceleration(const Element& g, const Tangent& xi, const Input& u,
                       const Scalar& t) const noexcept {
    return inertia_.acceleration(xi, forces_.wrench(g, xi, u, t), potential_.differential(g));
  }
  /// xi' from equation 19 at the state {g, xi}.
  Tangent acceleration(const State& s, const Input& u, const Scalar& t) const noexcept {
    return acceleration(s.g, Layout::twist(s), u, t);
  }
  /// The System derivative (xi, xi'): the body velocity of g, then the twist's rate. At float
  /// and double the body is compiled flattened (core/flatten.hpp).
  typename Space::Tangent derivative(const State& s, const Input& u,
                                     const Scalar& t) const noexcept {
    return flatten_for<Scalar>([&]() noexcept -> typename Space::Tangent {
      const Tangent xi = Layout::twist(s);
      return Layout::derivative(xi, acceleration(s.g, xi, u, t));
    });
  }

  // Energies and momenta of a twist xi at g: also for a model that composes this class with
  // actuator states (pass MechanicalLayout::twist(y)), so no model re-implements them.
  /// K = 1/2 xi^T I xi [J].
  Scalar kinetic_energy(const Tangent& xi) const noexcept {
    return Scalar(0.5) * xi.dot(inertia_.apply(xi));
  }
  /// Pi(g) [J].
  Scalar potential_energy(const Element& g) const noexcept { return potential_.energy(g); }
  /// E = K + Pi [J] at (g, xi).
  Scalar energy(const Element& g, const Tangent& xi) const noexcept {
    return kinetic_energy(xi) + potential_energy(g);
  }
  /// I xi: body momentum (angular about O, linear), body axes.
  Tangent body_momentum(const Tangent& xi) const noexcept { return inertia_.apply(xi); }
  /// Ad*_{g^-1} I xi = Ad_{g^-1}^T I xi: spatial momentum (angular about the inertial origin,
  /// linear), inertial axes; conserved when no loads act.
  Tangent spatial_momentum(const Element& g, const Tangent& xi) const noexcept {
    return Group::Ad(Group::inverse(g)).transpose() * inertia_.apply(xi);
  }

  /// K = 1/2 xi^T I xi [J] at the state {g, xi}.
  Scalar kinetic_energy(const State& s) const noexcept { return kinetic_energy(Tangent(s.x)); }
  /// Pi(g) [J] at the state {g, xi}.
  Scalar potential_energy(const State& s) const noexcept { return potential_energy(s.g); }
  /// E = K + Pi [J] at the state {g, xi}.
  Scalar energy(const State& s) const noexcept { return energy(s.g, Tangent(s.x)); }
  /// I xi at the state {g, xi}.
  Tangent body_momentum(const State& s) const noexcept { return body_momentum(Tangent(s.x)); }
  /// Ad*_{g^-1} I xi at the state {g, xi}.
  Tangent spatial_momentum(const State& s) const noexcept {
    return spatial_momentum(s.g, Tangent(s.x));
  }

  /// The inertia I.
  const InertiaT& inertia() const noexcept { return inertia_; }
  /// The potential Pi.
  const PotentialT& potential() const noexcept { return potential_; }
  /// The forces b + f.
  const ForcesT& forces() const noexcept { return forces_; }
  /// The inertia I, writable (replace it through Inertia::make to keep it checked).
  InertiaT& inertia() noexcept { return inertia_; }
  /// The potential Pi, writable.
  PotentialT& potential() noexcept { return potential_; }
  /// The forces b + f, writable.
  ForcesT& forces() noexcept { return forces_; }

 private:
  InertiaT inertia_;
  PotentialT potential_;
  ForcesT forces_;
};

/// Deduction helper: make_euler_poincare<Group>(inertia, potential, forces) is
/// EulerPoincare<Group, InertiaT, PotentialT, ForcesT>(inertia, potential, forces).
template <typename Group, typename InertiaT, typename PotentialT, typename ForcesT>
EulerPoincare<Group, InertiaT, PotentialT, ForcesT> make_euler_poincare(
    const InertiaT& inertia, const PotentialT& potential, const ForcesT& forces) noexcept {
  return EulerPoincare<Group, InertiaT, PotentialT, ForcesT>(inertia, potential, forces);
}

}  // namespace liedyn
