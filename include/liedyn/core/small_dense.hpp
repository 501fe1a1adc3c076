/// \file
/// liedyn/core/small_dense.hpp: Cholesky and partial-pivoting LU factorisations of small
/// fixed-size matrices, written as plain loops over the coefficients.
///
/// They replace Eigen::LLT, Eigen::LDLT, Eigen::PartialPivLU and MatrixBase::inverse() where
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

}  // namespace liedyn
