// tests/fuzz/fuzz_liedyn.cpp: the libFuzzer harness of liedyn (docs/embedded.md#4-fuzzing).
// Arbitrary bytes become scalars, states, parameters, inputs and step sizes, in float and double,
// and are handed to: the groups' exp/log/Jacobians (SO3, SE3), the checked builders of the
// mechanics (Inertia, gravity, buoyancy, input matrix) and EulerPoincare::acceleration, every
// integrator's step (held input and sampled input signal), the quadrotor (Quadrotor::make from
// perturbed parameters, the mixer, the geometric controller, a CG4 step with any command), its
// hover trim, the trajectories, the added-mass builders, the thrust-level quadrotor, the airship
// (make from perturbed parameters, RK4 and CG4 steps), a closed loop in FixedStep with a
// state-feedback law, and linearize. The
// harness itself asserts the contract of docs/design.md#errors and traps (__builtin_trap) on a
// violation:
//   * a builder or a step that returns kOk wrote only finite numbers;
//   * a builder or a step that fails leaves its output bit-for-bit untouched;
//   * a non-finite time, step, state or input, h <= 0, or R far off SO(3) is never kOk;
//   * in the "valid" mode (every number drawn finite and bounded, parameters physical, the state
//     on the group) the groups' identities hold to a loose tolerance, the acceleration is finite,
//     a step returns kOk or kDiverged (never a rejection of good data), Lie-group steps stay on
//     the group, and a step is deterministic (two calls agree bitwise).
// Crashes, hangs (libFuzzer -timeout) and sanitizer reports (ASan, UBSan with
// -fno-sanitize-recover=all) are findings too. Build and run: cmake/ci_fuzz.sh.
//
// Input layout: byte 0 selects the target (kTargets below), byte 1 the flags (bit 0: double,
// bit 1: valid mode); the rest is read by FuzzedDataProvider (integers from the end, raw bytes
// from the front). In wild mode a scalar is one of 16 special values (0, -0, +-1, +-inf, NaN,
// the smallest subnormal, the largest finite, eps, pi and pi - sqrt(eps), ...) or raw bits.
// Seeds: tests/fuzz/corpus/ (one per target family, see tests/fuzz/README.md).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/LU>
#include <fuzzer/FuzzedDataProvider.h>

#include "liedyn/analysis/linearize.hpp"
#include "liedyn/control/geometric_controller.hpp"
#include "liedyn/control/mixer.hpp"
#include "liedyn/control/trajectory.hpp"
#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/integrate/commutator_free.hpp"
#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/integrate/fixed_step.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/integrate/rkmk.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"
#include "liedyn/lie/state_space.hpp"
#include "liedyn/mechanics/buoyancy.hpp"
#include "liedyn/mechanics/euler_poincare.hpp"
#include "liedyn/mechanics/forces.hpp"
#include "liedyn/mechanics/gravity.hpp"
#include "liedyn/mechanics/inertia.hpp"
#include "liedyn/mechanics/potential.hpp"
#include "liedyn/models/added_mass.hpp"
#include "liedyn/models/airship.hpp"
#include "liedyn/models/airship_presets.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"

#define FUZZ_CHECK(cond)                                                              \
  do {                                                                                \
    if (!(cond)) {                                                                    \
      std::fprintf(stderr, "fuzz_liedyn: property violated at %s:%d: %s\n", __FILE__, \
                   __LINE__, #cond);                                                  \
      __builtin_trap();                                                               \
    }                                                                                 \
  } while (0)

namespace {

using liedyn::Status;
using liedyn::Tolerance;

// ---- decoding ----------------------------------------------------------------------------------

template <typename S>
class Decoder {
 public:
  Decoder(FuzzedDataProvider& fdp, bool valid) : fdp_(fdp), valid_(valid) {}
  bool valid() const { return valid_; }

  /// Any scalar (wild) or a uniform one in [-bound, bound] (valid).
  S any(S bound) {
    if (valid_) return bound * (S(2) * unit() - S(1));
    return wild();
  }
  /// A physical parameter: log-uniform in [lo, hi] (valid), anything (wild).
  S positive(S lo, S hi) {
    if (!valid_) return wild();
    using std::exp;
    using std::log;
    return exp(log(lo) + (log(hi) - log(lo)) * unit());
  }
  /// A step size: (0, hi] (valid), anything (wild).
  S step(S hi) {
    if (!valid_) return wild();
    return hi * (S(1) + S(4095) * unit()) / S(4096);
  }
  template <int N>
  Eigen::Matrix<S, N, 1> vec(S bound) {
    Eigen::Matrix<S, N, 1> v;
    for (int i = 0; i < N; ++i) v(i) = any(bound);
    return v;
  }
  template <int R, int C>
  Eigen::Matrix<S, R, C> mat(S bound) {
    Eigen::Matrix<S, R, C> m;
    for (int j = 0; j < C; ++j) {
      for (int i = 0; i < R; ++i) m(i, j) = any(bound);
    }
    return m;
  }
  /// A rotation: exp of a bounded vector, perturbed by at most kOnGroup / 16 per entry (valid);
  /// in wild mode mostly an arbitrary 3x3 matrix, sometimes a true rotation.
  Eigen::Matrix<S, 3, 3> rotation() {
    if (!valid_ && fdp_.ConsumeBool()) return mat<3, 3>(S(1));
    Eigen::Matrix<S, 3, 3> R = liedyn::SO3<S>::exp(vec<3>(S(4)));
    if (valid_) {
      const S d = S(Tolerance<S>::kOnGroup) / S(16);
      for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) R(i, j) += d * (S(2) * unit() - S(1));
      }
    }
    return R;
  }
  std::uint8_t byte() { return fdp_.ConsumeIntegral<std::uint8_t>(); }

 private:
  S unit() {
    return static_cast<S>(fdp_.ConsumeIntegral<std::uint16_t>()) / S(65535);
  }
  S wild() {
    using L = std::numeric_limits<S>;
    const std::uint8_t kind = fdp_.ConsumeIntegral<std::uint8_t>();
    switch (kind % 20) {
      case 0: return S(0);
      case 1: return -S(0);
      case 2: return S(1);
      case 3: return S(-1);
      case 4: return L::infinity();
      case 5: return -L::infinity();
      case 6: return L::quiet_NaN();
      case 7: return L::denorm_min();
      case 8: return L::max();
      case 9: return -L::max();
      case 10: return L::epsilon();
      case 11: return S(3.14159265358979323846L);
      case 12: return S(3.14159265358979323846L) - S(Tolerance<S>::kSqrtEps);
      case 13: return L::min();
      default: {
        using Bits = std::conditional_t<sizeof(S) == 4, std::uint32_t, std::uint64_t>;
        const Bits bits = fdp_.ConsumeIntegral<Bits>();
        S x;
        std::memcpy(&x, &bits, sizeof x);
        return x;
      }
    }
  }
  FuzzedDataProvider& fdp_;
  bool valid_;
};

