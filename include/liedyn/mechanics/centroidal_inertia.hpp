/// \file
/// liedyn/mechanics/centroidal_inertia.hpp: the inertia of a rigid body on SE3 whose body origin
/// O is its centre of mass, I = diag(J, m I3), stored as m, 1/m, J and J^-1 (no 6x6 matrix, no
/// 6x6 product); with a diagonal J (principal body axes) as the special case
/// CentroidalInertia<Scalar, InertiaForm::kDiagonal> (J and J^-1 stored as 3-vectors).
/// A model of the Inertia concept of mechanics/inertia.hpp (apply, solve, coadjoint, acceleration,
/// matrix), so
/// it plugs into EulerPoincare unchanged. The coadjoint term is written blockwise: with
/// xi = (omega, v) and I xi = (J omega, m v), ad*_xi (I xi) = (J omega x omega + m v x v,
/// m v x omega) (lie/se3.hpp, coad_apply), and m v x v = 0, so
///   ad*_xi (I xi) = (J omega x omega, m v x omega)       (docs/theory.md#quadrotor),
/// the gyroscopic torque and the transport force of eq. 7 (Newton-Euler at the centre of mass).
/// Validated once when built, by exactly the checks (and Status values) of
/// rigid_body_inertia(m, Jc, out) on the dense diag(Jc, m I3).
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/status.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/mechanics/inertia.hpp"

namespace liedyn {

/// How the rotational inertia J of a CentroidalInertia is stored.
enum class InertiaForm : std::uint8_t {
  kFull,      ///< J a symmetric 3x3 matrix (any body axes)
  kDiagonal,  ///< J = diag(J_x, J_y, J_z) (principal body axes)
};

namespace inertia_detail {
/// J stored as a 3x3 matrix (kFull) or as its diagonal (kDiagonal), with its inverse.
template <typename Scalar, InertiaForm F>
struct RotationalBlock;

template <typename Scalar>
struct RotationalBlock<Scalar, InertiaForm::kFull> {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  Matrix3 J = Matrix3::Identity();
  Matrix3 J_inv = Matrix3::Identity();
  Vector3 apply(const Vector3& w) const noexcept { return J * w; }
  Vector3 solve(const Vector3& tau) const noexcept { return J_inv * tau; }
  Matrix3 matrix() const noexcept { return J; }
  Matrix3 inverse() const noexcept { return J_inv; }
  void set(const Matrix3& J_in, const Matrix3& J_inv_in) noexcept {
    J = J_in;
    J_inv = J_inv_in;
  }
};

template <typename Scalar>
struct RotationalBlock<Scalar, InertiaForm::kDiagonal> {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  Vector3 J = Vector3::Ones();
  Vector3 J_inv = Vector3::Ones();
  Vector3 apply(const Vector3& w) const noexcept { return J.cwiseProduct(w); }
  Vector3 solve(const Vector3& tau) const noexcept { return J_inv.cwiseProduct(tau); }
  Matrix3 matrix() const noexcept { return J.asDiagonal(); }
  Matrix3 inverse() const noexcept { return J_inv.asDiagonal(); }
  void set(const Matrix3& J_in, const Matrix3& J_inv_in) noexcept {
    J = J_in.diagonal();
    J_inv = J_inv_in.diagonal();
  }
};
}  // namespace inertia_detail

/// I = diag(J, m I3): a rigid body on SE3 about its centre of mass, with mass m [kg] and
/// rotational inertia J about the centre of mass in body axes [kg m^2] (a symmetric 3x3 matrix
/// for InertiaForm::kFull, principal moments for kDiagonal). Twists (omega, v) and wrenches
/// (torque about the centre of mass, force), angular first. Build it with make().
/// \tparam Scalar float, double or an autodiff scalar.
/// \tparam F how J is stored (InertiaForm).
template <typename Scalar_, InertiaForm F = InertiaForm::kFull>
class CentroidalInertia {
 public:
  using Scalar = Scalar_;  ///< The scalar type.
  using Group = SE3<Scalar>;  ///< The group: SE3.
  using Matrix = typename Group::Matrix;  ///< A 6x6 matrix (matrix(), inverse()).
  using Tangent = typename Group::Tangent;  ///< A twist, or a momentum / wrench covector.
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< A 3-vector.
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;  ///< A 3x3 matrix.
  static constexpr InertiaForm kForm = F;  ///< How J is stored.

  /// m = 1, J = I3: the identity inertia (a valid object; build real ones with make()).
  CentroidalInertia() noexcept = default;

