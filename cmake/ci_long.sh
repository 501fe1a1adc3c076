#!/usr/bin/env bash
# cmake/ci_long.sh: the long runs (tests/robustness/*_long_test.cpp, label `long`):
# a Release build with -DLIEDYN_LONG_TESTS=ON, only the long-test executables, then
# `ctest -L long`. Figures and times are printed by the tests (docs/embedded.md, "Long runs").
#   bash cmake/ci_long.sh              build dir build/embedded/long
# Installs what it needs when missing (apt-get, as root or sudo).
set -euo pipefail

cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build/embedded/long}

missing=()
for p in libeigen3-dev libgtest-dev cmake ninja-build g++; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ] && command -v apt-get >/dev/null 2>&1; then
  sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    "${missing[@]}"
fi

start=$SECONDS
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIEDYN_LONG_TESTS=ON \
  -DLIEDYN_BUILD_EXAMPLES=OFF -DLIEDYN_BUILD_BENCHMARKS=OFF >/dev/null
# Only the long tests: every *_long_test.cpp, named as tests/CMakeLists.txt names them.
targets=()
while IFS= read -r f; do
  name=${f#tests/}
  name=${name%.cpp}
  targets+=("${name//\//_}")
done < <(find tests -name '*_long_test.cpp' -not -path 'tests/consumer/*' -not -path 'tests/fuzz/*' | sort)
if [ ${#targets[@]} -eq 0 ]; then
  echo "ci_long: no *_long_test.cpp found" >&2
  exit 1
fi
cmake --build "$BUILD_DIR" -j "${CMAKE_BUILD_PARALLEL_LEVEL:-2}" --target "${targets[@]}"
echo "ci_long: built ${#targets[@]} long test(s) in $((SECONDS - start)) s"
start=$SECONDS
rc=0
ctest --test-dir "$BUILD_DIR" -L long --output-on-failure -V >"$BUILD_DIR/long.log" 2>&1 || rc=$?
grep -E '\[long\]|tests passed|tests failed|Total Test time' "$BUILD_DIR/long.log" || true
if [ $rc -ne 0 ]; then
  grep -E 'Failure|Expected|actual|FAILED' "$BUILD_DIR/long.log" | head -n 40 || true
  echo "ci_long: long tests FAILED after $((SECONDS - start)) s" >&2
  exit 1
fi
echo "ci_long: long tests passed in $((SECONDS - start)) s"
