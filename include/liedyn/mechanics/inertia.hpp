/// \file
/// liedyn/mechanics/inertia.hpp: the constant inertia I : g -> g* of Definition 2 (seed), an SPD
/// dim x dim matrix, checked and factorised once when built; apply() is I xi and solve() is
/// I^-1 mu, one small matrix-vector product each, no allocation.
/// Conventions: angular-first (torque, force) covectors and (omega, v) twists (docs/theory.md).
/// Builders (docs/theory.md#rigid-body-inertia-about-the-centre-of-volume; the seed's sign, E1):
///   SE3 rigid body about an origin O, centre of mass at body offset r from O:
///     I_RB = [[J_O, m hat(r)], [-m hat(r), m I3]],  J_O = Jc + m (r^T r I3 - r r^T)
///   at the centre of mass (r = 0): diag(Jc, m I3);  SO3: J;  plus a symmetric added mass I_A.
/// Every builder returns a Status and writes its output only on kOk.
///
/// The Inertia concept (what EulerPoincare needs of an inertia on a group G):
/// \code
///   Tangent apply(const Tangent& xi) const noexcept;      // I xi (body momentum)
///   Tangent solve(const Tangent& mu) const noexcept;      // I^-1 mu
///   Tangent coadjoint(const Tangent& xi) const noexcept;  // ad*_xi (I xi) (gyroscopic term)
///   Tangent acceleration(const Tangent& xi, const Tangent& b,  // I^-1 (ad*_xi (I xi) + b - d)
///                        const Tangent& d) const noexcept;   //   (d = g^*dPi)
///   Matrix  matrix() const noexcept;                      // I as a dim x dim matrix
/// \endcode
/// One type per structure, each validated once when built: Inertia<Group> here (dense SPD, any
/// origin: offset centre of mass, added mass), and CentroidalInertia / DiagonalInertia
/// (mechanics/centroidal_inertia.hpp: origin at the centre of mass, blockwise, no 6x6 product).
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/small_dense.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"

namespace liedyn {

namespace inertia_detail {
/// scale = max |M_ij| and asymmetry = max |M_ij - M_ji| of a square matrix M (finite), entry by
/// entry: plain loops instantiate one function per matrix type, where the Eigen expressions of
/// the same check instantiated a chain of expression and evaluator types for each, which cost
/// compile time in every unit that builds an inertia (docs/benchmarks.md#build-cost).
template <typename Matrix>
void magnitude_and_asymmetry(const Matrix& M, typename Matrix::Scalar& scale,
                             typename Matrix::Scalar& asymmetry) noexcept {
  using std::abs;
  using Scalar = typename Matrix::Scalar;
  scale = Scalar(0);
  asymmetry = Scalar(0);
  for (Eigen::Index j = 0; j < M.cols(); ++j) {
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      const Scalar a = abs(M(i, j)), d = abs(M(i, j) - M(j, i));
      if (a > scale) scale = a;
      if (d > asymmetry) asymmetry = d;
    }
  }
}
}  // namespace inertia_detail

/// The constant inertia I: a symmetric positive definite dim x dim matrix on Group (SO3: J
/// [kg m^2]; SE3: blocks [[kg m^2, kg m], [kg m, kg]] in the angular-first order), with I^-1
/// stored alongside. apply() maps a body twist (omega, v) to the body momentum (angular about
/// O, linear); solve() maps a wrench (torque, force) back. Build it with make() (or
/// rigid_body_inertia(), rotational_inertia()), which checks the matrix and returns a Status.
template <typename Group>
class Inertia {
 public:
  using Scalar = typename Group::Scalar;  ///< The scalar type of the group.
  using Real = RealOf<Scalar>;  ///< The underlying real type (tolerances).
  using Matrix = typename Group::Matrix;  ///< A dim x dim matrix (I or I^-1).
  using Tangent = typename Group::Tangent;  ///< A twist, or a momentum / wrench covector.

  /// The identity inertia (a valid object; build real ones with make()).
  Inertia() noexcept : I_(Matrix::Identity()), I_inv_(Matrix::Identity()) {}

