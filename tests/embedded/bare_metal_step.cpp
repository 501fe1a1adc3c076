// tests/embedded/bare_metal_step.cpp: the bare-metal size and stack image of docs/embedded.md,
// for the Cortex-M7 (tests/embedded/CMakeLists.txt, cmake/ci_arm.sh): the roots of
// embedded_roots.hpp, linked against newlib with --specs=nosys.specs. It is built, not run (the
// image that runs is qemu_step.cpp, cmake/ci_qemu.sh), but main() drives every root so that
// nothing is discarded and the linker must resolve every routine a step needs: ci_arm.sh fails if
// malloc, operator new or a double-precision routine is among them.
#include <cstdint>

#include "embedded_roots.hpp"

// Results go to volatiles so nothing is folded away.
volatile float g_checksum;
volatile std::uint32_t g_failures;
volatile int g_steps = 100;

int main() {
  using namespace embedded;
  float checksum = 0.0f;
  std::uint32_t failures = 0;
  std::uint32_t elapsed = 0;
  for (const NamedRigidStep& r : kRigidRoots) {
    RigidState y;
    failures += run_rigid_body(r.step, g_steps, y, nullptr, elapsed);
    checksum += y.g.R(0, 1) + y.g.p(2) + y.x(2);
  }
  for (const NamedQuadStep& r : kQuadRoots) {
    QuadState y;
    failures += run_quad(r.step, g_steps, y, nullptr, elapsed);
    checksum += y.g.p(0) + y.x(6);
  }
  g_checksum = checksum;
  g_failures = failures;
  return failures == 0u ? 0 : 1;
}
