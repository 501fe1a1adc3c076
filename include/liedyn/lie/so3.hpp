/// \file
/// liedyn/lie/so3.hpp: SO(3) as rotation matrices R_AB (p_A = R_AB * p_B).
/// Storage: Element = Eigen 3x3 matrix. Tangent: rotation vector w [rad] in body (right) axes.
/// Conventions (docs/theory.md#conventions,
/// docs/integrators.md#closed-forms-and-series-thresholds):
///   hat(w) * v == w.cross(v);  kinematics R' = R hat(w)  (w = omega_B, body rates);
///   exp(w) = I + A W + B W^2 (Rodrigues), log total with angle in [0, pi];
///   right Jacobian:  exp(w + d) ~ exp(w) exp(Jr(w) d)      [Sola18, Eq. 143]
///   left Jacobian:   exp(w + d) ~ exp(Jl(w) d) exp(w)      [Sola18, Eq. 145],
///   Jl(w) = Jr(-w) = Jr^T
///   Jr = I - B W + C W^2, Jr^-1 = I + W/2 + D W^2 (Barfoot17 §7.1.3; Sola18 Eqs. 143-146);
///   Ad_R = R, ad_w = hat(w), coad_w = ad_w^T = -hat(w) (so coad_w mu = mu x w).
/// Each coefficient switches to its series at its own angle (lie/coefficients.hpp).
/// log near pi takes the axis from the symmetric part (never from a vanishing sin).
/// Sources: [Sola18] Sola, Deray, Atchuthan, "A micro Lie theory for state estimation in
///   robotics", arXiv:1812.01537v4. [Barfoot17] T. Barfoot, "State Estimation for Robotics", 2017.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/lie/coefficients.hpp"

namespace liedyn {

/// The rotation group SO(3) as a traits struct: every operation is a static, noexcept,
/// allocation-free function, templated on the scalar (float, double, or an autodiff scalar
/// such as Eigen::AutoDiffScalar).
///
/// Storage: an Element is a 3x3 rotation matrix R_AB (B's orientation in A, p_A = R_AB p_B);
/// a Tangent is a rotation vector [rad] or a body angular rate omega_B [rad/s], in body (right)
/// axes, with the kinematics R' = R hat(omega_B).
/// Jacobians: the right (body) Jacobian satisfies exp(w + d) ~ exp(w) exp(Jr(w) d), the left
/// one exp(w + d) ~ exp(Jl(w) d) exp(w), with Jl(w) = Jr(-w) = Jr(w)^T.
/// Error behaviour: nothing fails and nothing is checked. An Element is assumed to be a
/// rotation (test it with is_valid()); a non-finite argument is not detected and propagates
/// (project() returns all NaN for it). Every finite argument gives a finite result, however
/// large (exp, the Jacobians, interpolate: the large-angle path), except Jr^-1 and Jl^-1 at
/// their poles |w| = 2 pi k.
template <typename Scalar_>  // float, double, or a scalar like Eigen::AutoDiffScalar
struct SO3 {
  using Scalar = Scalar_;  ///< The scalar type (float, double or an autodiff scalar).
  using Real = RealOf<Scalar>;  ///< The underlying real type (tolerances): RealOf<Scalar>.
  static constexpr int dim = 3;  ///< Dimension of the group (the size of a Tangent).
  /// A rotation matrix R_AB: B's orientation in A (p_A = R_AB p_B).
  using Element = Eigen::Matrix<Scalar, 3, 3>;  // R_AB
  /// A rotation vector [rad] or a body angular rate omega_B [rad/s], in body axes.
  using Tangent = Eigen::Matrix<Scalar, 3, 1>;  // rotation vector / body rate [rad, rad/s]
  /// An element hat(w) of the Lie algebra so(3): a 3x3 skew-symmetric matrix.
  using Algebra = Eigen::Matrix<Scalar, 3, 3>;  // hat(w)
  /// A 3x3 operator on Tangent: Ad, ad, coad and the Jacobians.
  using Matrix = Eigen::Matrix<Scalar, 3, 3>;   // Ad, ad, Jacobians
  /// A vector of R^3 that the group acts on (act()).
  using Point = Eigen::Matrix<Scalar, 3, 1>;    // what the group acts on

