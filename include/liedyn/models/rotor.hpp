/// \file
/// liedyn/models/rotor.hpp: the rotors of a multirotor as a list, and the allocation matrix
/// from rotor thrusts to the body wrench they produce (docs/theory.md#quadrotor).
/// Frames: body FRD (x forward, y right, z down), origin O at the centre of mass.
/// Rotor i sits at body point s_i [m] (its hub), pushes with thrust T_i >= 0 along -e3 body
/// ("up"), and spins with sign sigma_i = +1 when it turns positively about +z body, i.e.
/// CLOCKWISE SEEN FROM ABOVE; sigma_i = -1 is counter-clockwise seen from above. Its wrench on
/// the body, (torque about O, force) in body axes, is (docs/theory.md#quadrotor)
///   force  -T_i e3,    torque  s_i x (-T_i e3) - sigma_i kappa_i T_i e3,
/// the last term being the reaction of the rotor's aerodynamic drag torque, kappa_i = k_m / k_f
/// [m] its torque/thrust ratio. With rotor speed W_i [rad/s]: T_i = k_f W_i^2 [N],
/// drag torque k_m W_i^2 [N m].
/// So a clockwise rotor (sigma = +1) yaws the body counter-clockwise seen from above (negative
/// yaw about +z down), as PX4's KM sign says: "a positive value for a rotor with CCW rotation"
/// gives a positive yaw moment (PX4-Autopilot src/modules/control_allocator/module.yaml).
///
/// Layouts (docs/parameters.md#px4-quad-x, docs/parameters.md#asctec-hummingbird):
///   quad_x_rotors:    PX4 quad X numbering (4001_quad_x; PX4-Autopilot
///                     docs/en/dev_airframes/adding_a_new_frame.md): index 0..3 = PX4 motor 1..4
///                     0 front-right CCW, 1 rear-left CCW, 2 front-left CW, 3 rear-right CW,
///                     at (+-a, +-a, 0), a = arm / sqrt(2).
///   quad_plus_rotors: RotorS Hummingbird numbering (rotors_description/urdf/hummingbird.xacro
///                     l.69-155, frame converted FLU -> FRD): 0 front CW, 1 left CCW, 2 back CW,
///                     3 right CCW, at arm length on the body axes.
/// Allocation: allocation_matrix (6 x N, thrusts -> (torque, force)) and
/// thrust_moment_matrix (4 x N, thrusts -> (collective thrust T = sum T_i, M_x, M_y, M_z)).
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/small_dense.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"

namespace liedyn {

/// One rotor of a multirotor, body FRD axes, origin at the centre of mass: it pushes with
/// thrust T along -e3 body ("up") and its wrench on the body (torque about the centre of
/// mass, force) is (s x (-T e3) - spin kappa T e3, -T e3) (docs/theory.md#quadrotor).
template <typename Scalar>
struct Rotor {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< 3-vector, FRD
  /// Hub position s_i from the centre of mass, body FRD axes [m].
  Vector3 position = Vector3::Zero();
  /// +1: turns positively about +z body (clockwise seen from above); -1: counter-clockwise.
  Scalar spin = Scalar(1);
  /// Thrust coefficient k_f: T = k_f W^2 [N/(rad/s)^2]. For a thrust-level rotor (no speed
  /// model) it only scales k_m into the torque/thrust ratio; set it to 1 there.
  Scalar k_f = Scalar(1);
  /// Drag-torque coefficient k_m: Q = k_m W^2 [N m/(rad/s)^2].
  Scalar k_m = Scalar(0);

  /// kappa = k_m / k_f [m]: yaw reaction torque per newton of thrust.
  Scalar torque_ratio() const noexcept { return k_m / k_f; }

