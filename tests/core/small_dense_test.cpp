// tests/core/small_dense_test.cpp: core/small_dense.hpp. SmallCholesky on random symmetric
// positive definite matrices (L L^T = A and A A^-1 = I to a multiple of eps times the condition
// number, an exactly symmetric inverse, the inverse of a diagonal matrix diagonal and within an ulp) and its
// refusals (indefinite, semi-definite, not finite); SmallLu on random general matrices (A X = B),
// on a matrix that needs a row exchange, and its refusals (singular, not finite); SmallSvd on
// random, badly scaled, ill-conditioned and rank-deficient matrices (U diag(sigma) V^T = A,
// U and V orthogonal, the singular values those of a Jacobi SVD computed here in long double)
// and its refusal of a non-finite matrix; float and double.
#include "liedyn/core/small_dense.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace liedyn {
namespace small_dense_test {
namespace {

template <typename S>
class SmallDenseTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SmallDenseTest, Scalars, );

template <typename S, int N>
using Mat = Eigen::Matrix<S, N, N>;

// A random SPD matrix M M^T + N I (condition number below ~10 for these sizes), fixed seed.
template <typename S, int N>
Mat<S, N> random_spd(unsigned seed) {
  std::srand(seed);
  const Mat<S, N> M = Mat<S, N>::Random();
  return M * M.transpose() + S(N) * Mat<S, N>::Identity();
}

// max |entry| of A, and the bound 64 N eps max|A| max|A^-1| for products and residuals.
template <typename Derived>
double max_abs(const Eigen::MatrixBase<Derived>& A) {
  return static_cast<double>(A.cwiseAbs().maxCoeff());
}

TYPED_TEST(SmallDenseTest, CholeskyFactorsAndInvertsSpdMatrices) {
  using S = TypeParam;
  constexpr int N = 6;
  const double eps = std::numeric_limits<S>::epsilon();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Mat<S, N> A = random_spd<S, N>(seed);
    const SmallCholesky<S, N> llt(A);
    ASSERT_TRUE(llt.ok()) << "seed " << seed;
    const Mat<S, N> L = llt.matrix_l();
    EXPECT_EQ(max_abs(L.template triangularView<Eigen::StrictlyUpper>().toDenseMatrix()), 0.0);
    EXPECT_LE(max_abs(L * L.transpose() - A), 16.0 * N * eps * max_abs(A)) << "seed " << seed;
    for (int j = 0; j < N; ++j) EXPECT_EQ(llt.pivot(j), L(j, j) * L(j, j));
    const Mat<S, N> X = llt.inverse();
    EXPECT_EQ(max_abs(X - X.transpose()), 0.0) << "the inverse must be exactly symmetric";
    const double bound = 64.0 * N * eps * max_abs(A) * max_abs(X);
    EXPECT_LE(max_abs(A * X - Mat<S, N>::Identity()), bound) << "seed " << seed;
    // solve() against a 6 x 2 right-hand side.
    const Eigen::Matrix<S, N, 2> B = Eigen::Matrix<S, N, 2>::Random();
    const Eigen::Matrix<S, N, 2> Y = llt.template solve<2>(B);
    EXPECT_LE(max_abs(A * Y - B), bound * (1.0 + max_abs(B))) << "seed " << seed;
  }
}

TYPED_TEST(SmallDenseTest, CholeskyInverseOfDiagonalIsDiagonalToAnUlp) {
  using S = TypeParam;
  const Mat<S, 3> J = Eigen::Matrix<S, 3, 1>(S(1), S(2), S(3)).asDiagonal();
  const Mat<S, 3> X = SmallCholesky<S, 3>(J).inverse();
  const S eps = std::numeric_limits<S>::epsilon();
  for (int i = 0; i < 3; ++i) {
    const S want = S(1) / J(i, i);
    EXPECT_LE(std::abs(X(i, i) - want), eps * want) << i;  // (1 / sqrt(d)) / sqrt(d): two roundings
  }
  EXPECT_EQ(max_abs(X - Mat<S, 3>(X.diagonal().asDiagonal())), 0.0);
}

