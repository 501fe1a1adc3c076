/// \file
/// liedyn/control/lqr.hpp: linear-quadratic regulator gains, u = -K x, for a fixed-size linear
/// model, from the stabilising Riccati solution of control/riccati.hpp:
///   discrete_lqr:   x_{k+1} = A x_k + B u_k, cost sum x^T Q x + u^T R u,
///                   K = (R + B^T P B)^-1 B^T P A, P the DARE solution;
///   continuous_lqr: x' = A x + B u, cost integral of x^T Q x + u^T R u,
///                   K = R^-1 B^T P, P the CARE solution.
/// The closed loop A - B K is stable (checked by the solver). A linearisation of a liedyn model
/// (analysis/linearize.hpp, analysis/discretize.hpp) is in the local coordinates
/// delta = (log(g0^-1 g), x - x0), so u = u0 - K delta (examples/lqr_hover.hpp).
/// Status as in control/riccati.hpp (kNoSolution for a pair that is not stabilisable);
/// K, P and the report are written only on kOk. Allocation-free, float and double.
#pragma once

#include <Eigen/Core>

#include "liedyn/control/riccati.hpp"
#include "liedyn/core/small_dense.hpp"
#include "liedyn/core/status.hpp"

namespace liedyn {

/// The discrete-time LQR gain K (and the DARE solution P, the solver's report).
template <typename Scalar, int N, int M>
Status discrete_lqr(const Eigen::Matrix<Scalar, N, N>& A,
                    const Eigen::Matrix<Scalar, N, M>& B,
                    const Eigen::Matrix<Scalar, N, N>& Q,
                    const Eigen::Matrix<Scalar, M, M>& R,
                    Eigen::Matrix<Scalar, M, N>& K,
                    Eigen::Matrix<Scalar, N, N>& P,
                    RiccatiReport<Scalar>& report) noexcept {
  Eigen::Matrix<Scalar, N, N> X;
  RiccatiReport<Scalar> r;
  const Status s = solve_dare(A, B, Q, R, X, r);
  if (!ok(s)) return s;
  const SmallCholesky<Scalar, M> llt(R + B.transpose() * X * B);
  if (!llt.ok()) return Status::kNearSingular;  // solve_dare checked it
  K = llt.template solve<N>(B.transpose() * X * A);
  P = X;
  report = r;
  return Status::kOk;
}

/// The discrete-time LQR gain K; written only on kOk.
template <typename Scalar, int N, int M>
Status discrete_lqr(const Eigen::Matrix<Scalar, N, N>& A,
                    const Eigen::Matrix<Scalar, N, M>& B,
                    const Eigen::Matrix<Scalar, N, N>& Q,
                    const Eigen::Matrix<Scalar, M, M>& R,
                    Eigen::Matrix<Scalar, M, N>& K) noexcept {
  Eigen::Matrix<Scalar, N, N> P;
  RiccatiReport<Scalar> report;
  return discrete_lqr(A, B, Q, R, K, P, report);
}

/// The continuous-time LQR gain K (and the CARE solution P, the solver's report).
template <typename Scalar, int N, int M>
Status continuous_lqr(const Eigen::Matrix<Scalar, N, N>& A,
                      const Eigen::Matrix<Scalar, N, M>& B,
                      const Eigen::Matrix<Scalar, N, N>& Q,
                      const Eigen::Matrix<Scalar, M, M>& R,
                      Eigen::Matrix<Scalar, M, N>& K,
                      Eigen::Matrix<Scalar, N, N>& P,
                      RiccatiReport<Scalar>& report) noexcept {
  Eigen::Matrix<Scalar, N, N> X;
  RiccatiReport<Scalar> r;
  const Status s = solve_care(A, B, Q, R, X, r);
  if (!ok(s)) return s;
  const SmallCholesky<Scalar, M> llt(R);
  if (!llt.ok()) return Status::kNearSingular;  // solve_care checked it
  K = llt.template solve<N>(B.transpose() * X);
  P = X;
  report = r;
  return Status::kOk;
}

/// The continuous-time LQR gain K; written only on kOk.
template <typename Scalar, int N, int M>
Status continuous_lqr(const Eigen::Matrix<Scalar, N, N>& A,
                      const Eigen::Matrix<Scalar, N, M>& B,
                      const Eigen::Matrix<Scalar, N, N>& Q,
                      const Eigen::Matrix<Scalar, M, M>& R,
                      Eigen::Matrix<Scalar, M, N>& K) noexcept {
  Eigen::Matrix<Scalar, N, N> P;
  RiccatiReport<Scalar> report;
  return continuous_lqr(A, B, Q, R, K, P, report);
}

}  // namespace liedyn
