// benchmarks/build_cost_tu.cpp: the build-cost probe of docs/benchmarks.md#build-cost (not a CMake
// target, so CI does not pay for it): one translation unit that includes liedyn/liedyn.hpp, builds
// an SE3 rigid body with gravity (quadrotor mass properties) through the checked builders and steps
// it with RK4, CF4 and CG4. Measure with (docs/benchmarks.md, "Build cost"):
//   /usr/bin/time -v g++ -std=c++17 -O2 -Iinclude -isystem /usr/include/eigen3
//       -c benchmarks/build_cost_tu.cpp -o /tmp/build_cost_tu.o        (one line)
// and read "User time" and "Maximum resident set size".
#include <cstdio>

#include "liedyn/liedyn.hpp"
#include "probe_body.hpp"

namespace {

using probe::Body;
using probe::G;
using probe::S;

template <template <typename> class Method>
liedyn::Status fly(const Body& body, Body::State& y, const Body::Input& u) {
  for (int i = 0; i < 1000; ++i) {
    const liedyn::Status st = Method<Body>::step(body, y, u, S(0.001) * S(i), S(0.001), y);
    if (!liedyn::ok(st)) return st;
  }
  return liedyn::Status::kOk;
}

}  // namespace

int main() {
  liedyn::Inertia<G> inertia;
  liedyn::UniformGravity<G> gravity;
  liedyn::InputMatrix<G, 6> forces;
  if (!probe::make_parts(inertia, gravity, forces)) return 1;
  const Body body(inertia, gravity, forces);
  Body::Input hover;
  hover << 0, 0, 0, 0, 0, -1.02 * 0.716 * 9.80665;  // 2% above hover: climbs
  Body::State a{G::identity(), Eigen::Matrix<S, 6, 1>::Zero()}, b = a, c = a;
  if (!liedyn::ok(fly<liedyn::RK4>(body, a, hover)) ||
      !liedyn::ok(fly<liedyn::CF4>(body, b, hover)) ||
      !liedyn::ok(fly<liedyn::CG4>(body, c, hover))) {
    return 2;
  }
  std::printf("z after 1 s: RK4 %.3e, CF4 %.3e, CG4 %.3e m\n", a.g.p(2), b.g.p(2), c.g.p(2));
  return 0;
}