  /// Checks that I is finite (kNotFinite), symmetric to Tolerance::kSymmetry relative
  /// (kNotSymmetric; then symmetrised), positive definite (its Cholesky factorisation succeeds;
  /// kNotPositiveDefinite) and not near singular: its Frobenius condition number
  /// kappa_F = |I|_F |I^-1|_F below 1/(64 eps) (kNearSingular). kappa_F bounds the 2-norm
  /// condition number from above, kappa_2 <= kappa_F <= dim kappa_2: diag(1, .., 1, lambda) has
  /// kappa_F ~ sqrt(dim - 1) / lambda and is accepted for lambda > sqrt(dim - 1) 64 eps. The
  /// check is on the matrix as given, so it depends on the units of its blocks (kg m^2 and kg).
  /// Writes out (I and I^-1) only on kOk. No eigen-solver: Eigen's SelfAdjointEigenSolver was
  /// measured far dearer to compile than this check (docs/benchmarks.md#build-cost).
  static Status make(const Matrix& I, Inertia& out) noexcept {
    if (!is_finite(I)) return Status::kNotFinite;
    Scalar scale, asymmetry;
    inertia_detail::magnitude_and_asymmetry(I, scale, asymmetry);
    if (!(scale > Scalar(0))) return Status::kNotPositiveDefinite;
    if (asymmetry > Tolerance<Scalar>::kSymmetry * scale) return Status::kNotSymmetric;
    Matrix sym;  // (I + I^T) / 2
    for (int j = 0; j < Group::dim; ++j) {
      for (int i = 0; i < Group::dim; ++i) sym(i, j) = Scalar(0.5) * (I(i, j) + I(j, i));
    }
    const SmallCholesky<Scalar, Group::dim> llt(sym);  // fails on a pivot <= 0: not SPD
    if (!llt.ok()) return Status::kNotPositiveDefinite;
    const Matrix inv = llt.inverse();  // symmetric by construction
    if (!is_finite(inv)) return Status::kNearSingular;
    // kappa_F^2 = |I / s|_F^2 |s I^-1|_F^2 with s = max |I_ij| (no overflow before the test), on
    // the plain real values (an autodiff scalar's derivatives play no part in the check).
    const Real s = real_value(scale);
    Real n2 = Real(0), n2_inv = Real(0);
    for (int j = 0; j < Group::dim; ++j) {
      for (int i = 0; i < Group::dim; ++i) {
        const Real a = real_value(sym(i, j)) / s;
        const Real b = real_value(inv(i, j)) * s;
        n2 += a * a;
        n2_inv += b * b;
      }
    }
    const Real limit = Real(1) / (Real(64) * Tolerance<Scalar>::kEps);
    if (!(n2 * n2_inv < limit * limit)) return Status::kNearSingular;
    out.I_ = sym;
    out.I_inv_ = inv;
    return Status::kOk;
  }

  /// I + I_A for a constant symmetric added-mass (or any extra) inertia I_A; the sum is checked
  /// as in make(). Written to `out` only on kOk.
  Status with_added(const Matrix& I_A, Inertia& out) const noexcept {
    if (!is_finite(I_A)) return Status::kNotFinite;
    Scalar scale, asymmetry;
    inertia_detail::magnitude_and_asymmetry(I_A, scale, asymmetry);
    if (asymmetry > Tolerance<Scalar>::kSymmetry * (scale > Scalar(0) ? scale : Scalar(1))) {
      return Status::kNotSymmetric;
    }
    return make(I_ + I_A, out);
  }

  /// I xi (the body momentum of a twist).
  Tangent apply(const Tangent& xi) const noexcept { return I_ * xi; }
  /// I^-1 mu.
  Tangent solve(const Tangent& mu) const noexcept { return I_inv_ * mu; }
  /// ad*_xi (I xi) = Group::coad_apply(xi, I xi): the gyroscopic term of eq. 19 (with an
  /// added mass, the Munk moment among it).
  Tangent coadjoint(const Tangent& xi) const noexcept { return Group::coad_apply(xi, apply(xi)); }
  /// I^-1 (ad*_xi (I xi) + b - d): the twist rate of eq. 19 under the body wrench b and the
  /// potential's differential d = g^*dPi (kept apart so that a structured inertia combines them
  /// block by block: on SE3 with doubles, a 6-vector sum read back by 3-vector blocks, or the
  /// reverse, stalls store-to-load forwarding, which cost CentroidalInertia 1.6x in time).
  Tangent acceleration(const Tangent& xi, const Tangent& b, const Tangent& d) const noexcept {
    return solve(coadjoint(xi) + (b - d));
  }
  /// The matrix I.
  const Matrix& matrix() const noexcept { return I_; }
  /// The matrix I^-1.
  const Matrix& inverse() const noexcept { return I_inv_; }

