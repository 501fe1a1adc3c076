/// \file
/// liedyn/lie/coefficients.hpp: the scalar coefficient functions of the SO(3)/SE(3) closed forms.
/// With t = |w|, W = hat(w) (INTEGRATORS.md §6):
///   A = sin t / t                 exp:   R = I + A W + B W^2
///   B = (1 - cos t) / t^2         Jr = I - B W + C W^2,  Jl = I + B W + C W^2
///   C = (t - sin t) / t^3         Jr^-1 = I + W/2 + D W^2,  Jl^-1 = I - W/2 + D W^2
///   D = 1/t^2 - (1 + cos t)/(2 t sin t)
///   Q2 = (t^2 + 2 cos t - 2)/(2 t^4),  Q3 = (2t - 3 sin t + t cos t)/(2 t^5)   (SE(3) Q block)
///   L = asin(s)/s, in terms of s = sin t (SO(3) log, cos t >= 0 only)
/// Each function switches to its own Horner series below its own angle (core/tolerance.hpp),
/// with the exact series coefficients of INTEGRATORS.md §6. Closed forms avoid cancellation:
/// B = A^2/(1 + cos t) for cos t > 0, (1 - cos t)/t^2 otherwise; D through
/// cot(t/2) = sin t / (1 - cos t), accurate up to and at t = pi.
/// AngleFunctions evaluates one sqrt and one sin/cos pair for all of them.
#pragma once

#include <cmath>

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

struct FnA {  // sin t / t = sum (-1)^k t^2k / (2k+1)!
  static constexpr double coefficient(int k) { return alternating(k) / factorial(2 * k + 1); }
  static constexpr double kRoundingK = 1.0;
  static constexpr int kRoundingM = 0;
  static constexpr int kMaxTerms = 10;
};
struct FnB {  // (1 - cos t)/t^2 = sum (-1)^k t^2k / (2k+2)!
  static constexpr double coefficient(int k) { return alternating(k) / factorial(2 * k + 2); }
  static constexpr double kRoundingK = 2.0;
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
  static constexpr double kRoundingK = 16.0;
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
  static constexpr double kRoundingK = 20.0;
  static constexpr int kRoundingM = 2;
  static constexpr int kMaxTerms = 11;
};
struct FnQ3 {  // (2t - 3 sin t + t cos t)/(2 t^5) = sum (-1)^k (k+1) t^2k / (2k+5)!
  static constexpr double coefficient(int k) {
    return alternating(k) * static_cast<double>(k + 1) / factorial(2 * k + 5);
  }
  static constexpr double kRoundingK = 180.0;
  static constexpr int kRoundingM = 4;
  static constexpr int kMaxTerms = 11;
};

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
    if (!below_switch<FnA>(t2)) {
      t_ = sqrt(t2);
      s_ = sin(t_);
      c_ = cos(t_);
    } else {
      t_ = s_ = Scalar(0);
      c_ = Scalar(1);
    }
  }
  const Scalar& t2() const noexcept { return t2_; }
  Scalar A() const noexcept { return below_switch<FnA>(t2_) ? series<FnA>(t2_) : s_ / t_; }
  Scalar B() const noexcept {
    if (below_switch<FnB>(t2_)) return series<FnB>(t2_);
    if (c_ > Scalar(0)) {
      const Scalar a = s_ / t_;
      return a * a / (Scalar(1) + c_);
    }
    return (Scalar(1) - c_) / t2_;
  }
  Scalar C() const noexcept {
    return below_switch<FnC>(t2_) ? series<FnC>(t2_) : (t_ - s_) / (t_ * t2_);
  }
  Scalar D() const noexcept {
    if (below_switch<FnD>(t2_)) return series<FnD>(t2_);
    // cot(t/2) = sin t / (1 - cos t): no cancellation for t >= t_s(D) ~ 1, exact at t = pi.
    return (Scalar(1) - Scalar(0.5) * t_ * s_ / (Scalar(1) - c_)) / t2_;
  }
  Scalar Q2() const noexcept {
    return below_switch<FnQ2>(t2_) ? series<FnQ2>(t2_) : (Scalar(0.5) - B()) / t2_;
  }
  Scalar Q3() const noexcept {
    if (below_switch<FnQ3>(t2_)) return series<FnQ3>(t2_);
    return (Scalar(2) * t_ - Scalar(3) * s_ + t_ * c_) / (Scalar(2) * t2_ * t2_ * t_);
  }

 private:
  Scalar t2_, t_, s_, c_;
};

}  // namespace lie_detail
}  // namespace liedyn