TYPED_TEST(SmallDenseTest, CholeskyRefusesWhatIsNotPositiveDefinite) {
  using S = TypeParam;
  Mat<S, 3> indefinite = Mat<S, 3>::Identity();
  indefinite(2, 2) = S(-1);
  EXPECT_FALSE((SmallCholesky<S, 3>(indefinite).ok()));
  Mat<S, 3> semidefinite = Mat<S, 3>::Ones();  // rank 1: the second pivot is 0
  EXPECT_FALSE((SmallCholesky<S, 3>(semidefinite).ok()));
  EXPECT_FALSE((SmallCholesky<S, 3>(Mat<S, 3>::Zero()).ok()));
  Mat<S, 3> nan = Mat<S, 3>::Identity();
  nan(1, 0) = std::numeric_limits<S>::quiet_NaN();
  EXPECT_FALSE((SmallCholesky<S, 3>(nan).ok()));
  Mat<S, 3> inf = Mat<S, 3>::Identity();
  inf(0, 0) = std::numeric_limits<S>::infinity();
  EXPECT_FALSE((SmallCholesky<S, 3>(inf).ok()));
}

TYPED_TEST(SmallDenseTest, LuSolvesGeneralMatrices) {
  using S = TypeParam;
  constexpr int N = 5;
  const double eps = std::numeric_limits<S>::epsilon();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::srand(seed);
    const Mat<S, N> A = Mat<S, N>::Random() + S(2) * Mat<S, N>::Identity();
    const SmallLu<S, N> lu(A);
    ASSERT_TRUE(lu.ok()) << "seed " << seed;
    const Mat<S, N> X = lu.inverse();
    const double bound = 64.0 * N * eps * max_abs(A) * max_abs(X);
    EXPECT_LE(max_abs(A * X - Mat<S, N>::Identity()), bound) << "seed " << seed;
    EXPECT_LE(max_abs(X * A - Mat<S, N>::Identity()), bound) << "seed " << seed;
    const Eigen::Matrix<S, N, 3> B = Eigen::Matrix<S, N, 3>::Random();
    const Eigen::Matrix<S, N, 3> Y = lu.template solve<3>(B);
    EXPECT_LE(max_abs(A * Y - B), bound * (1.0 + max_abs(B))) << "seed " << seed;
  }
}

TYPED_TEST(SmallDenseTest, LuExchangesRows) {
  using S = TypeParam;
  Mat<S, 3> A;  // a zero leading pivot: unsolvable without a row exchange
  A << S(0), S(1), S(2), S(1), S(0), S(3), S(4), S(-3), S(8);
  const SmallLu<S, 3> lu(A);
  ASSERT_TRUE(lu.ok());
  const Eigen::Matrix<S, 3, 1> x(S(1), S(-2), S(0.5));
  const Eigen::Matrix<S, 3, 1> b = A * x;
  const double eps = std::numeric_limits<S>::epsilon();
  EXPECT_LE(max_abs(lu.template solve<1>(b) - x), 256.0 * eps);
}

TYPED_TEST(SmallDenseTest, LuRefusesSingularOrNonFiniteMatrices) {
  using S = TypeParam;
  Mat<S, 3> singular;  // the third row is the sum of the first two: exactly singular
  singular << S(1), S(2), S(3), S(0), S(1), S(1), S(1), S(3), S(4);
  EXPECT_FALSE((SmallLu<S, 3>(singular).ok()));
  EXPECT_FALSE((SmallLu<S, 3>(Mat<S, 3>::Zero()).ok()));
  Mat<S, 3> nan = Mat<S, 3>::Identity();
  nan(2, 1) = std::numeric_limits<S>::quiet_NaN();
  EXPECT_FALSE((SmallLu<S, 3>(nan).ok()));
}

// The singular values of A by the two-sided Jacobi method in long double (an independent
// reference: rotations from both sides on A^T A's eigenproblem would square the condition
// number, so the reference works on A itself), sorted decreasingly.
template <typename S, int N>
Eigen::Matrix<long double, N, 1> reference_singular_values(const Mat<S, N>& A) {
  using L = long double;
  Eigen::Matrix<L, N, N> W = A.template cast<L>();
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool done = true;
    for (int p = 0; p < N - 1; ++p) {
      for (int q = p + 1; q < N; ++q) {
        const L a = W.col(p).squaredNorm(), b = W.col(q).squaredNorm(), g = W.col(p).dot(W.col(q));
        if (!(std::fabs(g) > 1e-30L * std::sqrt(a * b))) continue;
        done = false;
        const L zeta = (b - a) / (2 * g);
        const L t = (zeta < 0 ? -1 : 1) / (std::fabs(zeta) + std::sqrt(1 + zeta * zeta));
        const L c = 1 / std::sqrt(1 + t * t), s = c * t;
        for (int i = 0; i < N; ++i) {
          const L wp = W(i, p), wq = W(i, q);
          W(i, p) = c * wp - s * wq;
          W(i, q) = s * wp + c * wq;
        }
      }
    }
    if (done) break;
  }
  Eigen::Matrix<long double, N, 1> sigma;
  for (int j = 0; j < N; ++j) sigma(j) = W.col(j).norm();
  std::sort(sigma.data(), sigma.data() + N, [](L x, L y) { return x > y; });
  return sigma;
}

