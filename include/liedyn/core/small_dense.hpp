/// \file
/// liedyn/core/small_dense.hpp: Cholesky, partial-pivoting LU and one-sided Jacobi SVD
/// factorisations of small fixed-size matrices, written as plain loops over the coefficients.
///
/// They replace Eigen::LLT, Eigen::LDLT, Eigen::PartialPivLU, MatrixBase::inverse() and
/// Eigen::JacobiSVD (SO3::project's polar factor) where
/// liedyn factors a matrix of a few to a few tens of rows (an inertia, a mixer's Gram matrix,
/// a Riccati iterate): the same algorithms (unblocked, the same pivot order), so the same
/// results to rounding, at a fraction of the compile cost. Eigen's decompositions instantiate
/// their blocked kernels and triangular-solve machinery for every matrix size and scalar they
/// meet, which made these one-time checks the dearest code of many translation units
/// (docs/benchmarks.md#build-cost). A loop over fixed bounds costs little to instantiate and
/// works at any scalar that has +, -, *, / and comparisons (float, double, an autodiff scalar:
/// pivots are compared on their values).
///
/// Every function is noexcept and allocation-free; a factorisation reports failure (a pivot
/// that is not positive, or zero, or not finite) through its `ok()`, never by throwing.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"

namespace liedyn {

/// The Cholesky factorisation A = L L^T of a symmetric N x N matrix, from its lower triangle
/// (the upper one is not read). ok() is false when a pivot is not positive or not finite: A is
/// not positive definite (to rounding), and L is then meaningless.
template <typename Scalar, int N>
class SmallCholesky {
 public:
  using Matrix = Eigen::Matrix<Scalar, N, N>;  ///< The N x N matrix type.

  /// Factors A (lower triangle read).
  explicit SmallCholesky(const Matrix& A) noexcept : L_(Matrix::Zero()) {
    using std::sqrt;
    for (int j = 0; j < N; ++j) {
      Scalar d = A(j, j);
      for (int k = 0; k < j; ++k) d -= L_(j, k) * L_(j, k);
      if (!(d > Scalar(0)) || !is_finite_scalar(d)) {
        ok_ = false;
        return;
      }
      const Scalar l = sqrt(d);
      L_(j, j) = l;
      const Scalar inv = Scalar(1) / l;
      for (int i = j + 1; i < N; ++i) {
        Scalar s = A(i, j);
        for (int k = 0; k < j; ++k) s -= L_(i, k) * L_(j, k);
        L_(i, j) = s * inv;
      }
    }
  }

  /// True when A was positive definite (every pivot positive and finite).
  bool ok() const noexcept { return ok_; }
  /// The lower-triangular factor L (meaningful only when ok()).
  const Matrix& matrix_l() const noexcept { return L_; }
  /// The pivot d_j = L_jj^2 of column j (the diagonal of LDL^T).
  Scalar pivot(int j) const noexcept { return L_(j, j) * L_(j, j); }

  /// X = A^-1 B for an N x K matrix B (forward then backward substitution).
  template <int K>
  Eigen::Matrix<Scalar, N, K> solve(const Eigen::Matrix<Scalar, N, K>& B) const noexcept {
    Eigen::Matrix<Scalar, N, K> X = B;
    for (int c = 0; c < K; ++c) {
      for (int i = 0; i < N; ++i) {  // L y = b
        Scalar s = X(i, c);
        for (int k = 0; k < i; ++k) s -= L_(i, k) * X(k, c);
        X(i, c) = s / L_(i, i);
      }
      for (int i = N - 1; i >= 0; --i) {  // L^T x = y
        Scalar s = X(i, c);
        for (int k = i + 1; k < N; ++k) s -= L_(k, i) * X(k, c);
        X(i, c) = s / L_(i, i);
      }
    }
    return X;
  }
  /// A^-1, symmetric by construction (its lower triangle mirrored).
  Matrix inverse() const noexcept {
    Matrix X = solve<N>(Matrix::Identity());
    for (int j = 0; j < N; ++j) {
      for (int i = 0; i < j; ++i) X(i, j) = X(j, i);
    }
    return X;
  }

 private:
  Matrix L_;
  bool ok_ = true;
};

/// The LU factorisation P A = L U of a general N x N matrix with partial (row) pivoting, as
/// Eigen::PartialPivLU computes it (unblocked). ok() is false when a pivot is zero or not
/// finite (A singular to working precision, or not finite).
template <typename Scalar, int N>
class SmallLu {
 public:
  using Matrix = Eigen::Matrix<Scalar, N, N>;  ///< The N x N matrix type.

