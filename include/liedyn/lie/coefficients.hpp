/// \file
/// liedyn/lie/coefficients.hpp: the scalar coefficient functions of the SO(3)/SE(3) closed forms.
/// With t = |w|, W = hat(w) (docs/integrators.md#closed-forms-and-series-thresholds):
///   A = sin t / t                 exp:   R = I + A W + B W^2
///   B = (1 - cos t) / t^2         Jr = I - B W + C W^2,  Jl = I + B W + C W^2
///   C = (t - sin t) / t^3         Jr^-1 = I + W/2 + D W^2,  Jl^-1 = I - W/2 + D W^2
///   D = 1/t^2 - (1 + cos t)/(2 t sin t)
///   Q2 = (t^2 + 2 cos t - 2)/(2 t^4),  Q3 = (2t - 3 sin t + t cos t)/(2 t^5)   (SE(3) Q block)
///   L = asin(s)/s, in terms of s = sin t (SO(3) log, cos t >= 0 only)
/// The one series policy of liedyn (SeriesPolicy below), derived from epsilon:
///   - each function F has its accuracy switch t_s(F) (core/tolerance.hpp, SeriesSwitch): below
///     it the closed form loses more than 16 eps to cancellation, so the series is needed;
///   - t_f = min(t_s(C), t_s(D)) is the trig-free angle: below it C and D are series anyway, so
///     A and B are taken as series there too, with as many terms as make the first omitted term
///     eps/4 at t_f. Below t_f no sqrt, sin, cos or division is evaluated at all, which is what
///     makes an integrator stage's exponential cheap (its angle h |w| is small);
///   - so F is a series below max(t_s(F), t_f) and a closed form above
///     (docs/integrators.md#series-thresholds);
///   - below the smaller angle where its first 4 terms already reach eps/4 (0.046 rad for A in
///     double, 0.57 rad in float), F takes those 4 terms only: an integrator stage's angle is
///     about 1e-3 rad (docs/benchmarks.md#after-the-redesign).
/// Closed forms avoid cancellation: B = A^2/(1 + cos t) for cos t > 0, (1 - cos t)/t^2
/// otherwise; D through cot(t/2) = sin t / (1 - cos t) where cos t < 0 and (1 + cos t) / sin t
/// where cos t >= 0 (so D stays accurate at pi and up to its pole at 2 pi, where 1 - cos t
/// cancels).
/// AngleFunctions evaluates one sqrt and one sin/cos pair for all of them.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "liedyn/core/tolerance.hpp"

