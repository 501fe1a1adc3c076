#!/bin/sh
# The README's quick start, on Debian or Ubuntu:
#   sh cmake/quickstart.sh example   build and run the flagship example (needs Eigen)
#   sh cmake/quickstart.sh test      build the tests and run them (Eigen and GoogleTest)
# Installs only the Debian packages that are missing (sudo when not root), then uses the
# CMake presets in CMakePresets.json; the build tree is build/release.
set -eu

cd "$(dirname "$0")/.."

usage() {
  echo "usage: sh cmake/quickstart.sh example|test" >&2
  exit 2
}

[ $# -eq 1 ] || usage
case $1 in
  example) packages="libeigen3-dev" ;;
  test) packages="libeigen3-dev libgtest-dev" ;;
  *) usage ;;
esac

# The tools, unless some other install provides them already.
command -v cmake >/dev/null 2>&1 || packages="$packages cmake"
command -v ninja >/dev/null 2>&1 || packages="$packages ninja-build"
command -v c++ >/dev/null 2>&1 || packages="$packages g++"

install_missing() {
  if ! command -v dpkg >/dev/null 2>&1; then
    echo "quickstart: no dpkg here; make sure these are installed: $packages" >&2
    return 0
  fi
  missing=""
  for p in $packages; do
    dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
  done
  [ -n "$missing" ] || return 0
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "quickstart: installing$missing"
  $sudo apt-get update
  # shellcheck disable=SC2086  # one word per package
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $missing
}

install_missing
case $1 in
  example)
    cmake --workflow --preset example
    ./build/release/examples/flagship
    ;;
  test)
    cmake --workflow --preset test
    ;;
esac