  /// Factors A.
  explicit SmallLu(const Matrix& A) noexcept : LU_(A) {
    using std::abs;
    for (int i = 0; i < N; ++i) perm_[i] = i;
    for (int k = 0; k < N; ++k) {
      int p = k;  // the row of the largest |a_ik|, i >= k (the first one on ties)
      for (int i = k + 1; i < N; ++i) {
        if (abs(LU_(i, k)) > abs(LU_(p, k))) p = i;
      }
      if (!(abs(LU_(p, k)) > Scalar(0)) || !is_finite_scalar(LU_(p, k))) {
        ok_ = false;
        return;
      }
      if (p != k) {
        for (int j = 0; j < N; ++j) {
          const Scalar tmp = LU_(k, j);
          LU_(k, j) = LU_(p, j);
          LU_(p, j) = tmp;
        }
        const int tmp = perm_[k];
        perm_[k] = perm_[p];
        perm_[p] = tmp;
      }
      const Scalar inv = Scalar(1) / LU_(k, k);
      for (int i = k + 1; i < N; ++i) {
        LU_(i, k) *= inv;
        const Scalar f = LU_(i, k);
        for (int j = k + 1; j < N; ++j) LU_(i, j) -= f * LU_(k, j);
      }
    }
  }

  /// True when every pivot was nonzero and finite.
  bool ok() const noexcept { return ok_; }

  /// X = A^-1 B for an N x K matrix B.
  template <int K>
  Eigen::Matrix<Scalar, N, K> solve(const Eigen::Matrix<Scalar, N, K>& B) const noexcept {
    Eigen::Matrix<Scalar, N, K> X;
    for (int c = 0; c < K; ++c) {
      for (int i = 0; i < N; ++i) {  // L y = P b (unit diagonal)
        Scalar s = B(perm_[i], c);
        for (int k = 0; k < i; ++k) s -= LU_(i, k) * X(k, c);
        X(i, c) = s;
      }
      for (int i = N - 1; i >= 0; --i) {  // U x = y
        Scalar s = X(i, c);
        for (int k = i + 1; k < N; ++k) s -= LU_(i, k) * X(k, c);
        X(i, c) = s / LU_(i, i);
      }
    }
    return X;
  }
  /// A^-1.
  Matrix inverse() const noexcept { return solve<N>(Matrix::Identity()); }

 private:
  Matrix LU_;
  int perm_[static_cast<unsigned>(N > 0 ? N : 1)] = {};
  bool ok_ = true;
};

/// The singular value decomposition A = U diag(sigma) V^T of a real N x N matrix by one-sided
/// (Hestenes) Jacobi rotations [Demmel & Veselic, "Jacobi's method is more accurate than QR",
/// SIAM J. Matrix Anal. Appl. 13(4), 1204-1245, 1992, Section 4; Golub & Van Loan, "Matrix
/// Computations", 4th ed., Algorithm 8.4.1 for the rotation]: plane rotations J of column
/// pairs (p, q), W <- W J, V <- V J, until every pair of columns of W = A V is orthogonal to
/// working precision, |w_p . w_q| <= eps |w_p| |w_q|. Then sigma_i = |w_i| and u_i = w_i /
/// sigma_i. A is first scaled by the power of two nearest its largest entry (exact), so no
/// square overflows or underflows needlessly. A column of W that is zero (a rank-deficient A)
/// gets a unit u_i orthogonal to the others by Gram-Schmidt on the coordinate axes. The
/// singular values are not sorted. ok() is false when A is not finite or the sweeps did not
/// converge (U, V and sigma are then NaN). For real (arithmetic) scalars only.
template <typename Scalar, int N>
class SmallSvd {
  static_assert(std::is_floating_point_v<Scalar>, "SmallSvd: a floating-point scalar");

 public:
  using Matrix = Eigen::Matrix<Scalar, N, N>;  ///< The N x N matrix type.
  using Vector = Eigen::Matrix<Scalar, N, 1>;  ///< A vector of N singular values.