  /// The identity rotation I.
  static Element identity() noexcept { return Element::Identity(); }
  /// a b (R_AC = R_AB R_BC).
  static Element compose(const Element& a, const Element& b) noexcept { return a * b; }
  /// R^-1 = R^T.
  static Element inverse(const Element& a) noexcept { return a.transpose(); }
  /// R x.
  static Point act(const Element& g, const Point& x) noexcept { return g * x; }

  /// The skew matrix with hat(w) v = w x v.
  template <typename Derived>
  static Algebra hat(const Eigen::MatrixBase<Derived>& w) noexcept {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3)
    Algebra W;
    // clang-format off
    W << Scalar(0), -w(2),      w(1),
         w(2),       Scalar(0), -w(0),
         -w(1),      w(0),      Scalar(0);
    // clang-format on
    return W;
  }
  /// Inverse of hat; of a general matrix it returns the vee of its skew part.
  static Tangent vee(const Algebra& W) noexcept {
    return Tangent(Scalar(0.5) * (W(2, 1) - W(1, 2)), Scalar(0.5) * (W(0, 2) - W(2, 0)),
                   Scalar(0.5) * (W(1, 0) - W(0, 1)));
  }

  /// exp(hat(w)) = I + A W + B W^2 (Rodrigues), with W = hat(w), t = |w| and
  /// W^2 = w w^T - t^2 I. Any w (the angle is not wrapped); below each coefficient's switch
  /// angle its series is used, so w = 0 needs no sqrt or trigonometry.
  static Element exp(const Tangent& w) noexcept {
    const Scalar t2 = w.squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) return exp_large(w);
    const lie_detail::AngleFunctions<Scalar> f(t2);
    return exp_with(w, f.A(), f.B());
  }

  /// The rotation vector of R, angle in [0, pi] (at pi either sign is returned).
  /// Angle from atan2(|s_v|, c) with s_v = vee(R - R^T)/2, c = (tr R - 1)/2; for c < 0 the
  /// axis comes from the symmetric part (R + R^T)/2 - c I = (1 - c) a a^T
