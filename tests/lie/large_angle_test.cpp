// tests/lie/large_angle_test.cpp: SO3 and SE3 at the ends of their range (include/liedyn/lie/so3.hpp,
// se3.hpp, coefficients.hpp), in float and double:
//   * every finite argument gives a finite exp, Jacobian, inverse Jacobian (away from its poles)
//     and interpolate, up to |w| near the largest finite scalar (|w|^2 overflows from ~1.3e154 in
//     double and ~1.8e19 in float: the large-angle path normalises the axis first), and the
//     results are still rotations / Jacobians that agree with the closed forms at the switch;
//   * Jr^-1 near its pole at 2 pi: finite at 2 pi - 1e-4 in float and within 1e3 eps of the exact
//     value (computed in long double at the same float argument), for SO3 and SE3's rotation
//     block; D is taken through (1 + cos t)/sin t where cos t >= 0, so 1 - cos t no longer cancels
//     there (before, float Jr^-1 was NaN at 2 pi - 1e-4);
//   * the fused g <- g exp(xi) and Jr(w)^-1 k of the large-angle path equal compose(g, exp(xi))
//     and the matrix product to rounding (SE3's Jr^-1 k only in its rotational block: at such
//     angles its linear block is a difference of terms of order t^2 |v|, rounding noise either
//     way, so only its finiteness is compared).
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"

