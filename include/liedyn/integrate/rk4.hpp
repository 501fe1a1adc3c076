/// \file
/// liedyn/integrate/rk4.hpp: classical RK4 [Kutta01] in the embedding (docs/design.md#integrators).
/// The group element is advanced as a matrix: its velocity g hat(K) is Space::embedded_velocity
/// (SO3: R hat(w); SE3: (R hat(w), R v)) and g + h d is Space::embedded_add, so the stages and the
/// result leave the group by O(h^5) a step (measured drift: docs/integrators.md#drift). The System
/// is evaluated at off-group stage points: legitimately, so stages are never checked.
///   RK4<System>           no projection (use FixedStep's re-projection every N steps, or none);
///   RK4Projected<System>  the result projected onto the group after every step
///                         (Space::project, the group's project: lie/state_space.hpp).
/// Entry check: g within Tolerance<Scalar>::kOnGroup of the group, like every method; RK4's own
/// drift stays inside it at moderate steps (3e-9 after 1e5 steps of 0.01 on the heavy top,
/// docs/integrators.md#drift) but not at coarse ones (h |w| ~ 0.3), where step returns
/// kNotOnManifold (docs/integrators.md#errors).
/// Stage times t + (0, 1/2, 1/2, 1) h. Tableau: RK4Tableau (integrate/tableaus.hpp).
/// Source: [Kutta01] W. Kutta, Z. Math. Phys. 46 (1901) 435-453.
/// API (docs/design.md#integrators): static Status step(system, y, u, t, h, out) noexcept (u held
/// over the step) and the same with a noexcept input signal u(t) sampled at the stage times.
#pragma once

#include <type_traits>

#include <Eigen/Core>

#include "liedyn/core/status.hpp"
#include "liedyn/integrate/checked_step.hpp"
#include "liedyn/integrate/step_checks.hpp"
#include "liedyn/integrate/tableaus.hpp"
#include "liedyn/integrate/unroll.hpp"

namespace liedyn {

/// An explicit RK method (Tableau::kButcher) in the embedding, optionally projecting the result
/// (kProject: Space::project after every step). Stage i is evaluated at t + c_i h; `step`, its
/// inputs and its Status values: CheckedStep. EntryTolerance (integrate/step_checks.hpp) sets how
/// far off the group an entry state may be: by default kOnGroup, which RK4 without projection
/// exceeds within a few steps when h |w| is large (heavy top at h = 0.1: 3.8e-6 after 100 steps;
/// kOnGroup is 9.5e-7 in double), so that step returns kNotOnManifold: project (RK4Projected,
/// FixedStep::set_projection_every).
template <typename Tableau,
          typename System,
          bool kProject,
          typename EntryTolerance = OnGroupTolerance>
class EmbeddedRungeKutta
    : public CheckedStep<EmbeddedRungeKutta<Tableau, System, kProject, EntryTolerance>,
                         Tableau,
                         System,
                         EntryTolerance> {
  using Base = CheckedStep<EmbeddedRungeKutta, Tableau, System, EntryTolerance>;
  friend Base;

 public:
  /// Group, Scalar, Space and State of the step (StepTypes, through CheckedStep).
  using typename Base::Group, typename Base::Scalar, typename Base::Space, typename Base::State;

 private:
  static constexpr const auto& kTab = Tableau::kButcher;
  static constexpr int kStages = std::decay_t<decltype(kTab)>::kStages;
  using Element = typename Group::Element;

  static constexpr double weight(int i, int j) noexcept {  // row i of a; b for i == kStages
    return i < kStages ? kTab.a[i][j] : kTab.b[j];
  }
  static constexpr int first_nonzero(int i) noexcept {
    for (int j = 0; j < (i < kStages ? i : kStages); ++j) {
      if (!tableau_is_zero(weight(i, j))) return j;
    }
    return kStages;
  }

  // y + h sum_j w_ij (v_j, k_x,j): the point of stage i (i == kStages: the result); the first
  // nonzero term starts from y, so no copy of y is made.
  template <int i, typename Step>
  static State combine(const State& y,
                       const Element* v,
                       const typename Space::Tangent* k,
                       const Step& step) noexcept {
    constexpr int first = first_nonzero(i);
    static_assert(first < kStages, "an explicit RK stage after the first uses earlier stages");
    State out;
    integrate_detail::static_for<(i < kStages ? i : kStages)>([&](auto J) {
      constexpr int j = decltype(J)::value;
      constexpr double w = weight(i, j);
      if constexpr (j == first) {
        const Scalar hw = step.scaled(w);
        Space::embedded_add(y.g, v[j], hw, out.g);
        out.x = y.x + hw * k[j].template tail<Space::vector_dim>();
      } else if constexpr (!tableau_is_zero(w)) {
        const Scalar hw = step.scaled(w);
        Space::embedded_add(out.g, v[j], hw, out.g);
        out.x += hw * k[j].template tail<Space::vector_dim>();
      }
    });
    return out;
  }

  // The stages and the result (the header comment); `step`: integrate_detail::StepContext.
  template <typename Step>
  static Status advance(const State& y, const Step& step, State& out) noexcept {
    integrate_detail::StageArray<typename Space::Tangent, kStages> k;
    integrate_detail::StageArray<Element, kStages> v;  // embedded velocities G_i hat(K_i)
    Status status = step.derivative(y, step.scaled(kTab.c[0]), k[0]);
    if (!ok(status)) return status;  // k[0] unwritten
    Space::embedded_velocity(y.g, k[0].template head<Space::group_dim>(), v[0]);
    integrate_detail::static_for<kStages - 1>([&](auto I) {
      constexpr int i = decltype(I)::value + 1;
      if (!ok(status)) return;
      const State y_i = combine<i>(y, v, k, step);
      status = step.derivative(y_i, step.scaled(kTab.c[i]), k[i]);
      if (!ok(status)) return;  // k[i] unwritten
      Space::embedded_velocity(y_i.g, k[i].template head<Space::group_dim>(), v[i]);
    });
    if (!ok(status)) return status;
    State result = combine<kStages>(y, v, k, step);
    if constexpr (kProject) {
      if (!Space::is_finite(result)) return Status::kDiverged;
      result.g = Space::project(result.g);
    }
    return finish_step<Space>(result, out);
  }
};

/// Classical RK4 in the embedding, no projection (the result drifts off the group by O(h^4) t).
/// Stages at t + (0, 1/2, 1/2, 1) h. `step` (held input or sampled signal) and its Status:
/// CheckedStep; kNotOnManifold once the drift exceeds Tolerance<Scalar>::kOnGroup.
template <typename System>
class RK4 : public EmbeddedRungeKutta<RK4Tableau, System, false> {};

/// Classical RK4 in the embedding with the result projected onto the group after every step.
/// Stages at t + (0, 1/2, 1/2, 1) h. `step` (held input or sampled signal) and its Status:
/// CheckedStep.
template <typename System>
class RK4Projected : public EmbeddedRungeKutta<RK4Tableau, System, true> {};

}  // namespace liedyn
