// tests/core/tolerance_test.cpp: core/tolerance.hpp — the epsilon-derived constants, the
// constexpr roots, SeriesSwitch's rule on a test function, series() and below_switch().
// (The switches of the real coefficient functions are checked in tests/lie/coefficients_test.)
#include "liedyn/core/tolerance.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include <gtest/gtest.h>

#include "support/tolerances.hpp"

template struct liedyn::Tolerance<float>;
template struct liedyn::Tolerance<double>;

namespace liedyn {
namespace tolerance_test {
// A test function exp(x) = sum x^k / k! as a "series in t2": no cancellation (K = 1, m = 0).
struct FnExp {
  static constexpr double coefficient(int k) {
    double f = 1.0;
    for (int i = 2; i <= k; ++i) f *= static_cast<double>(i);
    return 1.0 / f;
  }
  static constexpr double kRoundingK = 1.0;
  static constexpr int kRoundingM = 0;
  static constexpr int kMaxTerms = 10;
};
// One with cancellation: its closed form costs K eps / t^m, so N must grow (K = 64, m = 2).
struct FnCancelling {
  static constexpr double coefficient(int k) { return FnExp::coefficient(k); }
  static constexpr double kRoundingK = 64.0;
  static constexpr int kRoundingM = 2;
  static constexpr int kMaxTerms = 12;
};

}  // namespace tolerance_test
}  // namespace liedyn

template struct liedyn::SeriesSwitch<float, liedyn::tolerance_test::FnExp>;
template struct liedyn::SeriesSwitch<double, liedyn::tolerance_test::FnCancelling>;

namespace liedyn {
namespace {

using tolerance_test::FnCancelling;
using tolerance_test::FnExp;

template <typename Scalar>
class ToleranceTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ToleranceTest, Scalars, );

TYPED_TEST(ToleranceTest, EpsilonAndRoots) {
  using T = Tolerance<TypeParam>;
  static_assert(std::is_same_v<typename T::Real, TypeParam>);
  const double eps = static_cast<double>(std::numeric_limits<TypeParam>::epsilon());
  const double tol = 4.0 * eps;  // the roots are rounded once to Real
  EXPECT_NEAR(static_cast<double>(T::kEps) / eps, 1.0, tol);
  const double s = static_cast<double>(T::kSqrtEps);
  const double c = static_cast<double>(T::kCbrtEps);
  EXPECT_NEAR(s * s / eps, 1.0, tol);
  EXPECT_NEAR(c * c * c / eps, 1.0, tol);
  EXPECT_NEAR(static_cast<double>(T::kOnGroup) / (64.0 * s), 1.0, tol);
  EXPECT_NEAR(static_cast<double>(T::kSymmetry) / (64.0 * eps), 1.0, tol);
}

TEST(Tolerance, NthRootIsAccurate) {
  for (const double x : {1e-30, 2.2e-16, 0.5, 1.0, 3.0, 1e10}) {
    for (int n = 1; n <= 20; ++n) {
      SCOPED_TRACE(::testing::Message() << x << "^(1/" << n << ")");
      const double r = detail::nth_root(x, n);
      EXPECT_NEAR(std::pow(r, n) / x, 1.0, 64.0 * std::numeric_limits<double>::epsilon());
    }
  }
  static_assert(detail::nth_root(8.0, 3) > 1.999 && detail::nth_root(8.0, 3) < 2.001,
                "nth_root is constexpr");
}

// The rule of docs/integrators.md#series-thresholds on the test functions:
// t_s = (eps |a_0/a_N|)^(1/(2N)), N the smallest >= 2 with K / t_s^m <= 16.
TYPED_TEST(ToleranceTest, SeriesSwitchFollowsTheRule) {
  const double eps = static_cast<double>(std::numeric_limits<TypeParam>::epsilon());
  using E = SeriesSwitch<TypeParam, FnExp>;
  EXPECT_EQ(E::kTerms, 2);  // m = 0: no cancellation, the minimum
  EXPECT_NEAR(static_cast<double>(E::kAngle) / std::pow(eps * 2.0, 0.25), 1.0, 4.0 * eps);
  using C = SeriesSwitch<TypeParam, FnCancelling>;
  const auto angle = [eps](int n) {
    return std::pow(eps / FnExp::coefficient(n), 1.0 / (2.0 * n));
  };
  int expected = FnCancelling::kMaxTerms;
  for (int n = 2; n < FnCancelling::kMaxTerms; ++n) {
    if (64.0 / (angle(n) * angle(n)) <= 16.0) {
      expected = n;
      break;
    }
  }
  EXPECT_EQ(C::kTerms, expected);
  EXPECT_GT(C::kTerms, 2);
  EXPECT_NEAR(static_cast<double>(C::kAngle) / angle(expected), 1.0, 4.0 * eps);
  EXPECT_NEAR(static_cast<double>(C::kAngle2) / (angle(expected) * angle(expected)), 1.0,
              4.0 * eps);
}

TYPED_TEST(ToleranceTest, SeriesAndBelowSwitch) {
  using C = SeriesSwitch<TypeParam, FnCancelling>;
  const TypeParam t2 = C::kAngle2 / TypeParam(3);
  long double expected = 0.0L;
  long double power = 1.0L;
  for (int k = 0; k < C::kTerms; ++k) {
    expected += static_cast<long double>(static_cast<TypeParam>(FnExp::coefficient(k))) * power;
    power *= static_cast<long double>(t2);
  }
  EXPECT_LE(
      test::relative_error_scalar(static_cast<long double>(series<FnCancelling>(t2)), expected),
      static_cast<long double>(test::Tol<TypeParam>::kCoefficient));
  EXPECT_TRUE(below_switch<FnCancelling>(t2));
  EXPECT_TRUE(below_switch<FnCancelling>(std::nextafter(C::kAngle2, TypeParam(0))));
  EXPECT_FALSE(below_switch<FnCancelling>(C::kAngle2));
  EXPECT_FALSE(below_switch<FnCancelling>(TypeParam(4) * C::kAngle2));
}

// The shared test tolerances are what their comments say (tests/support/tolerances.hpp).
TYPED_TEST(ToleranceTest, TestTolerancesAreScaledFromEpsilon) {
  using T = test::Tol<TypeParam>;
  const double eps = static_cast<double>(std::numeric_limits<TypeParam>::epsilon());
  const double h = std::cbrt(std::numeric_limits<double>::epsilon());
  EXPECT_NEAR(T::kFdStep / h, 1.0, 1e-12);
  EXPECT_NEAR(T::kFiniteDifference / std::max(32.0 * h * h, 64.0 * eps), 1.0, 1e-12);
  EXPECT_LE(T::kIdentity, T::kIssueBound);  // identities held to the accuracy target or better
  EXPECT_LT(T::kSwitchJump, T::kCoefficient);
  EXPECT_GT(T::kFdMustMiss, T::kFiniteDifference);
}

}  // namespace
}  // namespace liedyn