template <typename T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

template <typename T>
void fill_sentinel(T& x) {
  std::memset(&x, 0x5a, sizeof(T));
}

template <typename S>
bool finite_scalar(S x) {
  return std::isfinite(x);
}

/// max |R^T R - I| and det R, computed here (not with the library's is_valid).
template <typename S>
bool far_off_rotation(const Eigen::Matrix<S, 3, 3>& R) {
  if (!R.allFinite()) return true;
  const Eigen::Matrix<S, 3, 3> E = R.transpose() * R - Eigen::Matrix<S, 3, 3>::Identity();
  return E.cwiseAbs().maxCoeff() > S(2) * S(Tolerance<S>::kOnGroup) || R.determinant() < S(0.5);
}

// ---- target: the groups ------------------------------------------------------------------------

template <typename S>
void fuzz_so3(Decoder<S>& d) {
  using G = liedyn::SO3<S>;
  const S loose = S(Tolerance<S>::kSqrtEps);
  const typename G::Tangent w = d.template vec<3>(S(8));
  const typename G::Element R = G::exp(w);
  const typename G::Tangent phi = G::log(R);
  const typename G::Element A = d.rotation();
  const typename G::Tangent a = G::log(A);
  const typename G::Matrix Jr = G::right_jacobian(w);
  const typename G::Matrix Jri = G::right_jacobian_inverse(w);
  const typename G::Element P = G::project(A);
  const typename G::Element I = G::interpolate(A, R, d.any(S(2)));
  static_cast<void>(I);
  if (!d.valid()) return;
  FUZZ_CHECK(G::is_valid(R, Tolerance<S>::kOnGroup));
  FUZZ_CHECK(phi.allFinite() && a.allFinite());
  FUZZ_CHECK(phi.norm() <= S(3.14159265358979323846L) * (S(1) + loose));
  FUZZ_CHECK((G::exp(phi) - R).cwiseAbs().maxCoeff() <= loose);
  FUZZ_CHECK((G::exp(a) - A).cwiseAbs().maxCoeff() <= S(Tolerance<S>::kOnGroup));
  FUZZ_CHECK(G::is_valid(P, S(64) * S(Tolerance<S>::kEps)));
  if (w.norm() < S(3)) {  // inside the principal ball: log inverts exp; Jr^-1 is bounded
    FUZZ_CHECK((phi - w).norm() <= loose * (S(1) + w.norm()));
    FUZZ_CHECK((Jr * Jri - G::Matrix::Identity()).cwiseAbs().maxCoeff() <= loose);
  }
}

template <typename S>
void fuzz_se3(Decoder<S>& d) {
  using G = liedyn::SE3<S>;
  const S loose = S(Tolerance<S>::kSqrtEps);
  typename G::Tangent xi;
  xi << d.template vec<3>(S(8)), d.template vec<3>(S(100));
  const typename G::Element X = G::exp(xi);
  const typename G::Tangent z = G::log(X);
  const typename G::Element Y{d.rotation(), d.template vec<3>(S(100))};
  const typename G::Tangent y = G::log(Y);
  const typename G::Matrix Jl = G::left_jacobian(xi);
  const typename G::Matrix Jli = G::left_jacobian_inverse(xi);
  const typename G::Matrix Ad = G::Ad(Y);
  const typename G::Element P = G::project(Y);
  static_cast<void>(Ad);
  static_cast<void>(P);
  if (!d.valid()) return;
  FUZZ_CHECK(G::is_valid(X, Tolerance<S>::kOnGroup));
  FUZZ_CHECK(z.allFinite() && y.allFinite());
  const typename G::Element X2 = G::exp(z);
  const S scale = S(1) + X.p.norm();
  FUZZ_CHECK((X2.R - X.R).cwiseAbs().maxCoeff() <= loose);
  FUZZ_CHECK((X2.p - X.p).norm() <= S(64) * loose * scale);
  const typename G::Element Y2 = G::exp(y);
  FUZZ_CHECK((Y2.R - Y.R).cwiseAbs().maxCoeff() <= S(Tolerance<S>::kOnGroup));
  if (xi.template head<3>().norm() < S(3)) {
    FUZZ_CHECK((z - xi).norm() <= S(64) * loose * (S(1) + xi.norm()));
    FUZZ_CHECK((Jl * Jli - G::Matrix::Identity()).cwiseAbs().maxCoeff() <=
               S(64) * loose * (S(1) + xi.norm()));
  }
}

// ---- target: the mechanics ---------------------------------------------------------------------

template <typename Group>
struct Bodies;