/// (docs/integrators.md#closed-forms-and-series-thresholds).
  /// R must be a rotation (not checked; see is_valid()).
  static Tangent log(const Element& R) noexcept {
    using std::atan2;
    using std::sqrt;
    const Tangent s_v = vee(R);
    const Scalar c = Scalar(0.5) * (R.trace() - Scalar(1));
    const Scalar s2 = s_v.squaredNorm();
    if (c >= Scalar(0)) {
      // phi = (t / sin t) s_v = (asin(s)/s) s_v; series in s^2 near 0 (no sqrt at s = 0).
      if (below_switch<lie_detail::FnL>(s2)) {
        return series<lie_detail::FnL>(s2) * s_v;
      }
      const Scalar s = sqrt(s2);
      return (atan2(s, c) / s) * s_v;
    }
    const Scalar s = sqrt(s2);
    const Scalar t = atan2(s, c);
    Matrix S = Scalar(0.5) * (R + R.transpose());
    S.diagonal().array() -= c;
    int k = 0;
    if (S(1, 1) > S(k, k)) k = 1;
    if (S(2, 2) > S(k, k)) k = 2;
    Tangent a = S.col(k) / sqrt(S(k, k) * (Scalar(1) - c));
    if (a.dot(s_v) < Scalar(0)) a = -a;
    return t * a;
  }

  /// The adjoint matrix Ad_R = R: Ad_R w = vee(R hat(w) R^T), a body rate expressed in A.
  static Matrix Ad(const Element& g) noexcept { return g; }
  /// The algebra's adjoint ad_w = hat(w): ad_w eta = [w, eta] = w x eta.
  static Matrix ad(const Tangent& w) noexcept { return hat(w); }
  /// ad_w^T, the matrix of ad*_w: coad(w) mu = mu x w.
  static Matrix coad(const Tangent& w) noexcept { return -hat(w); }
  /// coad(w) mu = ad*_w mu = mu x w, without forming the matrix.
  static Tangent coad_apply(const Tangent& w, const Tangent& mu) noexcept { return mu.cross(w); }

  /// The right (body) Jacobian Jr(w) = I - B W + C W^2: exp(w + d) ~ exp(w) exp(Jr(w) d)
  /// to first order in d. Source: Sola18, Eq. 143.
  static Matrix right_jacobian(const Tangent& w) noexcept { return jacobian(w, Scalar(-1)); }
  /// The left Jacobian Jl(w) = I + B W + C W^2 = Jr(-w): exp(w + d) ~ exp(Jl(w) d) exp(w).
  static Matrix left_jacobian(const Tangent& w) noexcept { return jacobian(w, Scalar(1)); }
  /// Jr(w)^-1 = I + W/2 + D W^2. Not finite at |w| = 2 pi k (k >= 1), where Jr is singular;
  /// finite on the range |w| <= pi of log().
  static Matrix right_jacobian_inverse(const Tangent& w) noexcept {
    return jacobian_inverse(w, Scalar(1));
  }
  /// Jl(w)^-1 = I - W/2 + D W^2 = Jr(-w)^-1 (not finite at |w| = 2 pi k, as Jr^-1).
  static Matrix left_jacobian_inverse(const Tangent& w) noexcept {
    return jacobian_inverse(w, Scalar(-1));
  }
  /// Jl(w) = I + B W + C W^2 with the coefficients f = Coefficients(|w|^2) already evaluated
  /// (below the large-angle path: |w| < 1/eps; SE3's Jacobians share f with their Q block).
  static Matrix left_jacobian(const Tangent& w,
                              const lie_detail::AngleFunctions<Scalar>& f) noexcept {
    return jacobian_with(hat(w), Scalar(1), f);
  }
  /// Jl(w)^-1 = I - W/2 + D W^2 with the coefficients f of w already evaluated (as above).
  static Matrix left_jacobian_inverse(const Tangent& w,
                                      const lie_detail::AngleFunctions<Scalar>& f) noexcept {
    return jacobian_inverse_with(hat(w), Scalar(-1), f);
  }

  // ---- fused operations: equal to their definitions to rounding, without temporaries ----
  /// The coefficient functions of the angle |w| (lie/coefficients.hpp), so that exp(w) and
  /// Jr(w)^-1 at one w share one evaluation (RKMK needs both at every stage).
  using Coefficients = lie_detail::AngleFunctions<Scalar>;
  /// The coefficients of the angle of w.
  static Coefficients coefficients(const Tangent& w) noexcept {
    return Coefficients(w.squaredNorm());
  }
  /// R <- R exp(w), in place (= compose(R, exp(w)) to rounding): column j of R E is
  /// sum_k R e_k E_kj with E = d I + A W + B w w^T, d = 1 - B t^2 (no temporary matrix).
  static void right_multiply_exp(Element& R, const Tangent& w) noexcept {
    const Scalar t2 = w.squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) {
      // exp(w) = I + s N + (1 - c) N^2 on the unit axis n (exp_large), by the fused kernel.
      const LargeAngle a(w);
      right_multiply_exp(R, a.n, a.s, Scalar(1) - a.c);
      return;
    }
    right_multiply_exp(R, w, Coefficients(t2));
  }
  /// R <- R exp(w) with the coefficients of w already evaluated (coefficients(w)).
  static void right_multiply_exp(Element& R, const Tangent& w, const Coefficients& f) noexcept {
    right_multiply_exp(R, w, f.A(), f.B());
  }
  /// R <- R exp(w) with A = sin t / t and B = (1 - cos t) / t^2 of w already evaluated (SE3's
  /// exponential needs B for its translation too, and each coefficient is evaluated once).
  static void right_multiply_exp(Element& R, const Tangent& w, const Scalar& A,
                                 const Scalar& B) noexcept {
    const Tangent Bw = B * w;
    const Scalar d = Scalar(1) - Bw.dot(w);
    const Scalar Aw0 = A * w(0), Aw1 = A * w(1), Aw2 = A * w(2);
    const Scalar b01 = Bw(0) * w(1), b02 = Bw(0) * w(2), b12 = Bw(1) * w(2);
    const Tangent c0 = R.col(0), c1 = R.col(1), c2 = R.col(2);
    R.col(0) = c0 * (d + Bw(0) * w(0)) + c1 * (Aw2 + b01) + c2 * (b02 - Aw1);
    R.col(1) = c0 * (b01 - Aw2) + c1 * (d + Bw(1) * w(1)) + c2 * (Aw0 + b12);
    R.col(2) = c0 * (Aw1 + b02) + c1 * (b12 - Aw0) + c2 * (d + Bw(2) * w(2));
  }
  /// Jr(w)^-1 k = k + (1/2) w x k + D w x (w x k) (= right_jacobian_inverse(w) * k to rounding).
  static Tangent apply_right_jacobian_inverse(const Tangent& w, const Tangent& k) noexcept {
    const Scalar t2 = w.squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) {
      // On the unit axis n: Jr^-1 = I + (t/2) N + (1 - (t/2) cot(t/2)) N^2 (jacobian_inverse).
      const LargeAngle a(w);
      return apply_jacobian_inverse_terms(a.n, k, Scalar(0.5) * a.t, a.inverse_n2());
    }
    return apply_right_jacobian_inverse(w, k, Coefficients(t2));
  }
  /// Jr(w)^-1 k with the coefficients of w already evaluated.
  static Tangent apply_right_jacobian_inverse(const Tangent& w, const Tangent& k,
                                              const Coefficients& f) noexcept {
    return apply_jacobian_inverse_terms(w, k, Scalar(0.5), f.D());
  }
  /// k + h u x k + d u x (u x k): Jr(w)^-1 k with (u, h, d) = (w, 1/2, D) below the large-angle
  /// path and (n, t/2, 1 - (t/2) cot(t/2)) on it (n the unit axis: nothing overflows).
  static Tangent apply_jacobian_inverse_terms(const Tangent& u, const Tangent& k, const Scalar& h,
                                              const Scalar& d) noexcept {
    const Tangent uxk = u.cross(k);
    return k + h * uxk + d * u.cross(uxk);
  }

  /// a exp(t log(a^-1 b)): t = 0 gives a, t = 1 gives b, along the shorter geodesic (the
  /// angle of log is in [0, pi]); t outside [0, 1] extrapolates.
  static Element interpolate(const Element& a, const Element& b, const Scalar& t) noexcept {
    return a * exp(t * log(a.transpose() * b));
  }

  /// The rotation nearest to `near` in the Frobenius norm, the polar factor U diag(1, 1,
  /// det(U V^T)) V^T of an SVD (for a rank-deficient matrix, one of its nearest rotations).
  /// Near the group (max |R^T R - I| <= sqrt(eps), det R > 0) one Newton-Schulz step of the
  /// polar iteration, R <- R - R E / 2 with E = R^T R - I, gives the same result to rounding
  /// (its error is (3/2) |E|^2 + O(|E|^3) [Higham08, §8.3, Eq. 8.20]) with two 3x3 products
  /// instead of an SVD; farther away, the SVD. A non-finite argument gives an all-NaN result
  /// (never an unwritten one: Eigen's SVD returns early on non-finite input). [Higham08] N. J.
  /// Higham, "Functions of Matrices", SIAM 2008, Chapter 8.
  static Element project(const Element& near) noexcept {
    if (!is_finite(near)) return Element::Constant(std::numeric_limits<Real>::quiet_NaN());
    Element E = near.transpose() * near;
    E.diagonal().array() -= Scalar(1);
    if (E.cwiseAbs().maxCoeff() <= Scalar(Tolerance<Real>::kSqrtEps) &&
        near.determinant() > Scalar(0)) {
      return near - Scalar(0.5) * (near * E);
    }
    if constexpr (std::is_arithmetic_v<Scalar>) {
      const Eigen::JacobiSVD<Element> svd(near, Eigen::ComputeFullU | Eigen::ComputeFullV);
      if (svd.info() != Eigen::Success) {
        return Element::Constant(std::numeric_limits<Real>::quiet_NaN());
      }
      Element U = svd.matrixU();
      const Element V = svd.matrixV();
      if ((U * V.transpose()).determinant() < Scalar(0)) U.col(2) = -U.col(2);
      return U * V.transpose();
    } else {
      // At a scalar such as an autodiff one (Eigen's SVD needs a plain real): Newton's polar
      // iteration X <- (X + X^-T) / 2 [Higham08, Eq. 8.17], quadratically convergent from any
      // X with det X > 0; 32 iterations reach rounding from a condition number of 1e8. A matrix
      // with det <= 0 has no rotation as its polar factor here: all NaN.
      if (!(near.determinant() > Scalar(0))) {
        return Element::Constant(std::numeric_limits<Real>::quiet_NaN());
      }
      Element X = near;
      for (int k = 0; k < 32; ++k) X = Scalar(0.5) * (X + X.inverse().transpose());
      return X;
    }
  }

  /// True when R is finite, max |R^T R - I| <= tol (entrywise) and det R > 0. tol is absolute,
  /// e.g. Tolerance<Scalar>::kOnGroup. Computed from the six distinct entries of R^T R (column
  /// dot products) and det R = c0 . (c1 x c2); a NaN or infinity fails a comparison.
  static bool is_valid(const Element& R, const Real& tol) noexcept {
    using std::abs;
    const auto c0 = R.col(0), c1 = R.col(1), c2 = R.col(2);
    const Scalar t = Scalar(tol);
    return abs(c0.squaredNorm() - Scalar(1)) <= t && abs(c1.squaredNorm() - Scalar(1)) <= t &&
           abs(c2.squaredNorm() - Scalar(1)) <= t && abs(c0.dot(c1)) <= t &&
           abs(c0.dot(c2)) <= t && abs(c1.dot(c2)) <= t && c0.dot(c1.cross(c2)) > Scalar(0);
  }
  /// True when every entry of R is finite.
  static bool is_finite(const Element& R) noexcept { return liedyn::is_finite(R); }

  /// R as a 3x3 matrix (R itself: the matrix representation of Group-generic code).
  static Algebra to_matrix(const Element& g) noexcept { return g; }

  /// R hat(w): the velocity of R in the embedding R^(3x3) (used by RK4).
  static Element embedded_velocity(const Element& g, const Tangent& w) noexcept {
    Element d;
    embedded_velocity_to(g, w, d);
    return d;
  }
  /// d = R hat(w) written in place (d must not be g).
  static void embedded_velocity_to(const Element& g, const Tangent& w, Element& d) noexcept {
    // R hat(w): column j of hat(w) is w x e_j, so column j of R hat(w) is R (w x e_j).
    d.col(0) = g.col(1) * w(2) - g.col(2) * w(1);
    d.col(1) = g.col(2) * w(0) - g.col(0) * w(2);
    d.col(2) = g.col(0) * w(1) - g.col(1) * w(0);
  }
  /// g + h d in the embedding (off the group).
  static Element embedded_add(const Element& g, const Element& d, const Scalar& h) noexcept {
    Element out;
    embedded_axpy(g, d, h, out);
    return out;
  }
  /// out = g + h d in place (out may be g: the sum is taken entry by entry).
  static void embedded_axpy(const Element& g, const Element& d, const Scalar& h,
                            Element& out) noexcept {
    out = g + h * d;
  }

  /// I + A W + B W^2 from precomputed coefficients (shared with SE3::exp). A and B must be the
  /// coefficients A(|w|), B(|w|) of lie/coefficients.hpp, or the result is not a rotation.
  static Element exp_with(const Tangent& w, const Scalar& A, const Scalar& B) noexcept {
    Element R = B * (w * w.transpose());
    const Scalar diag = Scalar(1) - B * w.squaredNorm();
    const Tangent aw = A * w;
    // clang-format off
    R(0, 0) += diag;  R(0, 1) -= aw(2); R(0, 2) += aw(1);
    R(1, 0) += aw(2); R(1, 1) += diag;  R(1, 2) -= aw(0);
    R(2, 0) -= aw(1); R(2, 1) += aw(0); R(2, 2) += diag;
    // clang-format on
    return R;
  }

  /// The large-angle terms of t = |w| >= 1/eps (lie/coefficients.hpp, kLargeAngle2): the unit
  /// axis n, and the Jacobians' coefficients multiplied by the powers of t that go with them,
  /// so that nothing overflows: with N = hat(n), W = t N,
  ///   exp = I + s N + (1 - c) N^2,  J = I +- ((1 - c)/t) N + ((t - s)/t) N^2,
  ///   J^-1 = I +- (t/2) N + (1 - (t/2) cot(t/2)) N^2.
  struct LargeAngle {
    Tangent n;  ///< unit axis
    Scalar t;   ///< the angle |w|
    Scalar s;   ///< sin t
    Scalar c;   ///< cos t
    /// The axis and angle of w (lie_detail::axis_and_angle: scaled before squaring) and the
    /// sine and cosine of the angle.
    explicit LargeAngle(const Tangent& w) noexcept {
      using std::cos;
      using std::sin;
      lie_detail::axis_and_angle(w, n, t);
      s = sin(t);
      c = cos(t);
    }
    /// (1 - c)/t: the coefficient of N in Jl (of -N in Jr), and in SE3's Jl(w) v.
    Scalar jacobian_n() const noexcept { return (Scalar(1) - c) / t; }
    /// (t - s)/t: the coefficient of N^2 in Jl and Jr.
    Scalar jacobian_n2() const noexcept { return (t - s) / t; }
    /// 1 - (t/2) cot(t/2): the coefficient of N^2 in Jl^-1 and Jr^-1.
    Scalar inverse_n2() const noexcept {
      return Scalar(1) - Scalar(0.5) * t * lie_detail::cot_half(s, c);
    }
  };

 private:
  static Element exp_large(const Tangent& w) noexcept {
    const LargeAngle a(w);
    return exp_with(a.n, a.s, Scalar(1) - a.c);
  }
  // I + sign B W + C W^2
  static Matrix jacobian(const Tangent& w, const Scalar& sign) noexcept {
    const Scalar t2 = w.squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) {
      const LargeAngle a(w);
      const Matrix N = hat(a.n);
      return Matrix::Identity() + (sign * a.jacobian_n()) * N + a.jacobian_n2() * (N * N);
    }
    return jacobian_with(hat(w), sign, lie_detail::AngleFunctions<Scalar>(t2));
  }
  static Matrix jacobian_with(const Matrix& W, const Scalar& sign,
                              const lie_detail::AngleFunctions<Scalar>& f) noexcept {
    return Matrix::Identity() + (sign * f.B()) * W + f.C() * (W * W);
  }
  // I + sign W/2 + D W^2
  static Matrix jacobian_inverse(const Tangent& w, const Scalar& sign) noexcept {
    const Scalar t2 = w.squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) {
      const LargeAngle a(w);
      const Matrix N = hat(a.n);
      return Matrix::Identity() + (sign * Scalar(0.5) * a.t) * N + a.inverse_n2() * (N * N);
    }
    return jacobian_inverse_with(hat(w), sign, lie_detail::AngleFunctions<Scalar>(t2));
  }
  static Matrix jacobian_inverse_with(const Matrix& W, const Scalar& sign,
                                      const lie_detail::AngleFunctions<Scalar>& f) noexcept {
    return Matrix::Identity() + (sign * Scalar(0.5)) * W + f.D() * (W * W);
  }
};

}  // namespace liedyn