  /// kNotFinite for non-finite data; kInvalidArgument unless spin is +1 or -1, k_f > 0 and
  /// k_m >= 0.
  Status validate() const noexcept {
    if (!is_finite(position) || !is_finite_scalar(spin) || !is_finite_scalar(k_f) ||
        !is_finite_scalar(k_m)) {
      return Status::kNotFinite;
    }
    using std::abs;
    const bool unit_spin = abs(abs(spin) - Scalar(1)) <= Scalar(0);
    if (!unit_spin || !(k_f > Scalar(0)) || !(k_m >= Scalar(0))) return Status::kInvalidArgument;
    return Status::kOk;
  }
};

/// The rotor list of an N-rotor vehicle (fixed size, no allocation).
template <typename Scalar, int N>
using RotorArray = std::array<Rotor<Scalar>, static_cast<std::size_t>(N)>;

/// Status of the first rotor that fails Rotor::validate, else kOk.
template <typename Scalar, int N>
Status validate_rotors(const RotorArray<Scalar, N>& rotors) noexcept {
  for (const Rotor<Scalar>& r : rotors) {
    const Status s = r.validate();
    if (!ok(s)) return s;
  }
  return Status::kOk;
}

/// Quad X, PX4 motor numbering (docs/parameters.md#px4-quad-x; index i = PX4 "Motor i+1"):
///   0: front-right (+a, +a) CCW;  1: rear-left (-a, -a) CCW;
///   2: front-left  (+a, -a) CW;   3: rear-right (-a, +a) CW;     a = arm / sqrt(2), z = 0.
/// `arm` is the hub distance from the centre of mass [m]; `z` the hub height (FRD, down) [m].
template <typename Scalar>
RotorArray<Scalar, 4> quad_x_rotors(const Scalar& arm, const Scalar& k_f, const Scalar& k_m,
                                    const Scalar& z = Scalar(0)) noexcept {
  using std::sqrt;
  const Scalar a = arm * sqrt(Scalar(0.5));
  using V = typename Rotor<Scalar>::Vector3;
  RotorArray<Scalar, 4> r;
  r[0] = Rotor<Scalar>{V(a, a, z), Scalar(-1), k_f, k_m};
  r[1] = Rotor<Scalar>{V(-a, -a, z), Scalar(-1), k_f, k_m};
  r[2] = Rotor<Scalar>{V(a, -a, z), Scalar(1), k_f, k_m};
  r[3] = Rotor<Scalar>{V(-a, a, z), Scalar(1), k_f, k_m};
  return r;
}

/// Quad +, RotorS Hummingbird numbering (docs/parameters.md, FLU -> FRD: y and z negated):
///   0: front (+l, 0) CW;  1: left (0, -l) CCW;  2: back (-l, 0) CW;  3: right (0, +l) CCW.
/// `arm` = l [m]; `z` the hub height (FRD, down) [m].
template <typename Scalar>
RotorArray<Scalar, 4> quad_plus_rotors(const Scalar& arm, const Scalar& k_f, const Scalar& k_m,
                                       const Scalar& z = Scalar(0)) noexcept {
  using V = typename Rotor<Scalar>::Vector3;
  const Scalar o(0);
  RotorArray<Scalar, 4> r;
  r[0] = Rotor<Scalar>{V(arm, o, z), Scalar(1), k_f, k_m};
  r[1] = Rotor<Scalar>{V(o, -arm, z), Scalar(-1), k_f, k_m};
  r[2] = Rotor<Scalar>{V(-arm, o, z), Scalar(1), k_f, k_m};
  r[3] = Rotor<Scalar>{V(o, arm, z), Scalar(-1), k_f, k_m};
  return r;
}

/// The wrench (torque about O, force), body axes, of rotor thrust T [N] (docs/theory.md#quadrotor):
/// (s x (-T e3) - sigma kappa T e3, -T e3).
template <typename Scalar>
Eigen::Matrix<Scalar, 6, 1> rotor_wrench(const Rotor<Scalar>& rotor, const Scalar& T) noexcept {
  const Eigen::Matrix<Scalar, 3, 1> f(Scalar(0), Scalar(0), -T);
  Eigen::Matrix<Scalar, 6, 1> w;
  w.template head<3>() = rotor.position.cross(f);
  w(2) -= rotor.spin * rotor.torque_ratio() * T;
  w.template tail<3>() = f;
  return w;
}

/// A (6 x N): body wrench (torque, force) = A * thrusts. Column i = rotor_wrench(rotor_i, 1).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, 6, N> allocation_matrix(const RotorArray<Scalar, N>& rotors) noexcept {
  Eigen::Matrix<Scalar, 6, N> A;
  for (int i = 0; i < N; ++i) {
    A.col(i) = rotor_wrench(rotors[static_cast<std::size_t>(i)], Scalar(1));
  }
  return A;
}