/// SE3: a rigid body with gravity and buoyancy, driven by a 6x4 input matrix.
template <typename S>
struct Bodies<liedyn::SE3<S>> {
  using Group = liedyn::SE3<S>;
  using Potential =
      liedyn::PotentialSum<Group, liedyn::UniformGravity<Group>, liedyn::Buoyancy<Group>>;
  using Forces = liedyn::InputMatrix<Group, 4>;
  using System = liedyn::EulerPoincare<Group, liedyn::Inertia<Group>, Potential, Forces>;

  static Status build(Decoder<S>& d, System& out) {
    using V3 = Eigen::Matrix<S, 3, 1>;
    using M3 = Eigen::Matrix<S, 3, 3>;
    const S m = d.positive(S(0.01), S(100));
    M3 Jc;
    if (d.valid()) {
      const M3 Q = liedyn::SO3<S>::exp(d.template vec<3>(S(4)));
      const V3 diag(d.positive(S(1e-3), S(10)), d.positive(S(1e-3), S(10)),
                    d.positive(S(1e-3), S(10)));
      Jc = Q * diag.asDiagonal() * Q.transpose();
      Jc = (S(0.5) * (Jc + Jc.transpose())).eval();
    } else {
      Jc = d.template mat<3, 3>(S(1));
    }
    const V3 r = d.template vec<3>(S(0.5));
    liedyn::Inertia<Group> inertia;
    const liedyn::Inertia<Group> before = inertia;
    const Status si = liedyn::rigid_body_inertia(m, Jc, r, inertia);
    check_builder(si, inertia, before);
    if (liedyn::ok(si)) {
      FUZZ_CHECK(inertia.matrix().allFinite() && inertia.inverse().allFinite());
    }
    // The general builder on an arbitrary matrix, too.
    {
      liedyn::Inertia<Group> raw;
      const liedyn::Inertia<Group> raw_before = raw;
      const Status sr = liedyn::Inertia<Group>::make(d.template mat<6, 6>(S(10)), raw);
      check_builder(sr, raw, raw_before);
      if (liedyn::ok(sr)) FUZZ_CHECK(raw.matrix().allFinite() && raw.inverse().allFinite());
    }
    liedyn::UniformGravity<Group> gravity;
    const auto gravity_before = gravity;
    const V3 g_n = d.valid() ? liedyn::ned_gravity<S>() : d.template vec<3>(S(10));
    const Status sg = liedyn::UniformGravity<Group>::make(m, r, g_n, gravity);
    check_builder(sg, gravity, gravity_before);
    if (liedyn::ok(sg)) FUZZ_CHECK(gravity.force().allFinite() && gravity.point().allFinite());
    liedyn::Buoyancy<Group> buoyancy;
    const auto buoyancy_before = buoyancy;
    const Status sb = liedyn::Buoyancy<Group>::make(d.positive(S(0.01), S(2)), d.positive(S(1e-3), S(10)),
                                                    d.template vec<3>(S(0.5)), g_n, buoyancy);
    check_builder(sb, buoyancy, buoyancy_before);
    if (liedyn::ok(sb)) FUZZ_CHECK(buoyancy.force().allFinite() && buoyancy.point().allFinite());
    Forces forces;
    const Forces forces_before = forces;
    const Status sf = Forces::make(d.template mat<6, 4>(S(10)), forces);
    check_builder(sf, forces, forces_before);
    if (liedyn::ok(sf)) FUZZ_CHECK(forces.matrix().allFinite());
    for (const Status s : {si, sg, sb, sf}) {
      if (!liedyn::ok(s)) return s;
    }
    out = System(inertia, Potential(gravity, buoyancy), forces);
    return Status::kOk;
  }
  static typename System::State state(Decoder<S>& d) {
    return typename System::State{typename Group::Element{d.rotation(), d.template vec<3>(S(100))},
                                  d.template vec<6>(S(20))};
  }
  static bool far_off(const typename System::State& y) { return far_off_rotation(y.g.R); }
  static bool state_finite(const typename System::State& y) {
    return y.g.R.allFinite() && y.g.p.allFinite() && y.x.allFinite();
  }
  static typename System::Input input(Decoder<S>& d) { return d.template vec<4>(S(10)); }

  template <typename T>
  static void check_builder(Status s, const T& out, const T& before) {
    if (!liedyn::ok(s)) FUZZ_CHECK(same_bytes(out, before));
  }
};

/// SO3: a heavy top (gravity about a pivot), driven by a 3x3 input matrix.
template <typename S>
struct Bodies<liedyn::SO3<S>> {
  using Group = liedyn::SO3<S>;
  using Potential = liedyn::UniformGravity<Group>;
  using Forces = liedyn::InputMatrix<Group, 3>;
  using System = liedyn::EulerPoincare<Group, liedyn::Inertia<Group>, Potential, Forces>;

