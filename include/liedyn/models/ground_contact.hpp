/// \file
/// liedyn/models/ground_contact.hpp: a flat ground and N body contact points (landing-gear feet,
/// hull points) with a compliant normal force that cannot pull and regularised Coulomb
/// friction, wrapped around a vehicle System (docs/sensors.md#ground-contact).
///
/// Per point i at body position r_i (FRD, from the vehicle's body origin), with the state's
/// pose (R_WB, p) and twist (omega_B, v_B):
///   p_i = p + R r_i,   v_i = R (v_B + omega_B x r_i)          (NED)
///   delta = p_i.z - ground_z  (penetration, NED z down),   delta' = v_i.z
///   f_n = max(0, k delta (1 + c delta'))  for delta > 0, else 0       (linear Hunt-Crossley)
///   f_t = -mu f_n v_t / sqrt(|v_t|^2 + v_s^2),  v_t = (v_i.x, v_i.y)  (regularised Coulomb)
///   F_i = (f_t, -f_n)  (NED; the ground pushes up),   wrench_B += (r_i x R^T F_i, R^T F_i)
/// Hunt and Crossley's damping k c delta delta' vanishes at first touch (no force jump) and the
/// max(0, .) keeps a separating contact from pulling [Hunt & Crossley, "Coefficient of
/// restitution interpreted as damping in vibroimpact", J. Appl. Mech. 42(2), 440-445, 1975;
/// the linear form as in Marhefka & Orin, IEEE Trans. SMC-A 29(6), 566-572, 1999]. The
/// regularisation v_s turns Coulomb's law into a smooth function of the slip velocity; a load
/// at rest then creeps at v_s F_t / (mu f_n), zero on level ground.
///
/// The wrapper GroundContact<Vehicle, N> is itself a System (integrate/system.hpp): its
/// derivative is the vehicle's plus I^-1 wrench in the twist rate, I the vehicle's generalised
/// inertia (mechanics().inertia(): the rigid body for the quadrotor, rigid body plus added mass
/// for the airship). It requires an SE3 vehicle composed on EulerPoincare with a
/// MechanicalLayout, `Vehicle::Layout` (mechanics/state_views.hpp): the body twist and its rate
/// are read and written through the layout's twist() and twist_rate() views (models/quadrotor.hpp,
/// models/airship.hpp).
///
/// Step-size limit. Linearised at rest on level ground, the contacts give the twist-and-pose
/// system [0, I; -I^-1 K, -I^-1 D] with K = k sum G_n^T G_n (normal stiffness) and
/// D = c f_rest sum G_n^T G_n + (mu f_rest / v_s) sum G_t^T G_t (Hunt-Crossley damping at the
/// resting load f_rest = m g / N, and the friction below the slip velocity), G the points'
/// velocity rows. Its spectral radius lambda_max is usually a real (overdamped) mode, and the
/// explicit methods are stable on the negative real axis up to h lambda = 2.785 (RK4, RKMK4 and
/// CF4, whose stability polynomial is 1 + z + z^2/2 + z^3/6 + z^4/24) and 2.33 (CG4a, five
/// stages: its polynomial has z^5 / 45.8); so check_step_size() rejects h > 2 / lambda_max
/// with kInvalidArgument. An impact deeper than the resting penetration raises the damping rate
/// in proportion (delta / delta_rest): keep a margin for hard landings.
#pragma once

#include <cmath>
#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/integrate/system.hpp"
#include "liedyn/lie/se3.hpp"
#include "liedyn/lie/so3.hpp"

namespace liedyn {

/// Ground and contact points of a GroundContact (N points).
template <typename Scalar, int N>
struct GroundContactParams {
  /// Contact points, body FRD from the vehicle's body origin [m] (one per column).
  Eigen::Matrix<Scalar, 3, N> points = Eigen::Matrix<Scalar, 3, N>::Zero();
  Scalar ground_z = Scalar(0);        ///< NED z of the ground plane [m]
  Scalar stiffness = Scalar(1000);    ///< k per point [N/m] (> 0)
  Scalar damping = Scalar(10);        ///< Hunt-Crossley c [s/m] (>= 0)
  Scalar friction = Scalar(0.5);      ///< Coulomb coefficient mu (>= 0)
  Scalar slip_velocity = Scalar(0.01);  ///< regularisation v_s [m/s] (> 0)
  /// Gravity [m/s^2] used for the resting load in the step-size limit (> 0).
  Scalar gravity = Scalar(9.80665);

