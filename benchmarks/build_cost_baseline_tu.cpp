// benchmarks/build_cost_baseline_tu.cpp: the reference translation unit of
// docs/benchmarks.md#build-cost: it includes <Eigen/Dense> and multiplies two 3x3 matrices, and
// nothing else. benchmarks/build_cost.sh compiles it beside the liedyn probes
// (build_cost_tu.cpp, build_cost_autodiff_tu.cpp) with the same flags and reports their ratios to
// it. Not a CMake target.
#include <cstdio>

#include <Eigen/Dense>

int main() {
  const Eigen::Matrix3d a = Eigen::Matrix3d::Random(), b = Eigen::Matrix3d::Random();
  const Eigen::Matrix3d c = a * b;
  std::printf("%g\n", c.sum());
  return 0;
}
