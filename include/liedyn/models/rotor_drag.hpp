/// \file
/// liedyn/models/rotor_drag.hpp: rotor drag ("H-force"), linear in rotor speed times the hub's
/// air-relative velocity, as in RotorPy (docs/parameters.md: rotorpy/vehicles/multirotor.py
/// l.338, l.348) and RotorS (docs/parameters.md: gazebo_motor_model.cpp l.440-451).
///   v_i = v_air + omega x s_i                       hub air-relative velocity, body axes
///   H_i = -|W_i| diag(k_d, k_d, k_z) v_i            applied at the hub s_i (body axes)
///   wrench_i = (s_i x H_i, H_i)                     (torque about O, force)
/// v_air = v - R^T w_n is the body's air-relative velocity (v the body-axis velocity of O, w_n
/// the wind in NED). k_d [N/((rad/s)(m/s)) = kg/rad] acts in the rotor plane (RotorPy k_d,
/// RotorS rotor_drag_coefficient), k_z along the rotor axis (RotorPy's "induced inflow" k_z;
/// RotorS has none: k_z = 0). The rotor axis is body z for every rotor of this model.
/// The matrix diag(k_d, k_d, k_z) is the same in FLU and FRD, so RotorPy's numbers carry over.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/models/rotor.hpp"

namespace liedyn {

/// Rotor drag ("H-force") H_i = -|W_i| diag(k_d, k_d, k_z) v_i at each hub, v_i the hub's
/// air-relative velocity in body axes, as in RotorPy (docs/parameters.md: multirotor.py l.338,
/// l.348) and RotorS (docs/parameters.md: gazebo_motor_model.cpp l.440-451; k_z = 0 there).
/// Zero by default (no rotor drag).
template <typename Scalar>
struct RotorDragParams {
  /// In-plane coefficient [N/((rad/s)(m/s))].
  Scalar k_d = Scalar(0);
  /// Axial coefficient [N/((rad/s)(m/s))].
  Scalar k_z = Scalar(0);

  /// kNotFinite for non-finite data, kInvalidArgument for a negative coefficient.
  Status validate() const noexcept {
    if (!is_finite_scalar(k_d) || !is_finite_scalar(k_z)) return Status::kNotFinite;
    if (!(k_d >= Scalar(0)) || !(k_z >= Scalar(0))) return Status::kInvalidArgument;
    return Status::kOk;
  }
};

/// The summed rotor-drag wrench (torque about O, force), body axes, for rotor speeds `speeds`
/// [rad/s], body rate omega [rad/s] and air-relative velocity v_air [m/s] (both body axes).
/// Written per component (the operations and their order are those of v_air + omega.cross(s_i),
/// s_i.cross(H_i) and the sums from zero, so the bits are those of the vector form): built
/// through 3-vectors, GCC's -O2 vectoriser stored each component and read pairs back as one
/// 16-byte load, a store-forwarding stall on every rotor (docs/benchmarks.md#flattened-hot-paths).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, 6, 1> rotor_drag_wrench(const RotorArray<Scalar, N>& rotors,
                                              const RotorDragParams<Scalar>& drag,
                                              const Eigen::Matrix<Scalar, N, 1>& speeds,
                                              const Eigen::Matrix<Scalar, 3, 1>& omega,
                                              const Eigen::Matrix<Scalar, 3, 1>& v_air) noexcept {
  using std::abs;
  Scalar m0(0), m1(0), m2(0), f0(0), f1(0), f2(0);
  for (int i = 0; i < N; ++i) {
    const Eigen::Matrix<Scalar, 3, 1>& s = rotors[static_cast<std::size_t>(i)].position;
    const Scalar s0 = s(0), s1 = s(1), s2 = s(2);
    // v_hub = v_air + omega x s
    const Scalar v0 = v_air(0) + (omega(1) * s2 - omega(2) * s1);
    const Scalar v1 = v_air(1) + (omega(2) * s0 - omega(0) * s2);
    const Scalar v2 = v_air(2) + (omega(0) * s1 - omega(1) * s0);
    const Scalar w = abs(speeds(i));
    const Scalar h0 = -w * drag.k_d * v0;
    const Scalar h1 = -w * drag.k_d * v1;
    const Scalar h2 = -w * drag.k_z * v2;
    m0 += s1 * h2 - s2 * h1;  // s x H
    m1 += s2 * h0 - s0 * h2;
    m2 += s0 * h1 - s1 * h0;
    f0 += h0;
    f1 += h1;
    f2 += h2;
  }
  // Coefficient by coefficient, not through Eigen's comma initializer, which where it is not
  // inlined (-Os, -O0, other compilers) costs about a hundred instructions a call
  // (docs/benchmarks.md#store-forwarding-stalls).
  Eigen::Matrix<Scalar, 6, 1> out;
  out(0) = m0;
  out(1) = m1;
  out(2) = m2;
  out(3) = f0;
  out(4) = f1;
  out(5) = f2;
  return out;
}

}  // namespace liedyn