  static Status build(Decoder<S>& d, System& out) {
    using V3 = Eigen::Matrix<S, 3, 1>;
    using M3 = Eigen::Matrix<S, 3, 3>;
    M3 J;
    if (d.valid()) {
      const M3 Q = liedyn::SO3<S>::exp(d.template vec<3>(S(4)));
      const V3 diag(d.positive(S(1e-3), S(10)), d.positive(S(1e-3), S(10)),
                    d.positive(S(1e-3), S(10)));
      J = Q * diag.asDiagonal() * Q.transpose();
      J = (S(0.5) * (J + J.transpose())).eval();
    } else {
      J = d.template mat<3, 3>(S(1));
    }
    liedyn::Inertia<Group> inertia;
    const liedyn::Inertia<Group> before = inertia;
    const Status si = liedyn::rotational_inertia(J, inertia);
    if (!liedyn::ok(si)) FUZZ_CHECK(same_bytes(inertia, before));
    if (liedyn::ok(si)) FUZZ_CHECK(inertia.matrix().allFinite() && inertia.inverse().allFinite());
    Potential gravity;
    const Potential gravity_before = gravity;
    const Status sg = Potential::make(d.positive(S(0.01), S(100)), d.template vec<3>(S(0.5)), gravity);
    if (!liedyn::ok(sg)) FUZZ_CHECK(same_bytes(gravity, gravity_before));
    if (liedyn::ok(sg)) FUZZ_CHECK(gravity.force().allFinite());
    Forces forces;
    const Forces forces_before = forces;
    const Status sf = Forces::make(d.template mat<3, 3>(S(10)), forces);
    if (!liedyn::ok(sf)) FUZZ_CHECK(same_bytes(forces, forces_before));
    for (const Status s : {si, sg, sf}) {
      if (!liedyn::ok(s)) return s;
    }
    out = System(inertia, gravity, forces);
    return Status::kOk;
  }
  static typename System::State state(Decoder<S>& d) {
    return typename System::State{d.rotation(), d.template vec<3>(S(20))};
  }
  static bool far_off(const typename System::State& y) { return far_off_rotation(y.g); }
  static bool state_finite(const typename System::State& y) {
    return y.g.allFinite() && y.x.allFinite();
  }
  static typename System::Input input(Decoder<S>& d) { return d.template vec<3>(S(10)); }
};

template <typename Group>
void fuzz_mechanics(Decoder<typename Group::Scalar>& d) {
  using B = Bodies<Group>;
  typename B::System sys;
  if (!liedyn::ok(B::build(d, sys))) return;
  const typename B::System::State y = B::state(d);
  const typename B::System::Input u = B::input(d);
  const auto t = d.any(typename Group::Scalar(100));
  const typename Group::Tangent acc = sys.acceleration(y, u, t);
  const auto E = sys.energy(y);
  const typename Group::Tangent L = sys.spatial_momentum(y);
  if (!d.valid()) return;
  FUZZ_CHECK(acc.allFinite());
  FUZZ_CHECK(finite_scalar(E));
  FUZZ_CHECK(L.allFinite());
}

// ---- target: the integrators -------------------------------------------------------------------

template <template <typename> class Method, typename Group>
void fuzz_step(Decoder<typename Group::Scalar>& d, bool sampled) {
  using S = typename Group::Scalar;
  using B = Bodies<Group>;
  using System = typename B::System;
  using State = typename System::State;
  using Input = typename System::Input;
  System sys;
  if (!liedyn::ok(B::build(d, sys))) return;
  const State y = B::state(d);
  const Input u = B::input(d);
  const S t = d.any(S(100));
  const S h = d.step(S(0.1));

  State out;
  fill_sentinel(out);
  const State sentinel = out;
  Status st;
  if (sampled) {
    const Input u2 = B::input(d);
    const S t_switch = d.any(S(100));
    // A signal that switches from u to u2 inside the step (u2 may be non-finite in wild mode).
    const auto signal = [&](S tau) noexcept -> Input { return tau < t_switch ? u : u2; };
    st = Method<System>::step(sys, y, signal, t, h, out);
    // The first stage samples the signal at t itself.
    if (!signal(t).allFinite()) FUZZ_CHECK(!liedyn::ok(st));
  } else {
    st = Method<System>::step(sys, y, u, t, h, out);
    if (!u.allFinite()) FUZZ_CHECK(!liedyn::ok(st));
  }
  if (liedyn::ok(st)) {
    FUZZ_CHECK(B::state_finite(out));
  } else {
    FUZZ_CHECK(same_bytes(out, sentinel));
  }
  if (!finite_scalar(t) || !finite_scalar(h) || !(h > S(0)) || !B::state_finite(y) ||
      B::far_off(y)) {
    FUZZ_CHECK(!liedyn::ok(st));
  }
  if (!d.valid()) return;
  FUZZ_CHECK(st == Status::kOk || st == Status::kDiverged);
  if (!liedyn::ok(st) || sampled) return;
  // Deterministic: a second call gives the same bits.
  State again;
  fill_sentinel(again);
  FUZZ_CHECK(Method<System>::step(sys, y, u, t, h, again) == st);
  FUZZ_CHECK(same_bytes(again.g, out.g) && same_bytes(again.x, out.x));
}

// Lie-group methods keep the rotation on the group (to rounding, far inside kOnGroup).
template <template <typename> class Method, typename Group>
void fuzz_lie_step(Decoder<typename Group::Scalar>& d) {
  using S = typename Group::Scalar;
  using B = Bodies<Group>;
  using System = typename B::System;
  System sys;
  if (!d.valid() || !liedyn::ok(B::build(d, sys))) return;
  typename System::State y = B::state(d);
  // An exact group element (no perturbation), so the check below measures the step alone.
  if constexpr (std::is_same_v<Group, liedyn::SO3<S>>) {
    y.g = liedyn::SO3<S>::exp(d.template vec<3>(S(4)));
  } else {
    y.g.R = liedyn::SO3<S>::exp(d.template vec<3>(S(4)));
  }
  typename System::State out = y;
  const Status st = Method<System>::step(sys, y, B::input(d), d.any(S(10)), d.step(S(0.1)), out);
  if (!liedyn::ok(st)) return;
  if constexpr (std::is_same_v<Group, liedyn::SO3<S>>) {
    FUZZ_CHECK(!far_off_rotation(out.g));
  } else {
    FUZZ_CHECK(!far_off_rotation(out.g.R));
  }
}

// ---- target: the quadrotor, its mixer and its controller ---------------------------------------

template <typename T>
class Snapshot {
 public:
  explicit Snapshot(const T& x) { std::memcpy(bytes_, static_cast<const void*>(&x), sizeof(T)); }
  bool same(const T& x) const { return std::memcmp(bytes_, static_cast<const void*>(&x), sizeof(T)) == 0; }

 private:
  unsigned char bytes_[sizeof(T)];
};

