// examples/turbulent_hover.hpp: the hover-in-turbulence scenario shared by
// examples/monte_carlo_hover.cpp (the seeded campaign) and tests/sim/closed_loop_test.cpp (the
// scenario test a user can copy): the Lee 2010 vehicle (thrust level) with some airframe drag, so
// that the air moves it, in moderate Dryden turbulence (MIL-F-8785C, W20 = 30 kt, 10 m altitude)
// on a 5 m/s mean wind from the south, the turbulence discretised for the plant step and seeded;
// its hover trim at 10 m altitude; the geometric controller's gains, parameters and mixer
// (docs/simulation.md#the-harness).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "liedyn/control/geometric_controller.hpp"
#include "liedyn/control/mixer.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/models/dryden.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"

namespace turbulent_hover {

using Quad = liedyn::ThrustQuadrotor<double, liedyn::DrydenWind<double>>;

/// The vehicle, its controller and the trimmed start of one seeded flight.
struct Setup {
  Quad quad;
  liedyn::Mixer<double, 4> mixer;
  liedyn::GeometricGains<double> gains;
  liedyn::GeometricControllerParams<double> cp;
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, -10);  ///< hover point, NED [m]
  Quad::State y0;                                        ///< trimmed at the target
  Quad::Input u0;                                        ///< the trim thrusts [N]
};

/// Builds the scenario for `seed` (the turbulence's random stream) at plant step `step` [s];
/// the first failing Status, `out` then partly written.
inline liedyn::Status make(std::uint64_t seed, double step, Setup& out) noexcept {
  using namespace liedyn;  // NOLINT(build/namespaces): example
  QuadrotorParams<double, Actuation::kRotorThrust, 4> p = lee2010<double>();
  p.body_drag.coefficients = Eigen::Vector3d(0.1, 0.1, 0.15);
  DrydenParams<double> dp = dryden_low_altitude(TurbulenceSeverity::kModerate, 10.0, 5.0, step);
  dp.mean_wind = Eigen::Vector3d(5, 0, 0);
  DrydenWind<double> wind;
  Status st = DrydenWind<double>::make(dp, seed, 0, wind);
  if (!ok(st)) return st;
  st = Quad::make(p, wind, out.quad);
  if (!ok(st)) return st;
  st = make_mixer(out.quad.params(), out.mixer);
  if (!ok(st)) return st;
  out.gains = lee2010_gains(p.mass);
  out.cp = controller_params(p);
  return out.quad.hover_trim(out.target, 0.0, out.y0, out.u0);
}

}  // namespace turbulent_hover