  /// kNotFinite for a non-finite value; kInvalidArgument for k <= 0, c < 0, mu < 0,
  /// v_s <= 0 or gravity <= 0.
  Status validate() const noexcept {
    if (!is_finite(points) || !is_finite_scalar(ground_z) || !is_finite_scalar(stiffness) ||
        !is_finite_scalar(damping) || !is_finite_scalar(friction) ||
        !is_finite_scalar(slip_velocity) || !is_finite_scalar(gravity)) {
      return Status::kNotFinite;
    }
    if (!(stiffness > Scalar(0)) || !(damping >= Scalar(0)) || !(friction >= Scalar(0)) ||
        !(slip_velocity > Scalar(0)) || !(gravity > Scalar(0))) {
      return Status::kInvalidArgument;
    }
    return Status::kOk;
  }
};

/// The contact wrench (torque, force) in body axes [N m, N] of the points of p on the ground
/// at pose (R_WB, p_n) and twist (omega_B, v_B); also the number of points in contact.
template <typename Scalar, int N>
Eigen::Matrix<Scalar, 6, 1> ground_contact_wrench(const GroundContactParams<Scalar, N>& p,
                                                  const Eigen::Matrix<Scalar, 3, 3>& R_WB,
                                                  const Eigen::Matrix<Scalar, 3, 1>& p_n,
                                                  const Eigen::Matrix<Scalar, 3, 1>& omega_B,
                                                  const Eigen::Matrix<Scalar, 3, 1>& v_B,
                                                  int* in_contact = nullptr) noexcept {
  using std::sqrt;
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  Eigen::Matrix<Scalar, 6, 1> w = Eigen::Matrix<Scalar, 6, 1>::Zero();
  int contacts = 0;
  for (int i = 0; i < N; ++i) {
    const Vector3 r = p.points.col(i);
    const Vector3 p_i = p_n + R_WB * r;
    const Scalar delta = p_i.z() - p.ground_z;
    if (!(delta > Scalar(0))) continue;
    const Vector3 v_i = R_WB * (v_B + omega_B.cross(r));
    Scalar f_n = p.stiffness * delta * (Scalar(1) + p.damping * v_i.z());
    if (!(f_n > Scalar(0))) continue;  // separating fast: no pull (also NaN-safe)
    ++contacts;
    const Scalar vt2 = v_i.x() * v_i.x() + v_i.y() * v_i.y();
    const Scalar g = p.friction * f_n / sqrt(vt2 + p.slip_velocity * p.slip_velocity);
    const Vector3 F_n(-g * v_i.x(), -g * v_i.y(), -f_n);
    const Vector3 F_b = R_WB.transpose() * F_n;
    w.template head<3>() += r.cross(F_b);
    w.template tail<3>() += F_b;
  }
  if (in_contact != nullptr) *in_contact = contacts;
  return w;
}

/// A vehicle System with ground contact (see the file comment): same Space, Input and
/// Scalar; derivative = vehicle's + I^-1 (contact wrench) in the twist rate.
template <typename Vehicle, int N>
class GroundContact {
 public:
  using Scalar = typename Vehicle::Scalar;           ///< the scalar
  using Space = typename Vehicle::Space;             ///< the vehicle's state space
  using State = typename Space::State;               ///< (g, x)
  using Input = typename Vehicle::Input;             ///< the vehicle's input
  using Params = GroundContactParams<Scalar, N>;     ///< ground and points
  using Tangent6 = Eigen::Matrix<Scalar, 6, 1>;      ///< a twist or wrench
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;       ///< 6x6 matrix
  static_assert(std::is_same_v<typename Space::Group, SE3<Scalar>>,
                "GroundContact: an SE3 vehicle with a MechanicalLayout (Vehicle::Layout: "
                "mechanics/state_views.hpp)");

  /// A vehicle-less placeholder; build with make().
  GroundContact() noexcept = default;
  /// Validates p and wraps a copy of vehicle into out, computing the step-size limit.
  /// \return the Status of p.validate(); out untouched unless kOk.
  static Status make(const Vehicle& vehicle, const Params& p, GroundContact& out) noexcept {
    const Status s = p.validate();
    if (!ok(s)) return s;
    out.vehicle_ = vehicle;
    out.params_ = p;
    out.max_step_ = Scalar(2) / out.fastest_rate();
    return Status::kOk;
  }

  // ---- the System ----
  /// The vehicle's derivative plus the contact wrench's twist rate I^-1 w_c.
  typename Space::Tangent derivative(const State& y, const Input& u,
                                     const Scalar& t) const noexcept {
    typename Space::Tangent k = vehicle_.derivative(y, u, t);
    Vehicle::Layout::twist_rate(k) += vehicle_.mechanics().inertia().solve(contact_wrench(y));
    return k;
  }
  /// The vehicle's check_input (if it has one), else every coefficient finite.
  Status check_input(const Input& u) const noexcept {
    if constexpr (system_detail::HasCheckInput<Vehicle>::value) {
      return vehicle_.check_input(u);
    } else {
      return Status::kOk;
    }
  }
  /// kInvalidArgument for h > max_step() (the contact stability limit, file comment) or a
  /// step the vehicle rejects; kNotFinite for a non-finite h.
  Status check_step_size(const Scalar& h) const noexcept {
    if (!is_finite_scalar(h)) return Status::kNotFinite;
    if (!(h <= max_step_)) return Status::kInvalidArgument;
    if constexpr (system_detail::HasCheckStepSize<Vehicle>::value) {
      return vehicle_.check_step_size(h);
    } else {
      return Status::kOk;
    }
  }