template <typename S>
void fuzz_quadrotor(Decoder<S>& d) {
  using Quad = liedyn::Quadrotor<S>;
  using V3 = Eigen::Matrix<S, 3, 1>;
  auto p = liedyn::crazyflie2<S>();
  // Perturb the preset: in valid mode within physical ranges, in wild mode anything.
  p.mass = d.valid() ? p.mass * d.positive(S(0.5), S(2)) : d.any(S(1));
  p.inertia(0, 0) = d.valid() ? p.inertia(0, 0) * d.positive(S(0.5), S(2)) : d.any(S(1));
  p.actuator.tau_up = d.valid() ? d.positive(S(0.005), S(0.1)) : d.any(S(1));
  p.actuator.speed_max = d.valid() ? d.positive(S(1000), S(4000)) : d.any(S(1000));
  p.rotors[1].k_f = d.valid() ? p.rotors[1].k_f * d.positive(S(0.5), S(2)) : d.any(S(1));
  p.rotors[2].spin = d.valid() ? p.rotors[2].spin : d.any(S(1));
  Quad q;
  const Snapshot<Quad> q_before(q);
  const liedyn::Status sm = Quad::make(p, q);
  if (!liedyn::ok(sm)) {
    FUZZ_CHECK(q_before.same(q));
    return;
  }
  // The mixer: kOk or kSaturated give a finite, bounded output; anything else leaves it alone.
  liedyn::Mixer<S, 4> mixer;
  if (!liedyn::ok(liedyn::make_mixer(p, mixer))) return;
  typename liedyn::Mixer<S, 4>::Output mix;
  const Snapshot<typename liedyn::Mixer<S, 4>::Output> mix_before(mix);
  const liedyn::Status sx = mixer.mix(d.any(S(10)), d.template vec<3>(S(1)), mix);
  if (liedyn::ok(sx) || sx == liedyn::Status::kSaturated) {
    FUZZ_CHECK(mix.thrusts.allFinite() && mix.speeds.allFinite() && finite_scalar(mix.thrust) &&
               mix.moment.allFinite());
  } else {
    FUZZ_CHECK(mix_before.same(mix));
  }
  // The controller at a fuzzed state and reference.
  typename Quad::State y;
  y.g.R = d.rotation();
  y.g.p = d.template vec<3>(S(10));
  y.x = d.template vec<10>(S(100));
  if (d.valid()) y.x.template tail<4>() = y.x.template tail<4>().cwiseAbs() * S(20);
  liedyn::TrajectoryPoint<S> ref = liedyn::hold<S>(d.template vec<3>(S(10)), d.any(S(4)));
  ref.acceleration = d.template vec<3>(S(5));
  ref.jerk = d.template vec<3>(S(5));
  liedyn::GeometricControlOutput<S> c;
  const Snapshot<liedyn::GeometricControlOutput<S>> c_before(c);
  const liedyn::Status sc = liedyn::geometric_control(y, ref, liedyn::lee2010_gains(p.mass),
                                                      liedyn::controller_params(p), c);
  if (liedyn::ok(sc)) {
    FUZZ_CHECK(finite_scalar(c.thrust) && c.moment.allFinite() && c.R_d.allFinite() &&
               c.Omega_d.allFinite() && c.Omega_d_dot.allFinite());
  } else {
    FUZZ_CHECK(c_before.same(c));
  }
  // One step with a fuzzed rotor command (out of range is saturated by the motors).
  const typename Quad::Input u = d.template vec<4>(S(5000));
  typename Quad::State out;
  fill_sentinel(out);
  const typename Quad::State sentinel = out;
  const S h = d.step(S(0.01));
  const liedyn::Status st = liedyn::CG4<Quad>::step(q, y, u, S(0), h, out);
  if (liedyn::ok(st)) {
    FUZZ_CHECK(out.g.R.allFinite() && out.g.p.allFinite() && out.x.allFinite());
  } else {
    FUZZ_CHECK(same_bytes(out, sentinel));
  }
  if (!u.allFinite() || !y.x.allFinite() || !y.g.p.allFinite() || far_off_rotation(y.g.R)) {
    FUZZ_CHECK(!liedyn::ok(st));
  }
  static_cast<void>(V3::Zero());
}

// ---- target: hover trim ------------------------------------------------------------------------

// Quadrotor::hover_trim at a fuzzed position and yaw: kOk gives a finite state on the group and a
// finite input; a failure leaves both untouched; a non-finite argument is never kOk; valid data
// (|p| <= 1e3 m, |psi| <= 100 rad) always trims.
template <typename S>
void fuzz_hover_trim(Decoder<S>& d) {
  using Quad = liedyn::Quadrotor<S>;
  Quad q;
  if (!liedyn::ok(Quad::make(liedyn::crazyflie2<S>(), q))) return;
  const Eigen::Matrix<S, 3, 1> p = d.template vec<3>(S(1000));
  const S psi = d.any(S(100));
  typename Quad::State y;
  typename Quad::Input u;
  fill_sentinel(y);
  fill_sentinel(u);
  const typename Quad::State y_before = y;
  const typename Quad::Input u_before = u;
  const Status st = q.hover_trim(p, psi, y, u);
  if (liedyn::ok(st)) {
    FUZZ_CHECK(y.g.p.allFinite() && y.x.allFinite() && u.allFinite() && !far_off_rotation(y.g.R));
  } else {
    FUZZ_CHECK(same_bytes(y, y_before) && same_bytes(u, u_before));
  }
  if (!p.allFinite() || !finite_scalar(psi)) FUZZ_CHECK(!liedyn::ok(st));
  if (d.valid()) FUZZ_CHECK(liedyn::ok(st));
}

// ---- target: trajectories ----------------------------------------------------------------------

