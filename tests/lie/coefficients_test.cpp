// tests/lie/coefficients_test.cpp: lie/coefficients.hpp — the coefficient functions A, B, C, D,
// Q2, Q3 (AngleFunctions) and L (SO3::log's series), their series switches and coefficients.
// References: long double (lie/reference.hpp), never Python. Tolerances: support/tolerances.hpp.
#include "liedyn/lie/coefficients.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lie/reference.hpp"
#include "support/samples.hpp"
#include "support/tolerances.hpp"

// Every member of every class template, for float and double (code that compiles for double
// only is caught here).
template class liedyn::lie_detail::AngleFunctions<float>;
template class liedyn::lie_detail::AngleFunctions<double>;
template struct liedyn::SeriesSwitch<float, liedyn::lie_detail::FnA>;
template struct liedyn::SeriesSwitch<double, liedyn::lie_detail::FnA>;
template struct liedyn::SeriesSwitch<float, liedyn::lie_detail::FnB>;
template struct liedyn::SeriesSwitch<double, liedyn::lie_detail::FnB>;
template struct liedyn::SeriesSwitch<float, liedyn::lie_detail::FnC>;
template struct liedyn::SeriesSwitch<double, liedyn::lie_detail::FnC>;
template struct liedyn::SeriesSwitch<float, liedyn::lie_detail::FnD>;
template struct liedyn::SeriesSwitch<double, liedyn::lie_detail::FnD>;
template struct liedyn::SeriesSwitch<float, liedyn::lie_detail::FnL>;
template struct liedyn::SeriesSwitch<double, liedyn::lie_detail::FnL>;
template struct liedyn::SeriesSwitch<float, liedyn::lie_detail::FnQ2>;
template struct liedyn::SeriesSwitch<double, liedyn::lie_detail::FnQ2>;
template struct liedyn::SeriesSwitch<float, liedyn::lie_detail::FnQ3>;
template struct liedyn::SeriesSwitch<double, liedyn::lie_detail::FnQ3>;

