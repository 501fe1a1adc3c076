// examples/motor_orders.cpp: every firmware rotor layout of models/rotor_layouts.hpp as CSV
// (layout, motor number as the firmware writes it, hub azimuth [deg, FRD, from forward towards
// the right], spin seen from above), from the library's own tables, for
// examples/plot_motor_orders.py, which draws docs/images/motor_orders.png
// (docs/flight-stack.md#motor-orders). Writes motor_orders.csv, or the file named by argv[1].
#include <cstdio>

#include "liedyn/models/rotor_layouts.hpp"

namespace {

template <int N>
void rows(std::FILE* f, const char* name, const liedyn::RotorLayout<N>& layout) {
  for (int m = 0; m < N; ++m) {
    const auto k = static_cast<std::size_t>(m);
    std::fprintf(f, "%s,%d,%.4f,%s\n", name, m + 1, layout.azimuth_deg[k],
                 layout.spin[k] > 0 ? "CW" : "CCW");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : "motor_orders.csv";
  std::FILE* f = std::fopen(path, "w");
  if (f == nullptr) {
    std::fprintf(stderr, "motor_orders: cannot write %s\n", path);
    return 1;
  }
  std::fprintf(f, "layout,motor,azimuth_deg,spin\n");
  rows(f, "kPx4QuadX", liedyn::kPx4QuadX);
  rows(f, "kPx4QuadPlus", liedyn::kPx4QuadPlus);
  rows(f, "kPx4HexaX", liedyn::kPx4HexaX);
  rows(f, "kPx4OctoX", liedyn::kPx4OctoX);
  rows(f, "kArduPilotQuadX", liedyn::kArduPilotQuadX);
  rows(f, "kBetaflightQuadX", liedyn::kBetaflightQuadX);
  rows(f, "kCrazyflieQuadX", liedyn::kCrazyflieQuadX);
  const bool written = std::fclose(f) == 0;
  std::printf("motor_orders: 7 layouts written to %s\n", path);
  return written ? 0 : 1;
}
