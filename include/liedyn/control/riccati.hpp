/// \file
/// liedyn/control/riccati.hpp: the stabilising solutions of the discrete and the continuous
/// algebraic Riccati equations, fixed-size and allocation-free:
///   DARE  P = A^T P A - A^T P B (R + B^T P B)^-1 B^T P A + Q,  rho(A - B K) < 1,
///         K = (R + B^T P B)^-1 B^T P A;
///   CARE  0 = A^T P + P A - P B R^-1 B^T P + Q,               Re lambda(A - B K) < 0,
///         K = R^-1 B^T P.
/// Q symmetric positive semidefinite, R symmetric positive definite; no cross term.
///
/// Method: the structure-preserving doubling algorithm (SDA). For the DARE, with
/// G = B R^-1 B^T, A_0 = A, G_0 = G, H_0 = Q (Chu, Fan, Lin, Wang, "Structure-preserving
/// algorithms for periodic discrete-time algebraic Riccati equations", Int. J. Control 77(8),
/// 2004; Huang, Li, Lin, "Structure-Preserving Doubling Algorithms for Nonlinear Matrix
/// Equations", SIAM 2018, Alg. 3.1):
///   W_k = I + G_k H_k,
///   A_{k+1} = A_k W_k^-1 A_k,  G_{k+1} = G_k + A_k W_k^-1 G_k A_k^T,
///   H_{k+1} = H_k + A_k^T H_k W_k^-1 A_k.
/// H_k increases monotonically to P and converges quadratically, ||H_k - P|| = O(rho^(2^k)) with
/// rho the spectral radius of the closed loop: no stabilising start is needed (Newton-Kleinman
/// needs one), an unstable A is fine, and a closed loop with rho = 1 - 1e-6 takes about 25
/// steps. W_k is nonsingular for every k (G_k, H_k are positive semidefinite).
/// The CARE is first mapped to a DARE with the same stabilising solution by a Cayley transform
/// with shift gamma > 0 (SDA-C: Chu, Fan, Lin, "A structure-preserving doubling algorithm for
/// continuous-time algebraic Riccati equations", Linear Algebra Appl. 396, 2005):
///   A_g = A - gamma I,  W_g = A_g^T + Q A_g^-1 G,
///   A_0 = I + 2 gamma W_g^-T,  G_0 = 2 gamma A_g^-1 G W_g^-1,  H_0 = 2 gamma W_g^-1 Q A_g^-1,
/// which maps a closed-loop eigenvalue lambda to (lambda + gamma) / (lambda - gamma), inside the
/// unit circle exactly when Re lambda < 0. gamma = max(2 ||A||_F, sqrt(||G||_F ||Q||_F)): above
/// every |lambda(A)| (so A_g is nonsingular, and then W_g too) and near the closed-loop
/// bandwidth (for a scalar a = 0, sqrt(g q) is the closed-loop pole).
///
/// Convergence (all thresholds from the scalar's epsilon): the iteration stops when the
/// relative change ||H_{k+1} - H_k||_F <= 4 n eps ||H_{k+1}||_F, or, once the change has fallen
/// below sqrt(eps) ||H_{k+1}||_F, as soon as it no longer decreases (the rounding floor: under
/// quadratic convergence the step after sqrt(eps) is at eps); kDiverged after 64 steps. The
/// result is then checked, not trusted: it must be finite, its closed loop A - B K stable with
/// a margin of the rounding of the measure (control/stability.hpp): rho < 1 - 64 n eps, or
/// every Re lambda < -64 n eps ||A - B K||_F (a mode on the boundary comes out of rounding on
/// either side of it), and its relative residual
/// ||Res||_F / (||Q||_F + ||P||_F + ||A^T P A||_F) (DARE) or
/// ||Res||_F / (||Q||_F + 2 ||A^T P||_F + ||P G P||_F) (CARE) at most sqrt(eps).
///
/// Status: kNotFinite (NaN or infinity in A, B, Q, R), kNotSymmetric (Q or R beyond
/// Tolerance::kSymmetry), kNotPositiveDefinite (R not positive definite, or Q with an
/// eigenvalue below -64 n eps ||Q||_F), kNoSolution when (A, B) is not stabilisable
/// (control/controllability.hpp) or the solution found does not stabilise (a mode on the
/// stability boundary that Q does not see: (Q, A) not detectable), kDiverged when the iteration
/// does not converge or the residual check fails. The outputs are written only on kOk.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "liedyn/control/controllability.hpp"
#include "liedyn/control/stability.hpp"
#include "liedyn/core/finite.hpp"
#include "liedyn/core/small_dense.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"

