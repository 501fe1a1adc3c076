/// \file
/// \brief The umbrella header: every header of liedyn (docs/design.md#layers).
///
/// Layers are listed in dependency order; each block is one folder, include/liedyn/LAYER/.
/// Including it costs only parsing: templates are instantiated where they are used.
#pragma once

// core/
#include "liedyn/core/assert.hpp"
#include "liedyn/core/finite.hpp"
#include "liedyn/core/small_dense.hpp"
#include "liedyn/core/random.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"

// lie/
#include "liedyn/lie/attitude.hpp"
#include "liedyn/lie/coefficients.hpp"
#include "liedyn/lie/frames.hpp"
#include "liedyn/lie/group_concept.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"
#include "liedyn/lie/state_space.hpp"

// mechanics/
#include "liedyn/mechanics/buoyancy.hpp"
#include "liedyn/mechanics/centroidal_inertia.hpp"
#include "liedyn/mechanics/concepts.hpp"
#include "liedyn/mechanics/euler_poincare.hpp"
#include "liedyn/mechanics/forces.hpp"
#include "liedyn/mechanics/gravity.hpp"
#include "liedyn/mechanics/inertia.hpp"
#include "liedyn/mechanics/potential.hpp"
#include "liedyn/mechanics/state_views.hpp"

// integrate/
#include "liedyn/integrate/checked_step.hpp"
#include "liedyn/integrate/commutator_free.hpp"
#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/integrate/exponential_product.hpp"
#include "liedyn/integrate/fixed_step.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/integrate/rkmk.hpp"
#include "liedyn/integrate/step_checks.hpp"
#include "liedyn/integrate/step_input.hpp"
#include "liedyn/integrate/system.hpp"
#include "liedyn/integrate/tableaus.hpp"
#include "liedyn/integrate/unroll.hpp"

// models/
#include "liedyn/models/added_mass.hpp"
#include "liedyn/models/airship.hpp"
#include "liedyn/models/airship_aero.hpp"
#include "liedyn/models/airship_presets.hpp"
#include "liedyn/models/airship_trim.hpp"
#include "liedyn/models/atmosphere.hpp"
#include "liedyn/models/atmospheric_buoyancy.hpp"
#include "liedyn/models/body_drag.hpp"
#include "liedyn/models/command_maps.hpp"
#include "liedyn/models/dryden.hpp"
#include "liedyn/models/ground_contact.hpp"
#include "liedyn/models/gust.hpp"
#include "liedyn/models/ideal_imu.hpp"
#include "liedyn/models/motor.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_loads.hpp"
#include "liedyn/models/quadrotor_presets.hpp"
#include "liedyn/models/quadrotor_trim.hpp"
#include "liedyn/models/rotor.hpp"
#include "liedyn/models/rotor_drag.hpp"
#include "liedyn/models/rotor_layouts.hpp"
#include "liedyn/models/rotor_momentum.hpp"
#include "liedyn/models/vehicle_state.hpp"
#include "liedyn/models/wind.hpp"

// sensors/
#include "liedyn/sensors/barometer.hpp"
#include "liedyn/sensors/gps.hpp"
#include "liedyn/sensors/imu.hpp"
#include "liedyn/sensors/imu_presets.hpp"
#include "liedyn/sensors/magnetometer.hpp"
#include "liedyn/sensors/sample_clock.hpp"

// control/
#include "liedyn/control/controllability.hpp"
#include "liedyn/control/geometric_controller.hpp"
#include "liedyn/control/lqr.hpp"
#include "liedyn/control/mixer.hpp"
#include "liedyn/control/riccati.hpp"
#include "liedyn/control/stability.hpp"
#include "liedyn/control/trajectory.hpp"

// analysis/
#include "liedyn/analysis/discretize.hpp"
#include "liedyn/analysis/discretize_autodiff.hpp"
#include "liedyn/analysis/linearize.hpp"
#include "liedyn/analysis/linearize_autodiff.hpp"
#include "liedyn/analysis/trim.hpp"
#include "liedyn/sim/closed_loop.hpp"
#include "liedyn/sim/monte_carlo.hpp"
