/// \file
/// liedyn/lie/se3.hpp: SE(3) as poses X_AB = (R_AB, p_AB), acting as x -> R x + p.
/// Storage: Element {R, p} (homogeneous [[R, p], [0, 1]] via to_matrix).
/// Tangent: twist xi = (omega, v), ANGULAR FIRST (Drake, Featherstone), both in body axes;
///   v is the velocity of the body origin. Use angular(xi), linear(xi), twist(omega, v); manif,
///   Sophus and Pinocchio order linear first: convert with to_linear_first / from_linear_first.
/// Conventions (docs/theory.md#conventions,
/// docs/integrators.md#closed-forms-and-series-thresholds):
///   hat(xi) = [[hat(w), v], [0, 0]];  kinematics g' = g hat(xi): R' = R hat(w), p' = R v;
///   X1 X2 = (R1 R2, R1 p2 + p1);  X^-1 = (R^T, -R^T p);
///   exp(xi) = (exp(w), Jl(w) v) (SO(3) left Jacobian: one sin/cos for R and its V block);
///   log(R, p) = (phi, Jl(phi)^-1 p), phi = SO3::log(R);
///   Ad_X = [[R, 0], [hat(p) R, R]];  ad_xi = [[W, 0], [V, W]];  coad_xi = ad_xi^T;
///   right Jacobian: exp(xi + d) ~ exp(xi) exp(Jr(xi) d),
///   left: exp(xi + d) ~ exp(Jl(xi) d) exp(xi);
///   Jl(xi) = [[Jl(w), 0], [Q(w, v), Jl(w)]], Jr(xi) = Jl(-xi) = [[Jr(w), 0], [Q(-w, -v), Jr(w)]],
///   Q(w, v) = V/2 + C (WV + VW + WVW) + Q2 (W^2 V + V W^2 - 3 WVW) + Q3 (WVW^2 + W^2 VW)
///   [Barfoot17, Eq. 7.86, its Q(rho = v, phi = w), there in the upper-right block of the
///   translation-first order]; inverses [[J^-1, 0], [-J^-1 Q J^-1, J^-1]].
/// Sources: [Barfoot17] T. Barfoot, "State Estimation for Robotics", CUP 2017, §7.1;
///   [Sola18] Sola et al., arXiv:1812.01537v4, Appendix D (linear-first there).
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/lie/coefficients.hpp"
#include "liedyn/lie/so3.hpp"

namespace liedyn {

/// The rigid-motion group SE(3) as a traits struct with the same static members as SO3:
/// every operation is a static, noexcept, allocation-free function, templated on the scalar.
///
/// Storage: an Element is a pose X_AB = {R, p} (rotation matrix and position, not a 4x4
/// matrix; to_matrix() gives the homogeneous form), acting on points as x -> R x + p.
/// A Tangent is a twist xi = (omega, v), ANGULAR FIRST, both in body axes: omega = omega_B
/// [rad/s] and v the body origin's velocity [m/s] (or, for exp/log, a rotation [rad] and a
/// translation [m]); wrenches (torque, force) [N m, N] use the same order. Kinematics
/// g' = g hat(xi): R' = R hat(omega), p' = R v. Use angular(), linear() and twist() rather than
/// indices; to_linear_first() converts to the order of manif, Sophus and Pinocchio.
/// Jacobians: the right (body) Jacobian satisfies exp(xi + d) ~ exp(xi) exp(Jr(xi) d), the left
/// one exp(xi + d) ~ exp(Jl(xi) d) exp(xi).
/// Error behaviour: nothing fails and nothing is checked. R is assumed to be a rotation (test
/// an Element with is_valid()); a non-finite argument is not detected and propagates.
template <typename Scalar_>  // float, double, or a scalar like Eigen::AutoDiffScalar
struct SE3 {
  using Scalar = Scalar_;  ///< The scalar type (float, double or an autodiff scalar).
  using Real = RealOf<Scalar>;  ///< The underlying real type (tolerances): RealOf<Scalar>.
  using Rotation = SO3<Scalar>;  ///< The rotation group of the R block.
  static constexpr int dim = 6;  ///< Dimension of the group (the size of a Tangent).
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;  ///< A 3x3 block (rotation, hat of a 3-vector).
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;  ///< A 3-vector (position, omega, v).
  /// X_AB: R = R_AB (orientation of B in A), p = p_AB (A's origin to B's origin, in A).
  struct Element {
    Matrix3 R;  ///< R_AB, the orientation of B in A (p_A = R_AB p_B + p_AB).
    Vector3 p;  ///< p_AB, from A's origin to B's origin, in A axes [m].
  };
  /// A twist (omega, v) [rad/s, m/s] in body axes, angular first; or a displacement
  /// (rotation [rad], translation [m]) for exp() and log().
  using Tangent = Eigen::Matrix<Scalar, 6, 1>;  // (omega, v) [rad/s, m/s] or (rot, trans)
  /// An element hat(xi) = [[hat(omega), v], [0, 0]] of the Lie algebra se(3), 4x4.
  using Algebra = Eigen::Matrix<Scalar, 4, 4>;  // hat(xi)
  /// A 6x6 operator on Tangent, angular-first blocks: Ad, ad, coad and the Jacobians.
  using Matrix = Eigen::Matrix<Scalar, 6, 6>;   // Ad, ad, Jacobians
  /// A point of R^3 that the group acts on (act()).
  using Point = Eigen::Matrix<Scalar, 3, 1>;

