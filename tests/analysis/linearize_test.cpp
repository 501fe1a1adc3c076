// tests/analysis/linearize_test.cpp: analysis/linearize.hpp against closed forms - the hanging
// heavy top (A exact: [[0, I], [-J^-1 m g l diag(1, 1, 0), 0]], B = [0; J^-1 F]); a free body in
// steady spin about a principal axis (the local-coordinate block -ad_{omega0}); bad states and
// inputs; no allocation; float.
#include "liedyn/analysis/linearize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "liedyn/lie/so3.hpp"
#include "liedyn/mechanics/euler_poincare.hpp"
#include "liedyn/mechanics/forces.hpp"
#include "liedyn/mechanics/gravity.hpp"
#include "liedyn/mechanics/inertia.hpp"
#include "liedyn/mechanics/potential.hpp"

#include "support/tolerances.hpp"
#include "support/eigenvalues.hpp"

namespace liedyn {
namespace {

template <typename S>
using Top = EulerPoincare<SO3<S>, Inertia<SO3<S>>, UniformGravity<SO3<S>>, InputMatrix<SO3<S>, 2>>;
template <typename S>
using Free = EulerPoincare<SO3<S>, Inertia<SO3<S>>, NoPotential<SO3<S>>, NoForces<SO3<S>>>;

template <typename S>
Eigen::Matrix<S, 3, 3> inertia_matrix() {
  return Eigen::Matrix<S, 3, 1>(S(0.4), S(0.5), S(0.2)).asDiagonal();
}
template <typename S>
Eigen::Matrix<S, 3, 2> input_matrix() {
  Eigen::Matrix<S, 3, 2> F;
  F << S(1), S(0), S(0), S(1), S(0.5), S(-0.5);
  return F;
}

template <typename S>
Top<S> hanging_top() {  // CoM l = 0.3 m below the pivot, m = 2 kg
  Inertia<SO3<S>> J;
  EXPECT_EQ(rotational_inertia(inertia_matrix<S>(), J), Status::kOk);
  UniformGravity<SO3<S>> grav;
  EXPECT_EQ(UniformGravity<SO3<S>>::make(S(2), Eigen::Matrix<S, 3, 1>(S(0), S(0), S(0.3)), grav),
            Status::kOk);
  using Torque = InputMatrix<SO3<S>, 2>;
  Torque F;
  EXPECT_EQ(Torque::make(input_matrix<S>(), F), Status::kOk);
  return Top<S>(J, grav, F);
}

template <typename Scalar>
class LinearizeTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(LinearizeTest, Scalars, );

TYPED_TEST(LinearizeTest, HangingTopMatchesTheClosedForm) {
  using S = TypeParam;
  const Top<S> top = hanging_top<S>();
  const typename Top<S>::State y0{SO3<S>::identity(), Eigen::Matrix<S, 3, 1>::Zero()};
  Eigen::Matrix<S, 6, 6> A;
  Eigen::Matrix<S, 6, 2> B;
  Eigen::internal::set_is_malloc_allowed(false);
  const Status st = linearize(top, y0, Eigen::Matrix<S, 2, 1>::Zero().eval(), S(0), A, B);
  Eigen::internal::set_is_malloc_allowed(true);
  ASSERT_EQ(st, Status::kOk);
  const double mgl = 2.0 * 9.80665 * 0.3;
  Eigen::Matrix<double, 6, 6> A_want = Eigen::Matrix<double, 6, 6>::Zero();
  A_want.topRightCorner<3, 3>().setIdentity();
  A_want(3, 0) = -mgl / 0.4;
  A_want(4, 1) = -mgl / 0.5;
  Eigen::Matrix<double, 6, 2> B_want = Eigen::Matrix<double, 6, 2>::Zero();
  B_want.bottomRows<3>() =
      inertia_matrix<double>().inverse() * input_matrix<S>().template cast<double>();
  // FD in the type under test: O(h^2) + eps/h, h = eps^(1/3) (docs/style.md#tests).
  const double tol = 32.0 * std::pow(test::Tol<S>::kEps, 2.0 / 3.0);
  EXPECT_LT(test::scaled_error(A, A_want, A_want.norm()), tol);
  EXPECT_LT(test::scaled_error(B, B_want, B_want.norm()), tol);
  // omega^2 = m g l / J_xx from the eigenvalues.
  const Eigen::VectorXcd ev = test::eigenvalues(A.template cast<double>());
  ASSERT_EQ(ev.size(), 6);
  double best = 0.0;
  for (int i = 0; i < 6; ++i) best = std::max(best, std::fabs(ev(i).imag()));
  EXPECT_NEAR(best / std::sqrt(mgl / 0.4), 1.0, 10.0 * tol);
}

TEST(LinearizeTestD, SteadySpinHasTheMinusAdBlock) {
  // A free body spinning at omega0 about its principal z axis: the reference motion is
  // R0 exp(t omega0); the error delta = log(R_ref^-1 R) obeys delta' = d_omega - omega0 x delta.
  Inertia<SO3<double>> J;
  ASSERT_EQ(rotational_inertia(inertia_matrix<double>(), J), Status::kOk);
  const Free<double> body(J, NoPotential<SO3<double>>{}, NoForces<SO3<double>>{});
  const Eigen::Vector3d w0(0, 0, 1.3);
  const Free<double>::State y0{SO3<double>::exp(Eigen::Vector3d(0.2, 0.1, -0.4)), w0};
  Eigen::Matrix<double, 6, 6> A;
  ASSERT_EQ(linearize(body, y0, NoInput{}, 0.0, A), Status::kOk);
  const double tol = test::Tol<double>::kFiniteDifference;
  EXPECT_LT(((A.topLeftCorner<3, 3>() + SO3<double>::hat(w0)).norm()), tol);
  EXPECT_LT(((A.topRightCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm()), tol);
  EXPECT_LT((A.bottomLeftCorner<3, 3>().norm()), tol);  // no potential
  // Euler's equations linearised: J d_omega' = (J w0) x d_omega + (J d_omega) x w0.
  const Eigen::Matrix3d Jm = inertia_matrix<double>();
  const Eigen::Matrix3d want =
      Jm.inverse() * (SO3<double>::hat(Jm * w0) - SO3<double>::hat(w0) * Jm);
  EXPECT_LT(((A.bottomRightCorner<3, 3>() - want).norm()), tol);
}

TEST(LinearizeTestD, BadPointsReturnTheirStatus) {
  const Top<double> top = hanging_top<double>();
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Constant(7.0);
  Eigen::Matrix<double, 6, 2> B = Eigen::Matrix<double, 6, 2>::Constant(7.0);
  Top<double>::State bad{2.0 * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
  EXPECT_EQ(linearize(top, bad, Eigen::Vector2d::Zero().eval(), 0.0, A), Status::kNotOnManifold);
  bad.g.setIdentity();
  bad.x(0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(linearize(top, bad, Eigen::Vector2d::Zero().eval(), 0.0, A), Status::kNotFinite);
  const Top<double>::State good{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
  EXPECT_EQ(linearize(top, good, Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0),
                      0.0, A, B),
            Status::kNotFinite);
  LinearizeOptions<double> o;
  o.step = 0.0;
  EXPECT_EQ(linearize(top, good, Eigen::Vector2d::Zero().eval(), 0.0, A, o),
            Status::kInvalidArgument);
  EXPECT_EQ(A(0, 0), 7.0);  // untouched
  EXPECT_EQ(B(0, 0), 7.0);
}

}  // namespace
}  // namespace liedyn
