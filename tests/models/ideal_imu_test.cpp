// tests/models/ideal_imu_test.cpp: models/ideal_imu.hpp. The specific force of a body whose
// origin moves on a horizontal circle at constant speed, body x pointing out from the centre:
// the centripetal acceleration omega^2 r toward the centre minus gravity, and the gyro rate;
// a body at rest reads -g in its own axes at any attitude; float and double.
#include "liedyn/models/ideal_imu.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace liedyn {
namespace ideal_imu_test {
namespace {

template <typename S>
class IdealImuTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(IdealImuTest, Scalars, );

TYPED_TEST(IdealImuTest, CircleAtConstantSpeedReadsCentripetalMinusGravity) {
  using S = TypeParam;
  using V3 = Eigen::Matrix<S, 3, 1>;
  using V6 = Eigen::Matrix<S, 6, 1>;
  const S w = S(0.8);  // yaw rate [rad/s]
  const S r = S(5);    // radius [m]
  const S g = S(9.80665);
  const S tol = S(64) * std::numeric_limits<S>::epsilon() * g;
  for (int k = 0; k < 8; ++k) {
    const S theta = S(0.7) * S(k);
    const Eigen::Matrix<S, 3, 3> R = Eigen::AngleAxis<S>(theta, V3::UnitZ()).toRotationMatrix();
    V6 xi;
    xi << S(0), S(0), w, S(0), w * r, S(0);  // tangential speed w r along body y
    const V6 xi_dot = V6::Zero();            // steady turn: constant body twist
    const ImuSample<S> f = ideal_imu_sample<S>(xi, xi_dot, R, V3(S(0), S(0), g));
    EXPECT_NEAR(f.specific_force.x(), -w * w * r, tol) << k;  // toward the centre
    EXPECT_NEAR(f.specific_force.y(), S(0), tol) << k;
    EXPECT_NEAR(f.specific_force.z(), -g, tol) << k;
    EXPECT_EQ(f.angular_rate, xi.template head<3>());
  }
}

TYPED_TEST(IdealImuTest, AtRestItReadsMinusGravityInBodyAxes) {
  using S = TypeParam;
  using V3 = Eigen::Matrix<S, 3, 1>;
  using V6 = Eigen::Matrix<S, 6, 1>;
  const V3 g_n(S(0), S(0), S(9.80665));
  const Eigen::Matrix<S, 3, 3> R =
      (Eigen::AngleAxis<S>(S(0.4), V3::UnitZ()) * Eigen::AngleAxis<S>(S(-0.3), V3::UnitY()) *
       Eigen::AngleAxis<S>(S(1.1), V3::UnitX()))
          .toRotationMatrix();
  const ImuSample<S> f = ideal_imu_sample<S>(V6::Zero(), V6::Zero(), R, g_n);
  const V3 expected = -(R.transpose() * g_n);
  EXPECT_LE((f.specific_force - expected).norm(),
            S(16) * std::numeric_limits<S>::epsilon() * S(10));
  EXPECT_NEAR(f.specific_force.norm(), S(9.80665), S(1e-4));
  EXPECT_EQ(f.angular_rate, V3::Zero());
}

}  // namespace
}  // namespace ideal_imu_test
}  // namespace liedyn
