// tests/all_headers_noexcept.cpp: every liedyn header, compiled as flight code is compiled:
// -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC, asserts on (STYLE.md §6, tests/CMakeLists.txt).
// Explicit instantiations compile every member of every class template for float and double;
// add the templates of each new header below. main() runs a small computation, so a heap
// allocation on its path aborts the ctest run through Eigen's EIGEN_NO_MALLOC assert.
#include "liedyn/liedyn.hpp"

#ifndef EIGEN_NO_MALLOC
#error "build all_headers_noexcept with -DEIGEN_NO_MALLOC"
#endif
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#error "build all_headers_noexcept with -fno-exceptions"
#endif
#if defined(__GXX_RTTI) || defined(__cpp_rtti)
#error "build all_headers_noexcept with -fno-rtti"
#endif

// --- explicit instantiations: every class template of every layer, for float and double -------
// (tests/embedded/all_headers_arm.cpp does the same for float on the Cortex-M7 target.)
namespace liedyn {
namespace noexcept_check {
template <typename S>
using RigidBody = EulerPoincare<SE3<S>, Inertia<SE3<S>>,
                                PotentialSum<SE3<S>, UniformGravity<SE3<S>>, Buoyancy<SE3<S>>>,
                                InputMatrix<SE3<S>, 6>>;
template <typename S>
using HeavyTop = EulerPoincare<SO3<S>, Inertia<SO3<S>>, UniformGravity<SO3<S>>, NoForces<SO3<S>>>;
}  // namespace noexcept_check
}  // namespace liedyn

#define LIEDYN_INSTANTIATE_ALL(S)                                                              \
  /* lie/ */                                                                                   \
  template struct liedyn::SO3<S>;                                                              \
  template struct liedyn::SE3<S>;                                                              \
  template struct liedyn::StateSpace<liedyn::SO3<S>, 3>;                                       \
  template struct liedyn::StateSpace<liedyn::SE3<S>, 6>;                                       \
  template struct liedyn::StateSpace<liedyn::SE3<S>, 10>;                                      \
  /* mechanics/ */                                                                             \
  template class liedyn::Inertia<liedyn::SO3<S>>;                                              \
  template class liedyn::Inertia<liedyn::SE3<S>>;                                              \
  template class liedyn::ConstantForcePotential<liedyn::SE3<S>>;                               \
  template class liedyn::ConstantForcePotential<liedyn::SO3<S>>;                               \
  template class liedyn::UniformGravity<liedyn::SE3<S>>;                                       \
  template class liedyn::UniformGravity<liedyn::SO3<S>>;                                       \
  template class liedyn::Buoyancy<liedyn::SE3<S>>;                                             \
  template struct liedyn::NoPotential<liedyn::SE3<S>>;                                         \
  template struct liedyn::NoForces<liedyn::SE3<S>>;                                            \
  template class liedyn::InputMatrix<liedyn::SE3<S>, 6>;                                       \
  template class liedyn::EulerPoincare<                                                        \
      liedyn::SE3<S>, liedyn::Inertia<liedyn::SE3<S>>,                                         \
      liedyn::PotentialSum<liedyn::SE3<S>, liedyn::UniformGravity<liedyn::SE3<S>>,             \
                           liedyn::Buoyancy<liedyn::SE3<S>>>,                                  \
      liedyn::InputMatrix<liedyn::SE3<S>, 6>>;                                                 \
  template class liedyn::EulerPoincare<liedyn::SO3<S>, liedyn::Inertia<liedyn::SO3<S>>,        \
                                       liedyn::UniformGravity<liedyn::SO3<S>>,                 \
                                       liedyn::NoForces<liedyn::SO3<S>>>;                      \
  /* integrate/ */                                                                             \
  template class liedyn::RK4<liedyn::noexcept_check::RigidBody<S>>;                            \
  template class liedyn::RK4Projected<liedyn::noexcept_check::RigidBody<S>>;                   \
  template class liedyn::LieEuler<liedyn::noexcept_check::RigidBody<S>>;                       \
  template class liedyn::CG3<liedyn::noexcept_check::RigidBody<S>>;                            \
  template class liedyn::CG4<liedyn::noexcept_check::RigidBody<S>>;                            \
  template class liedyn::CF4<liedyn::noexcept_check::RigidBody<S>>;                            \
  template class liedyn::RKMK4<liedyn::noexcept_check::RigidBody<S>>;                          \
  template class liedyn::FixedStep<liedyn::CG4, liedyn::noexcept_check::RigidBody<S>>;         \
  template class liedyn::FixedStep<liedyn::RK4, liedyn::noexcept_check::HeavyTop<S>>;          \
  template class liedyn::RKMK4<liedyn::noexcept_check::HeavyTop<S>>;                           \
  /* models/, control/ */                                                                      \
  template class liedyn::Quadrotor<S>;                                                         \
  template class liedyn::Quadrotor<S, liedyn::Actuation::kRotorThrust>;                        \
  template class liedyn::Mixer<S, 4>;                                                          \
  template class liedyn::Airship<S>;                                                           \
  template struct liedyn::FigureEight<S>;                                                      \
  template class liedyn::CG4<liedyn::Quadrotor<S>>;                                            \
  template class liedyn::RK4<liedyn::Quadrotor<S>>;                                            \
  template class liedyn::CG4<liedyn::Airship<S>>;                                              \
  template liedyn::Status liedyn::geometric_control<S>(                                        \
      const liedyn::SE3<S>::Element&, const liedyn::SE3<S>::Tangent&,                          \
      const liedyn::TrajectoryPoint<S>&, const liedyn::GeometricGains<S>&,                     \
      const liedyn::GeometricControllerParams<S>&, liedyn::GeometricControlOutput<S>&) noexcept;

LIEDYN_INSTANTIATE_ALL(float)
LIEDYN_INSTANTIATE_ALL(double)
#undef LIEDYN_INSTANTIATE_ALL

namespace {

// exp then log of a twist: returns true when the round trip recovers it.
template <typename Scalar>
bool se3_round_trip() noexcept {
  using SE3 = liedyn::SE3<Scalar>;
  typename SE3::Tangent xi;
  xi << Scalar(0.3), Scalar(-0.2), Scalar(1.1), Scalar(1), Scalar(0.5), Scalar(-2);
  const typename SE3::Tangent back = SE3::log(SE3::exp(xi));
  return (back - xi).norm() <= Scalar(64) * liedyn::Tolerance<Scalar>::kEps * xi.norm();
}

}  // namespace

int main() { return se3_round_trip<float>() && se3_round_trip<double>() ? 0 : 1; }
