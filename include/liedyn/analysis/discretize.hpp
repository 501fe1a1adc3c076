/// \file
/// liedyn/analysis/discretize.hpp: the discrete-time linearisation (A_d, B_d) of one step of a
/// fixed-step integrator about an operating point, in the local coordinates of
/// analysis/linearize.hpp, by central finite differences through the integrator's step.
///
/// With Phi(y, u) = Method<System>::step(s, y, u, t, dt) (the input held over the step, the
/// default of every method) and the reference step y1 = Phi(y0, u0):
///   delta_1(delta, du) = (log(g1^-1 g(delta, du)), x(delta, du) - x1),
///   (g, x)(delta, du) = Phi((g0 exp(delta_g), x0 + delta_x), u0 + du),
///   A_d = d(delta_1)/d(delta),   B_d = d(delta_1)/d(du)   at 0,
/// so delta_{k+1} ~ A_d delta_k + B_d du_k. About an equilibrium (y1 = y0 up to the integrator's
/// error) A_d ~ exp(A dt) and B_d ~ the zero-order-hold int_0^dt exp(A s) ds B of the continuous
/// (A, B) of linearize / linearize_autodiff, to the method's order (O(dt^(p+1)) per step).
///
/// Why finite differences and not autodiff: the integrators static_assert is_system_v<System>,
/// which is false at an autodiff scalar (AutoDiffScalar's copy constructor is not noexcept and
/// derivative() takes t by value), so AD cannot flow through Method<System>::step without a
/// change to integrate/. Column j by (delta_1(+h e_j) - delta_1(-h e_j)) / (2 h), h as in
/// linearize.hpp (step * max(1, |x0_j|) on the vector part, step on delta_g and du); error
/// O(h^2) + eps/h, about 1e-10 relative in double.
///
/// Errors: the Status of the reference step (bad state, input, t or dt: the integrator's own
/// checks) or of a perturbed step; kInvalidArgument for step <= 0; kNotFinite for a non-finite
/// Jacobian. A_d and B_d are written only on kOk.
#pragma once

#include <type_traits>

#include <Eigen/Core>

#include "liedyn/analysis/linearize.hpp"
#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/integrate/system.hpp"

namespace liedyn {

namespace discretize_detail {

/// delta_1 of the header comment for the perturbed step result y.
template <typename Space>
typename Space::Tangent local_error(const typename Space::State& y1,
                                    const typename Space::State& y) noexcept {
  using Group = typename Space::Group;
  return Space::join(Group::log(Group::compose(Group::inverse(y1.g), y.g)), y.x - y1.x);
}

}  // namespace discretize_detail

/// A_d and B_d of one step of Method<System> of length dt at (y0, u0, t), the input perturbed
/// by `map` (an InputMap of linearize.hpp; header comment). Returns kOk; kInvalidArgument for
/// options.step <= 0; the Status of the reference step or of a perturbed step (the method's
/// own checks of state, input, t and dt); kNotFinite for a non-finite entry of A_d or B_d.
/// A_d and B_d are written only on kOk.
template <template <typename> class Method, typename System, typename InputMap>
Status discretize(
    const System& s,
    const typename System::Space::State& y0,
    const typename System::Input& u0,
    const typename System::Scalar& t,
    const typename System::Scalar& dt,
    Eigen::Matrix<typename System::Scalar, System::Space::dim, System::Space::dim>& A_d,
    Eigen::Matrix<typename System::Scalar, System::Space::dim, InputMap::kInputs>& B_d,
    const InputMap& map,
    const LinearizeOptions<typename System::Scalar>& options =
        LinearizeOptions<typename System::Scalar>()) noexcept {
  static_assert(is_system_v<System>, "discretize: see System in integrate/system.hpp");
  using Space = typename System::Space;
  using Group = typename Space::Group;
  using Scalar = typename System::Scalar;
  using State = typename Space::State;
  using Tangent = typename Space::Tangent;
  using Step = Method<System>;
  using std::abs;
  constexpr int n = Space::dim;
  constexpr int ng = Space::group_dim;
  constexpr int m = InputMap::kInputs;
  if (!(options.step > typename LinearizeOptions<Scalar>::Real(0))) return Status::kInvalidArgument;
  State y1;
  Status st = Step::step(s, y0, u0, t, dt, y1);
  if (!ok(st)) return st;

  Eigen::Matrix<Scalar, n, n> Ad;
  for (int j = 0; j < n; ++j) {
    Scalar h = Scalar(options.step);
    if (j >= ng) {
      const Scalar xj = abs(y0.x(j - ng));
      if (xj > Scalar(1)) h *= xj;
    }
    Tangent d = Tangent::Zero();
    d(j) = h;
    State yp{Group::compose(y0.g, Group::exp(Space::group_part(d))), y0.x + Space::vector_part(d)};
    State ym{Group::compose(y0.g, Group::exp(Space::group_part(Tangent(-d)))),
             y0.x - Space::vector_part(d)};
    State op, om;
    st = Step::step(s, yp, u0, t, dt, op);
    if (ok(st)) st = Step::step(s, ym, u0, t, dt, om);
    if (!ok(st)) return st;
    Ad.col(j) = (discretize_detail::local_error<Space>(y1, op) -
                 discretize_detail::local_error<Space>(y1, om)) /
                (Scalar(2) * h);
  }
  Eigen::Matrix<Scalar, n, m> Bd;
  for (int j = 0; j < m; ++j) {
    const Scalar h = Scalar(options.step);
    Eigen::Matrix<Scalar, m, 1> du = Eigen::Matrix<Scalar, m, 1>::Zero();
    du(j) = h;
    const typename System::Input up = map(u0, du);
    const typename System::Input um = map(u0, (-du).eval());
    State op, om;
    st = Step::step(s, y0, up, t, dt, op);
    if (ok(st)) st = Step::step(s, y0, um, t, dt, om);
    if (!ok(st)) return st;
    Bd.col(j) = (discretize_detail::local_error<Space>(y1, op) -
                 discretize_detail::local_error<Space>(y1, om)) /
                (Scalar(2) * h);
  }
  if (!is_finite(Ad) || !is_finite(Bd)) return Status::kNotFinite;
  A_d = Ad;
  B_d = Bd;
  return Status::kOk;
}

/// A_d and B_d for an Eigen-vector Input (u0 + du).
template <template <typename> class Method, typename System,
          typename = std::enable_if_t<System::Input::RowsAtCompileTime >= 1>>
Status discretize(
    const System& s,
    const typename System::Space::State& y0,
    const typename System::Input& u0,
    const typename System::Scalar& t,
    const typename System::Scalar& dt,
    Eigen::Matrix<typename System::Scalar, System::Space::dim, System::Space::dim>& A_d,
    Eigen::Matrix<typename System::Scalar, System::Space::dim, System::Input::RowsAtCompileTime>&
        B_d,
    const LinearizeOptions<typename System::Scalar>& options =
        LinearizeOptions<typename System::Scalar>()) noexcept {
  return discretize<Method>(s, y0, u0, t, dt, A_d, B_d, AdditiveInputMap<typename System::Input>(),
                            options);
}

}  // namespace liedyn
