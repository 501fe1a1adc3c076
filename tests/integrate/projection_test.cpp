// tests/integrate/projection_test.cpp: project_to_group (include/liedyn/integrate/projection.hpp)
// equals Group::project (the SVD polar factor) to rounding on drifted rotations, takes the SVD
// path far from the group and for reflections, leaves SE3's p alone; float and double.
#include "liedyn/integrate/projection.hpp"

#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"

#include "support/integrators_problems.hpp"

namespace liedyn {
namespace {

constexpr std::uint32_t kSeed = 7u;

template <typename S>
Eigen::Matrix<S, 3, 3> noise(std::mt19937& rng) {
  Eigen::Matrix<S, 3, 3> E;
  for (int i = 0; i < 9; ++i) {
    E(i / 3, i % 3) = S(double(rng()) / double(std::mt19937::max()) * 2.0 - 1.0);
  }
  return E;
}

template <typename S>
class ProjectionTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ProjectionTest, Scalars, );

TYPED_TEST(ProjectionTest, NearTheGroupItEqualsTheSvdPolarFactor) {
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
      const typename G::Element P = project_to_group<G>(drifted);
      EXPECT_LE(test::relative_difference(P, G::project(drifted)), 16 * eps) << size;
      EXPECT_LE(test::orthogonality_defect(P), 16 * eps) << size;
      EXPECT_GT(P.determinant(), S(0));
    }
  }
}

TYPED_TEST(ProjectionTest, FarFromTheGroupItIsTheSvd) {
  using S = TypeParam;
  using G = SO3<S>;
  std::mt19937 rng{kSeed + 1};
  const typename G::Element drifted =
      G::exp(typename G::Tangent(S(1), S(2), S(-0.5))) + S(0.1) * noise<S>(rng);
  EXPECT_LE(test::relative_difference(project_to_group<G>(drifted), G::project(drifted)), 0.0);
  // a reflection near the group: the SVD path returns a rotation
  typename G::Element reflection = G::identity();
  reflection(2, 2) = S(-1);
  const typename G::Element P = project_to_group<G>(reflection);
  EXPECT_GT(P.determinant(), S(0));
  EXPECT_LE(test::orthogonality_defect(P), 16 * double(Tolerance<S>::kEps));
}

TYPED_TEST(ProjectionTest, Se3KeepsThePosition) {
  using S = TypeParam;
  using G = SE3<S>;
  std::mt19937 rng{kSeed + 2};
  const typename G::Element X{SO3<S>::exp(typename G::Vector3(S(0.2), S(0.1), S(-0.3))) +
                                  S(1e-3) * S(Tolerance<S>::kSqrtEps) * noise<S>(rng),
                              typename G::Vector3(S(4), S(-5), S(6))};
  const typename G::Element P = project_to_group<G>(X);
  EXPECT_LE(test::relative_difference(P.p, X.p), 0.0);
  EXPECT_LE(test::relative_difference(P.R, SO3<S>::project(X.R)), 16 * double(Tolerance<S>::kEps));
}

}  // namespace
}  // namespace liedyn