template <typename S>
bool point_finite(const liedyn::TrajectoryPoint<S>& r) {
  return r.position.allFinite() && r.velocity.allFinite() && r.acceleration.allFinite() &&
         r.jerk.allFinite() && r.snap.allFinite() && r.b1.allFinite() && r.b1_dot.allFinite() &&
         r.b1_ddot.allFinite();
}

// evaluate(): kOk gives a finite point, a failure leaves `out` untouched, invalid parameters or a
// non-finite t are never kOk, and operator() then returns the all-NaN point.
template <typename Trajectory, typename S>
void check_trajectory(const Trajectory& traj, S t, bool valid) {
  liedyn::TrajectoryPoint<S> out;
  fill_sentinel(out);
  const liedyn::TrajectoryPoint<S> before = out;
  const Status st = traj.evaluate(t, out);
  if (liedyn::ok(st)) {
    FUZZ_CHECK(point_finite(out));
  } else {
    FUZZ_CHECK(same_bytes(out, before));
  }
  if (!liedyn::ok(traj.validate()) || !finite_scalar(t)) {
    FUZZ_CHECK(!liedyn::ok(st));
    FUZZ_CHECK(traj(t).position.array().isNaN().all());
  }
  if (valid) FUZZ_CHECK(liedyn::ok(st));
}

template <typename S>
void fuzz_trajectories(Decoder<S>& d) {
  liedyn::FigureEight<S> f;
  f.center = d.template vec<3>(S(100));
  f.a_x = d.any(S(10));
  f.a_y = d.any(S(10));
  f.omega = d.any(S(5));
  f.t0 = d.any(S(10));
  f.ramp_duration = d.valid() ? d.positive(S(0.1), S(10)) : d.any(S(10));
  f.yaw = d.any(S(10));
  liedyn::SmoothTransfer<S> m;
  m.start = d.template vec<3>(S(100));
  m.end = d.template vec<3>(S(100));
  m.t0 = d.any(S(10));
  m.duration = d.valid() ? d.positive(S(0.1), S(100)) : d.any(S(10));
  m.yaw = d.any(S(10));
  const S t = d.any(S(100));
  check_trajectory(f, t, d.valid());
  check_trajectory(m, t, d.valid());
}

// ---- target: added mass ------------------------------------------------------------------------

// lamb_coefficients and spheroid_added_mass: kOk gives finite coefficients (k1, k2, k' in [0, 1])
// and a finite I_A, a failure leaves the output untouched; valid data (fineness 1 to 1e6, any
// physical size and density) always succeed, however slender the hull.
template <typename S>
void fuzz_added_mass(Decoder<S>& d) {
  const S fineness = d.valid() ? d.positive(S(1), S(1e6)) : d.any(S(100));
  liedyn::LambCoefficients<S> k;
  fill_sentinel(k);
  const liedyn::LambCoefficients<S> k_before = k;
  const Status sk = liedyn::lamb_coefficients(fineness, k);
  if (liedyn::ok(sk)) {
    for (const S c : {k.k1, k.k2, k.k_prime}) FUZZ_CHECK(finite_scalar(c) && c >= S(0) && c <= S(1));
  } else {
    FUZZ_CHECK(same_bytes(k, k_before));
  }
  if (!finite_scalar(fineness)) FUZZ_CHECK(!liedyn::ok(sk));
  if (d.valid()) FUZZ_CHECK(liedyn::ok(sk));

  const S rho = d.valid() ? d.positive(S(0.01), S(2000)) : d.any(S(10));
  const S length = d.valid() ? d.positive(S(0.01), S(1000)) : d.any(S(10));
  const S diameter = d.valid() ? length / d.positive(S(1), S(1e4)) : d.any(S(10));
  const S volume = d.valid() ? liedyn::spheroid_volume(length, diameter) : d.any(S(10));
  typename liedyn::SE3<S>::Matrix IA;
  fill_sentinel(IA);
  const typename liedyn::SE3<S>::Matrix IA_before = IA;
  const Status sa = liedyn::spheroid_added_mass(rho, length, diameter, volume, IA);
  if (liedyn::ok(sa)) {
    FUZZ_CHECK(IA.allFinite());
  } else {
    FUZZ_CHECK(same_bytes(IA, IA_before));
  }
  if (d.valid()) FUZZ_CHECK(liedyn::ok(sa));
}

// ---- target: the thrust-level quadrotor ---------------------------------------------------------

// Quadrotor<S, kRotorThrust> (the Lee 2010 vehicle) from perturbed parameters, then a CG4 step
// with a fuzzed thrust command: the same contract as fuzz_quadrotor's step.
template <typename S>
void fuzz_thrust_quadrotor(Decoder<S>& d) {
  using Quad = liedyn::Quadrotor<S, liedyn::Actuation::kRotorThrust>;
  auto p = liedyn::lee2010<S>();
  p.mass = d.valid() ? p.mass * d.positive(S(0.5), S(2)) : d.any(S(10));
  // Thrust limits: unbounded as in the paper, or a finite range (wild: anything, NaN included).
  if (d.valid() ? (d.byte() & 1u) != 0 : true) {
    p.actuator.min = d.valid() ? S(0) : d.any(S(10));
    p.actuator.max = d.valid() ? d.positive(S(5), S(50)) : d.any(S(100));
  }
  Quad q;
  const Snapshot<Quad> q_before(q);
  if (!liedyn::ok(Quad::make(p, q))) {
    FUZZ_CHECK(q_before.same(q));
    return;
  }
  typename Quad::State y;
  y.g.R = d.rotation();
  y.g.p = d.template vec<3>(S(10));
  y.x = d.template vec<Quad::Space::Vector::RowsAtCompileTime>(S(10));
  const typename Quad::Input u = d.template vec<4>(S(20));
  typename Quad::State out;
  fill_sentinel(out);
  const typename Quad::State sentinel = out;
  const S h = d.step(S(0.01));
  const Status st = liedyn::CG4<Quad>::step(q, y, u, S(0), h, out);
  if (liedyn::ok(st)) {
    FUZZ_CHECK(out.g.R.allFinite() && out.g.p.allFinite() && out.x.allFinite());
  } else {
    FUZZ_CHECK(same_bytes(out, sentinel));
  }
  if (!u.allFinite() || !y.x.allFinite() || !y.g.p.allFinite() || far_off_rotation(y.g.R) ||
      !finite_scalar(h) || !(h > S(0))) {
    FUZZ_CHECK(!liedyn::ok(st));
  }
  if (d.valid()) FUZZ_CHECK(st == Status::kOk || st == Status::kDiverged);
}

