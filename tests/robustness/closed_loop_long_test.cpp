// tests/robustness/closed_loop_long_test.cpp: the long runs of docs/embedded.md#5-long-runs (label
// `long`; cmake/ci_long.sh configures with -DLIEDYN_LONG_TESTS=ON and runs `ctest -L long`).
//   * 1e7 fixed steps (dt = 2 ms, 20,000 s) of the closed-loop quadrotor on the figure-eight
//     (tests/robustness/closed_loop_support.hpp), with CG4 (no re-projection) and RK4
//     (re-projected every 50 steps), in double: the rotation stays on the
//     group, the tracking error stays bounded after the ramp, and a second run gives bitwise the
//     same states over its first 1e6 steps (kDeterminismSteps: a read of uninitialised or
//     stale memory shows within them; running the copy all the way doubled the CI step's cost).
//   * 1e8 steps of a float closed loop (a rate loop on the thrust-level Lee 2010 vehicle, RK4)
//     under FixedStep's default re-projection: the rotation stays far inside the on-group
//     tolerance.
//   * 1e6 steps (dt = 10 ms, 10,000 s) of the ideal-fluid airship pendulum with CG4: the
//     relative energy drift stays at the integrator's level, growing no faster than linearly
//     from its value after 1e5 steps.
// Figures and times are printed (docs/embedded.md, "Long runs").
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include <Eigen/Core>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/integrate/fixed_step.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/models/rotor.hpp"
#include "robustness/closed_loop_support.hpp"

