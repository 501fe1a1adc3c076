#!/bin/sh
# benchmarks/build_cost.sh: the build-cost table of docs/benchmarks.md#build-cost. Compiles the
# reference TU (build_cost_baseline_tu.cpp: <Eigen/Dense> and a 3x3 product) and the two liedyn
# probes (build_cost_tu.cpp: every header, an SE3 rigid body stepped by RK4, CF4 and CG4;
# build_cost_autodiff_tu.cpp: the quadrotor linearised by autodiff) one after the other with the
# same command, and prints the CPU time (user + sys) and peak memory of each and their ratios to
# the reference. Run from the top of the repository on an idle machine:
#   sh benchmarks/build_cost.sh            (CXX and CXXFLAGS may be set; default g++ -O2)
set -eu
cd "$(dirname "$0")/.."
CXX=${CXX:-g++}
CXXFLAGS=${CXXFLAGS:--O2}
EIGEN=${EIGEN_INCLUDE:-/usr/include/eigen3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
measure() {  # prints "cpu_seconds peak_kb"
  /usr/bin/time -f "%U %S %M" -o "$out/time" \
    "$CXX" -std=c++17 $CXXFLAGS -Iinclude -isystem "$EIGEN" -c "benchmarks/$1.cpp" -o "$out/$1.o"
  awk '{ printf "%.2f %d\n", $1 + $2, $3 }' "$out/time"
}
set -- $(measure build_cost_baseline_tu)
base_cpu=$1 base_kb=$2
printf '%-28s %8s %8s %8s %8s\n' "translation unit" "CPU s" "peak MB" "CPU x" "memory x"
printf '%-28s %8.2f %8d %8.2f %8.2f\n' build_cost_baseline_tu "$base_cpu" $((base_kb / 1024)) 1 1
for tu in build_cost_tu build_cost_autodiff_tu; do
  set -- $(measure "$tu")
  awk -v n="$tu" -v c="$1" -v k="$2" -v bc="$base_cpu" -v bk="$base_kb" \
    'BEGIN { printf "%-28s %8.2f %8d %8.2f %8.2f\n", n, c, k / 1024, c / bc, k / bk }'
done
