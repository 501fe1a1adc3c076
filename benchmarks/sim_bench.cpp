// benchmarks/sim_bench.cpp: ns per step of the full closed loop with sensors and turbulence, run
// through sim/closed_loop.hpp's ClosedLoop, against the same loop written by hand in this binary.
// Both: Hummingbird (models/quadrotor_presets.hpp) with first-order motors, rotor and body drag, in
// moderate Dryden turbulence (stepped once per plant step) on a 2 m/s mean wind; a BMI088-class
// IMU sampled at 1 kHz from the true state; figure-eight reference, geometric controller and
// mixer at 1 kHz; RK4 at 1 kHz; double. One iteration = one plant step (sensor, controller,
// mixer, integrator step, turbulence step). The loop wraps around every 20 s of simulated time
// (back to the start), as quadrotor_bench does. Figures: docs/simulation.md#measured-figures.
#include <benchmark/benchmark.h>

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

namespace {

using namespace liedyn;  // NOLINT(build/namespaces): benchmark
using Q = Quadrotor<double, Actuation::kRotorSpeed, DrydenWind<double>>;
using V3 = Eigen::Vector3d;

struct Meas {
  Q::State truth{SE3<double>::identity(), Eigen::Matrix<double, 10, 1>::Zero()};
  V3 gyro = V3::Zero();
};

struct Setup {
  Q quad;
  Imu<double> imu;
  Mixer<double, 4> mixer;
  GeometricGains<double> gains;
  GeometricControllerParams<double> cp;
  FigureEight<double> f8;
  Q::State y0;
  Q::Input u0;
};

bool make_setup(Setup& s) {
  QuadrotorParams<double> p = hummingbird<double>();
  p.body_drag.coefficients = V3(0.01, 0.01, 0.02);
  DrydenParams<double> dp = dryden_low_altitude(TurbulenceSeverity::kModerate, 10.0, 2.0, 1e-3);
  dp.mean_wind = V3(2, 0, 0);
  DrydenWind<double> wind;
  if (!ok(DrydenWind<double>::make(dp, 1, 0, wind)) || !ok(Q::make(p, wind, s.quad)) ||
      !ok(make_mixer(s.quad.params(), s.mixer)) ||
      !ok(Imu<double>::make(bmi088<double>(1000.0), 1, 1, s.imu))) {
    return false;
  }
  s.gains = pole_placement_gains(p.mass, p.inertia, 6.0, 0.7, 25.0, 0.8);
  s.cp = controller_params(s.quad.params());
  s.f8.center = V3(0, 0, -1.5);
  s.f8.a_x = 2;
  s.f8.a_y = 1;
  s.f8.omega = 0.5152;
  s.f8.ramp_duration = 2;
  return ok(s.quad.hover_trim(s.f8.center, 0.0, s.y0, s.u0));
}

// The controller on the true pose and velocity with the gyroscope's rate.
Status control_law(const Setup& s, const double& t, const Meas& m, Q::Input& u) noexcept {
  Eigen::Matrix<double, 6, 1> xi = Q::twist(m.truth);
  xi.head<3>() = m.gyro;
  GeometricControlOutput<double> c;
  Status st = geometric_control<double>(m.truth.g, xi, s.f8(t), s.gains, s.cp, c);
  if (!ok(st)) return st;
  MixerOutput<double, 4> mo;
  st = s.mixer.mix(c.thrust, c.moment, mo);
  if (!ok(st) && st != Status::kSaturated) return st;
  u = mo.speeds;
  return Status::kOk;
}

void BM_SimClosedLoopRK4Double(benchmark::State& state) {
  Setup s;
  if (!make_setup(s)) {
    state.SkipWithError("setup failed");
    return;
  }
  using Loop = ClosedLoop<RK4, Q, Meas, 4>;
  ClosedLoopConfig<double> c;
  c.step = 1e-3;
  c.control_period = 1e-3;
  Loop loop0;
  if (!ok(Loop::make(s.quad, c, s.y0, s.u0, loop0))) {
    state.SkipWithError("loop failed");
    return;
  }
  Loop loop = loop0;
  Imu<double> imu = s.imu;
  const auto sense = [&imu, &loop](const Q::State& y, const Q::Input& u, const double& t,
                                   Meas& m) noexcept {
    m.truth = y;
    if (imu.due(t)) {
      const ImuSample<double> x = loop.system().imu(y, u, t);
      ImuReading<double> r;
      const Status st = imu.measure(x.angular_rate, x.specific_force, r);
      if (!ok(st)) return st;
      m.gyro = r.angular_rate;
    }
    return Status::kOk;
  };
  const auto control = [&s](const double& t, const Meas& m, Q::Input& u) noexcept {
    return control_law(s, t, m, u);
  };
  for (auto _ : state) {
    const Status st = loop.step(sense, control);
    benchmark::DoNotOptimize(st);
    loop.system().wind().step();
    if (loop.steps() == 20000) {
      loop = loop0;
      imu = s.imu;
    }
  }
  benchmark::DoNotOptimize(loop.state());
}

// The same loop by hand: sample, control, step, advance the wind.
void BM_SimHandWrittenRK4Double(benchmark::State& state) {
  Setup s;
  if (!make_setup(s)) {
    state.SkipWithError("setup failed");
    return;
  }
  Q quad = s.quad;
  Imu<double> imu = s.imu;
  Q::State y = s.y0;
  Q::Input u = s.u0;
  Meas m;
  const double h = 1e-3;
  int n = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(n) * h;
    m.truth = y;
    if (imu.due(t)) {
      const ImuSample<double> x = quad.imu(y, u, t);
      ImuReading<double> r;
      if (ok(imu.measure(x.angular_rate, x.specific_force, r))) m.gyro = r.angular_rate;
    }
    Q::Input cmd = u;
    const Status sc = control_law(s, t, m, cmd);
    benchmark::DoNotOptimize(sc);
    Q::State next;
    if (ok(RK4<Q>::step(quad, y, cmd, t, h, next))) {
      y = next;
      u = cmd;
    }
    quad.wind().step();
    benchmark::DoNotOptimize(y);
    if (++n == 20000) {
      n = 0;
      y = s.y0;
      u = s.u0;
      quad = s.quad;
      imu = s.imu;
    }
  }
}

BENCHMARK(BM_SimClosedLoopRK4Double);
BENCHMARK(BM_SimHandWrittenRK4Double);

}  // namespace
