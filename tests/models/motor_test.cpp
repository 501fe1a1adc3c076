// tests/models/motor_test.cpp: the first-order motors (liedyn/models/motor.hpp) inside the
// quadrotor System, stepped with the body by the library's integrators. A held step command
// gives the linear ODE W' = (W_c - W) / tau, so
//   exact:     W(t_n) = W_c + (W_0 - W_c) exp(-n h / tau)
//   RK4, CF4:  W_n   = W_c + (W_0 - W_c) R(-h / tau)^n,  R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24
// (CF4's vector part is classical RK4). The simulated speeds must equal the discrete solution
// to rounding, and the exact one within |R(z)^n - exp(nz)| |W_0 - W_c| (the method's error).
// Up and down use different time constants (Hummingbird: 0.0125 s up, 0.025 s down).
#include <cmath>
#include <cstdio>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "liedyn/integrate/commutator_free.hpp"
#include "liedyn/integrate/fixed_step.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/models/motor.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"
#include "support/tolerances.hpp"

namespace liedyn {
namespace {

using test::Tol;

template <typename Scalar>
class MotorTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(MotorTest, Scalars, );

double rk4_factor(double z) { return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0; }

struct StepResult {
  double worst_discrete = 0.0;  // |W - discrete| / max(W_c, W_0)
  double worst_exact = 0.0;     // |W - exact|
  double bound_exact = 0.0;     // max |R^n - e^{nz}| |W_0 - W_c|
};

/// Hummingbird in hover trim, then every motor commanded to `command` for 0.1 s.
template <typename S, template <typename> class Method>
StepResult step_response(double command, double h) {
  Quadrotor<S> q;
  EXPECT_EQ(Quadrotor<S>::make(hummingbird<S>(), q), Status::kOk);
  typename Quadrotor<S>::State y0;
  typename Quadrotor<S>::Input u;
  EXPECT_EQ(q.hover_trim(Eigen::Matrix<S, 3, 1>::Zero(), S(0), y0, u), Status::kOk);
  const double W0 = static_cast<double>(u(0));
  const MotorParams<S>& m = q.params().actuator;
  const double Wc = static_cast<double>(m.clamp(S(command)));
  const double tau = static_cast<double>(Wc > W0 ? m.tau_up : m.tau_down);
  const double scale = std::max(Wc, W0);
  FixedStep<Method, Quadrotor<S>> loop(q);
  EXPECT_EQ(loop.reset(y0, S(0), S(h)), Status::kOk);
  const Eigen::Matrix<S, 4, 1> cmd = Eigen::Matrix<S, 4, 1>::Constant(S(command));
  StepResult r;
  const double z = -h / tau;
  const Status st = loop.run(100, cmd, [&](const typename Quadrotor<S>::State& y, S t,
                                           std::int64_t n) noexcept {
    const double discrete = Wc + (W0 - Wc) * std::pow(rk4_factor(z), static_cast<double>(n));
    const double exact = Wc + (W0 - Wc) * std::exp(-static_cast<double>(t) / tau);
    const double exact_motor = static_cast<double>(m.step_response(S(W0), S(command), t));
    for (int i = 0; i < 4; ++i) {
      const double W = static_cast<double>(y.x(6 + i));
      r.worst_discrete = std::max(r.worst_discrete, std::abs(W - discrete) / scale);
      r.worst_exact = std::max(r.worst_exact, std::abs(W - exact));
    }
    r.bound_exact = std::max(r.bound_exact, std::abs(discrete - exact));
    // MotorParams::step_response is the same exponential.
    EXPECT_NEAR(exact_motor, exact, 64.0 * Tol<S>::kEps * scale);
  });
  EXPECT_EQ(st, Status::kOk);
  return r;
}

template <typename S>
void check_step(double command, const char* what) {
  const double h = 1e-3;
  for (int method = 0; method < 2; ++method) {
    const StepResult r = method == 0 ? step_response<S, RK4>(command, h)
                                     : step_response<S, CF4>(command, h);
    std::printf("[ figure   ] motor step %s, %s, max |W - exact| %.3e rad/s (method bound %.3e), "
                "|W - discrete|/max(W_c, W_0) %.3e, %s\n",
                what, method == 0 ? "RK4" : "CF4", r.worst_exact, r.bound_exact,
                r.worst_discrete, sizeof(S) == sizeof(float) ? "float" : "double");
    // Rounding of 100 steps of an O(1) update, relative.
    EXPECT_LE(r.worst_discrete, 100.0 * 16.0 * Tol<S>::kEps);
    EXPECT_LE(r.worst_exact, 2.0 * r.bound_exact + 100.0 * 16.0 * Tol<S>::kEps * 838.0);
  }
}

TYPED_TEST(MotorTest, StepUpFollowsTheFirstOrderResponse) {
  check_step<TypeParam>(700.0, "up 453 -> 700 (tau_up 0.0125 s)");
}

TYPED_TEST(MotorTest, StepDownFollowsTheFirstOrderResponse) {
  check_step<TypeParam>(200.0, "down 453 -> 200 (tau_down 0.025 s)");
}

TYPED_TEST(MotorTest, CommandsBeyondTheLimitsAreClamped) {
  check_step<TypeParam>(5000.0, "up 453 -> 5000 (clamped to 838)");
  check_step<TypeParam>(-100.0, "down 453 -> -100 (clamped to 0)");
}

TYPED_TEST(MotorTest, RatesUseTheTimeConstantOfTheirDirection) {
  using S = TypeParam;
  MotorParams<S> m;
  m.tau_up = S(0.01);
  m.tau_down = S(0.04);
  m.speed_min = S(100);
  m.speed_max = S(900);
  ASSERT_EQ(m.validate(), Status::kOk);
  EXPECT_NEAR(static_cast<double>(m.rate(S(500), S(600))), 100.0 / 0.01, Tol<S>::kIdentity * 1e4);
  EXPECT_NEAR(static_cast<double>(m.rate(S(500), S(400))), -100.0 / 0.04, Tol<S>::kIdentity * 1e4);
  EXPECT_NEAR(static_cast<double>(m.rate(S(500), S(5))), -400.0 / 0.04, Tol<S>::kIdentity * 1e4);
  EXPECT_NEAR(static_cast<double>(m.rate(S(500), S(500))), 0.0, 0.0);
  MotorParams<S> bad = m;
  bad.tau_down = S(-1);
  EXPECT_EQ(bad.validate(), Status::kInvalidArgument);
  bad = m;
  bad.speed_max = S(50);
  EXPECT_EQ(bad.validate(), Status::kInvalidArgument);
  bad = m;
  bad.tau_up = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(bad.validate(), Status::kNotFinite);
}

}  // namespace
}  // namespace liedyn
