/// \file
/// liedyn/analysis/trim.hpp: trim (steady-state) solvers for any System, by a damped Newton
/// (Levenberg-Marquardt) iteration with a central finite-difference Jacobian. Fixed sizes, no
/// allocation, noexcept.
///
/// Two layers:
/// 1. solve_trim(problem, z, options, report): find z in R^N with r(z) = 0, r in R^M (M >= N;
///    M > N is solved in the least-squares sense and succeeds only if the residual still falls
///    below the tolerance). A TrimProblem has
///    \code
///      using Scalar = ...;
///      static constexpr int kUnknowns = N, kResiduals = M;
///      Status residual(const Eigen::Matrix<Scalar, N, 1>& z,
///                      Eigen::Matrix<Scalar, M, 1>& r) const noexcept;
///    \endcode
/// 2. trim(system, map, t, z, options, report): the TrimProblem of a System. A TrimMap says how
///    the unknowns parametrise an operating point and which derivative components must vanish:
///    \code
///      static constexpr int kUnknowns = N, kResiduals = M;
///      Status point(const Eigen::Matrix<Scalar, N, 1>& z, State& y, Input& u) const noexcept;
///      Eigen::Matrix<Scalar, M, 1> residual(const State& y, const Input& u,
///                                           const typename Space::Tangent& f) const noexcept;
///    \endcode
///    with f = system.derivative(y, u, t). For a steady motion the residual is (a part of) the
///    vector part of f (the twist and actuator rates); the group part is the body velocity and
///    need not vanish. steady_residual(f) returns that vector part.
///
/// Iteration: J_j = (r(z + h_j e_j) - r(z - h_j e_j)) / (2 h_j), h_j = step * max(1, |z_j|)
/// (step = eps^(1/3) by default, docs/style.md); then (J^T J + lambda diag(J^T J)) dz = -J^T r,
/// accepted when ||r||_2 decreases (lambda /= 10), else lambda *= 10 and retried; near a regular
/// root lambda -> 0 and the step is Newton's. Stops when max_i |r_i| <= residual_tolerance
/// (kOk), or when no step decreases ||r||, the step is below eps (1 + ||z||), or max_iterations
/// is reached (kNoSolution: no trim found from this start - for a square, regular problem that
/// usually means none exists). A residual evaluation that fails returns its Status; z is written
/// only on kOk, report always.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "liedyn/core/finite.hpp"
#include "liedyn/core/small_dense.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/core/tolerance.hpp"
#include "liedyn/integrate/system.hpp"

