// examples/monte_carlo_hover.cpp: a seeded Monte Carlo campaign of hover flights
// (docs/simulation.md#the-monte-carlo-runner). Each seed flies the Lee 2010 quadrotor (thrust
// level, with airframe drag) holding 10 m altitude for 10 s in moderate Dryden turbulence
// (MIL-F-8785C, W20 = 30 kt) on a 5 m/s mean wind, under the geometric controller at 500 Hz
// fed by a BMI088-class IMU's gyroscope (1 kHz, noise and bias, its own random stream) for the
// body rate and the true pose and velocity (a perfect position estimator), with one plant step
// of command delay; plant 1 kHz, RK4. A flight passes when its worst position error stays
// within the bound.
//
//   monte_carlo_hover [--seeds A..B] [--threads T] [--bound METRES] [--scaling]
//
// prints the pass rate and the 50/90/99th percentiles (nearest rank) of the worst position
// error; --scaling runs the same seeds on 1 and on 2 threads and prints both wall times (the
// results are checked to be bit-identical). Seeds [A, B) can be split across machines: the
// results of [0, 100) are those of [0, 40) and [40, 100) put end to end.
#include <chrono>
#include <cmath>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <Eigen/Core>

#include "liedyn/control/geometric_controller.hpp"
#include "liedyn/control/mixer.hpp"
#include "liedyn/control/trajectory.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/models/dryden.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"
#include "liedyn/sensors/imu.hpp"
#include "liedyn/sensors/imu_presets.hpp"
#include "liedyn/sim/closed_loop.hpp"
#include "liedyn/sim/monte_carlo.hpp"
#include "turbulent_hover.hpp"