namespace liedyn {
namespace lie_detail {

constexpr double factorial(int n) {
  double r = 1.0;
  for (int i = 2; i <= n; ++i) r *= static_cast<double>(i);
  return r;
}
constexpr double alternating(int k) { return (k % 2 == 0) ? 1.0 : -1.0; }

// kRoundingK, kRoundingM: the closed form's rounding error is modelled as at most K eps / t^m;
// K is its measured maximum of (relative error / eps) t^m over 3e6 log-uniform angles in
// [1e-3, 3] against long double, rounded up (docs/integrators.md#series-thresholds), and checked
// on the groups' own evaluation path by tests/lie/coefficients_test.cpp
// (ClosedFormsStayWithinTheirRoundingModel). It sets N: an underestimated K puts the switch where
// the closed form already loses more than 16 eps.
struct FnA {  // sin t / t = sum (-1)^k t^2k / (2k+1)!
  static constexpr double coefficient(int k) { return alternating(k) / factorial(2 * k + 1); }
  static constexpr double kRoundingK = 1.0;
  static constexpr int kRoundingM = 0;
  static constexpr int kMaxTerms = 10;
};
struct FnB {  // (1 - cos t)/t^2 = sum (-1)^k t^2k / (2k+2)!
  static constexpr double coefficient(int k) { return alternating(k) / factorial(2 * k + 2); }
  static constexpr double kRoundingK = 3.0;
  static constexpr int kRoundingM = 0;
  static constexpr int kMaxTerms = 10;
};
struct FnC {  // (t - sin t)/t^3 = sum (-1)^k t^2k / (2k+3)!
  static constexpr double coefficient(int k) { return alternating(k) / factorial(2 * k + 3); }
  static constexpr double kRoundingK = 12.0;
  static constexpr int kRoundingM = 2;
  static constexpr int kMaxTerms = 10;
};
struct FnD {  // 1/t^2 - (1+cos t)/(2 t sin t) = sum |B_{2k+2}| / (2k+2)! t^2k
  static constexpr double coefficient(int k) {
    // |B_2|, |B_4|, ..., |B_24| (Bernoulli numbers), divided by (2k+2)!.
    constexpr double kBernoulli[12] = {1.0 / 6.0,          1.0 / 30.0,       1.0 / 42.0,
                                       1.0 / 30.0,         5.0 / 66.0,       691.0 / 2730.0,
                                       7.0 / 6.0,          3617.0 / 510.0,   43867.0 / 798.0,
                                       174611.0 / 330.0,   854513.0 / 138.0, 236364091.0 / 2730.0};
    return kBernoulli[k] / factorial(2 * k + 2);
  }
  static constexpr double kRoundingK = 17.0;
  static constexpr int kRoundingM = 2;
  static constexpr int kMaxTerms = 11;
};
struct FnL {  // asin(s)/s = sum (2k)! / (4^k (k!)^2 (2k+1)) s^2k
  static constexpr double coefficient(int k) {
    return factorial(2 * k) /
           (factorial(k) * factorial(k) * static_cast<double>(1 << (2 * k)) *
            static_cast<double>(2 * k + 1));
  }
  static constexpr double kRoundingK = 1.0;
  static constexpr int kRoundingM = 0;
  static constexpr int kMaxTerms = 8;
};
struct FnQ2 {  // (t^2 + 2 cos t - 2)/(2 t^4) = sum (-1)^k t^2k / (2k+4)!
  static constexpr double coefficient(int k) { return alternating(k) / factorial(2 * k + 4); }
  static constexpr double kRoundingK = 27.0;
  static constexpr int kRoundingM = 2;
  static constexpr int kMaxTerms = 11;
};
struct FnQ3 {  // (2t - 3 sin t + t cos t)/(2 t^5) = sum (-1)^k (k+1) t^2k / (2k+5)!
  static constexpr double coefficient(int k) {
    return alternating(k) * static_cast<double>(k + 1) / factorial(2 * k + 5);
  }
  static constexpr double kRoundingK = 240.0;
  static constexpr int kRoundingM = 4;
  static constexpr int kMaxTerms = 11;
};

/// The series policy of every coefficient function F (the file comment): F is evaluated by its
/// Horner series for t < kAngle = max(t_s(F), t_f), with kTerms terms; FnL (the log's asin(s)/s)
/// keeps its own accuracy switch.
template <typename Real, typename F>
struct SeriesPolicy {
 private:
  static constexpr double kEpsD = static_cast<double>(std::numeric_limits<Real>::epsilon());
  static constexpr double kOwn = static_cast<double>(SeriesSwitch<Real, F>::kAngle);
  static constexpr double trig_free() {
    if constexpr (std::is_same_v<F, FnL>) {
      return 0.0;
    } else {
      const double c = static_cast<double>(SeriesSwitch<Real, FnC>::kAngle);
      const double d = static_cast<double>(SeriesSwitch<Real, FnD>::kAngle);
      return c < d ? c : d;
    }
  }
  static constexpr double angle() { return kOwn > trig_free() ? kOwn : trig_free(); }
  // The fewest terms whose first omitted term at angle() is at most eps/4 relative to a_0.
  static constexpr int terms() {
    if (!(trig_free() > kOwn)) return SeriesSwitch<Real, F>::kTerms;
    const double a0 = detail::abs_value(F::coefficient(0));
    double power = 1.0;
    for (int n = 1; n < F::kMaxTerms; ++n) {
      power *= angle() * angle();
      if (detail::abs_value(F::coefficient(n)) * power <= 0.25 * kEpsD * a0) return n;
    }
    return F::kMaxTerms;
  }

