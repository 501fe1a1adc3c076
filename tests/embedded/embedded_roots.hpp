// tests/embedded/embedded_roots.hpp: the steps the bare-metal images run (docs/embedded.md), in
// float, shared by bare_metal_step.cpp (the size and stack image, newlib nosys) and qemu_step.cpp
// (the image run under QEMU, and the same code built for the host to compare with). Built
// through the checked builders: (1) a rigid body with gravity, stepped with every integrator, and
// (2) the Crazyflie quadrotor with its motors, the geometric controller and the mixer, where one
// control step is controller + mixer + one integrator step (CG4, RK4). Each step is a noinline
// root function `embedded_root_<vehicle>_<method>`: cmake/ci_arm.sh reads each root's worst stack
// depth from the call graph (-fcallgraph-info=su).
#pragma once

#include <cstdint>

#include "liedyn/control/geometric_controller.hpp"
#include "liedyn/control/mixer.hpp"
#include "liedyn/control/trajectory.hpp"
#include "liedyn/liedyn.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"

namespace embedded {

using liedyn::Status;
using SE3f = liedyn::SE3<float>;
using Vector3f = Eigen::Matrix<float, 3, 1>;
using Matrix3f = Eigen::Matrix<float, 3, 3>;
using Vector6f = Eigen::Matrix<float, 6, 1>;

// ---- a rigid body with gravity, driven by a body wrench ----------------------------------------
using RigidBody = liedyn::EulerPoincare<SE3f, liedyn::Inertia<SE3f>, liedyn::UniformGravity<SE3f>,
                                        liedyn::InputMatrix<SE3f, 6>>;
using RigidState = RigidBody::State;
using Wrench = RigidBody::Input;

inline Status make_rigid_body(RigidBody& out) noexcept {
  liedyn::Inertia<SE3f> inertia;
  Matrix3f Jc = Matrix3f::Zero();
  Jc.diagonal() << 0.0820f, 0.0845f, 0.1377f;  // Lee et al. 2010, Sec. IV [kg m^2]
  Status st = liedyn::rigid_body_inertia(4.34f, Jc, inertia);
  if (!liedyn::ok(st)) return st;
  liedyn::UniformGravity<SE3f> gravity;
  st = liedyn::UniformGravity<SE3f>::make(4.34f, Vector3f::Zero().eval(), gravity);
  if (!liedyn::ok(st)) return st;
  liedyn::InputMatrix<SE3f, 6> forces;
  st = liedyn::InputMatrix<SE3f, 6>::make(Eigen::Matrix<float, 6, 6>::Identity(), forces);
  if (!liedyn::ok(st)) return st;
  out = RigidBody(inertia, gravity, forces);
  return Status::kOk;
}

#define LIEDYN_EMBEDDED_ROOT(name, Method, System)                                           \
  inline __attribute__((noinline)) Status embedded_root_##name(                              \
      const System& s, const System::State& y, const System::Input& u, float t, float h,     \
      System::State& out) noexcept {                                                         \
    return liedyn::Method<System>::step(s, y, u, t, h, out);                                 \
  }

LIEDYN_EMBEDDED_ROOT(rigid_body_rk4, RK4, RigidBody)
LIEDYN_EMBEDDED_ROOT(rigid_body_rk4_projected, RK4Projected, RigidBody)
LIEDYN_EMBEDDED_ROOT(rigid_body_lie_euler, LieEuler, RigidBody)
LIEDYN_EMBEDDED_ROOT(rigid_body_cg3, CG3, RigidBody)
LIEDYN_EMBEDDED_ROOT(rigid_body_cg4, CG4, RigidBody)
LIEDYN_EMBEDDED_ROOT(rigid_body_cf4, CF4, RigidBody)
LIEDYN_EMBEDDED_ROOT(rigid_body_rkmk4, RKMK4, RigidBody)

using RigidStep = Status (*)(const RigidBody&, const RigidState&, const Wrench&, float, float,
                             RigidState&) noexcept;

// An up-counting timestamp for the step loops (cycles, timer ticks), or nullptr for none.
using Clock = std::uint32_t (*)() noexcept;

// A hover-like loop: thrust cancels gravity, a small torque spins the body. `y` is the final
// state; `elapsed` the clock's count over the steps alone (0 without a clock).
inline std::uint32_t run_rigid_body(RigidStep step, int steps, RigidState& y, Clock clock,
                                    std::uint32_t& elapsed) noexcept {
  elapsed = 0u;
  RigidBody body;
  if (!liedyn::ok(make_rigid_body(body))) return 1u;
  y = RigidState{SE3f::identity(), Vector6f::Zero()};
  Wrench u;
  u << 0.01f, -0.02f, 0.005f, 0.0f, 0.0f, -4.34f * 9.80665f;
  const float dt = 0.002f;
  std::uint32_t failures = 0;
  const std::uint32_t start = clock != nullptr ? clock() : 0u;
  for (int n = 0; n < steps; ++n) {
    RigidState next;
    if (liedyn::ok(step(body, y, u, static_cast<float>(n) * dt, dt, next))) {
      y = next;
    } else {
      ++failures;
    }
  }
  if (clock != nullptr) elapsed = clock() - start;
  return failures;
}