// ---- target: the airship -----------------------------------------------------------------------

// Airship::make from a perturbed MPI-IS blimp (hull, mass, centre of mass), then an RK4 and a CG4
// step with fuzzed commands: make leaves the airship untouched when it fails, a step that returns
// kOk wrote a finite state, one that fails leaves `out` untouched, bad data are never kOk.
template <typename S>
void fuzz_airship(Decoder<S>& d) {
  using Ship = liedyn::Airship<S>;
  auto p = liedyn::mpi_is_blimp<S>();
  p.hull.length = d.valid() ? p.hull.length * d.positive(S(0.8), S(1.25)) : d.any(S(10));
  p.hull.diameter = d.valid() ? p.hull.diameter * d.positive(S(0.8), S(1.25)) : d.any(S(10));
  p.mass.mass = d.valid() ? p.mass.mass * d.positive(S(0.8), S(1.25)) : d.any(S(10));
  p.mass.center_of_mass = d.valid() ? (d.template vec<3>(S(0.2))).eval() : d.template vec<3>(S(1));
  Ship ship;
  const Snapshot<Ship> ship_before(ship);
  if (!liedyn::ok(Ship::make(p, ship))) {
    FUZZ_CHECK(ship_before.same(ship));
    return;
  }
  typename Ship::State y;
  y.g.R = d.rotation();
  y.g.p = d.template vec<3>(S(100));
  y.x = d.template vec<8>(S(5));
  liedyn::AirshipInput<S> u;
  u.elevator = d.any(S(1));
  u.rudder = d.any(S(1));
  u.thrust = d.any(S(10));
  u.tilt = d.any(S(2));
  const S h = d.step(S(0.05));
  const bool bad = !y.x.allFinite() || !y.g.p.allFinite() || far_off_rotation(y.g.R) ||
                   !finite_scalar(h) || !(h > S(0)) || !finite_scalar(u.elevator) ||
                   !finite_scalar(u.rudder) || !finite_scalar(u.thrust) || !finite_scalar(u.tilt);
  typename Ship::State out;
  fill_sentinel(out);
  const typename Ship::State sentinel = out;
  for (int method = 0; method < 2; ++method) {
    const Status st = method == 0 ? liedyn::RK4<Ship>::step(ship, y, u, S(0), h, out)
                                  : liedyn::CG4<Ship>::step(ship, y, u, S(0), h, out);
    if (liedyn::ok(st)) {
      FUZZ_CHECK(out.g.R.allFinite() && out.g.p.allFinite() && out.x.allFinite());
    } else {
      FUZZ_CHECK(same_bytes(out, sentinel));
    }
    if (bad) FUZZ_CHECK(!liedyn::ok(st));
    if (d.valid()) FUZZ_CHECK(st == Status::kOk || st == Status::kDiverged);
    fill_sentinel(out);
  }
}

// ---- target: a closed loop in FixedStep, and linearize ------------------------------------------

// FixedStep<CG4> on the Crazyflie with a state-feedback law (the geometric controller and the
// mixer, the hover command as fallback) from a fuzzed start: reset() refuses bad data and changes
// nothing then; run() returns kOk with a finite state on the group, or an error with the loop's
// state as it was after its last good step.
template <typename S>
void fuzz_closed_loop(Decoder<S>& d) {
  using Quad = liedyn::Quadrotor<S>;
  const auto p = liedyn::crazyflie2<S>();
  Quad q;
  liedyn::Mixer<S, 4> mixer;
  if (!liedyn::ok(Quad::make(p, q)) || !liedyn::ok(liedyn::make_mixer(p, mixer))) return;
  typename Quad::State y;
  typename Quad::Input hover;
  if (!liedyn::ok(q.hover_trim(Eigen::Matrix<S, 3, 1>::Zero(), S(0), y, hover))) return;
  y.g.R = d.rotation();
  y.g.p = d.template vec<3>(S(10));
  y.x.template head<6>() = d.template vec<6>(S(5));
  const liedyn::TrajectoryPoint<S> target = liedyn::hold<S>(d.template vec<3>(S(10)), d.any(S(4)));
  const auto gains = liedyn::lee2010_gains(p.mass);
  const auto params = liedyn::controller_params(p);
  const auto law = [&](const typename Quad::State& s, S) noexcept -> typename Quad::Input {
    liedyn::GeometricControlOutput<S> c;
    if (!liedyn::ok(liedyn::geometric_control(s, target, gains, params, c))) return hover;
    typename liedyn::Mixer<S, 4>::Output m;
    const Status sm = mixer.mix(c.thrust, c.moment, m);
    return liedyn::ok(sm) || sm == Status::kSaturated ? m.speeds : hover;
  };
  liedyn::FixedStep<liedyn::CG4, Quad> loop(q);
  const S dt = d.step(S(0.01));
  const Status sr = loop.reset(y, S(0), dt);
  if (!finite_scalar(dt) || !(dt > S(0)) || !y.x.allFinite() || !y.g.p.allFinite() ||
      far_off_rotation(y.g.R)) {
    FUZZ_CHECK(!liedyn::ok(sr));
  }
  if (!liedyn::ok(sr)) return;
  const Status st = loop.run(20, law);
  const typename Quad::State& z = loop.state();
  FUZZ_CHECK(z.g.R.allFinite() && z.g.p.allFinite() && z.x.allFinite());
  if (liedyn::ok(st)) FUZZ_CHECK(!far_off_rotation(z.g.R));
  if (d.valid()) FUZZ_CHECK(st == Status::kOk || st == Status::kDiverged);
}