// Checks one SVD: reconstruction within 32 N eps |A|, orthogonality within 32 N eps, singular
// values within 32 N eps sigma_max of the reference (absolute: the backward-stable bound).
template <typename S, int N>
void expect_good_svd(const Mat<S, N>& A, const char* what) {
  SCOPED_TRACE(what);
  const SmallSvd<S, N> svd(A);
  ASSERT_TRUE(svd.ok());
  const double eps = double(std::numeric_limits<S>::epsilon());
  const double tol = 32.0 * N * eps;
  const Mat<S, N>& U = svd.matrixU();
  const Mat<S, N>& V = svd.matrixV();
  const Eigen::Matrix<S, N, 1>& sigma = svd.singularValues();
  EXPECT_TRUE((sigma.array() >= S(0)).all());
  const double scale = std::max(max_abs(A), std::numeric_limits<double>::min());
  EXPECT_LE(max_abs(U * sigma.asDiagonal() * V.transpose() - A), tol * scale);
  EXPECT_LE(max_abs(U.transpose() * U - Mat<S, N>::Identity()), tol);
  EXPECT_LE(max_abs(V.transpose() * V - Mat<S, N>::Identity()), tol);
  Eigen::Matrix<long double, N, 1> sorted = sigma.template cast<long double>();
  std::sort(sorted.data(), sorted.data() + N, [](long double x, long double y) { return x > y; });
  const Eigen::Matrix<long double, N, 1> ref = reference_singular_values<S, N>(A);
  EXPECT_LE(double((sorted - ref).cwiseAbs().maxCoeff()), tol * double(ref(0)) + 1e-300);
}

TYPED_TEST(SmallDenseTest, SvdOfGeneralScaledAndRankDeficientMatrices) {
  using S = TypeParam;
  using M3 = Mat<S, 3>;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::srand(seed);
    const M3 A = M3::Random();
    expect_good_svd<S, 3>(A, "random");
    expect_good_svd<S, 3>(M3(A * S(1e30)), "scaled up");
    expect_good_svd<S, 3>(M3(A * S(1e-30)), "scaled down");
    // rank 2 and rank 1 (columns that are combinations of the others)
    M3 R2 = A;
    R2.col(2) = S(0.5) * A.col(0) - S(2) * A.col(1);
    expect_good_svd<S, 3>(R2, "rank 2");
    const M3 R1 = A.col(0) * Eigen::Matrix<S, 1, 3>(S(1), S(-2), S(0.25));
    expect_good_svd<S, 3>(R1, "rank 1");
    // condition number about 1e6 (1e3 in float): columns scaled apart
    const S spread = std::numeric_limits<S>::digits > 30 ? S(1e6) : S(1e3);
    M3 C = A;
    C.col(2) *= S(1) / spread;
    expect_good_svd<S, 3>(C, "ill-conditioned");
    expect_good_svd<S, 4>(Mat<S, 4>::Random(), "4 x 4");
  }
  expect_good_svd<S, 3>(M3::Zero(), "zero");
  M3 one = M3::Zero();
  one(1, 2) = S(3);
  expect_good_svd<S, 3>(one, "one entry");
  // An exact zero column and a zero row together: U and V are completed to orthogonal bases.
  M3 holes = M3::Zero();
  holes(0, 0) = S(2);
  holes(2, 1) = S(-1);
  expect_good_svd<S, 3>(holes, "zero column");
}

TYPED_TEST(SmallDenseTest, SvdRefusesNonFiniteMatrices) {
  using S = TypeParam;
  for (const S bad : {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity()}) {
    Mat<S, 3> A = Mat<S, 3>::Identity();
    A(2, 1) = bad;
    const SmallSvd<S, 3> svd(A);
    EXPECT_FALSE(svd.ok());
    EXPECT_TRUE(svd.matrixU().array().isNaN().all());
    EXPECT_TRUE(svd.matrixV().array().isNaN().all());
    EXPECT_TRUE(svd.singularValues().array().isNaN().all());
  }
}

}  // namespace
}  // namespace small_dense_test
}  // namespace liedyn