namespace liedyn {
namespace test {
namespace {

constexpr std::int64_t kQuadSteps = 10000000;
constexpr std::int64_t kCheckEvery = 1000000;
constexpr std::int64_t kDeterminismSteps = 1000000;

template <typename State>
bool same_bits(const State& a, const State& b) {
  return std::memcmp(&a.g, &b.g, sizeof a.g) == 0 && std::memcmp(&a.x, &b.x, sizeof a.x) == 0;
}

template <template <typename> class Method>
void quad_long_run(const char* name, int project_every, double orthogonality_bound) {
  using Loop = QuadFigureEight<double, Method>;
  const double dt = Loop::kDt;
  Loop a(project_every), b(project_every);
  const auto start = std::chrono::steady_clock::now();
  // The ramp and the first laps: the worst error is measured from 10 s on.
  ASSERT_EQ(a.run_to(10.0), Status::kOk);
  ASSERT_EQ(b.run_to(10.0), Status::kOk);
  a.reset_worst();
  double worst_orth = 0.0;
  for (std::int64_t n = kCheckEvery; n <= kQuadSteps; n += kCheckEvery) {
    const double t = static_cast<double>(n) * dt;
    ASSERT_EQ(a.run_to(t), Status::kOk) << name << " at step " << n;
    if (n <= kDeterminismSteps) {
      ASSERT_EQ(b.run_to(t), Status::kOk) << name << " at step " << n;
      ASSERT_TRUE(same_bits(a.state(), b.state())) << name << ": runs differ at step " << n;
    }
    worst_orth = std::max(worst_orth, a.orthogonality());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double steps_run = static_cast<double>(a.steps() + b.steps());
  std::printf("[long] quad %s: %lld steps, a second run of %lld, in %.1f s (%.2f us/step incl. "
              "controller); max |R^T R - I| %.3e, worst tracking error after 10 s %.3e m, final "
              "%.3e m; the runs bitwise identical over the second one's steps\n",
              name, static_cast<long long>(a.steps()), static_cast<long long>(b.steps()), seconds,
              1e6 * seconds / steps_run, worst_orth, a.worst_error(), a.tracking_error());
  EXPECT_EQ(a.steps(), kQuadSteps);
  EXPECT_LT(worst_orth, orthogonality_bound) << name;
  EXPECT_LT(a.worst_error(), 1e-3) << name;
}

// CG4 keeps R on the group by construction: after 1e7 steps only rounding (a random walk of
// ~eps per step, ~1e-12) remains, far inside 1e-10.
TEST(ClosedLoopLong, QuadrotorCG4TenMillionSteps) { quad_long_run<CG4>("CG4", 0, 1e-10); }
// RK4 leaves the group by O(h^5) a step; re-projected every 50 steps it stays at rounding.
TEST(ClosedLoopLong, QuadrotorRK4TenMillionSteps) { quad_long_run<RK4>("RK4", 50, 1e-10); }

// A float closed loop of 1e8 steps under FixedStep's default re-projection (every
// kDefaultProjectionInterval steps, 45 in float, derived from epsilon): the Lee 2010 vehicle,
// thrust-level, with gravity off and its body rate held by a rate loop at a tumbling set point
// (0.3, -0.2, 1.0) rad/s, so R turns without rest for 1e8 steps of 2 ms (200,000 s), stepped by
// RK4, which leaves the group at every step. The rate loop (M = J k (w_d - w) + w x J w, zero
// collective thrust) keeps each step cheap, so the run fits the long step's budget; the flagship's
// figure-eight loop in float costs 2.4 us a step (its reference evaluates sin and cos of
// omega t ~ 1e5 rad). Without re-projection the same loop is run for 1e7 steps for comparison.
struct FloatRateLoop {
  using Quad = ThrustQuadrotor<float>;
  using State = Quad::State;
  using Input = Quad::Input;
  Quad quad;
  Eigen::Matrix4f allocation_inverse;  // (T, M) -> rotor thrusts
  Eigen::Matrix3f J;
  Eigen::Vector3f w_d{0.3f, -0.2f, 1.0f};
  Status status = Status::kOk;

  FloatRateLoop() {
    QuadrotorParams<float, Actuation::kRotorThrust, 4> p = lee2010<float>();
    p.gravity = 0.0f;
    status = Quad::make(p, quad);
    allocation_inverse = thrust_moment_matrix<float, 4>(p.rotors).inverse();
    J = p.inertia;
  }
  Input command(const State& y) const noexcept {
    const Eigen::Vector3f w = Quad::twist(y).head<3>();
    const Eigen::Vector3f M = J * (20.0f * (w_d - w)) + w.cross(J * w);
    Eigen::Vector4f tm;
    tm << 0.0f, M;
    return allocation_inverse * tm;
  }
  // Runs n steps from the set point with re-projection every `project_every` steps (negative:
  // FixedStep's default); returns the largest max |R^T R - I| seen (sampled every 997 steps, a
  // prime, so every phase of the projection interval is seen) and the final rate error.
  Status run(std::int64_t n, int project_every, double& worst_orth, double& rate_error) const {
    FixedStep<RK4, Quad> loop(quad);
    Quad::Tangent xi;
    xi << w_d, Eigen::Vector3f::Zero();
    const State y0 = Quad::make_state(SE3<float>::identity(), xi);
    Status st = loop.reset(y0, 0.0f, 0.002f);
    if (ok(st) && project_every >= 0) st = loop.set_projection_every(project_every);
    if (!ok(st)) return st;
    worst_orth = 0.0;
    const auto law = [this](const State& y, float) noexcept -> Input { return command(y); };
    st = loop.run(n, law, [&worst_orth](const State& y, float, std::int64_t k) noexcept {
      if (k % 997 != 0) return;
      const Eigen::Matrix3d R = y.g.R.cast<double>();
      worst_orth = std::max(worst_orth,
                            (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff());
    });
    rate_error = static_cast<double>((Quad::twist(loop.state()).head<3>() - w_d).norm());
    return st;
  }
};

TEST(ClosedLoopLong, FloatRateLoopHundredMillionStepsDefaultProjection) {
  const FloatRateLoop loop;
  ASSERT_EQ(loop.status, Status::kOk);
  const auto start = std::chrono::steady_clock::now();
  double orth = 0.0, rate_error = 0.0;
  ASSERT_EQ(loop.run(100000000, -1, orth, rate_error), Status::kOk);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double orth_off = 0.0, rate_error_off = 0.0;
  ASSERT_EQ(loop.run(10000000, 0, orth_off, rate_error_off), Status::kOk);
  const double kOnGroup = static_cast<double>(Tolerance<float>::kOnGroup);
  std::printf("[long] float rate loop, RK4, default re-projection (every %d steps): 1e8 steps in "
              "%.1f s (%.3f us/step); max |R^T R - I| %.3e (kOnGroup %.3e), rate error %.3e "
              "rad/s; without re-projection, after 1e7 steps: %.3e\n",
              FixedStep<RK4, FloatRateLoop::Quad>::kDefaultProjectionInterval, seconds,
              1e6 * seconds / 1e8, orth, kOnGroup, rate_error, orth_off);
  EXPECT_LT(orth, 1e-3 * kOnGroup);
  EXPECT_LT(rate_error, 1e-4);
  EXPECT_GT(orth_off, orth);  // the default is what keeps it there
}

TEST(ClosedLoopLong, AirshipIdealFluidMillionSteps) {
  ShipPendulum<double, CG4> ship(0.01);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(ship.run_steps(100000), Status::kOk);
  const double drift_1e5 = ship.relative_energy_drift();
  ASSERT_EQ(ship.run_steps(900000), Status::kOk);
  const double drift_1e6 = ship.relative_energy_drift();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[long] airship CG4 dt = 0.01 s: relative energy drift %.3e after 1e5 steps, "
              "%.3e after 1e6 steps (%.1f s, %.2f us/step)\n",
              drift_1e5, drift_1e6, seconds, seconds);
  EXPECT_GT(ship.disturbance_energy(), 0.0);
  EXPECT_LT(drift_1e6, 1e-5);
  // At most linear growth (10x over 10x the time), with a factor 2 of slack: not exponential.
  EXPECT_LT(drift_1e6, 20.0 * drift_1e5);
}

}  // namespace
}  // namespace test
}  // namespace liedyn