namespace liedyn {

/// How a Riccati solution was found and how well it holds.
template <typename Scalar>
struct RiccatiReport {
  /// Doubling steps taken.
  int iterations = 0;
  /// The relative residual of the file comment.
  Scalar residual = Scalar(0);
  /// The closed loop A - B K: its spectral radius (DARE) or its largest real part (CARE).
  Scalar closed_loop = Scalar(0);
  /// The Cayley shift gamma (CARE); 0 for the DARE.
  Scalar shift = Scalar(0);
};

namespace riccati_detail {

/// The largest doubling count: rho^(2^64) underflows for any rho < 1 representable.
constexpr int kMaxIterations = 64;

template <typename Scalar, int N>
void symmetrize(Eigen::Matrix<Scalar, N, N>& X) noexcept {
  const Eigen::Matrix<Scalar, N, N> S = (X + X.transpose()) * Scalar(0.5);
  X = S;
}

template <typename Scalar, int N>
bool is_symmetric(const Eigen::Matrix<Scalar, N, N>& X) noexcept {
  return (X - X.transpose()).norm() <= Scalar(Tolerance<Scalar>::kSymmetry) * X.norm();
}

/// Checks A, B, Q, R (the Status list of the file comment) and forms G = B R^-1 B^T.
template <typename Scalar, int N, int M>
Status check_and_form_g(const Eigen::Matrix<Scalar, N, N>& A,
                        const Eigen::Matrix<Scalar, N, M>& B,
                        const Eigen::Matrix<Scalar, N, N>& Q,
                        const Eigen::Matrix<Scalar, M, M>& R,
                        Eigen::Matrix<Scalar, N, N>& G) noexcept {
  using Real = RealOf<Scalar>;
  if (!is_finite(A) || !is_finite(B) || !is_finite(Q) || !is_finite(R)) {
    return Status::kNotFinite;
  }
  if (!is_symmetric(Q) || !is_symmetric(R)) return Status::kNotSymmetric;
  const SmallCholesky<Scalar, M> llt(R);
  if (!llt.ok()) return Status::kNotPositiveDefinite;
  // Q >= 0 (to rounding): Q + 64 n eps ||Q||_F I has a Cholesky factor exactly when the least
  // eigenvalue of Q exceeds -64 n eps ||Q||_F (a rank-deficient Q = C^T C may come out of
  // rounding with an eigenvalue of -eps ||Q||).
  const Scalar q_tol = Scalar(Real(64) * Real(N) * Tolerance<Scalar>::kEps) * Q.norm();
  const Eigen::Matrix<Scalar, N, N> shifted =
      Q + (q_tol > Scalar(0) ? q_tol : Scalar(1)) * Eigen::Matrix<Scalar, N, N>::Identity();
  const SmallCholesky<Scalar, N> llt_q(shifted);
  if (!llt_q.ok()) return Status::kNotPositiveDefinite;
  Eigen::Matrix<Scalar, N, N> g = B * llt.template solve<N>(B.transpose());
  symmetrize(g);
  G = g;
  return Status::kOk;
}

/// The doubling iteration from (A_0, G_0, H_0); writes H = lim H_k and the step count on kOk.
template <typename Scalar, int N>
Status doubling(const Eigen::Matrix<Scalar, N, N>& A0,
                const Eigen::Matrix<Scalar, N, N>& G0,
                const Eigen::Matrix<Scalar, N, N>& H0,
                Eigen::Matrix<Scalar, N, N>& H,
                int& iterations) noexcept {
  using Real = RealOf<Scalar>;
  using Mat = Eigen::Matrix<Scalar, N, N>;
  const Scalar converged = Scalar(Real(4) * Real(N) * Tolerance<Scalar>::kEps);
  const Scalar quadratic = Scalar(Tolerance<Scalar>::kSqrtEps);
  Mat Ak = A0, Gk = G0, Hk = H0;
  Scalar previous = Scalar(0);
  bool in_quadratic_regime = false;
  for (int k = 1; k <= kMaxIterations; ++k) {
    const SmallLu<Scalar, N> lu(Mat::Identity() + Gk * Hk);
    if (!lu.ok()) return Status::kDiverged;
    const Mat WA = lu.template solve<N>(Ak);
    const Mat WG = lu.template solve<N>(Gk);
    const Mat An = Ak * WA;
    Mat Gn = Gk + Ak * WG * Ak.transpose();
    Mat Hn = Hk + Ak.transpose() * Hk * WA;
    symmetrize(Gn);
    symmetrize(Hn);
    if (!is_finite(An) || !is_finite(Gn) || !is_finite(Hn)) return Status::kDiverged;
    const Scalar change = (Hn - Hk).norm();
    const Scalar size = Hn.norm();
    Ak = An;
    Gk = Gn;
    Hk = Hn;
    if (change <= converged * size || (in_quadratic_regime && change >= previous)) {
      H = Hk;
      iterations = k;
      return Status::kOk;
    }
    in_quadratic_regime = change <= quadratic * size;
    previous = change;
  }
  return Status::kDiverged;
}

template <typename Scalar, int N, int M>
Status require_stabilizable(const Eigen::Matrix<Scalar, N, N>& A,
                            const Eigen::Matrix<Scalar, N, M>& B,
                            TimeDomain domain) noexcept {
  Controllability<Scalar> c;
  const Status s = controllability(A, B, domain, c);
  if (!ok(s)) return s;
  return c.stabilizable ? Status::kOk : Status::kNoSolution;
}

}  // namespace riccati_detail

/// The stabilising solution P of the DARE (file comment: method, convergence, Status), with
/// how it was found in `report`. P and report are written only on kOk.
template <typename Scalar, int N, int M>
Status solve_dare(const Eigen::Matrix<Scalar, N, N>& A,
                  const Eigen::Matrix<Scalar, N, M>& B,
                  const Eigen::Matrix<Scalar, N, N>& Q,
                  const Eigen::Matrix<Scalar, M, M>& R,
                  Eigen::Matrix<Scalar, N, N>& P,
                  RiccatiReport<Scalar>& report) noexcept {
  using Real = RealOf<Scalar>;
  using Mat = Eigen::Matrix<Scalar, N, N>;
  using MatM = Eigen::Matrix<Scalar, M, M>;
  Mat G;
  Status s = riccati_detail::check_and_form_g(A, B, Q, R, G);
  if (!ok(s)) return s;
  s = riccati_detail::require_stabilizable(A, B, TimeDomain::kDiscrete);
  if (!ok(s)) return s;
  Mat X;
  int iterations = 0;
  s = riccati_detail::doubling(A, G, Q, X, iterations);
  if (!ok(s)) return s;
  // Check: K = (R + B^T X B)^-1 B^T X A stabilises, and X satisfies the equation.
  const MatM S = R + B.transpose() * X * B;
  const SmallCholesky<Scalar, M> llt(S);
  if (!llt.ok()) return Status::kDiverged;
  const Eigen::Matrix<Scalar, M, N> K = llt.template solve<N>(B.transpose() * X * A);
  const Scalar rho = spectral_radius<Scalar, N>(A - B * K);
  const Scalar margin = Scalar(Real(64) * Real(N) * Tolerance<Scalar>::kEps);
  if (!(rho < Scalar(1) - margin)) return Status::kNoSolution;
  const Mat AtXA = A.transpose() * X * A;
  const Mat res = AtXA - X - A.transpose() * X * B * K + Q;
  const Scalar scale = Q.norm() + X.norm() + AtXA.norm();
  const Scalar residual = scale > Scalar(0) ? res.norm() / scale : res.norm();
  if (!(residual <= Scalar(Tolerance<Scalar>::kSqrtEps))) return Status::kDiverged;
  P = X;
  report.iterations = iterations;
  report.residual = residual;
  report.closed_loop = rho;
  report.shift = Scalar(0);
  return Status::kOk;
}

/// The stabilising solution P of the DARE; P is written only on kOk.
template <typename Scalar, int N, int M>
Status solve_dare(const Eigen::Matrix<Scalar, N, N>& A,
                  const Eigen::Matrix<Scalar, N, M>& B,
                  const Eigen::Matrix<Scalar, N, N>& Q,
                  const Eigen::Matrix<Scalar, M, M>& R,
                  Eigen::Matrix<Scalar, N, N>& P) noexcept {
  RiccatiReport<Scalar> report;
  return solve_dare(A, B, Q, R, P, report);
}

/// The stabilising solution P of the CARE (file comment: Cayley transform, then doubling),
/// with how it was found in `report`. P and report are written only on kOk.
template <typename Scalar, int N, int M>
Status solve_care(const Eigen::Matrix<Scalar, N, N>& A,
                  const Eigen::Matrix<Scalar, N, M>& B,
                  const Eigen::Matrix<Scalar, N, N>& Q,
                  const Eigen::Matrix<Scalar, M, M>& R,
                  Eigen::Matrix<Scalar, N, N>& P,
                  RiccatiReport<Scalar>& report) noexcept {
  using std::sqrt;
  using Real = RealOf<Scalar>;
  using Mat = Eigen::Matrix<Scalar, N, N>;
  Mat G;
  Status s = riccati_detail::check_and_form_g(A, B, Q, R, G);
  if (!ok(s)) return s;
  s = riccati_detail::require_stabilizable(A, B, TimeDomain::kContinuous);
  if (!ok(s)) return s;
  const Scalar two_a = Scalar(2) * A.norm();
  const Scalar gq = sqrt(G.norm() * Q.norm());
  const Scalar gamma = two_a > gq ? two_a : gq;
  // gamma = 0: A = 0 and G Q = 0 (Q = 0 since B is not 0 for a stabilisable A = 0): the modes
  // at 0 are unseen by Q and cannot be stabilised by an optimal control of zero cost.
  if (!(gamma > Scalar(0))) return Status::kNoSolution;
  const Mat I = Mat::Identity();
  const Mat Ag = A - gamma * I;
  const SmallLu<Scalar, N> lu_ag(Ag);
  if (!lu_ag.ok()) return Status::kDiverged;
  const Mat Ag_inv = lu_ag.inverse();
  const Mat W = Ag.transpose() + Q * Ag_inv * G;
  const SmallLu<Scalar, N> lu_w(W);
  if (!lu_w.ok()) return Status::kDiverged;
  const Mat W_inv = lu_w.inverse();
  const Mat A0 = I + Scalar(2) * gamma * W_inv.transpose();
  Mat G0 = Scalar(2) * gamma * Ag_inv * G * W_inv;
  Mat H0 = Scalar(2) * gamma * W_inv * Q * Ag_inv;
  riccati_detail::symmetrize(G0);
  riccati_detail::symmetrize(H0);
  if (!is_finite(A0) || !is_finite(G0) || !is_finite(H0)) return Status::kDiverged;
  Mat X;
  int iterations = 0;
  s = riccati_detail::doubling(A0, G0, H0, X, iterations);
  if (!ok(s)) return s;
  // Check: A - G X is Hurwitz, and X satisfies the equation.
  const Mat F = A - G * X;
  const Scalar worst = spectral_abscissa<Scalar, N>(F);
  const Scalar margin = Scalar(Real(64) * Real(N) * Tolerance<Scalar>::kEps) * F.norm();
  if (!(worst < -margin)) return Status::kNoSolution;
  const Mat AtX = A.transpose() * X;
  const Mat XGX = X * G * X;
  const Mat res = AtX + AtX.transpose() - XGX + Q;
  const Scalar scale = Q.norm() + Scalar(2) * AtX.norm() + XGX.norm();
  const Scalar residual = scale > Scalar(0) ? res.norm() / scale : res.norm();
  if (!(residual <= Scalar(Tolerance<Scalar>::kSqrtEps))) return Status::kDiverged;
  P = X;
  report.iterations = iterations;
  report.residual = residual;
  report.closed_loop = worst;
  report.shift = gamma;
  return Status::kOk;
}

/// The stabilising solution P of the CARE; P is written only on kOk.
template <typename Scalar, int N, int M>
Status solve_care(const Eigen::Matrix<Scalar, N, N>& A,
                  const Eigen::Matrix<Scalar, N, M>& B,
                  const Eigen::Matrix<Scalar, N, N>& Q,
                  const Eigen::Matrix<Scalar, M, M>& R,
                  Eigen::Matrix<Scalar, N, N>& P) noexcept {
  RiccatiReport<Scalar> report;
  return solve_care(A, B, Q, R, P, report);
}

}  // namespace liedyn