namespace liedyn {
namespace test {
namespace {

using LD = long double;
using namespace lie_detail;

// ---- one descriptor per AngleFunctions member ----------------------------------------------

enum class Fn { kA, kB, kC, kD, kQ2, kQ3 };
constexpr Fn kAllFns[] = {Fn::kA, Fn::kB, Fn::kC, Fn::kD, Fn::kQ2, Fn::kQ3};

const char* fn_name(Fn f) {
  switch (f) {
    case Fn::kA:
      return "A";
    case Fn::kB:
      return "B";
    case Fn::kC:
      return "C";
    case Fn::kD:
      return "D";
    case Fn::kQ2:
      return "Q2";
    case Fn::kQ3:
      return "Q3";
  }
  return "?";
}

template <typename Scalar>
Scalar evaluate(Fn f, Scalar t2) {
  const AngleFunctions<Scalar> a(t2);
  switch (f) {
    case Fn::kA:
      return a.A();
    case Fn::kB:
      return a.B();
    case Fn::kC:
      return a.C();
    case Fn::kD:
      return a.D();
    case Fn::kQ2:
      return a.Q2();
    case Fn::kQ3:
      return a.Q3();
  }
  return Scalar(0);
}

LD reference(Fn f, LD t) {
  switch (f) {
    case Fn::kA:
      return ref::A(t);
    case Fn::kB:
      return ref::B(t);
    case Fn::kC:
      return ref::C(t);
    case Fn::kD:
      return ref::D(t);
    case Fn::kQ2:
      return ref::Q2(t);
    case Fn::kQ3:
      return ref::Q3(t);
  }
  return 0.0L;
}

// Calls v with a value of F's traits type (FnA ... FnQ3): the one place that maps Fn to a type.
template <typename Visitor>
auto visit_fn(Fn f, Visitor&& v) {
  switch (f) {
    case Fn::kA:
      return v(FnA{});
    case Fn::kB:
      return v(FnB{});
    case Fn::kC:
      return v(FnC{});
    case Fn::kD:
      return v(FnD{});
    case Fn::kQ2:
      return v(FnQ2{});
    case Fn::kQ3:
      break;
  }
  return v(FnQ3{});
}

template <typename Scalar>
Scalar switch_t2(Fn f) {
  return visit_fn(f, [](auto F) { return SeriesSwitch<Scalar, decltype(F)>::kAngle2; });
}

template <typename Scalar>
bool below(Fn f, Scalar t2) {
  return visit_fn(f, [t2](auto F) { return below_switch<decltype(F)>(t2); });
}

// The argument at which the header evaluates: t2 itself below A's switch (every function is then
// a series in t2), otherwise t = sqrt(t2) rounded to Scalar, which AngleFunctions computes once
// for its closed forms. A = sin t/t vanishes at pi, so its relative condition number in t is
// unbounded there: it is referenced at the header's own t (backward error <= 1/2 ulp of t).
template <typename Scalar>
LD reference_argument(Scalar t2) {
  using std::sqrt;
  if (below_switch<FnA>(t2)) return std::sqrt(static_cast<LD>(t2));
  return static_cast<LD>(sqrt(t2));
}

template <typename Scalar>
LD relative_error_at(Fn f, Scalar t2) {
  const LD value = static_cast<LD>(evaluate(f, t2));
  return relative_error_scalar(value, reference(f, reference_argument(t2)));
}

// Points of each sweep of the grid below: 2^14 by default; LIEDYN_COEFFICIENT_GRID=<n> in the
// environment runs a denser grid (docs/lie-errors.md#coefficient-functions prints both).
int sweep_points() {
  const char* env = std::getenv("LIEDYN_COEFFICIENT_GRID");
  const long n = env != nullptr ? std::strtol(env, nullptr, 10) : 0;
  return n >= 2 && n <= (1L << 24) ? static_cast<int>(n) : (1 << 14);
}

// The t2 grid: every edge angle of support/samples.hpp, both sides of every switch exactly
// (in t2), and two sweeps of sweep_points() angles each (log-spaced in [1e-14, 0.1], linear in
// [0.1, pi]).
template <typename Scalar>
std::vector<Scalar> t2_grid() {
  std::vector<Scalar> out;
  for (const EdgeAngle<Scalar>& e : edge_angles<Scalar>()) out.push_back(e.angle * e.angle);
  for (Fn f : kAllFns) {
    const Scalar s = switch_t2<Scalar>(f);
    out.push_back(std::nextafter(s, Scalar(0)));
    out.push_back(s);
    out.push_back(std::nextafter(s, Scalar(10)));
  }
  const int n = sweep_points();
  for (int i = 0; i < n; ++i) {
    const double t = std::pow(10.0, -14.0 + 13.0 * i / (n - 1.0));
    out.push_back(static_cast<Scalar>(t * t));
    const double u = 0.1 + (3.141592653589793 - 0.1) * i / (n - 1.0);
    const Scalar tu = static_cast<Scalar>(u);
    out.push_back(tu * tu);
  }
  return out;
}

template <typename Scalar>
class CoefficientsTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CoefficientsTest, Scalars, );

// The switch angles and term counts of docs/integrators.md#series-thresholds (printed to 6
// digits there). L is not
// compared: the header's series is asin(s)/s in s = sin t (see LSeriesSwitchFollowsTheRule).
TYPED_TEST(CoefficientsTest, SwitchTableMatchesIntegratorsReference) {
  using S = TypeParam;
  constexpr bool kF = std::is_same_v<S, float>;
  struct Row {
    const char* name;
    int terms;
    double angle;
    int terms_table;
    double angle_table;
  };
  const Row rows[] = {
      {"A", SeriesSwitch<S, FnA>::kTerms, SeriesSwitch<S, FnA>::kAngle, 2,
       kF ? 6.14997e-2 : 4.04022e-4},
      {"B", SeriesSwitch<S, FnB>::kTerms, SeriesSwitch<S, FnB>::kAngle, 2,
       kF ? 8.09381e-2 : 5.31723e-4},
      {"C", SeriesSwitch<S, FnC>::kTerms, SeriesSwitch<S, FnC>::kAngle, kF ? 4 : 8,
       kF ? 0.971436 : 1.09859},
      {"D", SeriesSwitch<S, FnD>::kTerms, SeriesSwitch<S, FnD>::kAngle, kF ? 5 : 10,
       kF ? 1.34096 : 1.06245},
      {"Q2", SeriesSwitch<S, FnQ2>::kTerms, SeriesSwitch<S, FnQ2>::kAngle, kF ? 5 : 9,
       kF ? 1.83506 : 1.67173},
      {"Q3", SeriesSwitch<S, FnQ3>::kTerms, SeriesSwitch<S, FnQ3>::kAngle, kF ? 6 : 10,
       kF ? 2.46561 : 2.09327},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(r.name);
    EXPECT_EQ(r.terms, r.terms_table);
    EXPECT_NEAR(r.angle / r.angle_table, 1.0, 1e-5);  // the table has 6 significant digits
  }
}

// The rule itself, for every F: the first omitted term is one eps at t_s, t_s^2 is kAngle2,
// and N is the smallest N >= 2 whose closed-form rounding bound K eps / t_s^m is <= 16 eps.
template <typename S, typename F>
void check_switch_rule(const char* name) {
  SCOPED_TRACE(name);
  using SW = SeriesSwitch<S, F>;
  const int n = SW::kTerms;
  const double eps = static_cast<double>(std::numeric_limits<S>::epsilon());
  const double ts = static_cast<double>(SW::kAngle);
  const double omitted = std::fabs(F::coefficient(n) / F::coefficient(0)) * std::pow(ts, 2 * n);
  EXPECT_NEAR(omitted / eps, 1.0, 1e-5);
  EXPECT_NEAR(static_cast<double>(SW::kAngle2) / (ts * ts), 1.0, 4.0 * eps);
  EXPECT_GE(n, 2);
  EXPECT_LE(F::kRoundingK / std::pow(ts, F::kRoundingM), 16.0);
  if (n > 2) {
    const double t_prev =
        std::pow(eps * std::fabs(F::coefficient(0) / F::coefficient(n - 1)), 1.0 / (2 * (n - 1)));
    EXPECT_GT(F::kRoundingK / std::pow(t_prev, F::kRoundingM), 16.0);
  }
}

TYPED_TEST(CoefficientsTest, SwitchFollowsTheRule) {
  using S = TypeParam;
  check_switch_rule<S, FnA>("A");
  check_switch_rule<S, FnB>("B");
  check_switch_rule<S, FnC>("C");
  check_switch_rule<S, FnD>("D");
  check_switch_rule<S, FnL>("L");
  check_switch_rule<S, FnQ2>("Q2");
  check_switch_rule<S, FnQ3>("Q3");
}

// Exact series coefficients (docs/integrators.md#series-thresholds; L: the asin series), as
// rationals.
TEST(CoefficientsSeries, CoefficientsAreExact) {
  const auto near = [](double got, LD expected) {
    return std::fabs(static_cast<LD>(got) - expected) <=
           4.0L * static_cast<LD>(std::numeric_limits<double>::epsilon()) * std::fabs(expected);
  };
  const LD d[10] = {1.0L / 12,
                    1.0L / 720,
                    1.0L / 30240,
                    1.0L / 1209600,
                    1.0L / 47900160,
                    691.0L / 1307674368000.0L,
                    1.0L / 74724249600.0L,
                    3617.0L / 10670622842880000.0L,
                    43867.0L / 5109094217170944000.0L,
                    174611.0L / 802857662698291200000.0L};
  for (int k = 0; k < 10; ++k) {
    SCOPED_TRACE(k);
    EXPECT_TRUE(near(FnD::coefficient(k), d[k])) << "D";
    const LD sign = (k % 2 == 0) ? 1.0L : -1.0L;
    EXPECT_TRUE(near(FnA::coefficient(k), sign * ref::inv_factorial(2 * k + 1))) << "A";
    EXPECT_TRUE(near(FnB::coefficient(k), sign * ref::inv_factorial(2 * k + 2))) << "B";
    EXPECT_TRUE(near(FnC::coefficient(k), sign * ref::inv_factorial(2 * k + 3))) << "C";
    EXPECT_TRUE(near(FnQ2::coefficient(k), sign * ref::inv_factorial(2 * k + 4))) << "Q2";
    EXPECT_TRUE(near(FnQ3::coefficient(k), sign * (k + 1) * ref::inv_factorial(2 * k + 5))) << "Q3";
  }
  const LD l[5] = {1.0L, 1.0L / 6, 3.0L / 40, 5.0L / 112, 35.0L / 1152};
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(near(FnL::coefficient(k), l[k])) << "L " << k;
}

// At t2 = 0 every function returns its leading coefficient, with no sqrt or trig evaluated.
TYPED_TEST(CoefficientsTest, LeadingCoefficientAtZero) {
  using S = TypeParam;
  const AngleFunctions<S> f(S(0));
  const double eps = Tol<S>::kEps;
  EXPECT_NEAR(static_cast<double>(f.A()), 1.0, eps);
  EXPECT_NEAR(static_cast<double>(f.B()), 1.0 / 2, eps);
  EXPECT_NEAR(static_cast<double>(f.C()), 1.0 / 6, eps);
  EXPECT_NEAR(static_cast<double>(f.D()), 1.0 / 12, eps);
  EXPECT_NEAR(static_cast<double>(f.Q2()), 1.0 / 24, eps);
  EXPECT_NEAR(static_cast<double>(f.Q3()), 1.0 / 120, eps);
}

// Where the groups evaluate F by its closed form (SeriesPolicy: t^2 >= kAngle2), and the rounding
// model that set F's series switch (docs/integrators.md#series-thresholds): kRoundingK,
// kRoundingM of lie/coefficients.hpp.
template <typename Scalar>
void closed_form_model(Fn f, Scalar& t2_start, double& K, int& m) {
  visit_fn(f, [&](auto F) {
    using T = decltype(F);
    t2_start = lie_detail::SeriesPolicy<Scalar, T>::kAngle2;
    K = T::kRoundingK;
    m = T::kRoundingM;
  });
}

// The rounding model behind every switch: from where the groups take the closed form up to t = 3,
// its relative error is at most K eps / t^m with the K of lie/coefficients.hpp (the measured
// maximum over 3e6 angles, rounded up). 20,000 seeded log-uniform angles per function and scalar.
// A K fitted too low fails here: Q2's first K, 20 from 3000 angles, is exceeded (26.9 measured),
// which had put its double switch where the closed form already lost 15 eps.
TYPED_TEST(CoefficientsTest, ClosedFormsStayWithinTheirRoundingModel) {
  using S = TypeParam;
  std::mt19937_64 rng(20261220);
  for (Fn f : kAllFns) {
    S t2_start(0);
    double K = 0.0;
    int m = 0;
    closed_form_model<S>(f, t2_start, K, m);
    std::uniform_real_distribution<double> u(0.5 * std::log(static_cast<double>(t2_start)),
                                             std::log(3.0));
    double worst = 0.0, at = 0.0;
    int n = 0;
    for (int i = 0; i < 20000; ++i) {
      const S t = static_cast<S>(std::exp(u(rng)));
      const S t2 = t * t;
      if (t2 < t2_start) continue;  // rounded below the switch: the series' domain
      const double tr = static_cast<double>(reference_argument(t2));
      const double k = static_cast<double>(relative_error_at(f, t2)) /
                       static_cast<double>(Tol<S>::kEps) * std::pow(tr, m);
      ++n;
      if (k > worst) {
        worst = k;
        at = tr;
      }
    }
    std::printf("[coefficients] %-6s %-2s closed form: max (error/eps) t^%d = %6.2f at t = %.4g "
                "over %d angles from t = %.4g (K = %g)\n",
                std::is_same_v<S, float> ? "float" : "double", fn_name(f), m, worst, at, n,
                std::sqrt(static_cast<double>(t2_start)), K);
    EXPECT_GT(n, 19000) << fn_name(f);
    EXPECT_LE(worst, K) << fn_name(f);
  }
}

// Against the long-double reference at every edge angle, both sides of every switch and a sweep
// from 1e-14 to pi: relative error <= Tol::kCoefficient. Prints the worst error per function.
TYPED_TEST(CoefficientsTest, FunctionsMatchLongDoubleReference) {
  using S = TypeParam;
  const LD tol = static_cast<LD>(Tol<S>::kCoefficient) + ref::reference_error();
  const std::vector<S> grid = t2_grid<S>();
  ASSERT_GT(grid.size(), 2u * static_cast<std::size_t>(sweep_points()));
  for (Fn f : kAllFns) {
    LD worst = 0.0L;
    S worst_t2 = S(0);
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const LD err = relative_error_at(f, grid[i]);
      if (!(err <= tol)) {
        ADD_FAILURE() << fn_name(f) << " at t2 = " << static_cast<double>(grid[i])
                      << " (grid index " << i << "): relative error " << static_cast<double>(err);
      }
      if (err > worst) {
        worst = err;
        worst_t2 = grid[i];
      }
    }
    std::printf(
        "[coefficients] %-6s %-2s worst relative error %.2e = %5.2f eps at t = %.6g (%zu angles)\n",
        std::is_same_v<S, float> ? "float" : "double", fn_name(f), static_cast<double>(worst),
        static_cast<double>(worst) / Tol<S>::kEps, std::sqrt(static_cast<double>(worst_t2)),
        grid.size());
  }
}

// At each switch the series (largest t2 below kAngle2) and the closed form (t2 = kAngle2) agree
// to 4 eps, after removing the function's own change over that one ulp of t2
// (docs/differences.md#continuity-at-the-series-switch).
TYPED_TEST(CoefficientsTest, JumpAtEachSwitchIsAtMostFourEps) {
  using S = TypeParam;
  const LD tol = static_cast<LD>(Tol<S>::kSwitchJump) + ref::reference_error();
  for (Fn f : kAllFns) {
    SCOPED_TRACE(fn_name(f));
    const S at = switch_t2<S>(f);
    const S before = std::nextafter(at, S(0));
    ASSERT_TRUE(below(f, before));
    ASSERT_FALSE(below(f, at));
    const LD series = static_cast<LD>(evaluate(f, before));
    const LD closed = static_cast<LD>(evaluate(f, at));
    const LD exact_change =
        reference(f, reference_argument(at)) - reference(f, reference_argument(before));
    const LD jump = std::fabs((closed - series) - exact_change) /
                    std::fabs(reference(f, reference_argument(at)));
    std::printf("[coefficients] %-6s %-2s jump at t_s = %.6g: %.2e = %4.2f eps\n",
                std::is_same_v<S, float> ? "float" : "double", fn_name(f),
                std::sqrt(static_cast<double>(at)), static_cast<double>(jump),
                static_cast<double>(jump) / Tol<S>::kEps);
    EXPECT_LE(jump, tol);
  }
}

// SO3::log uses L = asin(s)/s as a series in s2 = |s_v|^2 below its switch and
// atan2(s, c)/s above it (c = cos t >= 0 on that branch): both against the reference, and the
// jump between them at the switch.
TYPED_TEST(CoefficientsTest, LSeriesMatchesReferenceAndClosedFormAtSwitch) {
  using S = TypeParam;
  using std::atan2;
  using std::sqrt;
  const LD tol = static_cast<LD>(Tol<S>::kCoefficient) + ref::reference_error();
  const S at = SeriesSwitch<S, FnL>::kAngle2;
  const S before = std::nextafter(at, S(0));
  ASSERT_TRUE(below_switch<FnL>(before));
  ASSERT_FALSE(below_switch<FnL>(at));
  for (const S s2 : {S(0), S(1e-24), S(1e-16), S(1e-8), before}) {
    SCOPED_TRACE(static_cast<double>(s2));
    const LD value = static_cast<LD>(series<FnL>(s2));
    EXPECT_LE(relative_error_scalar(value, ref::L(std::sqrt(static_cast<LD>(s2)))), tol);
  }
  // The closed branch of SO3::log at s2 = kAngle2 (c = sqrt(1 - s2), the c >= 0 branch).
  const S s = sqrt(at);
  const S c = sqrt(S(1) - at);
  const LD closed = static_cast<LD>(atan2(s, c) / s);
  const LD series_value = static_cast<LD>(series<FnL>(before));
  const LD exact_change =
      ref::L(std::sqrt(static_cast<LD>(at))) - ref::L(std::sqrt(static_cast<LD>(before)));
  const LD jump =
      std::fabs((closed - series_value) - exact_change) / ref::L(std::sqrt(static_cast<LD>(at)));
  EXPECT_LE(jump, static_cast<LD>(Tol<S>::kSwitchJump) + ref::reference_error());
}

// The series helper of core/tolerance.hpp sums exactly N terms by Horner's rule.
TYPED_TEST(CoefficientsTest, SeriesSumsItsTerms) {
  using S = TypeParam;
  const S t2 = SeriesSwitch<S, FnQ3>::kAngle2 / S(2);
  LD expected = 0.0L;
  LD power = 1.0L;
  for (int k = 0; k < SeriesSwitch<S, FnQ3>::kTerms; ++k) {
    expected += static_cast<LD>(static_cast<S>(FnQ3::coefficient(k))) * power;
    power *= static_cast<LD>(t2);
  }
  EXPECT_LE(relative_error_scalar(static_cast<LD>(series<FnQ3>(t2)), expected),
            static_cast<LD>(Tol<S>::kCoefficient));
}

}  // namespace
}  // namespace test
}  // namespace liedyn