namespace liedyn {
namespace large_angle_test {

template <typename S>
class LargeAngleTest : public ::testing::Test {};
using LargeAngleScalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(LargeAngleTest, LargeAngleScalars, );

template <typename S>
Eigen::Matrix<S, 3, 1> axis() {
  return Eigen::Matrix<S, 3, 1>(S(0.48), S(-0.6), S(0.64));  // unit length
}

TYPED_TEST(LargeAngleTest, EveryFiniteArgumentGivesAFiniteResult) {
  using S = TypeParam;
  using V3 = Eigen::Matrix<S, 3, 1>;
  const S max = std::numeric_limits<S>::max();
  for (const S scale : {S(1e3), S(1) / Tolerance<S>::kEps, S(1e15), std::sqrt(max), max / S(4)}) {
    SCOPED_TRACE(scale);
    const V3 w = scale * axis<S>();
    const Eigen::Matrix<S, 3, 3> R = SO3<S>::exp(w);
    EXPECT_TRUE(R.allFinite());
    EXPECT_TRUE(SO3<S>::is_valid(R, Tolerance<S>::kOnGroup));
    EXPECT_TRUE(SO3<S>::right_jacobian(w).allFinite());
    EXPECT_TRUE(SO3<S>::left_jacobian(w).allFinite());
    typename SE3<S>::Tangent xi;
    xi << w, V3(S(1), S(2), S(3));
    const typename SE3<S>::Element X = SE3<S>::exp(xi);
    EXPECT_TRUE(X.R.allFinite() && X.p.allFinite());
    EXPECT_TRUE(SE3<S>::right_jacobian(xi).allFinite());
    EXPECT_TRUE(SE3<S>::left_jacobian(xi).allFinite());
    Eigen::Matrix<S, 3, 3> fused = SO3<S>::identity();
    SO3<S>::right_multiply_exp(fused, w);
    EXPECT_TRUE(fused.allFinite());
    // interpolate extrapolating by a huge factor: exp of a huge rotation vector
    const Eigen::Matrix<S, 3, 3> a = SO3<S>::exp(V3(S(0.1), S(0.2), S(0.3)));
    EXPECT_TRUE(SO3<S>::interpolate(a, R, scale).allFinite());
  }
}

TYPED_TEST(LargeAngleTest, LargeAnglePathAgreesWithTheClosedFormsAtItsSwitch) {
  using S = TypeParam;
  using V3 = Eigen::Matrix<S, 3, 1>;
  const S t = S(1) / Tolerance<S>::kEps;  // the switch: t^2 = 1/eps^2
  const S below = std::nextafter(t, S(0)), at = t;
  const V3 w_below = below * axis<S>(), w_at = at * axis<S>();
  // The same rotation to the rounding of the angle (one ulp of t is ~1 rad here, so compare the
  // Jacobians, which depend on t only through bounded functions, and exp's determinant/defect).
  EXPECT_LE((SO3<S>::right_jacobian(w_below) - SO3<S>::right_jacobian(w_at)).cwiseAbs().maxCoeff(),
            S(4) * std::sqrt(Tolerance<S>::kEps));
  EXPECT_TRUE(SO3<S>::is_valid(SO3<S>::exp(w_below), Tolerance<S>::kOnGroup));
  EXPECT_TRUE(SO3<S>::is_valid(SO3<S>::exp(w_at), Tolerance<S>::kOnGroup));
}

// The fused g <- g exp(xi) of the large-angle path (SO3 and SE3 right_multiply_exp: the axis is
// normalised and the small angles' kernels reused) is compose(g, exp(xi)) to rounding, from the
// switch up to |w| near the largest finite scalar.
TYPED_TEST(LargeAngleTest, FusedRightExpIsComposeExp) {
  using S = TypeParam;
  using V3 = Eigen::Matrix<S, 3, 1>;
  const S max = std::numeric_limits<S>::max();
  const typename SE3<S>::Element g{SO3<S>::exp(V3(S(0.3), S(0.1), S(-0.2))), V3(S(1), S(2), S(3))};
  for (const S scale : {S(1) / Tolerance<S>::kEps, S(3e15), std::sqrt(max), max / S(4)}) {
    SCOPED_TRACE(scale);
    const V3 w = scale * axis<S>();
    Eigen::Matrix<S, 3, 3> R = g.R;
    SO3<S>::right_multiply_exp(R, w);
    EXPECT_LE((R - SO3<S>::compose(g.R, SO3<S>::exp(w))).cwiseAbs().maxCoeff(),
              S(16) * Tolerance<S>::kEps);
    typename SE3<S>::Tangent xi;
    xi << w, V3(S(0.5), S(-2), S(1.5));
    typename SE3<S>::Element fused = g;
    SE3<S>::right_multiply_exp(fused, xi);
    const typename SE3<S>::Element plain = SE3<S>::compose(g, SE3<S>::exp(xi));
    EXPECT_LE((fused.R - plain.R).cwiseAbs().maxCoeff(), S(16) * Tolerance<S>::kEps);
    EXPECT_LE((fused.p - plain.p).cwiseAbs().maxCoeff(), S(16) * Tolerance<S>::kEps * S(8));
    // not vacuous: the step moved the pose
    EXPECT_GT((fused.R - g.R).cwiseAbs().maxCoeff(), S(1e-3));
    // Jr(w)^-1 k without the matrix (the axis form of the same terms), where the matrix is finite
    const V3 k(S(0.1), S(0.2), S(-0.3));
    const V3 jk = SO3<S>::right_jacobian_inverse(w) * k;
    if (jk.allFinite()) {
      EXPECT_LE((SO3<S>::apply_right_jacobian_inverse(w, k) - jk).cwiseAbs().maxCoeff(),
                S(256) * Tolerance<S>::kEps * (S(1) + jk.cwiseAbs().maxCoeff()));
    }
    typename SE3<S>::Tangent k6;
    k6 << k, V3(S(0.4), S(0.5), S(0.6));
    const typename SE3<S>::Tangent fused_k = SE3<S>::apply_right_jacobian_inverse(xi, k6);
    EXPECT_EQ(fused_k.template head<3>(), SO3<S>::apply_right_jacobian_inverse(w, k));
    EXPECT_EQ(fused_k.allFinite(), (SE3<S>::right_jacobian_inverse(xi) * k6).allFinite());
  }
}

// Jr^-1(w) = I + W/2 + D W^2 at |w| = 2 pi - delta, against D in long double at the same argument.
template <typename S>
long double exact_D(long double t) {
  return (1.0L - 0.5L * t * (1.0L + std::cos(t)) / std::sin(t)) / (t * t);
}

TYPED_TEST(LargeAngleTest, JacobianInverseNearTwoPi) {
  using S = TypeParam;
  const long double two_pi = 6.283185307179586476925286766559L;
  for (const long double delta : {1e-1L, 1e-2L, 1e-3L, 1e-4L}) {
    const S t = static_cast<S>(two_pi - delta);
    SCOPED_TRACE(static_cast<double>(delta));
    // along a coordinate axis, so that |w| is t exactly: the figure is the algorithm's error, not
    // the conditioning of D in |w| (about t / delta: 6e4 at delta = 1e-4, which would turn one
    // rounding of |w| into 4e-3 relative in float)
    const Eigen::Matrix<S, 3, 1> w(t, S(0), S(0));
    const Eigen::Matrix<S, 3, 3> Ji = SO3<S>::right_jacobian_inverse(w);
    ASSERT_TRUE(Ji.allFinite());
    // the exact matrix at the (rounded) w, in long double
    const Eigen::Matrix<long double, 3, 1> wl = w.template cast<long double>();
    const long double tl = wl.norm();
    Eigen::Matrix<long double, 3, 3> W;
    W << 0, -wl(2), wl(1), wl(2), 0, -wl(0), -wl(1), wl(0), 0;
    const Eigen::Matrix<long double, 3, 3> exact =
        Eigen::Matrix<long double, 3, 3>::Identity() + 0.5L * W + exact_D<S>(tl) * (W * W);
    const long double err =
        (Ji.template cast<long double>() - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
    EXPECT_LE(err, 1e3L * static_cast<long double>(Tolerance<S>::kEps));
    // Jr^-1 Jr = I to the conditioning of Jr there (|Jr^-1| ~ 2 / delta)
    const Eigen::Matrix<S, 3, 3> product = Ji * SO3<S>::right_jacobian(w);
    EXPECT_LE((product - Eigen::Matrix<S, 3, 3>::Identity()).cwiseAbs().maxCoeff(),
              S(64) * Tolerance<S>::kEps * static_cast<S>(2.0L / delta));
    // SE3's blocks use the same D: the rotation block of Jr^-1(xi)
    typename SE3<S>::Tangent xi;
    xi << w, Eigen::Matrix<S, 3, 1>(S(0.3), S(-0.2), S(0.1));
    const typename SE3<S>::Matrix Je = SE3<S>::right_jacobian_inverse(xi);
    ASSERT_TRUE(Je.allFinite());
    EXPECT_LE((Je.template topLeftCorner<3, 3>() - Ji).cwiseAbs().maxCoeff(), S(0));
  }
}

}  // namespace large_angle_test
}  // namespace liedyn