  /// Checks m [kg] and Jc [kg m^2] exactly as rigid_body_inertia(m, Jc, out) does for the dense
  /// diag(Jc, m I3), with the same Status values: kNotFinite for a non-finite m or Jc;
  /// kInvalidArgument for m <= 0; kNotSymmetric or kNotPositiveDefinite for a Jc that is not
  /// symmetric (relative Tolerance::kSymmetry) or not positive definite; kNearSingular when
  /// diag(Jc, m I3) is ill-conditioned (Inertia::make). For InertiaForm::kDiagonal, Jc's
  /// off-diagonal entries must be zero, else kInvalidArgument. Writes `out` only on kOk.
  static Status make(const Scalar& m, const Matrix3& Jc, CentroidalInertia& out) noexcept {
    Inertia<Group> dense;
    const Status s = rigid_body_inertia(m, Jc, dense);
    if (!ok(s)) return s;
    if constexpr (F == InertiaForm::kDiagonal) {
      const Matrix3 off = Jc - Matrix3(Jc.diagonal().asDiagonal());
      if (off.cwiseAbs().maxCoeff() > Scalar(0)) return Status::kInvalidArgument;
    }
    out.m_ = m;
    out.m_inv_ = Scalar(1) / m;
    out.rot_.set(dense.matrix().template topLeftCorner<3, 3>(),
                 dense.inverse().template topLeftCorner<3, 3>());
    return Status::kOk;
  }
  /// make() from the principal moments J = diag(j) [kg m^2]; the same Status values.
  static Status make(const Scalar& m, const Vector3& j, CentroidalInertia& out) noexcept {
    return make(m, Matrix3(j.asDiagonal()), out);
  }

  /// I xi = (J omega, m v): the body momentum (angular about the centre of mass, linear).
  Tangent apply(const Tangent& xi) const noexcept {
    Tangent mu;
    Group::angular(mu) = rot_.apply(Group::angular(xi));
    Group::linear(mu) = m_ * Group::linear(xi);
    return mu;
  }
  /// I^-1 mu = (J^-1 mu_omega, mu_v / m).
  Tangent solve(const Tangent& mu) const noexcept {
    Tangent xi;
    Group::angular(xi) = rot_.solve(Group::angular(mu));
    Group::linear(xi) = m_inv_ * Group::linear(mu);
    return xi;
  }
  /// ad*_xi (I xi) = (J omega x omega, m v x omega): the gyroscopic torque and the transport
  /// force (the m v x v term of the general coadjoint is zero).
  Tangent coadjoint(const Tangent& xi) const noexcept {
    const Vector3 w = Group::angular(xi);
    Tangent out;
    Group::angular(out) = rot_.apply(w).cross(w);
    Group::linear(out) = m_ * Group::linear(xi).cross(w);
    return out;
  }
  /// I^-1 (ad*_xi (I xi) + b - d) = (J^-1 (J omega x omega + tau), v x omega + F / m) with
  /// (tau, F) = b - d: the twist rate under the body wrench b and the potential's differential
  /// d = g^*dPi, combined block by block (Inertia::acceleration).
  Tangent acceleration(const Tangent& xi, const Tangent& b, const Tangent& d) const noexcept {
    const Vector3 w = Group::angular(xi);
    const Vector3 w_dot =
        rot_.solve(rot_.apply(w).cross(w) + (Group::angular(b) - Group::angular(d)));
    const Vector3 v_dot =
        Group::linear(xi).cross(w) + m_inv_ * (Group::linear(b) - Group::linear(d));
    // Stored coefficient by coefficient, not as two 3-vector halves: the halves' stores, (0, 1),
    // (2), (3, 4), (5), read back as the pairs (2, 3) and (4, 5) of a 6-vector copy stalled
    // store-to-load forwarding (docs/benchmarks.md#store-forwarding-stalls). The same values.
    Tangent a;
    a(0) = w_dot(0);
    a(1) = w_dot(1);
    a(2) = w_dot(2);
    a(3) = v_dot(0);
    a(4) = v_dot(1);
    a(5) = v_dot(2);
    return a;
  }
  /// The 6x6 matrix diag(J, m I3) (built on each call; for analyses, not the dynamics).
  Matrix matrix() const noexcept {
    Matrix I = Matrix::Zero();
    I.template topLeftCorner<3, 3>() = rot_.matrix();
    I.template bottomRightCorner<3, 3>() = m_ * Matrix3::Identity();
    return I;
  }
  /// The 6x6 matrix diag(J^-1, I3 / m) (built on each call).
  Matrix inverse() const noexcept {
    Matrix I = Matrix::Zero();
    I.template topLeftCorner<3, 3>() = rot_.inverse();
    I.template bottomRightCorner<3, 3>() = m_inv_ * Matrix3::Identity();
    return I;
  }
  /// The mass m [kg].
  const Scalar& mass() const noexcept { return m_; }
  /// J about the centre of mass, body axes [kg m^2].
  Matrix3 rotational() const noexcept { return rot_.matrix(); }

 private:
  Scalar m_ = Scalar(1);
  Scalar m_inv_ = Scalar(1);
  inertia_detail::RotationalBlock<Scalar, F> rot_;
};

/// A CentroidalInertia with a diagonal J (principal body axes).
template <typename Scalar>
using DiagonalInertia = CentroidalInertia<Scalar, InertiaForm::kDiagonal>;

}  // namespace liedyn
