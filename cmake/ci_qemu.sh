#!/usr/bin/env bash
# cmake/ci_qemu.sh: run the bare-metal Cortex-M7 image, not only build it (docs/embedded.md,
# "Cortex-M7 under QEMU"). Builds tests/embedded/qemu_step.cpp twice:
#   * for the Cortex-M7 (float, -Os, single-precision FPU, newlib with semihosting, the memory map
#     of tests/embedded/mps2_an500.ld), run under qemu-system-arm -M mps2-an500 with
#     -icount shift=0, which prints the instructions of one step of each root;
#   * for the host, from the same source;
# then compares the two outputs: the rigid-body roots must print the same final state bit for bit
# (nine significant digits of every float), the quadrotor roots within LIEDYN_QEMU_TOL (relative
# to max(1, |value|)), because newlib's and glibc's sinf/cosf/expf differ in the last bit.
#   bash cmake/ci_qemu.sh          build into build/embedded/qemu and compare
# Installs qemu-system-arm, the arm-none-eabi toolchain and Eigen when missing (apt-get).
set -euo pipefail

cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build/embedded/qemu}
EIGEN_INCLUDE=${EIGEN_INCLUDE:-/usr/include/eigen3}
TOL=${LIEDYN_QEMU_TOL:-1e-4}

# shellcheck source=cmake/ci_install.sh
. cmake/ci_install.sh
install_missing ci_qemu qemu-system-arm gcc-arm-none-eabi libnewlib-arm-none-eabi \
    libstdc++-arm-none-eabi-newlib libeigen3-dev g++

mkdir -p "$BUILD_DIR"
start=$SECONDS
# The same flags on both sides where they touch the arithmetic: no contraction into FMA, no SIMD
# (the M7 has none; SSE would reorder Eigen's sums), the library's warnings as errors.
common=(-std=c++17 -Os -ffp-contract=off -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC
        -DEIGEN_DONT_VECTORIZE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
        -Wdouble-promotion -Wfloat-equal -Wold-style-cast -Werror
        -Iinclude -Itests/embedded -isystem "$EIGEN_INCLUDE")
arm-none-eabi-g++ -mcpu=cortex-m7 -mfpu=fpv5-sp-d16 -mfloat-abi=hard -mthumb \
  -ffunction-sections -fdata-sections "${common[@]}" \
  --specs=rdimon.specs -T tests/embedded/mps2_an500.ld -Wl,--gc-sections \
  tests/embedded/qemu_step.cpp -o "$BUILD_DIR/qemu_step.elf" &
c++ "${common[@]}" tests/embedded/qemu_step.cpp -o "$BUILD_DIR/qemu_step_host" &
wait %1
wait %2
echo "ci_qemu: built in $((SECONDS - start)) s"
arm-none-eabi-size "$BUILD_DIR/qemu_step.elf"

start=$SECONDS
rc=0
timeout 300 qemu-system-arm -M mps2-an500 -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native -icount shift=0 \
  -kernel "$BUILD_DIR/qemu_step.elf" >"$BUILD_DIR/target.txt" || rc=$?
echo "ci_qemu: the image ran in $((SECONDS - start)) s under QEMU (exit $rc)"
if [ $rc -ne 0 ]; then
  cat "$BUILD_DIR/target.txt"
  echo "ci_qemu: the image failed (exit $rc; 99 is a fault, 124 a timeout)" >&2
  exit 1
fi
"$BUILD_DIR/qemu_step_host" >"$BUILD_DIR/host.txt"

echo "::: instructions of one step on the emulated Cortex-M7 (QEMU -icount shift=0, SysTick)"
grep -E '^(calibration|root)' "$BUILD_DIR/target.txt"

# compare HOST TARGET: for each state line, rigid_body_* must be identical text, quadrotor_*
# within TOL; prints one line per root, exits non-zero on any difference.
compare() {
awk -v tol="$TOL" '
  FNR == NR { if ($1 == "state") host[$2] = $0; next }
  $1 == "state" {
    name = $2; seen++
    if (!(name in host)) { printf "ci_qemu: %s missing from the host output\n", name; bad = 1; next }
    if (name ~ /^rigid_body_/) {
      if ($0 == host[name]) printf "  %-26s bit for bit\n", name
      else { printf "ci_qemu: %s differs from the host build\n  M7:   %s\n  host: %s\n", name, $0, host[name]; bad = 1 }
      next
    }
    n = split(host[name], h, " ")
    if (n != NF) { printf "ci_qemu: %s has %d fields on the host, %d on the M7\n", name, n, NF; bad = 1; next }
    worst = 0; same = 0
    for (i = 3; i <= NF; i++) {
      a = $i + 0; b = h[i] + 0; d = a - b; if (d < 0) d = -d
      s = b < 0 ? -b : b; if (s < 1) s = 1
      if (d / s > worst) worst = d / s
      if ($i == h[i]) same++
    }
    printf "  %-26s %d of %d floats bit for bit, worst relative difference %.2e (tolerance %s)\n", name, same, NF - 2, worst, tol
    if (worst > tol + 0) bad = 1
  }
  END {
    if (seen == 0) { print "ci_qemu: no state line from the image"; bad = 1 }
    exit bad
  }' "$1" "$2"
}

echo "::: final states, Cortex-M7 against host"
compare "$BUILD_DIR/host.txt" "$BUILD_DIR/target.txt"
grep -E '^done' "$BUILD_DIR/target.txt"
# Negative control: the same comparison must reject a host output whose first rigid-body state
# has one float changed in its last digit.
awk '!done && $1 == "state" && $2 ~ /^rigid_body_/ {
       v = $3; d = substr(v, length(v), 1); sub(/.$/, (d == "9" ? "8" : d + 1), v); $3 = v; done = 1 }
     { print }' "$BUILD_DIR/host.txt" >"$BUILD_DIR/host_planted.txt"
if compare "$BUILD_DIR/host_planted.txt" "$BUILD_DIR/target.txt" >/dev/null; then
  echo "ci_qemu: the comparison missed a planted one-digit difference (negative control)" >&2
  exit 1
fi
echo "ci_qemu: negative control: a one-digit change in a rigid-body state is caught"
echo "ci_qemu: the Cortex-M7 image agrees with the host build"
