// benchmarks/step_instructions.cpp: instructions per step of one method, counted by callgrind
// (deterministic, unlike the timings of a shared virtual machine: docs/benchmarks.md#after-the-redesign).
// N = 20000 x argc steps of METHOD on an SE3 rigid body with gravity (quadrotor mass properties,
// a constant body wrench, h = 0.002 s); two runs with different N cancel the set-up:
//   g++ -std=c++17 -O2 -DNDEBUG -DMETHOD=CG4 -Iinclude -isystem /usr/include/eigen3
//       benchmarks/step_instructions.cpp -o /tmp/steps                        (one line)
//   valgrind --tool=callgrind --callgrind-out-file=/tmp/a /tmp/steps
//   valgrind --tool=callgrind --callgrind-out-file=/tmp/b /tmp/steps x
//   instructions per step = (Ir of b - Ir of a) / 20000 ("summary:" line of each file).
// Not a CMake target.
#include <cstdio>

#include "liedyn/liedyn.hpp"
#include "probe_body.hpp"

#ifndef METHOD
#define METHOD CG4
#endif

namespace {
using probe::Body;
using probe::G;
using probe::S;
}  // namespace

int main(int argc, char**) {
  liedyn::Inertia<G> inertia;
  liedyn::UniformGravity<G> gravity;
  liedyn::InputMatrix<G, 6> forces;
  if (!probe::make_parts(inertia, gravity, forces)) return 1;
  const Body body(inertia, gravity, forces);
  Body::Input u;
  u << 1e-4, -2e-4, 5e-5, 0.05, -0.03, -1.02 * 0.716 * 9.81;
  Eigen::Matrix<S, 6, 1> xi;
  xi << 0.2, -0.1, 0.3, 1, 0, 0.5;
  Eigen::Matrix<S, 6, 1> pose;
  pose << 0.3, -0.2, 0.1, 1, 2, -3;
  Body::State y{G::exp(pose), xi};
  const int n = 20000 * argc;
  for (int i = 0; i < n; ++i) {
    if (!liedyn::ok(liedyn::METHOD<Body>::step(body, y, u, S(0), S(0.002), y))) return 2;
  }
  std::printf("%.6f\n", y.g.p(2));
  return 0;
}
