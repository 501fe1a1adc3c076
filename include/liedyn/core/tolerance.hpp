/// \file
/// liedyn/core/tolerance.hpp: every threshold of liedyn, derived once from the scalar's epsilon.
/// No literal epsilon appears anywhere else (docs/style.md#thresholds-from-the-scalar-type).
///
/// Tolerance<Scalar>::kEps is std::numeric_limits<Real>::epsilon(), with Real = RealOf<Scalar>
/// the underlying real type (double for Eigen::AutoDiffScalar<VectorXd>). Roots are computed by
/// constexpr Newton iterations with a fixed count (a `cur == prev` stop would trip
/// -Wfloat-equal).
///
/// SeriesSwitch<Real, F> gives the switch angle and term count of a coefficient function F
/// (docs/integrators.md#series-thresholds): below t_s = (eps |a_0 / a_N|)^(1/(2N)) the series
/// sum_{k<N} a_k t^(2k) is used, so that the first omitted term is one eps at t_s; N is the
/// smallest N >= 2 for which the closed form's rounding bound K eps / t_s^m is <= 16 eps.
#pragma once

#include <limits>

#include <Eigen/Core>

namespace liedyn {

/// The underlying real type of a scalar: float and double themselves, double for
/// Eigen::AutoDiffScalar<VectorXd> (Eigen's NumTraits<AutoDiffScalar>::Real is the AutoDiffScalar
/// itself, not a literal type; its Literal is the plain real).
template <typename Scalar>
using RealOf = typename Eigen::NumTraits<Scalar>::Literal;

namespace detail {

/// One Newton step y -> ((n - 1) y + x / y^(n-1)) / n towards x^(1/n).
constexpr double nth_root_step(double x, double y, int n) {
  double y_pow = 1.0;
  for (int j = 0; j < n - 1; ++j) y_pow *= y;
  return (static_cast<double>(n - 1) * y + x / y_pow) / static_cast<double>(n);
}

/// x^(1/n) for x > 0, n >= 1: the 800th iterate of Newton's method from max(x, 1) (from above).
/// The iteration reaches a fixed point, or a two-cycle between adjacent doubles, within a few
/// dozen steps; the loop stops there and returns the iterate the 800th step would give, so
/// the value does not depend on how long the compiler's constant evaluation runs (it is the
/// same, bit for bit, as running all 800 steps) and each root costs a few dozen steps of
/// constant evaluation instead of 800.
constexpr double nth_root(double x, int n) {
  constexpr int kSteps = 800;
  double y = x > 1.0 ? x : 1.0;
  double before = -1.0;  // the iterate two steps back
  for (int iter = 0; iter < kSteps; ++iter) {
    const double next = nth_root_step(x, y, n);
    // (a == b written as !(a < b) && !(a > b): -Wfloat-equal; these are exact comparisons.)
    if (!(next < y) && !(next > y)) return y;  // fixed point
    if (!(next < before) && !(next > before)) {  // two-cycle (y, next)
      return (kSteps - iter) % 2 == 1 ? next : y;
    }
    before = y;
    y = next;
  }
  return y;
}

constexpr double abs_value(double x) { return x < 0.0 ? -x : x; }

constexpr double int_power(double x, int n) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r *= x;
  return r;
}

}  // namespace detail

/// Every threshold of liedyn for a scalar type, derived once from the epsilon of its real type
/// (docs/style.md): float, double, or an autodiff scalar (whose real type's epsilon is used).
/// All members are dimensionless compile-time constants of type Real.
template <typename Scalar>
struct Tolerance {
  using Real = RealOf<Scalar>;  ///< The underlying real type (double for AutoDiffScalar<VectorXd>).
  /// Machine epsilon of the underlying real type.
  static constexpr Real kEps = std::numeric_limits<Real>::epsilon();
  /// sqrt(eps): 1.5e-8 (double), 3.5e-4 (float).
  static constexpr Real kSqrtEps =
      static_cast<Real>(detail::nth_root(static_cast<double>(kEps), 2));
  /// eps^(1/3): the step of a central finite difference.
  static constexpr Real kCbrtEps =
      static_cast<Real>(detail::nth_root(static_cast<double>(kEps), 3));
  /// Default tolerance of `is_valid` on a state handed to a step: 64 sqrt(eps)
  /// (9.5e-7 in double, 2.2e-2 in float). A Lie-group integrator's drift after 1e5 steps
  /// is ~1e-13 (double) and up to 2.9e-3 (float, CG4 without re-projection,
  /// docs/integrators.md#drift), both inside it; a corrupted state is not.
  static constexpr Real kOnGroup = Real(64) * kSqrtEps;
  /// Relative tolerance of symmetry checks on user matrices (inertia, added mass).
  static constexpr Real kSymmetry = Real(64) * kEps;
};

