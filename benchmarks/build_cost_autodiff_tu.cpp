// benchmarks/build_cost_autodiff_tu.cpp: the autodiff build-cost probe of
// docs/benchmarks.md#build-cost: one translation unit that linearises the quadrotor (Hummingbird
// preset, motors in the state: 16 states, 4 inputs) at hover by forward-mode autodiff
// (analysis/linearize_autodiff.hpp), as a new user would write it. benchmarks/build_cost.sh
// compiles it. Not a CMake target.
#include <cstdio>
#include <type_traits>

#include <Eigen/Core>

#include "liedyn/analysis/linearize_autodiff.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"

template <typename S>
using Quad = liedyn::Quadrotor<S>;

int main() {
  const auto build = [](auto& out) {
    using Q = std::decay_t<decltype(out)>;
    return Q::make(liedyn::hummingbird<typename Q::Scalar>(), out);
  };
  Quad<double> q;
  if (!liedyn::ok(build(q))) return 1;
  Quad<double>::State y0;
  Quad<double>::Input u0;
  if (!liedyn::ok(q.hover_trim(Eigen::Vector3d::Zero(), 0.0, y0, u0))) return 1;
  Eigen::Matrix<double, 16, 16> A;
  Eigen::Matrix<double, 16, 4> B;
  if (!liedyn::ok(liedyn::linearize_autodiff<Quad>(build, y0, u0, 0.0, A, B))) return 2;
  std::printf("|A| %.6e  |B| %.6e\n", A.norm(), B.norm());
  return 0;
}
