// tests/examples/lqr_design_test.cpp: the LQR design of the hover example (examples/lqr_hover.hpp,
// liedyn/control/lqr.hpp on the 16-state A_d, B_d of one CG4 step of the Hummingbird, motors
// included): the doubling solution agrees with the plain fixed-point Riccati iteration
// P <- Q + A^T P A - A^T P B (R + B^T P B)^-1 B^T P A run to its limit (the example's design
// before the library had a solver), its residual is at rounding level, and the closed loop's
// spectral radius from control/stability.hpp agrees with Eigen's eigenvalues.
#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <gtest/gtest.h>

#include "../../examples/lqr_hover.hpp"
#include "liedyn/core/status.hpp"
#include "support/eigenvalues.hpp"

namespace {

using lqr_hover::Gain;
using lqr_hover::Mat;

TEST(LqrDesignExampleTest, DoublingAgreesWithFixedPointIteration) {
  lqr_hover::Quad q;
  ASSERT_EQ(lqr_hover::Quad::make(liedyn::hummingbird<double>(), q), liedyn::Status::kOk);
  lqr_hover::Design d;
  ASSERT_EQ(lqr_hover::design(q, d), liedyn::Status::kOk);
  // The reference: the fixed-point iteration from P = Q, until P stops moving.
  Mat P = d.Q;
  Gain K = Gain::Zero();
  int iterations = 0;
  double change = 1.0;
  for (; iterations < 100000 && change > 1e-15; ++iterations) {
    const Eigen::Matrix4d S = d.R + d.Bd.transpose() * P * d.Bd;
    K = S.ldlt().solve(d.Bd.transpose() * P * d.Ad);
    const Mat Pn = d.Q + d.Ad.transpose() * P * (d.Ad - d.Bd * K);
    change = (Pn - P).norm() / Pn.norm();
    P = Pn;
  }
  const double dP = (d.P - P).norm() / P.norm(), dK = (d.K - K).norm() / K.norm();
  const Eigen::VectorXcd ev = liedyn::test::eigenvalues(d.Ad - d.Bd * d.K);
  ASSERT_EQ(ev.size(), 16);
  const double rho = ev.cwiseAbs().maxCoeff();
  std::printf("[ lqr_design ] 16 states: %d doublings, residual %.2e, closed-loop rho %.6f "
              "(Eigen %.6f); fixed point (%d iterations): |dP|/|P| %.2e, |dK|/|K| %.2e\n",
              d.report.iterations, d.report.residual, d.report.closed_loop, rho, iterations, dP,
              dK);
  EXPECT_LE(d.report.iterations, 30);
  EXPECT_LE(d.report.residual, 1e-12);
  EXPECT_LE(dP, 1e-9);
  EXPECT_LE(dK, 1e-9);
  EXPECT_NEAR(d.report.closed_loop, rho, 1e-9);
  EXPECT_LT(rho, 1.0);
}

}  // namespace
