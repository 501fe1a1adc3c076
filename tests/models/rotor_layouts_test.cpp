// tests/models/rotor_layouts_test.cpp: models/rotor_layouts.hpp — each firmware layout against
// that firmware's own mixing table (typed here from its source file, an independent statement of
// the same facts), and in flight terms: a positive roll, pitch and yaw command mixed in the
// firmware's motor order and permuted by match_layout gives a positive body angular acceleration
// about that axis in liedyn's Quadrotor (derivative at hover); fed unpermuted, it does not.
#include "liedyn/models/rotor_layouts.hpp"

#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "liedyn/control/mixer.hpp"
#include "liedyn/lie/frames.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"
#include "liedyn/models/rotor.hpp"
#include "support/bytes.hpp"
#include "support/tolerances.hpp"

namespace liedyn {
namespace test {
namespace {

constexpr double kPiLayouts = 3.14159265358979323846;

// The body angular acceleration (FRD) of a thrust-level vehicle with `rotors` (liedyn order) at
// rest, level, under rotor thrusts `t` (liedyn order).
template <int N>
Eigen::Vector3d layout_angular_acceleration(const RotorArray<double, N>& rotors,
                                     const Eigen::Matrix<double, N, 1>& t) {
  using Q = Multirotor<double, N, Actuation::kRotorThrust>;
  typename Q::Params p;
  p.mass = 0.03;
  p.inertia = Eigen::Vector3d(1.66e-5, 1.67e-5, 2.93e-5).asDiagonal();
  p.rotors = rotors;
  Q q;
  EXPECT_EQ(Q::make(p, q), Status::kOk);
  typename SE3<double>::Element g{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
  const typename Q::State y = Q::make_state(g, SE3<double>::Tangent::Zero());
  return q.derivative(y, t, 0.0).template segment<3>(6);
}

// Each of the three unit commands (roll, pitch, yaw) through `mix_firmware` (firmware order)
// must accelerate the vehicle positively about that axis in `axes` (FRD or FLU). Returns how many
// axes came out right (3 = all), so a negative control can ask for fewer.
template <int N, typename Mix>
int axes_right(const RotorArray<double, N>& vehicle, const MotorOrder<N>& order, Mix mix_firmware,
               BodyFrame axes, bool permute = true) {
  int right = 0;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d cmd = Eigen::Vector3d::Zero();
    cmd(axis) = 1.0;
    const Eigen::Matrix<double, N, 1> u_fw = mix_firmware(cmd);
    const Eigen::Matrix<double, N, 1> t = Eigen::Matrix<double, N, 1>::Constant(0.07) +
                                          1e-3 * (permute ? order.to_liedyn(u_fw) : u_fw);
    const Eigen::Vector3d alpha = convert_body_vector(axes, BodyFrame::kFRD,
                                                      layout_angular_acceleration<N>(vehicle, t));
    bool ok_axis = alpha(axis) > 0.0;
    for (int other = 0; other < 3; ++other) {
      if (other != axis) ok_axis = ok_axis && std::abs(alpha(other)) <= 1e-9 * std::abs(alpha(axis));
    }
    right += ok_axis ? 1 : 0;
  }
  return right;
}

// liedyn's Mixer built on the layout's rotors (firmware order): FRD moment in, thrusts in
// firmware order out.
template <int N>
auto liedyn_mixer_in_firmware_order(const RotorLayout<N>& layout) {
  Mixer<double, N> mixer;
  const Eigen::Matrix<double, N, 1> lo = Eigen::Matrix<double, N, 1>::Constant(-1e3);
  const Eigen::Matrix<double, N, 1> hi = Eigen::Matrix<double, N, 1>::Constant(1e3);
  const Status made = Mixer<double, N>::make(layout_rotors<double, N>(layout, 0.05, 1.0, 0.006), lo, hi, mixer);
  EXPECT_EQ(made, Status::kOk);
  return [mixer](const Eigen::Vector3d& M) {
    MixerOutput<double, N> out;
    EXPECT_EQ(mixer.mix(0.0, 1e-2 * M, out), Status::kOk);
    return Eigen::Matrix<double, N, 1>(out.thrusts);
  };
}

template <int N>
RotorArray<double, N> reversed_rotors(const RotorArray<double, N>& r) {
  RotorArray<double, N> out;
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) out[i] = r[static_cast<std::size_t>(N) - 1 - i];
  return out;
}

// --- PX4: the torque matrix of px_generate_mixers.py, Am = Ct pos x axis - Cm axis dir, with
// the positions and directions of the .toml files typed here; mixing = pinv(Am).
template <int N>
auto px4_mixer(const std::array<Eigen::Vector3d, static_cast<std::size_t>(N)>& pos,
               const std::array<double, static_cast<std::size_t>(N)>& dir_ccw,
               Eigen::Matrix<double, 3, N>* Am_out = nullptr) {
  const Eigen::Vector3d axis(0, 0, -1);
  Eigen::Matrix<double, 3, N> Am;
  for (int i = 0; i < N; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    Am.col(i) = pos[k].cross(axis) - 0.05 * axis * dir_ccw[k];
  }
  if (Am_out != nullptr) *Am_out = Am;
  const Eigen::Matrix<double, N, 3> B = Am.transpose() * (Am * Am.transpose()).inverse();
  return [B](const Eigen::Vector3d& M) { return Eigen::Matrix<double, N, 1>(B * M); };
}

TEST(RotorLayoutsPx4, QuadXMatchesGeometryTomlAndFlies) {
  const std::array<Eigen::Vector3d, 4> pos{{{0.707107, 0.707107, 0}, {-0.707107, -0.707107, 0},
                                            {0.707107, -0.707107, 0}, {-0.707107, 0.707107, 0}}};
  Eigen::Matrix<double, 3, 4> Am;
  const auto mix = px4_mixer<4>(pos, {{1, 1, -1, -1}}, &Am);
  // liedyn's allocation of the layout with arm 1, k_f 1, k_m 0.05 equals PX4's torque matrix.
  const Eigen::Matrix<double, 6, 4> A = allocation_matrix<double, 4>(layout_rotors<double, 4>(kPx4QuadX, 1.0, 1.0, 0.05));
  EXPECT_LE(scaled_error(A.topRows<3>().eval(), Am, 1.0), 1e-6);  // the toml's 6-digit positions
  const RotorArray<double, 4> vehicle = crazyflie2<double>().rotors;  // PX4 order
  MotorOrder<4> order;
  ASSERT_EQ((match_layout<double, 4>(kPx4QuadX, vehicle, order)), Status::kOk);
  EXPECT_EQ(order.liedyn_of_motor, (std::array<int, 4>{{0, 1, 2, 3}}));
  EXPECT_EQ((axes_right<4>(vehicle, order, mix, BodyFrame::kFRD)), 3);
  EXPECT_EQ((axes_right<4>(vehicle, order, liedyn_mixer_in_firmware_order<4>(kPx4QuadX), BodyFrame::kFRD)), 3);
}

TEST(RotorLayoutsPx4, QuadPlusMatchesGeometryTomlAndFliesOnHummingbirdOrder) {
  const std::array<Eigen::Vector3d, 4> pos{{{0, 1, 0}, {0, -1, 0}, {1, 0, 0}, {-1, 0, 0}}};
  Eigen::Matrix<double, 3, 4> Am;
  const auto mix = px4_mixer<4>(pos, {{1, 1, -1, -1}}, &Am);
  const Eigen::Matrix<double, 6, 4> A = allocation_matrix<double, 4>(layout_rotors<double, 4>(kPx4QuadPlus, 1.0, 1.0, 0.05));
  EXPECT_LE(scaled_error(A.topRows<3>().eval(), Am, 1.0), 64.0 * Tol<double>::kEps);
  // The Hummingbird preset numbers its + rotors differently (0 front, 1 left, 2 back, 3 right).
  const RotorArray<double, 4> vehicle = hummingbird<double>().rotors;
  MotorOrder<4> order;
  ASSERT_EQ((match_layout<double, 4>(kPx4QuadPlus, vehicle, order)), Status::kOk);
  EXPECT_EQ(order.liedyn_of_motor, (std::array<int, 4>{{3, 1, 0, 2}}));
  EXPECT_EQ((axes_right<4>(vehicle, order, mix, BodyFrame::kFRD)), 3);
  EXPECT_LT((axes_right<4>(vehicle, order, mix, BodyFrame::kFRD, false)), 3);  // unpermuted: wrong
}

TEST(RotorLayoutsPx4, HexaXMatchesGeometryTomlAndFlies) {
  const std::array<Eigen::Vector3d, 6> pos{{{0, 1, 0}, {0, -1, 0}, {0.866025, -0.5, 0},
                                            {-0.866025, 0.5, 0}, {0.866025, 0.5, 0}, {-0.866025, -0.5, 0}}};
  Eigen::Matrix<double, 3, 6> Am;
  const auto mix = px4_mixer<6>(pos, {{-1, 1, -1, 1, 1, -1}}, &Am);
  const Eigen::Matrix<double, 6, 6> A = allocation_matrix<double, 6>(layout_rotors<double, 6>(kPx4HexaX, 1.0, 1.0, 0.05));
  EXPECT_LE(scaled_error(A.topRows<3>().eval(), Am, 1.0), 1e-6);
  const RotorArray<double, 6> vehicle = reversed_rotors<6>(layout_rotors<double, 6>(kPx4HexaX, 0.25, 1e-5, 1e-7));
  MotorOrder<6> order;
  ASSERT_EQ((match_layout<double, 6>(kPx4HexaX, vehicle, order)), Status::kOk);
  EXPECT_EQ(order.liedyn_of_motor, (std::array<int, 6>{{5, 4, 3, 2, 1, 0}}));
  EXPECT_EQ((axes_right<6>(vehicle, order, mix, BodyFrame::kFRD)), 3);
  EXPECT_EQ((axes_right<6>(vehicle, order, liedyn_mixer_in_firmware_order<6>(kPx4HexaX), BodyFrame::kFRD)), 3);
  EXPECT_LT((axes_right<6>(vehicle, order, mix, BodyFrame::kFRD, false)), 3);
}

TEST(RotorLayoutsPx4, OctoXMatchesGeometryTomlAndFlies) {
  const double c = 0.9238795, s = 0.3826834;  // octa_x.toml's positions, as written
  const std::array<Eigen::Vector3d, 8> pos{{{c, s, 0}, {-c, -s, 0}, {s, c, 0}, {-c, s, 0},
                                            {c, -s, 0}, {-s, -c, 0}, {s, -c, 0}, {-s, c, 0}}};
  Eigen::Matrix<double, 3, 8> Am;
  // direction: CW CW CCW CCW CCW CCW CW CW (+1 for CCW, as px_generate_mixers.py).
  const auto mix = px4_mixer<8>(pos, {{-1, -1, 1, 1, 1, 1, -1, -1}}, &Am);
  const Eigen::Matrix<double, 6, 8> A =
      allocation_matrix<double, 8>(layout_rotors<double, 8>(kPx4OctoX, 1.0, 1.0, 0.05));
  EXPECT_LE(scaled_error(A.topRows<3>().eval(), Am, 1.0), 1e-6);
  const RotorArray<double, 8> vehicle =
      reversed_rotors<8>(layout_rotors<double, 8>(kPx4OctoX, 0.4, 2e-5, 3e-7));
  MotorOrder<8> order;
  ASSERT_EQ((match_layout<double, 8>(kPx4OctoX, vehicle, order)), Status::kOk);
  EXPECT_EQ(order.liedyn_of_motor, (std::array<int, 8>{{7, 6, 5, 4, 3, 2, 1, 0}}));
  EXPECT_EQ((axes_right<8>(vehicle, order, mix, BodyFrame::kFRD)), 3);
  EXPECT_EQ((axes_right<8>(vehicle, order, liedyn_mixer_in_firmware_order<8>(kPx4OctoX),
                           BodyFrame::kFRD)),
            3);
  EXPECT_LT((axes_right<8>(vehicle, order, mix, BodyFrame::kFRD, false)), 3);
}

// --- ArduPilot: add_motor(angle, yaw_factor): roll = cos(a + 90), pitch = cos(a), yaw = +-1;
// output = roll * rf + pitch * pf + yaw * yf (AP_MotorsMatrix::output_armed_stabilizing).
TEST(RotorLayoutsArduPilot, QuadXFactorsFromAddMotorFly) {
  const double angle[4] = {45, -135, -45, 135};
  const double yaw_factor[4] = {1, 1, -1, -1};  // CCW, CCW, CW, CW
  for (int m = 0; m < 4; ++m) {
    EXPECT_NEAR(kArduPilotQuadX.azimuth_deg[static_cast<std::size_t>(m)], angle[m], 0.0);
    EXPECT_EQ(kArduPilotQuadX.spin[static_cast<std::size_t>(m)], yaw_factor[m] > 0 ? -1 : 1);
  }
  auto mix = [&](const Eigen::Vector3d& c) {
    Eigen::Vector4d u;
    for (int m = 0; m < 4; ++m) {
      const double a = angle[m] * kPiLayouts / 180.0;
      u(m) = c(0) * std::cos(a + kPiLayouts / 2.0) + c(1) * std::cos(a) + c(2) * yaw_factor[m];
    }
    return u;
  };
  const RotorArray<double, 4> vehicle = crazyflie2<double>().rotors;
  MotorOrder<4> order;
  ASSERT_EQ((match_layout<double, 4>(kArduPilotQuadX, vehicle, order)), Status::kOk);
  EXPECT_EQ((axes_right<4>(vehicle, order, mix, BodyFrame::kFRD)), 3);
}

// --- Betaflight: mixerQuadX (roll, pitch, yaw columns), and mixer.c's default
// (yaw_motors_reversed = false) negation of the yaw PID sum. The roll column raises the left
// motors, the pitch column the REAR ones, the yaw column the CCW ones before negation: so the
// (roll, pitch, yaw) Betaflight mixes are torques about FLU axes (roll right-down, pitch
// nose-down, yaw nose-left positive). A first version of this test checked them as FRD and
// failed on pitch and yaw: the test can fail.
TEST(RotorLayoutsBetaflight, QuadXTableFliesInFluAxes) {
  const double table[4][3] = {{-1, 1, -1}, {-1, -1, 1}, {1, 1, 1}, {1, -1, -1}};  // RR, FR, RL, FL
  auto mix = [&](const Eigen::Vector3d& c) {
    const double yaw = -c(2);  // mixer.c: if (!yaw_motors_reversed) scaledAxisPidYaw = -...
    Eigen::Vector4d u;
    for (int m = 0; m < 4; ++m) u(m) = c(0) * table[m][0] + c(1) * table[m][1] + yaw * table[m][2];
    return u;
  };
  // The table's roll/pitch columns are -sign(y) and -sign(x) of the layout's hubs.
  const RotorArray<double, 4> r = layout_rotors<double, 4>(kBetaflightQuadX, 1.0, 1.0, 0.0);
  for (std::size_t m = 0; m < 4; ++m) {
    EXPECT_GT(-r[m].position(1) * table[m][0], 0.0);
    EXPECT_GT(-r[m].position(0) * table[m][1], 0.0);
    EXPECT_GT(-r[m].spin * table[m][2], 0.0);
  }
  const RotorArray<double, 4> vehicle = crazyflie2<double>().rotors;
  MotorOrder<4> order;
  ASSERT_EQ((match_layout<double, 4>(kBetaflightQuadX, vehicle, order)), Status::kOk);
  EXPECT_EQ(order.liedyn_of_motor, (std::array<int, 4>{{3, 0, 1, 2}}));
  EXPECT_EQ((axes_right<4>(vehicle, order, mix, BodyFrame::kFLU)), 3);
  EXPECT_LT((axes_right<4>(vehicle, order, mix, BodyFrame::kFRD)), 3);  // not FRD axes
  EXPECT_LT((axes_right<4>(vehicle, order, mix, BodyFrame::kFLU, false)), 3);  // unpermuted
}

// --- Crazyflie: powerDistributionForceTorque, in the firmware's FLU body frame: a positive FLU
// torque command must accelerate positively about that FLU axis.
TEST(RotorLayoutsCrazyflie, ForceTorqueDistributionFliesInFlu) {
  auto mix = [](const Eigen::Vector3d& tau_flu) {
    const double r = tau_flu(0), p = tau_flu(1), y = tau_flu(2);
    return Eigen::Vector4d(-r - p - y, -r + p + y, r + p - y, r - p + y);  // m1..m4
  };
  const RotorArray<double, 4> vehicle = crazyflie2<double>().rotors;  // PX4 order
  MotorOrder<4> order;
  ASSERT_EQ((match_layout<double, 4>(kCrazyflieQuadX, vehicle, order)), Status::kOk);
  EXPECT_EQ(order.liedyn_of_motor, (std::array<int, 4>{{0, 3, 1, 2}}));
  EXPECT_EQ((axes_right<4>(vehicle, order, mix, BodyFrame::kFLU)), 3);
  // The failure a user hits: firmware motors M1..M4 fed as liedyn's rotors 0..3.
  EXPECT_LT((axes_right<4>(vehicle, order, mix, BodyFrame::kFLU, false)), 3);
  // The same with liedyn's mixer in firmware order (FRD moments).
  EXPECT_EQ((axes_right<4>(vehicle, order, liedyn_mixer_in_firmware_order<4>(kCrazyflieQuadX), BodyFrame::kFRD)), 3);
}

TEST(RotorLayoutsOrder, PermutationsInvertAndReorderRotors) {
  const RotorArray<double, 4> vehicle = hummingbird<double>().rotors;
  MotorOrder<4> order;
  ASSERT_EQ((match_layout<double, 4>(kPx4QuadPlus, vehicle, order)), Status::kOk);
  const Eigen::Vector4d u(1.0, 2.0, 3.0, 4.0);
  EXPECT_TRUE(same_bytes(order.to_firmware(order.to_liedyn(u)), u));
  EXPECT_TRUE(same_bytes(order.to_liedyn(order.to_firmware(u)), u));
  const RotorArray<double, 4> fw = order.rotors_in_firmware_order(vehicle);
  const RotorArray<double, 4> ref = layout_rotors<double, 4>(kPx4QuadPlus, 0.17, 1.0, 0.0);
  for (std::size_t m = 0; m < 4; ++m) {
    EXPECT_GT(fw[m].position.head<2>().dot(ref[m].position.head<2>()), 0.0);
    EXPECT_TRUE(same_bytes(fw[m].spin, ref[m].spin));
    EXPECT_EQ(order.motor_of_liedyn(order.liedyn_of_motor[m]), static_cast<int>(m));
  }
}

TEST(RotorLayoutsOrder, MismatchedLayoutsAreRejectedAndOutputUntouched) {
  MotorOrder<4> order;
  order.liedyn_of_motor = {{9, 9, 9, 9}};
  const Snapshot<MotorOrder<4>> before(order);
  // A quad X layout on a quad + vehicle: no hub within 22.5 deg.
  EXPECT_EQ((match_layout<double, 4>(kPx4QuadX, hummingbird<double>().rotors, order)), Status::kNoSolution);
  // The right geometry with every spin reversed.
  RotorArray<double, 4> flipped = crazyflie2<double>().rotors;
  for (auto& r : flipped) r.spin = -r.spin;
  EXPECT_EQ((match_layout<double, 4>(kPx4QuadX, flipped, order)), Status::kNoSolution);
  RotorArray<double, 4> bad = crazyflie2<double>().rotors;
  bad[2].position(0) = std::nan("");
  EXPECT_EQ((match_layout<double, 4>(kPx4QuadX, bad, order)), Status::kNotFinite);
  EXPECT_TRUE(before.same(order));
}

}  // namespace
}  // namespace test
}  // namespace liedyn
