// tests/models/airship_support.hpp: shared helpers of the airship tests (tests/models/airship*).
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "liedyn/models/airship.hpp"
#include "liedyn/models/airship_presets.hpp"
#include "support/eigenvalues.hpp"

namespace liedyn {
namespace airship_test {

using Ship = Airship<double>;
using SE3d = SE3<double>;
using SO3d = SO3<double>;
constexpr double kG0 = 9.80665;
constexpr double kPi = 3.14159265358979323846;

inline Ship build(const AirshipParameters<double>& p) {
  Ship s;
  const Status st = Ship::make(p, s);
  EXPECT_EQ(st, Status::kOk) << message(st);
  return s;
}

// The preset made neutrally buoyant at its origin altitude with the CoM straight below the CV
// (r = (0, 0, r_z)) and no products of inertia coupling pitch to roll or yaw: the assumptions
// of docs/theory.md#pitch-and-roll-pendulum's formula.
inline AirshipParameters<double> neutral_and_below(AirshipParameters<double> p) {
  double m = 0.0;
  EXPECT_EQ(neutral_mass(p, p.origin_altitude, m), Status::kOk);
  p.mass.mass = m;
  p.mass.center_of_mass(0) = 0.0;
  p.mass.center_of_mass(1) = 0.0;
  p.mass.inertia_cm(0, 1) = p.mass.inertia_cm(1, 0) = 0.0;
  p.mass.inertia_cm(1, 2) = p.mass.inertia_cm(2, 1) = 0.0;
  return p;
}

struct Preset {
  const char* name;
  AirshipParameters<double> params;
};
inline std::vector<Preset> presets() {
  return {{"theory_test_hull", theory_test_hull<double>()},
          {"mpi_is_blimp", mpi_is_blimp<double>()},
          {"skyship_500", skyship_500<double>()}};
}

// docs/theory.md#pitch-and-roll-pendulum: omega^2 = m g r_z / ((J_O,yy + I_A,yy) - (m r_z)^2 / (m +
// m_Ax)).
inline double pitch_omega(const Ship& s) {
  const AirshipParameters<double>& p = s.parameters();
  const double m = p.mass.mass, rz = p.mass.center_of_mass(2);
  const double JOyy = p.mass.inertia_cm(1, 1) + m * rz * rz;
  const double IAyy = s.added_mass()(1, 1), mAx = s.added_mass()(3, 3);
  return std::sqrt(m * kG0 * rz / ((JOyy + IAyy) - (m * rz) * (m * rz) / (m + mAx)));
}

/// The oscillatory mode of a linearisation A nearest to omega: its frequency |Im lambda| and the
/// largest |Re lambda| over every oscillatory mode (|Im| > 1e-6).
struct PendulumMode {
  double omega = 0.0;     ///< |Im lambda| of the eigenvalue nearest to the requested omega
  double max_real = 0.0;  ///< largest |Re lambda| of the oscillatory modes
};
template <typename Matrix>
PendulumMode pendulum_mode(const Matrix& A, double omega) {
  const Eigen::VectorXcd ev = test::eigenvalues(A);
  EXPECT_EQ(ev.size(), A.rows());
  PendulumMode m;
  m.omega = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    const std::complex<double> l = ev(i);
    if (std::fabs(std::fabs(l.imag()) - omega) < std::fabs(m.omega - omega)) {
      m.omega = std::fabs(l.imag());
    }
    if (std::fabs(l.imag()) > 1e-6) m.max_real = std::max(m.max_real, std::fabs(l.real()));
  }
  return m;
}

inline double pitch_of(const SE3d::Element& g) { return -std::asin(g.R(2, 0)); }

inline Ship::State at_rest(const SE3d::Element& g) {
  return Ship::make_state(g, SE3d::Tangent::Zero());
}

}  // namespace airship_test
}  // namespace liedyn