namespace liedyn {

/// Settings of solve_trim() and trim(); the defaults derive from the scalar's epsilon.
/// Checked by validate() at the start of every solve.
template <typename Scalar>
struct TrimOptions {
  using Real = RealOf<Scalar>;  ///< The underlying real type of Scalar.
  int max_iterations = 100;  ///< Most Jacobians formed (Levenberg-Marquardt iterations), >= 1.
  /// Success when max_i |r_i| is at most this (in the residual's units).
  Real residual_tolerance = Tolerance<Scalar>::kSqrtEps;
  /// Relative finite-difference step: h_j = step * max(1, |z_j|).
  Real step = Tolerance<Scalar>::kCbrtEps;
  /// Initial Levenberg-Marquardt damping lambda.
  Real initial_damping = Real(1) / Real(1024);
  /// kOk, or kInvalidArgument for max_iterations < 1 or a non-positive (or NaN) tolerance,
  /// step or damping.
  Status validate() const noexcept {
    if (max_iterations < 1 || !(residual_tolerance > Real(0)) || !(step > Real(0)) ||
        !(initial_damping > Real(0))) {
      return Status::kInvalidArgument;
    }
    return Status::kOk;
  }
};

/// What solve_trim() and trim() did; written on every return, whatever the Status (reset to
/// zeros first, so an early failure leaves zero counts).
template <typename Scalar>
struct TrimReport {
  int iterations = 0;                ///< Jacobians formed
  int evaluations = 0;               ///< residual evaluations
  Scalar residual_norm = Scalar(0);  ///< max_i |r_i| at the returned (or last) z
};

/// Solves r(z) = 0 (header comment). z: the initial guess on entry, the solution on kOk.
/// Returns kOk when max_i |r_i| <= options.residual_tolerance; kInvalidArgument for invalid
/// options (TrimOptions::validate); kNotFinite for a non-finite initial z, residual or
/// Jacobian; the Status of a failing residual evaluation (except during a trial step, which
/// is then rejected); kNoSolution when the iteration stops above the tolerance. z is written
/// only on kOk, report always.
template <typename Problem>
Status solve_trim(const Problem& problem,
                  Eigen::Matrix<typename Problem::Scalar, Problem::kUnknowns, 1>& z,
                  const TrimOptions<typename Problem::Scalar>& options,
                  TrimReport<typename Problem::Scalar>& report) noexcept {
  using Scalar = typename Problem::Scalar;
  constexpr int N = Problem::kUnknowns;
  constexpr int M = Problem::kResiduals;
  static_assert(N >= 1 && M >= N, "solve_trim: need kResiduals >= kUnknowns >= 1");
  using VectorN = Eigen::Matrix<Scalar, N, 1>;
  using VectorM = Eigen::Matrix<Scalar, M, 1>;
  using MatrixN = Eigen::Matrix<Scalar, N, N>;
  using Jacobian = Eigen::Matrix<Scalar, M, N>;
  using std::abs;

  report = TrimReport<Scalar>{};
  Status st = options.validate();
  if (!ok(st)) return st;
  if (!is_finite(z)) return Status::kNotFinite;

  VectorN x = z;
  VectorM r;
  st = problem.residual(x, r);
  ++report.evaluations;
  if (!ok(st)) return st;
  if (!is_finite(r)) return Status::kNotFinite;
  Scalar cost = r.squaredNorm();
  Scalar lambda = Scalar(options.initial_damping);
  const Scalar tol = Scalar(options.residual_tolerance);
  const Scalar tiny = Scalar(Tolerance<Scalar>::kEps);

  for (int it = 0; it < options.max_iterations; ++it) {
    report.residual_norm = r.cwiseAbs().maxCoeff();
    if (report.residual_norm <= tol) break;
    ++report.iterations;
    Jacobian J;
    for (int j = 0; j < N; ++j) {
      const Scalar zj = abs(x(j));
      const Scalar h = Scalar(options.step) * (zj > Scalar(1) ? zj : Scalar(1));
      VectorN xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      VectorM rp, rm;
      st = problem.residual(xp, rp);
      if (ok(st)) st = problem.residual(xm, rm);
      report.evaluations += 2;
      if (!ok(st)) return st;
      J.col(j) = (rp - rm) / (xp(j) - xm(j));
    }
    if (!is_finite(J)) return Status::kNotFinite;
    const MatrixN A = J.transpose() * J;
    const VectorN g = J.transpose() * r;
    const Scalar scale = A.diagonal().cwiseAbs().maxCoeff();
    bool accepted = false;
    VectorN dx = VectorN::Zero();
    for (int tries = 0; tries < 40 && !accepted; ++tries) {
      MatrixN Ad = A;
      for (int j = 0; j < N; ++j) {
        Ad(j, j) += lambda * (A(j, j) + tiny * (scale > Scalar(0) ? scale : Scalar(1)));
      }
      const SmallCholesky<Scalar, N> llt(Ad);  // Ad is SPD for lambda > 0, to rounding
      if (llt.ok()) dx = llt.template solve<1>(-g);
      if (!llt.ok() || !is_finite(dx)) {
        lambda *= Scalar(10);
        continue;
      }
      const VectorN xn = x + dx;
      VectorM rn;
      const Status sn = problem.residual(xn, rn);
      ++report.evaluations;
      if (ok(sn) && is_finite(rn) && rn.squaredNorm() < cost) {
        x = xn;
        r = rn;
        cost = rn.squaredNorm();
        lambda /= Scalar(10);
        accepted = true;
      } else {
        lambda *= Scalar(10);
      }
    }
    if (!accepted) break;  // no descent from here
    if (dx.norm() <= Scalar(4) * tiny * (Scalar(1) + x.norm())) {
      report.residual_norm = r.cwiseAbs().maxCoeff();
      break;
    }
  }
  report.residual_norm = r.cwiseAbs().maxCoeff();
  if (!(report.residual_norm <= tol)) return Status::kNoSolution;
  z = x;
  return Status::kOk;
}

/// The vector part of a derivative (twist and actuator rates): what vanishes in steady motion.
template <typename Space>
typename Space::Vector steady_residual(const typename Space::Tangent& f) noexcept {
  return Space::vector_part(f);
}

/// The TrimProblem of System `s` at time t with TrimMap `map` (header comment). It keeps
/// references to s and map, which must outlive it.
template <typename System, typename Map>
class SystemTrimProblem {
 public:
  using Scalar = typename System::Scalar;  ///< The scalar type of the System.
  static constexpr int kUnknowns = Map::kUnknowns;  ///< N, the size of z (from the TrimMap).
  static constexpr int kResiduals = Map::kResiduals;  ///< M, the size of r (from the TrimMap).
  static_assert(is_system_v<System>, "SystemTrimProblem: see System in integrate/system.hpp");

  /// Refers to s and map (not copied), at the time t [s].
  SystemTrimProblem(const System& s, const Map& map, const Scalar& t) noexcept
      : s_(s), map_(map), t_(t) {}

  /// r = map.residual(y, u, f) with (y, u) = map.point(z) and f = s.derivative(y, u, t).
  /// Returns kOk; the Status of map.point when it fails; kNotFinite when f is not finite.
  /// r is written only on kOk.
  Status residual(const Eigen::Matrix<Scalar, kUnknowns, 1>& z,
                  Eigen::Matrix<Scalar, kResiduals, 1>& r) const noexcept {
    typename System::Space::State y;
    typename System::Input u;
    const Status st = map_.point(z, y, u);
    if (!ok(st)) return st;
    const typename System::Space::Tangent f = s_.derivative(y, u, t_);
    if (!is_finite(f)) return Status::kNotFinite;
    r = map_.residual(y, u, f);
    return Status::kOk;
  }

 private:
  const System& s_;
  const Map& map_;
  Scalar t_;
};

/// Trims System `s` at time t: z (initial guess in, solution out on kOk) parametrises the
/// operating point through `map`; the Status of solve_trim (kNoSolution when none is found)
/// on SystemTrimProblem(s, map, t). z is written only on kOk, report always.
template <typename System, typename Map>
Status trim(const System& s,
            const Map& map,
            const typename System::Scalar& t,
            Eigen::Matrix<typename System::Scalar, Map::kUnknowns, 1>& z,
            const TrimOptions<typename System::Scalar>& options,
            TrimReport<typename System::Scalar>& report) noexcept {
  const SystemTrimProblem<System, Map> problem(s, map, t);
  return solve_trim(problem, z, options, report);
}

}  // namespace liedyn