 public:
  /// The number of series terms used below kAngle.
  static constexpr int kTerms = terms();
  /// The switch angle: series below, closed form at and above.
  static constexpr Real kAngle = static_cast<Real>(angle());
  /// kAngle^2, compared against t^2 (no sqrt below the switch).
  static constexpr Real kAngle2 = static_cast<Real>(angle() * angle());
  /// a_0 ... a_{kTerms-1}, rounded to Real.
  static constexpr detail::CoefficientTable<Real, kTerms> kTable =
      detail::coefficient_table<F, Real, kTerms>();

 private:
  // The angle below which the first kShort terms suffice: their first omitted term
  // |a_kShort| t^(2 kShort) is eps/4 |a_0| there.
  static constexpr int kShort = kTerms < 4 ? kTerms : 4;
  static constexpr double short_angle2() {
    if (kShort >= kTerms) return angle() * angle();
    const double t = detail::nth_root(
        0.25 * kEpsD * detail::abs_value(F::coefficient(0) / F::coefficient(kShort)), 2 * kShort);
    return t * t < angle() * angle() ? t * t : angle() * angle();
  }

 public:
  /// The terms of the short series, used below kShortAngle2: 4 (or kTerms if fewer). An
  /// integrator stage's angle h |w| is about 1e-3 rad, where 9 terms of A are 6 too many; below
  /// kShortAngle (0.046 rad for A in double, 0.57 in float) 4 terms reach the same eps/4.
  static constexpr int kShortTerms = kShort;
  /// The square of the angle below which kShortTerms terms are used.
  static constexpr Real kShortAngle2 = static_cast<Real>(short_angle2());
};

/// The trig-free angle t_f of Real (the file comment): below it every coefficient is a series.
template <typename Real>
inline constexpr Real kTrigFreeAngle = SeriesPolicy<Real, FnA>::kAngle;

/// Angles at and above 1/eps (t^2 >= 1/eps^2) take the groups' large-angle path: the rotation
/// axis is normalised first, so that no power of t can overflow (|w|^2 overflows at ~1.3e154 in
/// double, ~1.8e19 in float). At such angles one ulp of t is a radian or more, so the rotation is
/// meaningless physically; the path exists so that every finite argument gives a finite result.
template <typename Real>
inline constexpr Real kLargeAngle2 =
    Real(1) / (std::numeric_limits<Real>::epsilon() * std::numeric_limits<Real>::epsilon());

/// The unit axis n and the angle t of a finite w, by scaling before squaring (no overflow).
template <typename Vector>
void axis_and_angle(const Vector& w, Vector& n, typename Vector::Scalar& t) noexcept {
  using std::sqrt;
  using Scalar = typename Vector::Scalar;
  const Scalar scale = w.cwiseAbs().maxCoeff();
  n = w / scale;
  const Scalar r = sqrt(n.squaredNorm());
  n /= r;
  t = scale * r;
}

/// cot(t/2) from s = sin t and c = cos t, in the form without cancellation: s / (1 - c) where
/// c < 0 (exact at pi, where s -> 0 and 1 - c = 2), (1 + c) / s where c >= 0 (near 2 pi,
/// 1 - c cancels and 1 + c does not; only s -> 0 remains, the true pole of cot(t/2) there).
/// D and the large-angle Jacobian inverses (lie/so3.hpp) both use it.
template <typename Scalar>
Scalar cot_half(const Scalar& s, const Scalar& c) noexcept {
  return c < Scalar(0) ? Scalar(s / (Scalar(1) - c)) : Scalar((Scalar(1) + c) / s);
}

/// True when F is evaluated by its series at t2 = t^2 (SeriesPolicy).
template <typename F, typename Scalar>
bool in_series(const Scalar& t2) noexcept {
  return t2 < SeriesPolicy<RealOf<Scalar>, F>::kAngle2;
}
/// a_0 + t2 (a_1 + t2 (... a_{n-1})) by Horner's rule over the first n entries of `table`,
/// unrolled at compile time (a loop over a constant table was not unrolled by GCC at -O2).
template <int n, int k = 0, typename Table, typename Scalar>
Scalar horner(const Table& table, const Scalar& t2) noexcept {
  if constexpr (k == n - 1) {
    return Scalar(table.a[k]);
  } else {
    return Scalar(table.a[k]) + t2 * horner<n, k + 1>(table, t2);
  }
}

/// F's series at t2 by Horner's rule, with SeriesPolicy's terms: kShortTerms below
/// kShortAngle2, kTerms above.
template <typename F, typename Scalar>
Scalar series_value(const Scalar& t2) noexcept {
  using Policy = SeriesPolicy<RealOf<Scalar>, F>;
  if constexpr (Policy::kShortTerms < Policy::kTerms) {
    if (t2 < Scalar(Policy::kShortAngle2)) {
      return horner<Policy::kShortTerms>(Policy::kTable, t2);
    }
  }
  return horner<Policy::kTerms>(Policy::kTable, t2);
}

/// The coefficient functions at one angle, sharing one sqrt and one sin/cos evaluation.
/// Construct from t2 = |w|^2; below every switch no sqrt or trig is evaluated at all
/// (so an autodiff scalar differentiates cleanly through t2 = 0).
template <typename Scalar>
class AngleFunctions {
 public:
  explicit AngleFunctions(const Scalar& t2) noexcept : t2_(t2) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    if (!in_series<FnA>(t2)) {
      t_ = sqrt(t2);
      s_ = sin(t_);
      c_ = cos(t_);
    } else {
      t_ = s_ = Scalar(0);
      c_ = Scalar(1);
    }
  }
  /// t^2.
  const Scalar& t2() const noexcept { return t2_; }
  /// A = sin t / t.
  Scalar A() const noexcept { return in_series<FnA>(t2_) ? series_value<FnA>(t2_) : s_ / t_; }
  /// B = (1 - cos t) / t^2.
  Scalar B() const noexcept {
    if (in_series<FnB>(t2_)) return series_value<FnB>(t2_);
    if (c_ > Scalar(0)) {
      const Scalar a = s_ / t_;
      return a * a / (Scalar(1) + c_);
    }
    return (Scalar(1) - c_) / t2_;
  }
  /// C = (t - sin t) / t^3.
  Scalar C() const noexcept {
    return in_series<FnC>(t2_) ? series_value<FnC>(t2_) : (t_ - s_) / (t_ * t2_);
  }
  /// D = 1/t^2 - (1 + cos t) / (2 t sin t) = (1 - (t/2) cot(t/2)) / t^2.
  Scalar D() const noexcept {
    if (in_series<FnD>(t2_)) return series_value<FnD>(t2_);
    return (Scalar(1) - Scalar(0.5) * t_ * lie_detail::cot_half(s_, c_)) / t2_;
  }
  /// Q2 = (t^2 + 2 cos t - 2) / (2 t^4) = (1/2 - B) / t^2.
  Scalar Q2() const noexcept {
    return in_series<FnQ2>(t2_) ? series_value<FnQ2>(t2_) : (Scalar(0.5) - B()) / t2_;
  }
  /// Q3 = (2 t - 3 sin t + t cos t) / (2 t^5).
  Scalar Q3() const noexcept {
    if (in_series<FnQ3>(t2_)) return series_value<FnQ3>(t2_);
    return (Scalar(2) * t_ - Scalar(3) * s_ + t_ * c_) / (Scalar(2) * t2_ * t2_ * t_);
  }

 private:
  Scalar t2_, t_, s_, c_;
};

}  // namespace lie_detail
}  // namespace liedyn