  /// Factors A.
  explicit SmallSvd(const Matrix& A) noexcept {
    using std::abs;
    using std::sqrt;
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    U_.setConstant(nan);
    V_.setConstant(nan);
    sigma_.setConstant(nan);
    if (!is_finite(A)) return;
    V_.setIdentity();
    const Scalar largest = A.cwiseAbs().maxCoeff();
    if (!(largest > Scalar(0))) {
      U_.setIdentity();
      sigma_.setZero();
      ok_ = true;
      return;
    }
    int exponent = 0;
    static_cast<void>(std::frexp(largest, &exponent));
    Matrix W;
    for (int j = 0; j < N; ++j) {
      for (int i = 0; i < N; ++i) W(i, j) = std::ldexp(A(i, j), -exponent);
    }
    const Scalar eps = std::numeric_limits<Scalar>::epsilon();
    // Above this |zeta|, zeta^2 would lose the 1 of 1 + zeta^2: t = 1 / (2 zeta) to rounding.
    const Scalar big = Scalar(1) / sqrt(eps);
    bool converged = false;
    for (int sweep = 0; sweep < kMaxSweeps && !converged; ++sweep) {
      converged = true;
      for (int p = 0; p < N - 1; ++p) {
        for (int q = p + 1; q < N; ++q) {
          Scalar alpha(0), beta(0), gamma(0);
          for (int i = 0; i < N; ++i) {
            alpha += W(i, p) * W(i, p);
            beta += W(i, q) * W(i, q);
            gamma += W(i, p) * W(i, q);
          }
          if (!(abs(gamma) > eps * sqrt(alpha) * sqrt(beta))) continue;
          converged = false;
          const Scalar zeta = (beta - alpha) / (Scalar(2) * gamma);
          const Scalar az = abs(zeta);
          Scalar t = az > big ? Scalar(0.5) / az : Scalar(1) / (az + sqrt(Scalar(1) + az * az));
          if (zeta < Scalar(0)) t = -t;
          const Scalar c = Scalar(1) / sqrt(Scalar(1) + t * t);
          const Scalar s = c * t;
          rotate(W, p, q, c, s);
          rotate(V_, p, q, c, s);
        }
      }
    }
    if (!converged) {
      V_.setConstant(nan);
      return;
    }
    // Columns below this norm (after scaling, where the largest entry is in [1/2, 1)) are
    // treated as zero: their direction is lost to underflow.
    const Scalar tiny = std::numeric_limits<Scalar>::min() / eps;
    bool null_column[static_cast<unsigned>(N > 0 ? N : 1)] = {};
    for (int j = 0; j < N; ++j) {
      const Scalar norm = W.col(j).norm();
      null_column[j] = !(norm > tiny);
      sigma_(j) = null_column[j] ? Scalar(0) : std::ldexp(norm, exponent);
      if (null_column[j]) {
        U_.col(j).setZero();
      } else {
        U_.col(j) = W.col(j) / norm;
      }
    }
    for (int j = 0; j < N; ++j) {
      if (!null_column[j]) continue;
      // The coordinate axis with the largest part orthogonal to the columns found so far.
      Vector best = Vector::Zero();
      Scalar best_norm(-1);
      for (int k = 0; k < N; ++k) {
        Vector v = Vector::Unit(k);
        for (int m = 0; m < N; ++m) {
          if (!null_column[m]) v -= U_.col(m).dot(v) * U_.col(m);
        }
        const Scalar n = v.norm();
        if (n > best_norm) {
          best_norm = n;
          best = v;
        }
      }
      U_.col(j) = best / best_norm;
      null_column[j] = false;
    }
    ok_ = true;
  }

  /// True when A was finite and the sweeps converged.
  bool ok() const noexcept { return ok_; }
  /// U (orthogonal; columns in the order of singularValues()).
  const Matrix& matrixU() const noexcept { return U_; }
  /// V (orthogonal, a product of plane rotations: det V = 1).
  const Matrix& matrixV() const noexcept { return V_; }
  /// The singular values sigma_i >= 0, unsorted (column i of U and of V belongs to sigma_i).
  const Vector& singularValues() const noexcept { return sigma_; }

 private:
  // Cyclic one-sided Jacobi converges quadratically once the columns are nearly orthogonal;
  // a 3 x 3 needs about 4 to 6 sweeps in double.
  static constexpr int kMaxSweeps = 64;

  // Columns (p, q) of M times the rotation [c s; -s c].
  static void rotate(Matrix& M, int p, int q, const Scalar& c, const Scalar& s) noexcept {
    for (int i = 0; i < N; ++i) {
      const Scalar mp = M(i, p);
      const Scalar mq = M(i, q);
      M(i, p) = c * mp - s * mq;
      M(i, q) = s * mp + c * mq;
    }
  }

  Matrix U_;
  Matrix V_;
  Vector sigma_;
  bool ok_ = false;
};

}  // namespace liedyn