 private:
  Matrix I_;
  Matrix I_inv_;
};

namespace inertia_detail {
template <typename Scalar>
Status check_mass_properties(const Scalar& m, const Eigen::Matrix<Scalar, 3, 3>& Jc,
                             const Eigen::Matrix<Scalar, 3, 1>& r) noexcept {
  if (!is_finite_scalar(m) || !is_finite(Jc) || !is_finite(r)) return Status::kNotFinite;
  if (!(m > Scalar(0))) return Status::kInvalidArgument;
  return Status::kOk;
}
}  // namespace inertia_detail

/// J_O = Jc + m (r^T r I3 - r r^T): the inertia about O of a body whose centre of mass sits at
/// r from O (parallel axis; docs/theory.md#rigid-body-inertia-about-the-centre-of-volume, seed E1).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> parallel_axis(const Scalar& m, const Eigen::Matrix<Scalar, 3, 3>& Jc,
                                          const Eigen::Matrix<Scalar, 3, 1>& r) noexcept {
  const Scalar rr = r.squaredNorm();
  Eigen::Matrix<Scalar, 3, 3> J;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      J(i, j) = Jc(i, j) + m * ((i == j ? rr : Scalar(0)) - r(i) * r(j));
    }
  }
  return J;
}

/// SE3 rigid body about O: [[J_O, m hat(r)], [-m hat(r), m I3]] (docs/theory.md, I_RB).
/// m > 0 [kg], Jc the inertia about the centre of mass in body axes [kg m^2], r the centre of
/// mass from O in body axes [m]. Returns kOk; kNotFinite for a non-finite m, Jc or r;
/// kInvalidArgument for m <= 0; kNotSymmetric or kNotPositiveDefinite for a Jc that is not
/// symmetric (relative Tolerance::kSymmetry) or not positive definite; else the Status of
/// Inertia::make on the 6x6 matrix (kNearSingular when ill-conditioned). out is written only
/// on kOk.
template <typename Scalar>
Status rigid_body_inertia(const Scalar& m, const Eigen::Matrix<Scalar, 3, 3>& Jc,
                          const Eigen::Matrix<Scalar, 3, 1>& r, Inertia<SE3<Scalar>>& out) noexcept {
  const Status s = inertia_detail::check_mass_properties(m, Jc, r);
  if (!ok(s)) return s;
  Scalar scale, asymmetry;
  inertia_detail::magnitude_and_asymmetry(Jc, scale, asymmetry);
  if (asymmetry > Tolerance<Scalar>::kSymmetry * scale) return Status::kNotSymmetric;
  {  // Jc itself must be SPD (the 6x6 matrix is SPD iff Jc is, given m > 0).
    if (!SmallCholesky<Scalar, 3>(Jc).ok()) return Status::kNotPositiveDefinite;
  }
  const Eigen::Matrix<Scalar, 3, 3> J_O = parallel_axis(m, Jc, r);
  const Eigen::Matrix<Scalar, 3, 3> hr = SO3<Scalar>::hat(r);
  typename SE3<Scalar>::Matrix I;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const Scalar mr = m * hr(i, j);
      I(i, j) = J_O(i, j);
      I(i, j + 3) = mr;
      I(i + 3, j) = -mr;
      I(i + 3, j + 3) = i == j ? m : Scalar(0);
    }
  }
  return Inertia<SE3<Scalar>>::make(I, out);
}

/// SE3 rigid body about its centre of mass: diag(Jc, m I3), m [kg], Jc [kg m^2] in body axes.
/// The Status values of the overload above (with r = 0); out is written only on kOk.
template <typename Scalar>
Status rigid_body_inertia(const Scalar& m, const Eigen::Matrix<Scalar, 3, 3>& Jc,
                          Inertia<SE3<Scalar>>& out) noexcept {
  return rigid_body_inertia(m, Jc, Eigen::Matrix<Scalar, 3, 1>::Zero().eval(), out);
}

/// SO3 body (a rotor, or a heavy top about its pivot): J in body axes [kg m^2].
/// The Status of Inertia::make(J, out); out is written only on kOk.
template <typename Scalar>
Status rotational_inertia(const Eigen::Matrix<Scalar, 3, 3>& J,
                          Inertia<SO3<Scalar>>& out) noexcept {
  return Inertia<SO3<Scalar>>::make(J, out);
}

}  // namespace liedyn