// ---- the quadrotor in closed loop: controller, mixer, motors, one step --------------------------
using Quad = liedyn::Quadrotor<float>;
using QuadState = Quad::State;

struct QuadLoop {
  Quad vehicle;
  liedyn::Mixer<float, 4> mixer;
  liedyn::GeometricGains<float> gains;
  liedyn::GeometricControllerParams<float> model;
  liedyn::FigureEight<float> path;
};

inline Status make_quad_loop(QuadLoop& out) noexcept {
  const liedyn::QuadrotorParams<float> p = liedyn::crazyflie2<float>();
  Status st = Quad::make(p, out.vehicle);
  if (!liedyn::ok(st)) return st;
  st = liedyn::make_mixer(p, out.mixer);
  if (!liedyn::ok(st)) return st;
  out.gains = liedyn::lee2010_gains(p.mass);
  out.model = liedyn::controller_params(p);
  out.path.center = Vector3f(0.0f, 0.0f, -1.0f);
  out.path.ramp_duration = 2.0f;
  return Status::kOk;
}

// One control period: the controller and the mixer on the sampled state, then one step with the
// rotor-speed command held. kSaturated from the mixer is not an error (the command is usable).
#define LIEDYN_EMBEDDED_QUAD_ROOT(name, Method)                                                 \
  inline __attribute__((noinline)) Status embedded_root_##name(                                 \
      const QuadLoop& loop, const QuadState& y, float t, float h, QuadState& out) noexcept {     \
    liedyn::GeometricControlOutput<float> c;                                                    \
    Status st = liedyn::geometric_control(y, loop.path(t), loop.gains, loop.model, c);          \
    if (!liedyn::ok(st)) return st;                                                             \
    liedyn::Mixer<float, 4>::Output m;                                                          \
    st = loop.mixer.mix(c.thrust, c.moment, m);                                                 \
    if (!liedyn::ok(st) && st != Status::kSaturated) return st;                                 \
    return liedyn::Method<Quad>::step(loop.vehicle, y, m.speeds, t, h, out);                    \
  }

LIEDYN_EMBEDDED_QUAD_ROOT(quadrotor_control_cg4, CG4)
LIEDYN_EMBEDDED_QUAD_ROOT(quadrotor_control_rk4, RK4)

using QuadStep = Status (*)(const QuadLoop&, const QuadState&, float, float, QuadState&) noexcept;

// The closed loop from the hover trim at the path's centre; `y`, `elapsed` as run_rigid_body.
inline std::uint32_t run_quad(QuadStep step, int steps, QuadState& y, Clock clock,
                              std::uint32_t& elapsed) noexcept {
  elapsed = 0u;
  QuadLoop loop;
  if (!liedyn::ok(make_quad_loop(loop))) return 1u;
  Quad::Input u;
  if (!liedyn::ok(loop.vehicle.hover_trim(loop.path.center, 0.0f, y, u))) return 1u;
  const float dt = 0.002f;
  std::uint32_t failures = 0;
  const std::uint32_t start = clock != nullptr ? clock() : 0u;
  for (int n = 0; n < steps; ++n) {
    QuadState next;
    if (liedyn::ok(step(loop, y, static_cast<float>(n) * dt, dt, next))) {
      y = next;
    } else {
      ++failures;
    }
  }
  if (clock != nullptr) elapsed = clock() - start;
  return failures;
}

// Every root with its name, in the order the images run them.
struct NamedRigidStep {
  const char* name;
  RigidStep step;
};
struct NamedQuadStep {
  const char* name;
  QuadStep step;
};
inline constexpr NamedRigidStep kRigidRoots[] = {
    {"rigid_body_rk4", embedded_root_rigid_body_rk4},
    {"rigid_body_rk4_projected", embedded_root_rigid_body_rk4_projected},
    {"rigid_body_lie_euler", embedded_root_rigid_body_lie_euler},
    {"rigid_body_cg3", embedded_root_rigid_body_cg3},
    {"rigid_body_cg4", embedded_root_rigid_body_cg4},
    {"rigid_body_cf4", embedded_root_rigid_body_cf4},
    {"rigid_body_rkmk4", embedded_root_rigid_body_rkmk4}};
inline constexpr NamedQuadStep kQuadRoots[] = {
    {"quadrotor_control_cg4", embedded_root_quadrotor_control_cg4},
    {"quadrotor_control_rk4", embedded_root_quadrotor_control_rk4}};

}  // namespace embedded
