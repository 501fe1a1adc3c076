// tests/analysis/discretize_test.cpp: analysis/discretize.hpp. About quadrotor hover, the A_d of
// one RK4 step equals exp(A dt) (A from linearize) to RK4's order: the error falls by ~32 when dt
// halves (local error O(dt^5)); B_d equals the zero-order-hold block of
// exp([[A, B], [0, 0]] dt) the same way; bad input returns a Status, outputs untouched.
#include <cmath>
#include <cstdio>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "liedyn/analysis/discretize.hpp"
#include "liedyn/analysis/linearize.hpp"
#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"

namespace liedyn {
namespace {

using QuadD = Quadrotor<double>;
using Mat = Eigen::Matrix<double, 16, 16>;
using MatB = Eigen::Matrix<double, 16, 4>;

struct Hover {
  QuadD q;
  QuadD::State y;
  Eigen::Vector4d u;
};

Hover hover() {
  Hover h;
  QuadrotorParams<double> p = hummingbird<double>();
  p.actuator.tau_down = p.actuator.tau_up;  // smooth motor rate at the trim (no kink)
  EXPECT_EQ(QuadD::make(p, h.q), Status::kOk);
  EXPECT_EQ(h.q.hover_trim(Eigen::Vector3d(0.0, 0.0, -5.0), 0.4, h.y, h.u), Status::kOk);
  return h;
}

/// max |A_d - exp(A dt)| and max |B_d - ZOH(A, B, dt)| for a method.
template <template <typename> class Method>
void errors(const Hover& h, const Mat& A, const MatB& B, double dt, double& eA, double& eB) {
  Mat Ad;
  MatB Bd;
  ASSERT_EQ(discretize<Method>(h.q, h.y, h.u, 0.0, dt, Ad, Bd), Status::kOk);
  Eigen::Matrix<double, 20, 20> M = Eigen::Matrix<double, 20, 20>::Zero();
  M.topLeftCorner<16, 16>() = A * dt;
  M.topRightCorner<16, 4>() = B * dt;
  const Eigen::Matrix<double, 20, 20> E = M.exp();
  eA = (Ad - E.topLeftCorner<16, 16>()).cwiseAbs().maxCoeff();
  eB = (Bd - E.topRightCorner<16, 4>()).cwiseAbs().maxCoeff();
}

TEST(DiscretizeTest, Rk4StepMatchesMatrixExponentialToFourthOrder) {
  const Hover h = hover();
  Mat A;
  MatB B;
  ASSERT_EQ(linearize(h.q, h.y, h.u, 0.0, A, B), Status::kOk);
  double eA[3], eB[3];
  const double dt[3] = {0.01, 0.005, 0.0025};
  for (int k = 0; k < 3; ++k) {
    errors<RK4>(h, A, B, dt[k], eA[k], eB[k]);
    std::printf("[ discrete ] RK4 dt %.4f: |A_d - exp(A dt)| %.3e  |B_d - ZOH| %.3e\n", dt[k],
                eA[k], eB[k]);
  }
  for (int k = 0; k < 2; ++k) {
    const double rA = eA[k] / eA[k + 1], rB = eB[k] / eB[k + 1];
    std::printf("[ discrete ] ratio A %.2f  B %.2f (32 for O(dt^5))\n", rA, rB);
    EXPECT_GT(rA, 26.0);
    EXPECT_LT(rA, 38.0);
    EXPECT_GT(rB, 26.0);
    EXPECT_LT(rB, 38.0);
  }
  EXPECT_LT(eA[0], 1e-2);
}

TEST(DiscretizeTest, Cg4StepMatchesMatrixExponentialToFourthOrder) {
  const Hover h = hover();
  Mat A;
  MatB B;
  ASSERT_EQ(linearize(h.q, h.y, h.u, 0.0, A, B), Status::kOk);
  double e1, e2, b1, b2;
  errors<CG4>(h, A, B, 0.01, e1, b1);
  errors<CG4>(h, A, B, 0.005, e2, b2);
  std::printf("[ discrete ] CG4 ratio A %.2f  B %.2f\n", e1 / e2, b1 / b2);
  EXPECT_GT(e1 / e2, 26.0);
  EXPECT_LT(e1 / e2, 38.0);
}

TEST(DiscretizeTest, BadInputReturnsStatusAndLeavesOutputs) {
  const Hover h = hover();
  Mat Ad = Mat::Constant(3.0);
  MatB Bd = MatB::Constant(3.0);
  EXPECT_EQ(discretize<RK4>(h.q, h.y, h.u, 0.0, -0.01, Ad, Bd), Status::kInvalidArgument);
  QuadD::State bad = h.y;
  bad.x(0) = std::nan("");
  EXPECT_EQ(discretize<RK4>(h.q, bad, h.u, 0.0, 0.01, Ad, Bd), Status::kNotFinite);
  LinearizeOptions<double> o;
  o.step = 0.0;
  EXPECT_EQ(discretize<RK4>(h.q, h.y, h.u, 0.0, 0.01, Ad, Bd, o), Status::kInvalidArgument);
  EXPECT_TRUE((Ad.array() == 3.0).all());
  EXPECT_TRUE((Bd.array() == 3.0).all());
}

}  // namespace
}  // namespace liedyn