/// B (4 x N): (collective thrust T = sum T_i [N], M_x, M_y, M_z [N m]) = B * thrusts, the form
/// of Lee et al. 2010 eq. (1) ([f; M]); the force is -T e3 (in-plane forces are zero).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, 4, N> thrust_moment_matrix(const RotorArray<Scalar, N>& rotors) noexcept {
  const Eigen::Matrix<Scalar, 6, N> A = allocation_matrix<Scalar, N>(rotors);
  Eigen::Matrix<Scalar, 4, N> B;
  B.row(0) = -A.row(5);
  B.template bottomRows<3>() = A.template topRows<3>();
  return B;
}

/// P = B^T (B B^T)^-1 (N x 4), the least-norm right inverse of a thrust_moment_matrix B: for a
/// quad, B^-1. The rank test is made on B with unit rows (thrust and moment rows have unlike
/// units and sizes: a Lee 2010 yaw row is 1e3 smaller than its thrust row): kNearSingular when
/// the smallest pivot of that Gram matrix is below 64 eps times the largest, or a row is zero;
/// kNotFinite for a non-finite entry. P is written only on kOk.
template <typename Scalar, int N>
Status allocation_pseudo_inverse(const Eigen::Matrix<Scalar, 4, N>& B,
                                 Eigen::Matrix<Scalar, N, 4>& P) noexcept {
  if (!is_finite(B)) return Status::kNotFinite;
  Eigen::Matrix<Scalar, 4, 1> inv_norm;  // 1 / |row r of B|
  for (int r = 0; r < 4; ++r) {
    const Scalar norm = B.row(r).norm();
    if (!(norm > Scalar(0))) return Status::kNearSingular;
    inv_norm(r) = Scalar(1) / norm;
  }
  Eigen::Matrix<Scalar, 4, N> Bn;  // B with unit rows
  for (int c = 0; c < N; ++c) {
    for (int r = 0; r < 4; ++r) Bn(r, c) = inv_norm(r) * B(r, c);
  }
  // The Gram matrix has a unit diagonal, so the unpivoted Cholesky pivots d_j measure how far
  // row j is from the span of the rows before it. Both products are plain loops, summed in the
  // order of Eigen's vectorised fixed-size products on x86-64 (so P keeps its bits there) at a
  // fraction of their compile time (docs/benchmarks.md#build-cost): the Gram matrix term by
  // term, P's four-term sums in pairs.
  Eigen::Matrix<Scalar, 4, 4> gram;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      Scalar sum = Bn(i, 0) * Bn(j, 0);
      for (int k = 1; k < N; ++k) sum += Bn(i, k) * Bn(j, k);
      gram(i, j) = sum;
    }
  }
  const SmallCholesky<Scalar, 4> llt(gram);
  if (!llt.ok()) return Status::kNearSingular;
  Scalar d_min = llt.pivot(0), d_max = llt.pivot(0);
  for (int j = 1; j < 4; ++j) {
    d_min = llt.pivot(j) < d_min ? llt.pivot(j) : d_min;
    d_max = llt.pivot(j) > d_max ? llt.pivot(j) : d_max;
  }
  if (!(d_min > Scalar(64) * Scalar(Tolerance<Scalar>::kEps) * d_max)) {
    return Status::kNearSingular;
  }
  const Eigen::Matrix<Scalar, 4, 4> G_inv = llt.inverse();
  for (int j = 0; j < 4; ++j) {  // P = Bn^T G^-1 diag(inv_norm)
    for (int i = 0; i < N; ++i) {
      const Scalar even = Bn(0, i) * G_inv(0, j) + Bn(2, i) * G_inv(2, j);
      const Scalar odd = Bn(1, i) * G_inv(1, j) + Bn(3, i) * G_inv(3, j);
      P(i, j) = (even + odd) * inv_norm(j);
    }
  }
  return Status::kOk;
}

}  // namespace liedyn