  // ---- twist accessors: the only place that knows the angular-first layout ----
  /// The angular part omega of a twist (or the torque of a wrench).
  template <typename Derived>
  static Vector3 angular(const Eigen::MatrixBase<Derived>& xi) noexcept {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 6)
    return xi.template head<3>();
  }
  /// The linear part v of a twist (or the force of a wrench).
  template <typename Derived>
  static Vector3 linear(const Eigen::MatrixBase<Derived>& xi) noexcept {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 6)
    return xi.template tail<3>();
  }
  /// Writable view of the angular part.
  static Eigen::Block<Tangent, 3, 1> angular(Tangent& xi) noexcept {
    return xi.template head<3>();
  }
  /// Writable view of the linear part.
  static Eigen::Block<Tangent, 3, 1> linear(Tangent& xi) noexcept { return xi.template tail<3>(); }
  /// The twist (omega, v) (or the wrench (torque, force)).
  static Tangent twist(const Vector3& omega, const Vector3& v) noexcept {
    // Fixed-size blocks, not a comma initializer: at -O3 GCC 12 sees the initializer's
    // dynamic-size block path load 4 floats from a Vector3f (-Warray-bounds, a false positive
    // that -Werror turns into a build failure).
    Tangent xi;
    xi.template head<3>() = omega;
    xi.template tail<3>() = v;
    return xi;
  }
  /// (omega, v) -> (v, omega), the order of manif, Sophus, Pinocchio and Fossen.
  static Tangent to_linear_first(const Tangent& xi) noexcept {
    Tangent out;  // fixed-size blocks, as in twist()
    out.template head<3>() = xi.template tail<3>();
    out.template tail<3>() = xi.template head<3>();
    return out;
  }
  /// (v, omega) -> (omega, v).
  static Tangent from_linear_first(const Tangent& lf) noexcept { return to_linear_first(lf); }
  /// P M P with P the order swap: an Ad, ad or Jacobian in linear-first order (and back).
  static Matrix to_linear_first(const Matrix& M) noexcept {
    Matrix out;
    out << M.template bottomRightCorner<3, 3>(), M.template bottomLeftCorner<3, 3>(),
        M.template topRightCorner<3, 3>(), M.template topLeftCorner<3, 3>();
    return out;
  }
  /// Inverse of to_linear_first for matrices (the swap is an involution).
  static Matrix from_linear_first(const Matrix& M) noexcept { return to_linear_first(M); }

  // ---- group ----
  /// The identity pose (I, 0).
  static Element identity() noexcept { return Element{Matrix3::Identity(), Vector3::Zero()}; }
  /// X_AC = X_AB X_BC = (R_AB R_BC, R_AB p_BC + p_AB).
  static Element compose(const Element& a, const Element& b) noexcept {
    return Element{a.R * b.R, a.R * b.p + a.p};
  }
  /// X_BA = (R^T, -R^T p).
  static Element inverse(const Element& a) noexcept {
    const Matrix3 Rt = a.R.transpose();
    return Element{Rt, -(Rt * a.p)};
  }
  /// R x + p.
  static Point act(const Element& g, const Point& x) noexcept { return g.R * x + g.p; }

  /// [[hat(w), v], [0, 0]].
  template <typename Derived>
  static Algebra hat(const Eigen::MatrixBase<Derived>& xi) noexcept {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 6)
    Algebra X = Algebra::Zero();
    X.template topLeftCorner<3, 3>() = Rotation::hat(xi.template head<3>());
    X.template topRightCorner<3, 1>() = xi.template tail<3>();
    return X;
  }
  /// Inverse of hat (the skew part of the rotation block is used).
  static Tangent vee(const Algebra& X) noexcept {
    return twist(Rotation::vee(X.template topLeftCorner<3, 3>()), X.template topRightCorner<3, 1>());
  }

  /// exp(xi) = (exp(w), Jl(w) v) for xi = (w, v), with Jl the SO(3) left Jacobian: one sqrt
  /// and one sin/cos for R and p. Any xi (the angle is not wrapped).
  static Element exp(const Tangent& xi) noexcept {
    const Vector3 w = xi.template head<3>();
    const Vector3 v = xi.template tail<3>();
    const Scalar t2 = w.squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) {
      return Element{Rotation::exp(w), Rotation::left_jacobian(w) * v};
    }
    const lie_detail::AngleFunctions<Scalar> f(t2);
    const Scalar B = f.B();
    const Vector3 wxv = w.cross(v);
    return Element{Rotation::exp_with(w, f.A(), B), v + B * wxv + f.C() * w.cross(wxv)};
  }
  /// (phi, Jl(phi)^-1 p) with phi = SO3::log(R) (angle in [0, pi]). R must be a rotation
  /// (not checked; see is_valid()).
  static Tangent log(const Element& g) noexcept {
    const Vector3 phi = Rotation::log(g.R);
    const lie_detail::AngleFunctions<Scalar> f(phi.squaredNorm());
    const Vector3 pxp = phi.cross(g.p);
    return twist(phi, g.p - Scalar(0.5) * pxp + f.D() * phi.cross(pxp));
  }

  /// The adjoint matrix Ad_X = [[R, 0], [hat(p) R, R]] (angular first): Ad_X xi is the twist
  /// xi of B expressed in A's axes and about A's origin, vee(X hat(xi) X^-1).
  static Matrix Ad(const Element& g) noexcept {
    Matrix M;
    M.template topLeftCorner<3, 3>() = g.R;
    M.template topRightCorner<3, 3>().setZero();
    M.template bottomLeftCorner<3, 3>() = Rotation::hat(g.p) * g.R;
    M.template bottomRightCorner<3, 3>() = g.R;
    return M;
  }
  /// The algebra's adjoint ad_xi = [[W, 0], [V, W]] with W = hat(w), V = hat(v):
  /// ad_xi eta = [xi, eta] = (w x w', w x v' - w' x v) for eta = (w', v').
  static Matrix ad(const Tangent& xi) noexcept {
    const Matrix3 W = Rotation::hat(xi.template head<3>());
    Matrix M;
    M.template topLeftCorner<3, 3>() = W;
    M.template topRightCorner<3, 3>().setZero();
    M.template bottomLeftCorner<3, 3>() = Rotation::hat(xi.template tail<3>());
    M.template bottomRightCorner<3, 3>() = W;
    return M;
  }
  /// ad_xi^T = [[-W, -V], [0, -W]]: coad(xi) mu = (mu_w x w + mu_v x v, mu_v x w).
  static Matrix coad(const Tangent& xi) noexcept { return ad(xi).transpose(); }
  /// coad(xi) mu = ad*_xi mu = (mu_w x w + mu_v x v, mu_v x w), without forming the matrix.
  static Tangent coad_apply(const Tangent& xi, const Tangent& mu) noexcept {
    const Vector3 w = xi.template head<3>();
    const Vector3 mu_v = mu.template tail<3>();
    return twist(mu.template head<3>().cross(w) + mu_v.cross(xi.template tail<3>()), mu_v.cross(w));
  }

  /// The right (body) Jacobian Jr(xi) = [[Jr(w), 0], [Q(-w, -v), Jr(w)]]: exp(xi + d) ~
  /// exp(xi) exp(Jr(xi) d) to first order in d. Q: Barfoot17, Eq. 7.86 (see the file).
  static Matrix right_jacobian(const Tangent& xi) noexcept { return jacobian(-xi); }
  /// The left Jacobian Jl(xi) = [[Jl(w), 0], [Q(w, v), Jl(w)]] = Jr(-xi):
  /// exp(xi + d) ~ exp(Jl(xi) d) exp(xi).
  static Matrix left_jacobian(const Tangent& xi) noexcept { return jacobian(xi); }
  /// Jr(xi)^-1 = Jl(-xi)^-1, in closed form. Not finite at |w| = 2 pi k (k >= 1), where the
  /// SO(3) block is singular; finite on the range |w| <= pi of log().
  static Matrix right_jacobian_inverse(const Tangent& xi) noexcept {
    return jacobian_inverse(-xi);
  }
  /// Jl(xi)^-1 = [[Jl^-1, 0], [-Jl^-1 Q Jl^-1, Jl^-1]] (not finite at |w| = 2 pi k, as Jr^-1).
  static Matrix left_jacobian_inverse(const Tangent& xi) noexcept { return jacobian_inverse(xi); }

  // ---- fused operations: equal to their definitions to rounding, without temporaries ----
  /// The coefficient functions of the angle |w| of xi = (w, v) (lie/coefficients.hpp), shared
  /// by exp(xi) and Jr(xi)^-1 at one xi.
  using Coefficients = lie_detail::AngleFunctions<Scalar>;
  /// The coefficients of the angle of xi.
  static Coefficients coefficients(const Tangent& xi) noexcept {
    return Coefficients(xi.template head<3>().squaredNorm());
  }
  /// g <- g exp(xi), in place (= compose(g, exp(xi)) to rounding):
  /// (R, p) exp(w, v) = (R exp(w), p + R Jl(w) v), Jl(w) v = v + B w x v + C w x (w x v).
  static void right_multiply_exp(Element& g, const Tangent& xi) noexcept {
    const Scalar t2 = xi.template head<3>().squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) {
      right_multiply_exp_large(g, xi);
      return;
    }
    right_multiply_exp(g, xi, Coefficients(t2));
  }
  /// g <- g exp(xi) with the coefficients of xi already evaluated (coefficients(xi)).
  static void right_multiply_exp(Element& g, const Tangent& xi, const Coefficients& f) noexcept {
    const Vector3 w = xi.template head<3>();
    const Vector3 v = linear_by_pairs(xi);
    const Vector3 wxv = w.cross(v);
    const Scalar B = f.B();
    g.p += g.R * (v + B * wxv + f.C() * w.cross(wxv));
    Rotation::right_multiply_exp(g.R, w, f.A(), B);
  }
  /// Jr(xi)^-1 k (= right_jacobian_inverse(xi) * k to rounding), without the 6x6 matrix:
  /// Jr(xi)^-1 = [[Ji, 0], [-Ji Q Ji, Ji]] with Ji = Jr(w)^-1 and Q = Q(-w, -v), so the linear
  /// part is Ji (k_v - Q (Ji k_w)), Q applied by cross products.
  static Tangent apply_right_jacobian_inverse(const Tangent& xi, const Tangent& k) noexcept {
    const Scalar t2 = xi.template head<3>().squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) {
      // On the unit axis n, each coefficient times the power of t of its terms (q_block below):
      // the SO3 block's (t/2, 1 - (t/2) cot(t/2)) and Q's c1 = C t, c2 = C t^2, Q2 t^2, Q3 t^3.
      const typename Rotation::LargeAngle a(xi.template head<3>());
      const Scalar half_t = Scalar(0.5) * a.t;
      const Scalar d = a.inverse_n2();
      const Vector3 top =
          Rotation::apply_jacobian_inverse_terms(a.n, k.template head<3>(), half_t, d);
      const QTerms q(a.n, linear_by_pairs(xi), top);
      const LargeQ f(a);
      const Vector3 Qt = Scalar(-0.5) * q.Vt + f.c1 * (q.WVt + q.VWt) - f.c2 * q.WVWt +
                         f.q2 * (Scalar(3) * q.WVWt - q.WWVt - q.VWWt) +
                         f.q3 * (q.WVWWt + q.WWVWt);
      return jacobian_inverse_result(k, top, Qt, a.n, half_t, d);
    }
    return apply_right_jacobian_inverse(xi, k, Coefficients(t2));
  }
  /// Jr(xi)^-1 k with the coefficients of xi already evaluated.
  static Tangent apply_right_jacobian_inverse(const Tangent& xi, const Tangent& k,
                                              const Coefficients& f) noexcept {
    const Vector3 w = xi.template head<3>();
    const Vector3 top = Rotation::apply_right_jacobian_inverse(w, k.template head<3>(), f);
    // Q(-w, -v) t = -V t/2 + C (WV + VW - WVW) t + Q2 (3 WVW - W^2 V - V W^2) t
    //               + Q3 (WVW^2 + W^2 VW) t,   W y = w x y, V y = v x y, t = top.
    const QTerms q(w, linear_by_pairs(xi), top);
    const Vector3 Qt = Scalar(-0.5) * q.Vt + f.C() * (q.WVt + q.VWt - q.WVWt) +
                       f.Q2() * (Scalar(3) * q.WVWt - q.WWVt - q.VWWt) +
                       f.Q3() * (q.WVWWt + q.WWVWt);
    return jacobian_inverse_result(k, top, Qt, w, Scalar(0.5), f.D());
  }

  /// a exp(t log(a^-1 b)): t = 0 gives a, t = 1 gives b (a screw motion; the rotation takes
  /// the shorter way); t outside [0, 1] extrapolates.
  static Element interpolate(const Element& a, const Element& b, const Scalar& t) noexcept {
    return compose(a, exp(t * log(compose(inverse(a), b))));
  }
  /// (nearest rotation to R, p): R by SO3::project(), p unchanged (all NaN if g is not finite).
  static Element project(const Element& near) noexcept {
    if (!is_finite(near)) {
      return Element{Matrix3::Constant(std::numeric_limits<Real>::quiet_NaN()),
                     Vector3::Constant(std::numeric_limits<Real>::quiet_NaN())};
    }
    return Element{Rotation::project(near.R), near.p};
  }
  /// True when R is valid to tol (SO3::is_valid: finite, max |R^T R - I| <= tol, det R > 0)
  /// and p is finite. tol is absolute, e.g. Tolerance<Scalar>::kOnGroup.
  static bool is_valid(const Element& g, const Real& tol) noexcept {
    return Rotation::is_valid(g.R, tol) && liedyn::is_finite(g.p);
  }
  /// The homogeneous 4x4 matrix [[R, p], [0, 1]].
  static Algebra to_matrix(const Element& g) noexcept {
    Algebra M = Algebra::Identity();
    M.template topLeftCorner<3, 3>() = g.R;
    M.template topRightCorner<3, 1>() = g.p;
    return M;
  }
  /// g hat(xi) as an element-shaped matrix pair: (R hat(w), R v) (used by RK4).
  static Element embedded_velocity(const Element& g, const Tangent& xi) noexcept {
    Element d;
    embedded_velocity_to(g, xi, d);
    return d;
  }
  /// d = (R hat(w), R v) written in place (d must not be g).
  static void embedded_velocity_to(const Element& g, const Tangent& xi, Element& d) noexcept {
    Rotation::embedded_velocity_to(g.R, xi.template head<3>(), d.R);
    d.p.noalias() = g.R * xi.template tail<3>();
  }
  /// (R + h dR, p + h dp), off the group.
  static Element embedded_add(const Element& g, const Element& d, const Scalar& h) noexcept {
    Element out;
    embedded_axpy(g, d, h, out);
    return out;
  }
  /// out = (R + h dR, p + h dp) in place (out may be g: the sums are taken entry by entry).
  static void embedded_axpy(const Element& g, const Element& d, const Scalar& h,
                            Element& out) noexcept {
    out.R = g.R + h * d.R;
    out.p = g.p + h * d.p;
  }
  /// True when every entry of g is finite.
  static bool is_finite(const Element& g) noexcept {
    return liedyn::all_finite(g.R, g.p);
  }

 private:
  // g <- g exp(xi) at |w| >= 1/eps (the large-angle path, lie/so3.hpp SO3::LargeAngle): with the
  // unit axis n, exp(w) = I + s N + (1 - c) N^2 and Jl(w) v = v + ((1 - c)/t) n x v +
  // ((t - s)/t) n x (n x v), through the same fused kernels as the small angles (nothing
  // overflows; compose(g, exp(xi)) to rounding).
  static void right_multiply_exp_large(Element& g, const Tangent& xi) noexcept {
    const typename Rotation::LargeAngle a(xi.template head<3>());
    const Vector3 v = linear_by_pairs(xi);
    const Vector3 nxv = a.n.cross(v);
    g.p += g.R * (v + a.jacobian_n() * nxv + a.jacobian_n2() * a.n.cross(nxv));
    Rotation::right_multiply_exp(g.R, a.n, a.s, Scalar(1) - a.c);
  }
  // Q's coefficients on the large-angle path (q_block): C t, C t^2, Q2 t^2 and Q3 t^3, in terms
  // of the unit axis's angle t, sine s and cosine c.
  struct LargeQ {
    Scalar c1, c2, q2, q3;
    explicit LargeQ(const typename Rotation::LargeAngle& a) noexcept {
      const Scalar tt = a.t * a.t;
      c1 = (a.t - a.s) / tt;
      c2 = a.jacobian_n2();
      q2 = Scalar(0.5) - (Scalar(1) - a.c) / tt;
      q3 = (Scalar(2) * a.t - Scalar(3) * a.s + a.t * a.c) / (Scalar(2) * tt);
    }
  };
  // The cross products of Q(-w, -v) t in apply_right_jacobian_inverse (W y = u x y, V y = v x y:
  // u is w, or the unit axis n on the large-angle path).
  struct QTerms {
    Vector3 Vt, WVt, WWVt, VWt, WVWt, WWVWt, VWWt, WVWWt;
    QTerms(const Vector3& u, const Vector3& v, const Vector3& t) noexcept {
      Vt = v.cross(t);
      WVt = u.cross(Vt);
      WWVt = u.cross(WVt);
      const Vector3 Wt = u.cross(t);
      VWt = v.cross(Wt);
      WVWt = u.cross(VWt);
      WWVWt = u.cross(WVWt);
      VWWt = v.cross(u.cross(Wt));
      WVWWt = u.cross(VWWt);
    }
  };
  // (top, Ji (k_v - Q t)) with Ji y = y + h u x y + d u x (u x y) (SO3's terms).
  static Tangent jacobian_inverse_result(const Tangent& k, const Vector3& top, const Vector3& Qt,
                                         const Vector3& u, const Scalar& h,
                                         const Scalar& d) noexcept {
    Tangent out;
    out.template head<3>() = top;
    // k_v - Q t by coefficient: k is a sum of 6-vectors too (linear_by_pairs).
    const Vector3 kv_minus_Qt(k(3) - Qt(0), k(4) - Qt(1), k(5) - Qt(2));
    out.template tail<3>() = Rotation::apply_jacobian_inverse_terms(u, kv_minus_Qt, h, d);
    return out;
  }
  // The linear part of a twist read as xi(3) and the pair (xi(4), xi(5)): an integrator's
  // stage twist is a sum of 6-vectors, stored by pairs (0, 1), (2, 3), (4, 5), and a 16-byte
  // load of (3, 4) spans two of those stores, which store-to-load forwarding cannot serve
  // (docs/benchmarks.md#store-forwarding-stalls). The same values as xi.tail<3>().
  static Vector3 linear_by_pairs(const Tangent& xi) noexcept {
    Vector3 v;
    v(0) = xi(3);
    v.template tail<2>() = xi.template tail<2>();
    return v;
  }
  // Q(w, v) of Barfoot's left Jacobian,
  //   Q = V/2 + C (WV + VW + WVW) + Q2 (WWV + VWW - 3 WVW) + Q3 (WVWW + WWVW),
  // written on a matrix N = W / k with the coefficients times their powers of k:
  //   Q = V/2 + c1 (NV + VN) + c2 NVN + q2 (NNV + VNN - 3 NVN) + q3 (NVNN + NNVN),
  // c1 = C k, c2 = C k^2, q2 = Q2 k^2, q3 = Q3 k^3. Below the large-angle path k = 1 (N = W);
  // on it N = hat(n), the unit axis, and k = t, so that no power of t can overflow.
  static Matrix3 q_block(const Matrix3& N, const Matrix3& V, const Scalar& c1, const Scalar& c2,
                         const Scalar& q2, const Scalar& q3) noexcept {
    const Matrix3 NV = N * V;
    const Matrix3 VN = V * N;
    const Matrix3 NVN = NV * N;
    const Matrix3 NN = N * N;
    return Scalar(0.5) * V + c1 * (NV + VN) + c2 * NVN + q2 * (NN * V + VN * N - Scalar(3) * NVN) +
           q3 * (NVN * N + NN * VN);
  }
  // The left Jacobian's blocks at xi: J = Jl(w) (or its inverse, kInverse) and Q(w, v), from one
  // evaluation of the coefficients (or the large-angle terms).
  template <bool kInverse>
  static void jacobian_blocks(const Tangent& xi, Matrix3& J, Matrix3& Q) noexcept {
    const Vector3 w = xi.template head<3>();
    const Matrix3 V = Rotation::hat(xi.template tail<3>());
    const Scalar t2 = w.squaredNorm();
    if (!(t2 < Scalar(lie_detail::kLargeAngle2<Real>))) {
      const typename Rotation::LargeAngle a(w);
      const LargeQ f(a);
      J = kInverse ? Rotation::left_jacobian_inverse(w) : Rotation::left_jacobian(w);
      Q = q_block(Rotation::hat(a.n), V, f.c1, f.c2, f.q2, f.q3);
      return;
    }
    const lie_detail::AngleFunctions<Scalar> f(t2);
    J = kInverse ? Rotation::left_jacobian_inverse(w, f) : Rotation::left_jacobian(w, f);
    const Scalar C = f.C();
    Q = q_block(Rotation::hat(w), V, C, C, f.Q2(), f.Q3());
  }
  static Matrix jacobian(const Tangent& xi) noexcept {  // left Jacobian at xi
    Matrix3 J, Q;
    jacobian_blocks<false>(xi, J, Q);
    Matrix M;
    M.template topLeftCorner<3, 3>() = J;
    M.template topRightCorner<3, 3>().setZero();
    M.template bottomLeftCorner<3, 3>() = Q;
    M.template bottomRightCorner<3, 3>() = J;
    return M;
  }
  static Matrix jacobian_inverse(const Tangent& xi) noexcept {  // inverse left Jacobian at xi
    Matrix3 Ji, Q;
    jacobian_blocks<true>(xi, Ji, Q);
    Matrix M;
    M.template topLeftCorner<3, 3>() = Ji;
    M.template topRightCorner<3, 3>().setZero();
    M.template bottomLeftCorner<3, 3>() = -(Ji * Q * Ji);
    M.template bottomRightCorner<3, 3>() = Ji;
    return M;
  }
};

}  // namespace liedyn