/// Switch angle and term count of the series of a coefficient function.
/// F provides: `static constexpr double coefficient(int k)` (the a_k of sum a_k t^(2k)),
/// `kRoundingK`, `kRoundingM` (closed-form rounding bound K eps / t^m) and `kMaxTerms`.
template <typename Real, typename F>
struct SeriesSwitch {
 private:
  static constexpr double kEpsD = static_cast<double>(std::numeric_limits<Real>::epsilon());
  static constexpr double angle_for(int n) {
    return detail::nth_root(kEpsD * detail::abs_value(F::coefficient(0) / F::coefficient(n)),
                            2 * n);
  }
  static constexpr int terms() {
    for (int n = 2; n < F::kMaxTerms; ++n) {
      if (F::kRoundingK / detail::int_power(angle_for(n), F::kRoundingM) <= 16.0) return n;
    }
    return F::kMaxTerms;
  }

 public:
  /// N: the number of series terms used below the switch.
  static constexpr int kTerms = terms();
  /// t_s in double (kAngle before rounding to Real).
  static constexpr double kAngleD = angle_for(kTerms);
  /// t_s: the series is used for t < t_s.
  static constexpr Real kAngle = static_cast<Real>(kAngleD);
  /// t_s^2, compared against t^2 so that no sqrt is taken below the switch.
  static constexpr Real kAngle2 = static_cast<Real>(kAngleD * kAngleD);
};

namespace detail {
template <typename Real, int N>
struct CoefficientTable {
  Real a[static_cast<unsigned>(N)];
};
/// a_0 ... a_{N-1} of F, rounded to Real, at compile time.
template <typename F, typename Real, int N>
constexpr CoefficientTable<Real, N> coefficient_table() {
  CoefficientTable<Real, N> t{};
  for (int k = 0; k < N; ++k) t.a[k] = static_cast<Real>(F::coefficient(k));
  return t;
}
}  // namespace detail

/// The series coefficients of F in Real, a constant table. (Calling F::coefficient(k) inside
/// the Horner loop evaluated its double factorials at run time wherever the loop was not
/// unrolled, e.g. at -Os: software double arithmetic in float code on a single-precision FPU.)
template <typename F, typename Real>
struct SeriesCoefficients {
  static constexpr int kTerms = SeriesSwitch<Real, F>::kTerms;  ///< N, the table's length.
  /// a_0 ... a_{N-1} of F, each rounded to Real.
  static constexpr detail::CoefficientTable<Real, kTerms> kTable =
      detail::coefficient_table<F, Real, kTerms>();
};

/// sum_{k<N} a_k t2^k by Horner's rule, N = SeriesSwitch<Real, F>::kTerms.
template <typename F, typename Scalar>
Scalar series(const Scalar& t2) noexcept {
  using Real = RealOf<Scalar>;
  using Table = SeriesCoefficients<F, Real>;
  constexpr int n = Table::kTerms;
  Scalar r = Scalar(Table::kTable.a[n - 1]);
  for (int k = n - 2; k >= 0; --k) r = Scalar(Table::kTable.a[k]) + t2 * r;
  return r;
}

/// True when t2 = t^2 lies below the series switch of F.
template <typename F, typename Scalar>
bool below_switch(const Scalar& t2) noexcept {
  using Real = RealOf<Scalar>;
  return t2 < SeriesSwitch<Real, F>::kAngle2;
}

}  // namespace liedyn