namespace {

using namespace liedyn;  // NOLINT(build/namespaces): example
using Quad = turbulent_hover::Quad;

struct Measurements {
  // pose and velocity used as if estimated
  Quad::State truth{SE3<double>::identity(), Eigen::Matrix<double, 6, 1>::Zero()};
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  // latest IMU angular rate [rad/s]
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // latest IMU specific force [m/s^2]
};
using Loop = ClosedLoop<RK4, Quad, Measurements, 4>;

struct Flight {
  double worst_error = 0;  // max |x - x_d| over the flight [m]
  double rms_error = 0;    // RMS |x - x_d| [m]
};

constexpr double kStep = 1e-3;
constexpr double kDuration = 10.0;

Status fly(std::uint64_t seed, Flight& out) noexcept {
  turbulent_hover::Setup setup;
  Status st = turbulent_hover::make(seed, kStep, setup);
  if (!ok(st)) return st;
  const Quad& quad = setup.quad;
  Imu<double> imu;
  st = Imu<double>::make(bmi088<double>(1000.0), seed, 1, imu);
  if (!ok(st)) return st;
  const Mixer<double, 4>& mixer = setup.mixer;
  const GeometricGains<double>& gains = setup.gains;
  const GeometricControllerParams<double>& cp = setup.cp;
  const Eigen::Vector3d target = setup.target;
  const TrajectoryPoint<double> ref = hold<double>(target, 0.0);
  const Quad::State& y0 = setup.y0;
  const Quad::Input& u0 = setup.u0;
  ClosedLoopConfig<double> c;
  c.step = kStep;
  c.control_period = 2e-3;
  c.delay_steps = 1;
  Loop loop;
  st = Loop::make(quad, c, y0, u0, loop);
  if (!ok(st)) return st;

  // The IMU at its own rate, from the true state and the thrusts acting at t.
  const auto sense = [&imu, &loop](const Quad::State& y, const Quad::Input& u, const double& t,
                                   Measurements& m) noexcept {
    m.truth = y;
    if (imu.due(t)) {
      const ImuSample<double> s = loop.system().imu(y, u, t);
      ImuReading<double> r;
      const Status si = imu.measure(s.angular_rate, s.specific_force, r);
      if (!ok(si)) return si;
      m.gyro = r.angular_rate;
      m.accel = r.specific_force;
    }
    return Status::kOk;
  };
  const auto control = [&](const double&, const Measurements& m, Quad::Input& u) noexcept {
    Eigen::Matrix<double, 6, 1> xi = Quad::twist(m.truth);
    xi.head<3>() = m.gyro;  // the body rate from the gyroscope
    GeometricControlOutput<double> g;
    Status sc = geometric_control<double>(m.truth.g, xi, ref, gains, cp, g);
    if (!ok(sc)) return sc;
    MixerOutput<double, 4> mo;
    sc = mixer.mix(g.thrust, g.moment, mo);
    if (!ok(sc) && sc != Status::kSaturated) return sc;
    u = mo.thrusts;
    return Status::kOk;
  };
  double sum_sq = 0;
  const auto observe = [&](Loop& l) noexcept {
    l.system().wind().step();
    const double e = (l.state().g.p - target).norm();
    if (e > out.worst_error) out.worst_error = e;
    sum_sq += e * e;
  };
  const auto steps = static_cast<std::int64_t>(kDuration / kStep + 0.5);
  st = loop.run(steps, sense, control, observe);
  if (!ok(st)) return st;
  out.rms_error = std::sqrt(sum_sq / static_cast<double>(steps));
  return Status::kOk;
}

bool parse_range(const char* s, SeedRange& r) {
  char* end = nullptr;
  const unsigned long long a = std::strtoull(s, &end, 10);
  if (end == s || end[0] != '.' || end[1] != '.') return false;
  const char* b_text = end + 2;
  const unsigned long long b = std::strtoull(b_text, &end, 10);
  if (end == b_text || *end != '\0') return false;
  r.first = a;
  r.end = b;
  return true;
}

double run_campaign(const SeedRange& seeds, unsigned threads, std::vector<Flight>& flights,
                    std::vector<Status>& statuses, Status& st) {
  const auto trial = [](std::uint64_t seed, Flight& f) noexcept { return fly(seed, f); };
  const auto t0 = std::chrono::steady_clock::now();
  st = run_trials(seeds, threads, trial, flights.data(), statuses.data());
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(t1 - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  SeedRange seeds{0, 64};
  unsigned threads = 2;
  double bound = 1.0;
  bool scaling = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc) {
      if (!parse_range(argv[++i], seeds)) {
        std::fprintf(stderr, "--seeds A..B: two integers, e.g. 0..100\n");
        return 2;
      }
    } else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) {
      threads = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    } else if (std::strcmp(argv[i], "--bound") == 0 && i + 1 < argc) {
      bound = std::strtod(argv[++i], nullptr);
    } else if (std::strcmp(argv[i], "--scaling") == 0) {
      scaling = true;
    } else {
      std::fprintf(stderr,
                   "usage: monte_carlo_hover [--seeds A..B] [--threads T] [--bound METRES] "
                   "[--scaling]\n");
      return 2;
    }
  }
  if (seeds.size() == 0 || threads == 0) {
    std::fprintf(stderr, "an empty seed range or zero threads: %s\n",
                 message(Status::kInvalidArgument));
    return 2;
  }
  const auto n = static_cast<std::size_t>(seeds.size());
  std::vector<Flight> flights(n);
  std::vector<Status> statuses(n);
  Status st = Status::kOk;
  const double wall = run_campaign(seeds, threads, flights, statuses, st);
  std::printf("seeds [%" PRIu64 ", %" PRIu64 "): %zu flights of %.0f s on %u thread(s): %.2f s "
              "wall (%.1f flights/s)\n",
              seeds.first, seeds.end, n, kDuration, threads, wall, static_cast<double>(n) / wall);
  std::size_t passed = 0;
  std::size_t failed_runs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok(statuses[i])) {
      ++failed_runs;
      flights[i].worst_error = HUGE_VAL;  // a failed flight ranks last
    } else if (flights[i].worst_error <= bound) {
      ++passed;
    }
  }
  std::printf("pass rate (worst |x - x_d| <= %.2f m): %zu / %zu = %.1f %%%s\n", bound, passed, n,
              100.0 * static_cast<double>(passed) / static_cast<double>(n),
              failed_runs > 0 ? " (some flights failed: see their Status)" : "");
  if (!ok(st)) std::printf("first failing flight: %s\n", message(st));
  const double ps[3] = {50, 90, 99};
  double pct[3];
  std::vector<double> scratch(n);
  const auto worst = [](const Flight& f) noexcept { return f.worst_error; };
  const Status sp = percentiles(flights.data(), n, worst, ps, 3, PercentileMethod::kNearestRank,
                                scratch.data(), pct);
  if (!ok(sp)) {
    std::fprintf(stderr, "percentiles: %s\n", message(sp));
    return 1;
  }
  std::printf("worst position error, nearest rank: p50 %.3f m, p90 %.3f m, p99 %.3f m\n", pct[0],
              pct[1], pct[2]);
  if (scaling) {
    std::vector<Flight> one(n);
    std::vector<Flight> two(n);
    Status s1 = Status::kOk;
    Status s2 = Status::kOk;
    const double w1 = run_campaign(seeds, 1, one, statuses, s1);
    const double w2 = run_campaign(seeds, 2, two, statuses, s2);
    const bool same = std::memcmp(one.data(), two.data(), n * sizeof(Flight)) == 0;
    std::printf("scaling: 1 thread %.2f s, 2 threads %.2f s: %.2fx throughput; results %s\n", w1,
                w2, w1 / w2, same ? "bit-identical" : "DIFFER");
    if (!same) return 1;
  }
  return 0;
}
