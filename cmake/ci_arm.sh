#!/usr/bin/env bash
# cmake/ci_arm.sh: the bare-metal build check (docs/embedded.md, "Cortex-M7").
# Builds tests/embedded for an ARM Cortex-M7 with a single-precision FPU
# (-mcpu=cortex-m7 -mfpu=fpv5-sp-d16 -mfloat-abi=hard -mthumb, cmake/arm-none-eabi.cmake) with
# Debian's gcc-arm-none-eabi and newlib, in float, -Os -fno-exceptions -fno-rtti, EIGEN_NO_MALLOC,
# the project's warnings with -Wdouble-promotion and -Werror; links an image with
# --specs=nosys.specs; then
#   * reports the image's .text/.data/.bss (arm-none-eabi-size) and the code of the TU itself;
#   * reports the worst stack depth of one step per vehicle and method (-fcallgraph-info=su,
#     tests/embedded/stack_usage.cpp, built for the host) and fails if a step reaches
#     malloc/free/operator new, uses a dynamic stack frame, recurses or passes the limit;
#   * fails if the float objects reference any double-precision routine (__aeabi_d*, __aeabi_f2d,
#     sin, sqrt, ...): software double arithmetic that -Wdouble-promotion cannot see.
# Installs the toolchain when missing (apt-get, as root or with sudo). When it cannot be installed,
# the check fails, unless LIEDYN_ARM_OPTIONAL=1, where it is skipped with a message.
#   bash cmake/ci_arm.sh                    build dir build/embedded/arm
#   LIEDYN_ARM_EIGEN_ALIGN=none bash cmake/ci_arm.sh   (EIGEN_MAX_STATIC_ALIGN_BYTES=0)
set -euo pipefail

cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build/embedded/arm}
ALIGN=${LIEDYN_ARM_EIGEN_ALIGN:-default}
# A step uses about 1-2 KiB (docs/embedded.md); fail well before a typical 8 KiB task stack.
STACK_LIMIT=${LIEDYN_ARM_STACK_LIMIT:-4096}

# shellcheck source=cmake/ci_install.sh
. cmake/ci_install.sh
install_missing ci_arm gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib \
    libeigen3-dev cmake ninja-build || true
if ! command -v arm-none-eabi-g++ >/dev/null 2>&1 ||
   ! echo '#include <cmath>' | arm-none-eabi-g++ -x c++ -fsyntax-only - >/dev/null 2>&1; then
  if [ "${LIEDYN_ARM_OPTIONAL:-0}" = 1 ]; then
    echo "ci_arm: SKIPPED: arm-none-eabi-g++ with newlib's libstdc++ is not installable here"
    exit 0
  fi
  echo "ci_arm: arm-none-eabi-g++ with libstdc++ (newlib) is missing and could not be installed" >&2
  exit 1
fi

start=$SECONDS
cmake -S tests/embedded -B "$BUILD_DIR" -G Ninja \
  -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/arm-none-eabi.cmake" \
  -DLIEDYN_ARM_EIGEN_ALIGN="$ALIGN" >/dev/null
cmake --build "$BUILD_DIR" -j "${CMAKE_BUILD_PARALLEL_LEVEL:-2}"
echo "ci_arm: built in $((SECONDS - start)) s ($(arm-none-eabi-g++ --version | head -n 1)," \
  "Eigen static alignment: $ALIGN)"

objdir_step="$BUILD_DIR/CMakeFiles/bare_metal_step.dir"
objdir_all="$BUILD_DIR/CMakeFiles/all_headers_arm.dir"
step_obj=$(find "$objdir_step" -name 'bare_metal_step.cpp.o*' | head -n 1)
all_obj=$(find "$objdir_all" -name 'all_headers_arm.cpp.o*' | head -n 1)

echo "::: image size (arm-none-eabi-size, Cortex-M7, -Os, newlib nosys)"
arm-none-eabi-size "$BUILD_DIR/bare_metal_step"
echo "::: code of the step TU alone (before --gc-sections; liedyn, Eigen and the test driver)"
arm-none-eabi-size "$step_obj"

echo "::: double-precision routines referenced by the float objects (must be none)"
double_re='^(__aeabi_(d[a-z0-9]*|cd[a-z]*|f2d|i2d|ui2d|l2d|ul2d)|__(add|sub|mul|div|extendsf|trunc)df[0-9]*|(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|expm1|log|log1p|log10|pow|sqrt|cbrt|hypot|fmod|floor|ceil|round|trunc|fabs|fmin|fmax|ldexp|frexp|copysign)l?)$'
bad=0
for o in "$step_obj" "$all_obj"; do
  found=$(arm-none-eabi-nm -u "$o" | awk '{print $2}' | grep -E "$double_re" || true)
  if [ -n "$found" ]; then
    echo "ci_arm: $(basename "$o") calls double-precision routines:" $found
    bad=1
  fi
done
[ $bad -eq 0 ] || exit 1
echo "none"
# Negative control: the same check must see the helper of one double multiplication.
control="$BUILD_DIR/double_control.o"
echo 'double liedyn_control(double a, double b) { return a * b; }' |
  arm-none-eabi-g++ -x c++ -mcpu=cortex-m7 -mfpu=fpv5-sp-d16 -mfloat-abi=hard -mthumb -Os -c - \
    -o "$control"
if ! arm-none-eabi-nm -u "$control" | awk '{print $2}' | grep -qE "$double_re"; then
  echo "ci_arm: the double-routine check missed __aeabi_dmul in its negative control" >&2
  exit 1
fi

# The stack report: tests/embedded/stack_usage.cpp, a host C++ tool (CI stays Python-free).
echo "::: worst stack depth of one step (-fcallgraph-info=su; libm's sinf/cosf/sqrtf not counted)"
host_cxx=${HOST_CXX:-c++}
"$host_cxx" -std=c++17 -O2 tests/embedded/stack_usage.cpp -o "$BUILD_DIR/stack_usage"
"$BUILD_DIR/stack_usage" --root 'embedded_root_' \
  --forbid 'malloc|free|calloc|realloc|operator new|operator delete|__aeabi_d' \
  --limit "$STACK_LIMIT" "$objdir_step"/*.ci >"$BUILD_DIR/stack_usage.txt" || {
  cat "$BUILD_DIR/stack_usage.txt"
  echo "ci_arm: stack check failed" >&2
  exit 1
}
grep -v '^ *+' "$BUILD_DIR/stack_usage.txt"
echo "::: heap routines in the image (reachable from the builders only, never from a step)"
arm-none-eabi-nm "$BUILD_DIR/bare_metal_step" | awk '$3 ~ /^(malloc|_malloc_r|_sbrk|_Znwj|_Znaj)$/ {print "  " $3}'
echo "ci_arm: done in $((SECONDS - start)) s"
