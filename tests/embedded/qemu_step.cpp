// tests/embedded/qemu_step.cpp: the roots of embedded_roots.hpp run and printed, in two builds of
// this one file (cmake/ci_qemu.sh, docs/embedded.md#2-bare-metal-arm-cortex-m7-with-a-single-precision-fpu):
//   * the Cortex-M7 image, run under QEMU (board mps2-an500, newlib with semihosting for the
//     output, tests/embedded/mps2_an500.ld for the memory map), and
//   * the host build of the same code, to compare with.
// Each root runs kSteps steps from its start state. Both builds print, per root, the failures and
// every float of the final state with %.9g (nine significant digits identify a float, so equal
// text is equal bits); the image also prints the instructions per step, read from SysTick: with
// `-icount shift=0` QEMU's virtual clock advances 1 ns per instruction and the board's SysTick
// counts its 25 MHz clock, one tick per 40 instructions, which main() calibrates against a loop of
// known length. Both builds use -ffp-contract=off and EIGEN_DONT_VECTORIZE (the M7 has no SIMD;
// on the host SSE would change the order of Eigen's sums), so the rigid-body steps, whose
// coefficients stay on their series (no sin, cos or exp is called), agree bit for bit;
// the quadrotor also calls sinf/cosf (the reference path) and expf (the motors), which newlib and
// glibc round differently in the last bit, and ci_qemu.sh holds it to a stated tolerance.
#include <cstdint>
#include <cstdio>

#include "embedded_roots.hpp"

#if defined(__arm__)
extern "C" void _start();        // newlib's crt0 (rdimon.specs): .bss, argv, main(), exit
extern "C" void _exit(int code);  // semihosting SYS_EXIT
extern "C" std::uint32_t __stack;  // top of RAM (mps2_an500.ld)

// Reset: enable the FPU (CPACR: full access to CP10 and CP11) before any float instruction, then
// newlib's start-up. A fault exits with code 99, so the run fails instead of hanging.
extern "C" __attribute__((noreturn)) void liedyn_reset_handler() {
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u) |= (0xFu << 20);
  __asm volatile("dsb\n\tisb" ::: "memory");
  _start();
  for (;;) {
  }
}
extern "C" void liedyn_fault_handler() { _exit(99); }

// The vector table (ARMv7-M): initial stack pointer, reset, NMI, HardFault, MemManage, BusFault,
// UsageFault, 4 reserved, SVCall, DebugMonitor, reserved, PendSV, SysTick.
using Handler = void (*)();
__attribute__((section(".vectors"), used)) const Handler g_vectors[16] = {
    reinterpret_cast<Handler>(&__stack), liedyn_reset_handler, liedyn_fault_handler,
    liedyn_fault_handler, liedyn_fault_handler, liedyn_fault_handler, liedyn_fault_handler,
    nullptr, nullptr, nullptr, nullptr, liedyn_fault_handler, liedyn_fault_handler, nullptr,
    liedyn_fault_handler, liedyn_fault_handler};

namespace {
// SysTick (ARMv7-M SCS): CSR, RVR, CVR. A 24-bit down-counter, read here as counting up.
volatile std::uint32_t* const kSysTick = reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
constexpr std::uint32_t kMask24 = 0xFFFFFFu;
std::uint32_t systick_now() noexcept { return kMask24 - (kSysTick[2] & kMask24); }
void systick_start() noexcept {
  kSysTick[1] = kMask24;  // reload value
  kSysTick[2] = 0u;       // clear the current value
  kSysTick[0] = 5u;       // enable, processor clock, no interrupt
}
// 2 n instructions (subs, bne).
__attribute__((noinline)) void spin(std::uint32_t n) noexcept {
  __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n));
}
constexpr embedded::Clock kClock = systick_now;
}  // namespace
#else
namespace {
constexpr embedded::Clock kClock = nullptr;
}  // namespace
#endif

namespace {

constexpr int kSteps = 200;

void print_floats(const char* name, const float* v, int n) {
  std::printf("state %s", name);
  for (int i = 0; i < n; ++i) std::printf(" %.9g", static_cast<double>(v[i]));
  std::printf("\n");
}

template <typename State>
void print_result(const char* name, std::uint32_t failures, std::uint32_t elapsed,
                  double instructions_per_tick, const State& y) {
  std::printf("root %s failures %lu", name, static_cast<unsigned long>(failures));
  if (instructions_per_tick > 0.0) {
    const double ticks = static_cast<double>(elapsed & 0xFFFFFFu);
    std::printf(" instructions_per_step %.0f", ticks * instructions_per_tick / kSteps);
  }
  std::printf("\n");
  constexpr int kX = decltype(y.x)::RowsAtCompileTime;
  float v[static_cast<unsigned>(9 + 3 + kX)];
  int n = 0;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) v[n++] = y.g.R(i, j);
  }
  for (int i = 0; i < 3; ++i) v[n++] = y.g.p(i);
  for (int i = 0; i < kX; ++i) v[n++] = y.x(i);
  print_floats(name, v, n);
}

}  // namespace

int main() {
  using namespace embedded;
  double instructions_per_tick = 0.0;
#if defined(__arm__)
  systick_start();
  constexpr std::uint32_t kSpin = 1000000u;
  const std::uint32_t t0 = systick_now();
  spin(kSpin);
  const std::uint32_t ticks = (systick_now() - t0) & kMask24;
  instructions_per_tick = ticks > 0u ? 2.0 * kSpin / ticks : 0.0;
  std::printf("calibration %.3f instructions per SysTick tick (%lu ticks for %lu instructions)\n",
              instructions_per_tick, static_cast<unsigned long>(ticks),
              static_cast<unsigned long>(2u * kSpin));
#endif
  std::uint32_t failures = 0;
  for (const NamedRigidStep& r : kRigidRoots) {
    RigidState y;
    std::uint32_t elapsed = 0;
    const std::uint32_t f = run_rigid_body(r.step, kSteps, y, kClock, elapsed);
    print_result(r.name, f, elapsed, instructions_per_tick, y);
    failures += f;
  }
  for (const NamedQuadStep& r : kQuadRoots) {
    QuadState y;
    std::uint32_t elapsed = 0;
    const std::uint32_t f = run_quad(r.step, kSteps, y, kClock, elapsed);
    print_result(r.name, f, elapsed, instructions_per_tick, y);
    failures += f;
  }
  std::printf("done failures %lu\n", static_cast<unsigned long>(failures));
  return failures == 0u ? 0 : 1;
}
