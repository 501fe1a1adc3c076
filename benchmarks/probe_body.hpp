// benchmarks/probe_body.hpp: the SE3 rigid body with gravity of the probe translation units
// (build_cost_tu.cpp, step_instructions.cpp): the dense inertia, uniform gravity and a body-wrench
// input, with the AscTec Hummingbird mass properties (docs/parameters.md). Not a CMake target.
#pragma once

#include <Eigen/Core>

#include "liedyn/liedyn.hpp"

namespace probe {

using S = double;
using G = liedyn::SE3<S>;
using Body = liedyn::
    EulerPoincare<G, liedyn::Inertia<G>, liedyn::UniformGravity<G>, liedyn::InputMatrix<G, 6>>;

/// The parts of the body (m = 0.716 kg, J = diag(0.007, 0.007, 0.012) kg m^2, the input the body
/// wrench itself) through the checked builders; false when a builder refuses.
inline bool make_parts(liedyn::Inertia<G>& inertia,
                       liedyn::UniformGravity<G>& gravity,
                       liedyn::InputMatrix<G, 6>& forces) {
  const Eigen::Matrix3d J = Eigen::Vector3d(0.007, 0.007, 0.012).asDiagonal();
  return liedyn::ok(liedyn::rigid_body_inertia(0.716, J, inertia)) &&
         liedyn::ok(liedyn::UniformGravity<G>::make(0.716, Eigen::Vector3d::Zero(), gravity)) &&
         liedyn::ok(liedyn::InputMatrix<G, 6>::make(Eigen::Matrix<S, 6, 6>::Identity(), forces));
}

}  // namespace probe