  /// What an ideal IMU at the body origin reads with the ground's push included: the
  /// vehicle's imu() (specific force v' + omega x v - g R^T e3 and rate omega_B, body axes)
  /// plus the linear part of the contact's twist rate I^-1 w_c, the only term the contact adds
  /// to v' (docs/sensors.md#ground-contact). Exact for any body origin and inertia (offset
  /// centre of mass, added mass), because I^-1 is the vehicle's own: resting on the ground,
  /// it reads (0, 0, -g) where the vehicle's imu() alone would read free fall. Exists when
  /// the vehicle has an imu(y, u, t) returning such a sample (the quadrotor, the airship).
  template <typename V = Vehicle>
  auto imu(const State& y, const Input& u, const Scalar& t) const noexcept
      -> decltype(std::declval<const V&>().imu(y, u, t)) {
    auto sample = vehicle_.imu(y, u, t);
    const Tangent6 rate = vehicle_.mechanics().inertia().solve(contact_wrench(y));
    sample.specific_force += rate.template tail<3>();
    return sample;
  }

  /// The contact wrench (torque, force) in body axes at state y.
  Tangent6 contact_wrench(const State& y, int* in_contact = nullptr) const noexcept {
    const Tangent6 xi = Vehicle::Layout::twist(y);
    return ground_contact_wrench<Scalar, N>(params_, y.g.R, y.g.p, xi.template head<3>(),
                                            xi.template tail<3>(), in_contact);
  }
  /// The largest step allowed, 2 / lambda_max [s] (file comment).
  const Scalar& max_step() const noexcept { return max_step_; }
  /// The wrapped vehicle.
  const Vehicle& vehicle() const noexcept { return vehicle_; }
  /// The wrapped vehicle, mutable (its wind, ...).
  Vehicle& vehicle() noexcept { return vehicle_; }
  /// Ground and points.
  const Params& params() const noexcept { return params_; }

 private:
  // lambda_max: the spectral radius of the contacts' linearisation at rest on level ground
  // (file comment), by power iteration.
  Scalar fastest_rate() const noexcept {
    using Matrix12 = Eigen::Matrix<Scalar, 12, 12>;
    const Matrix6& Minv = vehicle_.mechanics().inertia().inverse();
    // Rows of each point at R = I: its NED velocity is v + omega x r = v - hat(r) omega, and
    // its displacement p - hat(r) theta for a small rotation theta.
    Matrix6 Gn = Matrix6::Zero();
    Matrix6 Gt = Matrix6::Zero();
    for (int i = 0; i < N; ++i) {
      const Eigen::Matrix<Scalar, 3, 3> rx = SO3<Scalar>::hat(params_.points.col(i));
      Eigen::Matrix<Scalar, 3, 6> J;
      J.template leftCols<3>() = -rx;
      J.template rightCols<3>().setIdentity();
      Gn += J.row(2).transpose() * J.row(2);
      Gt += J.row(0).transpose() * J.row(0) + J.row(1).transpose() * J.row(1);
    }
    // Resting load per point (equal sharing) from the vehicle's mass 1 / Minv(5, 5).
    const Scalar f_rest = params_.gravity / Minv(5, 5) / Scalar(N);
    const Matrix6 K = params_.stiffness * Gn;
    const Matrix6 D = (params_.damping * f_rest) * Gn +
                      (params_.friction * f_rest / params_.slip_velocity) * Gt;
    Matrix12 A = Matrix12::Zero();
    A.template topRightCorner<6, 6>().setIdentity();
    A.template bottomLeftCorner<6, 6>() = -Minv * K;
    A.template bottomRightCorner<6, 6>() = -Minv * D;
    return spectral_radius(A);
  }
  // Spectral radius of A: the geometric mean growth of power iterations over the last 100 of
  // 400 (also for a dominant complex pair), from a fixed start.
  template <typename MatrixA>
  static Scalar spectral_radius(const MatrixA& A) noexcept {
    using std::exp;
    using std::log;
    using std::sqrt;
    using Vector = Eigen::Matrix<Scalar, MatrixA::RowsAtCompileTime, 1>;
    Vector x;
    for (int i = 0; i < x.size(); ++i) x(i) = Scalar(1) + Scalar(0.1) * Scalar(i % 7);
    Scalar log_sum = Scalar(0);
    for (int k = 0; k < 400; ++k) {
      const Vector y = A * x;
      const Scalar n = sqrt(y.squaredNorm()) / sqrt(x.squaredNorm());
      if (!(n > Scalar(0))) return Scalar(1);
      if (k >= 300) log_sum += log(n);
      x = y / sqrt(y.squaredNorm());
    }
    return exp(log_sum / Scalar(100));
  }

  Vehicle vehicle_{};
  Params params_{};
  Scalar max_step_ = Scalar(0);
};

}  // namespace liedyn
