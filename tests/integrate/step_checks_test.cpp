// tests/integrate/step_checks_test.cpp: the entry checks of
// include/liedyn/integrate/step_checks.hpp. element_is_valid (the cheap route for SO3 and SE3)
// agrees with Group::is_valid on rotations, drifted ones on both sides of the tolerance,
// reflections, zero, NaN and infinity; check_state and check_time_step return the documented
// Status.
#include "liedyn/integrate/step_checks.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"
#include "liedyn/lie/state_space.hpp"

namespace liedyn {
namespace {

template <typename S>
class StepChecksTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(StepChecksTest, Scalars, );

TYPED_TEST(StepChecksTest, CheapOnGroupTestIsGroupIsValid) {
  using S = TypeParam;
  using G = SO3<S>;
  using M = typename G::Element;
  const S tol = Tolerance<S>::kOnGroup;
  const M R = G::exp(typename G::Tangent(S(0.4), S(-1.1), S(2.3)));
  M cases[12] = {R, R, R, R, R, R, R, R, R, M::Zero(), R, R};
  cases[1] *= S(1) + S(0.4) * tol;  // inside (|R^T R - I| = 0.8 tol)
  cases[2] *= S(1) + S(0.6) * tol;  // outside (1.2 tol)
  cases[3](0, 1) += S(0.5) * tol;   // sheared, inside
  cases[4](2, 0) += S(2) * tol;     // sheared, outside
  cases[5].col(1) *= S(-1);         // reflection
  cases[6] = -R;                    // det -1
  cases[7](1, 1) = std::numeric_limits<S>::quiet_NaN();
  cases[8](2, 2) = std::numeric_limits<S>::infinity();
  cases[10] = G::identity();
  cases[11] = R * S(2);
  for (int i = 0; i < 12; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(element_is_valid<G>(cases[i], tol), G::is_valid(cases[i], tol));
    const typename SE3<S>::Element X{cases[i], typename SE3<S>::Vector3(S(1), S(2), S(3))};
    EXPECT_EQ(element_is_valid<SE3<S>>(X, tol), SE3<S>::is_valid(X, tol));
  }
  // the two sides of the tolerance really are on the two sides
  EXPECT_TRUE(element_is_valid<G>(cases[1], tol));
  EXPECT_FALSE(element_is_valid<G>(cases[2], tol));
  const typename SE3<S>::Element bad_p{
      R, typename SE3<S>::Vector3(S(1), std::numeric_limits<S>::quiet_NaN(), S(3))};
  EXPECT_FALSE(element_is_valid<SE3<S>>(bad_p, tol));
}

TYPED_TEST(StepChecksTest, StatusOfStatesAndSteps) {
  using S = TypeParam;
  using Space = StateSpace<SO3<S>, 3>;
  typename Space::State y{SO3<S>::identity(), Space::Vector::Zero()};
  EXPECT_EQ(check_state<Space>(y), Status::kOk);
  y.x(2) = std::numeric_limits<S>::infinity();
  EXPECT_EQ(check_state<Space>(y), Status::kNotFinite);
  y.x(2) = S(0);
  y.g(0, 0) = S(1.5);
  EXPECT_EQ(check_state<Space>(y), Status::kNotOnManifold);
  y.g(0, 0) = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(check_state<Space>(y), Status::kNotFinite);
  EXPECT_EQ(check_time_step(S(0), S(0.1)), Status::kOk);
  EXPECT_EQ(check_time_step(S(0), S(0)), Status::kInvalidArgument);
  EXPECT_EQ(check_time_step(S(0), S(-0.1)), Status::kInvalidArgument);
  EXPECT_EQ(check_time_step(S(0), std::numeric_limits<S>::quiet_NaN()), Status::kNotFinite);
  EXPECT_EQ(check_time_step(std::numeric_limits<S>::infinity(), S(0.1)), Status::kNotFinite);
}

}  // namespace
}  // namespace liedyn