// linearize() of the Crazyflie at a fuzzed state and input: kOk gives a finite A, a failure
// leaves A untouched, a bad state or input is never kOk.
template <typename S>
void fuzz_linearize(Decoder<S>& d) {
  using Quad = liedyn::Quadrotor<S>;
  Quad q;
  if (!liedyn::ok(Quad::make(liedyn::crazyflie2<S>(), q))) return;
  typename Quad::State y;
  y.g.R = d.rotation();
  y.g.p = d.template vec<3>(S(10));
  y.x = d.template vec<10>(S(10));
  if (d.valid()) y.x.template tail<4>() = y.x.template tail<4>().cwiseAbs() * S(200);
  const typename Quad::Input u = d.template vec<4>(S(2000));
  Eigen::Matrix<S, Quad::Space::dim, Quad::Space::dim> A;
  fill_sentinel(A);
  const Eigen::Matrix<S, Quad::Space::dim, Quad::Space::dim> A_before = A;
  const Status st = liedyn::linearize(q, y, u, S(0), A);
  if (liedyn::ok(st)) {
    FUZZ_CHECK(A.allFinite());
  } else {
    FUZZ_CHECK(same_bytes(A, A_before));
  }
  if (!u.allFinite() || !y.x.allFinite() || !y.g.p.allFinite() || far_off_rotation(y.g.R)) {
    FUZZ_CHECK(!liedyn::ok(st));
  }
}

// The number of targets: byte 0 of an input modulo kTargets selects one.
constexpr unsigned kTargets = 32;

template <typename S>
void run(std::uint8_t target, Decoder<S>& d) {
  using SO3 = liedyn::SO3<S>;
  using SE3 = liedyn::SE3<S>;
  const bool sampled = (target & 1u) != 0;
  switch (target % kTargets) {
    case 0: fuzz_so3(d); break;
    case 1: fuzz_se3(d); break;
    case 2: fuzz_mechanics<SO3>(d); break;
    case 3: fuzz_mechanics<SE3>(d); break;
    case 4: case 5: fuzz_step<liedyn::RK4, SE3>(d, sampled); break;
    case 6: case 7: fuzz_step<liedyn::RK4Projected, SE3>(d, sampled); break;
    case 8: case 9: fuzz_step<liedyn::LieEuler, SE3>(d, sampled); break;
    case 10: case 11: fuzz_step<liedyn::CG3, SE3>(d, sampled); break;
    case 12: case 13: fuzz_step<liedyn::CG4, SE3>(d, sampled); break;
    case 14: case 15: fuzz_step<liedyn::CF4, SE3>(d, sampled); break;
    case 16: case 17: fuzz_step<liedyn::RKMK4, SE3>(d, sampled); break;
    case 18: fuzz_step<liedyn::RK4, SO3>(d, false); break;
    case 19: fuzz_step<liedyn::CG4, SO3>(d, false); break;
    case 20: fuzz_step<liedyn::RKMK4, SO3>(d, false); break;
    case 21: fuzz_lie_step<liedyn::CG4, SE3>(d); break;
    case 22: fuzz_lie_step<liedyn::CF4, SO3>(d); break;
    case 23: fuzz_lie_step<liedyn::RKMK4, SE3>(d); break;
    case 24: fuzz_quadrotor(d); break;
    case 25: fuzz_hover_trim(d); break;
    case 26: fuzz_trajectories(d); break;
    case 27: fuzz_added_mass(d); break;
    case 28: fuzz_thrust_quadrotor(d); break;
    case 29: fuzz_airship(d); break;
    case 30: fuzz_closed_loop(d); break;
    case 31: fuzz_linearize(d); break;
    default: break;
  }
}

}  // namespace

namespace {
// Executions per target, printed at exit when LIEDYN_FUZZ_STATS is set (cmake/ci_fuzz.sh sets it):
// the per-target figures of docs/embedded.md#fuzzing-cmakeci_fuzzsh-60-s.
unsigned long long g_executions[kTargets] = {};
// LIEDYN_FUZZ_TARGET=<k> pins every input to target k (byte 0 is then ignored): the per-target
// runs of cmake/ci_fuzz.sh (FUZZ_PER_TARGET_SECONDS). -1: byte 0 selects.
int g_forced_target = -1;
void print_target_stats() {
  std::fprintf(stderr, "fuzz_liedyn: executions per target:");
  for (unsigned t = 0; t < kTargets; ++t) std::fprintf(stderr, " %u:%llu", t, g_executions[t]);
  std::fprintf(stderr, "\n");
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (std::getenv("LIEDYN_FUZZ_STATS") != nullptr) std::atexit(print_target_stats);
  if (const char* forced = std::getenv("LIEDYN_FUZZ_TARGET")) {
    const long k = std::strtol(forced, nullptr, 10);
    if (k >= 0 && k < static_cast<long>(kTargets)) g_forced_target = static_cast<int>(k);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::uint8_t target =
      g_forced_target >= 0 ? static_cast<std::uint8_t>(g_forced_target) : data[0];
  const std::uint8_t flags = data[1];
  ++g_executions[target % kTargets];
  FuzzedDataProvider fdp(data + 2, size - 2);
  const bool valid = (flags & 2u) != 0;
  if ((flags & 1u) != 0) {
    Decoder<double> d(fdp, valid);
    run(target, d);
  } else {
    Decoder<float> d(fdp, valid);
    run(target, d);
  }
  return 0;
}
