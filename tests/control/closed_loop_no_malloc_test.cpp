// tests/control/closed_loop_no_malloc_test.cpp: the whole closed loop - trajectory, geometric
// controller, mixer, quadrotor model with motors, drag and wind, stepped by RK4, CG4 and CF4 -
// runs with Eigen's heap forbidden (EIGEN_RUNTIME_NO_MALLOC, asserts live), in float and double;
// the thrust-level vehicle too. The death test is the negative control (an allocation is caught).
// Float follows double along the same closed loop to its precision.
#include <cmath>
#include <cstdio>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "lie/no_malloc.hpp"
#include "liedyn/control/geometric_controller.hpp"
#include "liedyn/control/mixer.hpp"
#include "liedyn/control/trajectory.hpp"
#include "liedyn/integrate/commutator_free.hpp"
#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/integrate/fixed_step.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"
#include "support/tolerances.hpp"

namespace liedyn {
namespace {

using test::NoMallocScope;
using test::Tol;

template <typename S>
using V3 = Eigen::Matrix<S, 3, 1>;

template <typename Scalar>
class ClosedLoopNoMalloc : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ClosedLoopNoMalloc, Scalars, );

/// 500 steps (0.5 s) of the Hummingbird on a figure-eight, in wind; returns the final position.
template <typename S, template <typename> class Method>
V3<S> fly(int steps) {
  using Q = Quadrotor<S>;
  Q q;
  ConstantWind<S> wind;
  wind.velocity = V3<S>(S(2), S(-1), S(0));
  QuadrotorParams<S> p = hummingbird<S>();
  p.body_drag.coefficients = V3<S>(S(0.01), S(0.01), S(0.02));
  Mixer<S, 4> mixer;
  GeometricGains<S> gains;
  FigureEight<S> f8;
  typename Q::State y;
  typename Q::Input u;
  {
    NoMallocScope no_heap;  // building is allocation-free too
    EXPECT_EQ(Q::make(p, wind, q), Status::kOk);
    EXPECT_EQ(make_mixer(q.params(), mixer), Status::kOk);
    gains = pole_placement_gains(p.mass, p.inertia, S(6), S(0.7), S(25), S(0.8));
    f8.center = V3<S>(S(0), S(0), S(-1.5));
    f8.a_x = S(2);
    f8.a_y = S(1);
    f8.omega = S(0.5);
    f8.ramp_duration = S(0.2);
    EXPECT_EQ(q.hover_trim(f8.center, S(0), y, u), Status::kOk);
  }
  FixedStep<Method, Q> loop(q);
  EXPECT_EQ(loop.reset(y, S(0), S(1e-3)), Status::kOk);
  const GeometricControllerParams<S> cp = controller_params(q.params());
  bool all_ok = true;
  {
    NoMallocScope no_heap;
    for (int i = 0; i < steps; ++i) {
      GeometricControlOutput<S> c;
      MixerOutput<S, 4> mo;
      all_ok = all_ok && ok(geometric_control(loop.state(), f8(loop.time()), gains, cp, c));
      const Status st = mixer.mix(c.thrust, c.moment, mo);
      all_ok = all_ok && (st == Status::kOk || st == Status::kSaturated);
      all_ok = all_ok && ok(loop.step(mo.speeds));
      const ImuSample<S> imu = q.imu(loop.state(), mo.speeds, loop.time());
      all_ok = all_ok && imu.specific_force.allFinite();
    }
  }
  EXPECT_TRUE(all_ok);
  return loop.state().g.p;
}

TYPED_TEST(ClosedLoopNoMalloc, FullLoopAllocatesNothing) {
  using S = TypeParam;
  const V3<S> p_rk4 = fly<S, RK4>(500);
  const V3<S> p_cg4 = fly<S, CG4>(500);
  const V3<S> p_cf4 = fly<S, CF4>(500);
  EXPECT_TRUE(p_rk4.allFinite() && p_cg4.allFinite() && p_cf4.allFinite());
  // Three 4th-order methods on the same loop agree to their error (h = 1e-3).
  EXPECT_LE(static_cast<double>((p_rk4 - p_cg4).norm()), 1e-6 + 1e4 * Tol<S>::kEps);
  EXPECT_LE(static_cast<double>((p_rk4 - p_cf4).norm()), 1e-6 + 1e4 * Tol<S>::kEps);
}

TYPED_TEST(ClosedLoopNoMalloc, ThrustLevelVehicleAllocatesNothing) {
  using S = TypeParam;
  using Q = ThrustQuadrotor<S>;
  Q q;
  ASSERT_EQ(Q::make(lee2010<S>(), q), Status::kOk);
  Mixer<S, 4> mixer;
  ASSERT_EQ(make_mixer(q.params(), mixer), Status::kOk);
  const GeometricGains<S> gains = lee2010_gains(q.params().mass);
  const GeometricControllerParams<S> cp = controller_params(q.params());
  typename Q::State y = Q::make_state(SE3<S>::identity(), SE3<S>::Tangent::Zero());
  bool all_ok = true;
  {
    NoMallocScope no_heap;
    for (int i = 0; i < 200; ++i) {
      const S t = S(i) * S(1e-3);
      GeometricControlOutput<S> c;
      MixerOutput<S, 4> mo;
      all_ok = all_ok && ok(geometric_control(y, hold<S>(V3<S>(S(1), S(0), S(-1)), S(0.5)),
                                              gains, cp, c));
      all_ok = all_ok && ok(mixer.mix(c.thrust, c.moment, mo));
      typename Q::State next;
      all_ok = all_ok && ok(CF4<Q>::step(q, y, mo.thrusts, t, S(1e-3), next));
      y = next;
    }
  }
  EXPECT_TRUE(all_ok);
}

TEST(ClosedLoopNoMalloc, FloatFollowsDouble) {
  const V3<float> pf = fly<float, CG4>(500);
  const V3<double> pd = fly<double, CG4>(500);
  const double diff = (pf.cast<double>() - pd).norm();
  std::printf("[ figure   ] closed loop 0.5 s, float vs double final position: %.2e m\n", diff);
  // A stable loop keeps float's rounding (eps_f |p| per step, damped) near its own size.
  EXPECT_LE(diff, 1e3 * Tol<float>::kEps * pd.norm());
}

TEST(ClosedLoopNoMallocDeathTest, AnAllocationIsCaught) {
  EXPECT_DEATH(test::allocate_with_heap_forbidden(), "heap allocation is forbidden");
}

}  // namespace
}  // namespace liedyn
