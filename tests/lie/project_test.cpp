// tests/lie/project_test.cpp: SO3::project and SE3::project (include/liedyn/lie/so3.hpp, se3.hpp)
// equal the SVD polar factor (computed here) to rounding on drifted rotations (the Newton-Schulz
// path), take the SVD path far from the group and for reflections, leave SE3's p alone, and give
// an all-NaN result for a non-finite argument (Eigen's SVD returns early on one without writing
// U and V); float and double.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"

#include "support/integrators_problems.hpp"

namespace liedyn {
namespace project_test {

constexpr std::uint32_t kSeed = 7u;

template <typename S>
Eigen::Matrix<S, 3, 3> noise(std::mt19937& rng) {
  Eigen::Matrix<S, 3, 3> E;
  for (int i = 0; i < 9; ++i) {
    E(i / 3, i % 3) = S(double(rng()) / double(std::mt19937::max()) * 2.0 - 1.0);
  }
  return E;
}

// The polar factor U diag(1, 1, det(U V^T)) V^T by Eigen's SVD: the definition.
template <typename S>
Eigen::Matrix<S, 3, 3> svd_polar(const Eigen::Matrix<S, 3, 3>& M) {
  const Eigen::JacobiSVD<Eigen::Matrix<S, 3, 3>> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix<S, 3, 3> U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < S(0)) U.col(2) = -U.col(2);
  return U * svd.matrixV().transpose();
}

template <typename S>
class ProjectTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ProjectTest, Scalars, );

TYPED_TEST(ProjectTest, NearTheGroupItEqualsTheSvdPolarFactor) {
  using S = TypeParam;
  using G = SO3<S>;
  std::mt19937 rng{kSeed};
  const double eps = double(Tolerance<S>::kEps);
  // drifts from rounding-sized to sqrt(eps): the Newton-Schulz path
  for (const double size : {64 * eps, 1e3 * eps, 0.5 * double(Tolerance<S>::kSqrtEps)}) {
    for (int trial = 0; trial < 20; ++trial) {
      const typename G::Element R =
          G::exp(typename G::Tangent(S(0.3), S(-1.2), S(2.0)) * S(trial) / S(10));
      const typename G::Element drifted = R + S(size) * noise<S>(rng);
      const typename G::Element P = G::project(drifted);
      EXPECT_LE(test::relative_difference(P, svd_polar(drifted)), 16 * eps) << size;
      EXPECT_LE(test::orthogonality_defect(P), 16 * eps) << size;
      EXPECT_GT(P.determinant(), S(0));
    }
  }
}

TYPED_TEST(ProjectTest, FarFromTheGroupItIsTheSvd) {
  using S = TypeParam;
  using G = SO3<S>;
  std::mt19937 rng{kSeed + 1};
  const typename G::Element drifted =
      G::exp(typename G::Tangent(S(1), S(2), S(-0.5))) + S(0.1) * noise<S>(rng);
  EXPECT_LE(test::relative_difference(G::project(drifted), svd_polar(drifted)), 0.0);
  // a reflection near the group: the SVD path returns a rotation
  typename G::Element reflection = G::identity();
  reflection(2, 2) = S(-1);
  const typename G::Element P = G::project(reflection);
  EXPECT_GT(P.determinant(), S(0));
  EXPECT_LE(test::orthogonality_defect(P), 16 * double(Tolerance<S>::kEps));
}

TYPED_TEST(ProjectTest, Se3KeepsThePosition) {
  using S = TypeParam;
  using G = SE3<S>;
  std::mt19937 rng{kSeed + 2};
  const typename G::Element X{SO3<S>::exp(typename G::Vector3(S(0.2), S(0.1), S(-0.3))) +
                                  S(1e-3) * S(Tolerance<S>::kSqrtEps) * noise<S>(rng),
                              typename G::Vector3(S(4), S(-5), S(6))};
  const typename G::Element P = G::project(X);
  EXPECT_LE(test::relative_difference(P.p, X.p), 0.0);
  EXPECT_LE(test::relative_difference(P.R, svd_polar(X.R)), 16 * double(Tolerance<S>::kEps));
}

// A non-finite matrix: every entry of the result is NaN (never memory the SVD did not write), for
// NaN and infinite entries, for SO3 and for SE3 (a non-finite R or p).
TYPED_TEST(ProjectTest, NonFiniteGivesAllNaN) {
  using S = TypeParam;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  for (const S bad : {nan, inf, -inf}) {
    for (int i = 0; i < 9; ++i) {
      Eigen::Matrix<S, 3, 3> M = SO3<S>::exp(Eigen::Matrix<S, 3, 1>(S(0.1), S(0.2), S(0.3)));
      M(i / 3, i % 3) = bad;
      const Eigen::Matrix<S, 3, 3> P = SO3<S>::project(M);
      for (int j = 0; j < 9; ++j) EXPECT_TRUE(std::isnan(P(j / 3, j % 3))) << i << " " << j;
      const typename SE3<S>::Element X = SE3<S>::project({M, Eigen::Matrix<S, 3, 1>::Ones()});
      EXPECT_TRUE(X.R.array().isNaN().all() && X.p.array().isNaN().all());
    }
    const typename SE3<S>::Element Y =
        SE3<S>::project({Eigen::Matrix<S, 3, 3>::Identity(), Eigen::Matrix<S, 3, 1>(S(0), bad, S(0))});
    EXPECT_TRUE(Y.R.array().isNaN().all() && Y.p.array().isNaN().all());
  }
}

}  // namespace project_test
}  // namespace liedyn
