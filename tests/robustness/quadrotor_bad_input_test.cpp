// tests/robustness/quadrotor_bad_input_test.cpp: the quadrotor and its controller given bad data
// (docs/embedded.md, "What is checked where"): every parameter check of QuadrotorParams (mass,
// inertia, gravity, rotors, motors, thrust limits, drag), Quadrotor::make, the rotor command of a
// step (non-finite: rejected, state untouched; out of range: saturated by the motor model),
// Quadrotor::saturate for both actuation kinds (kSaturated, kOk, kNotFinite with out untouched;
// its output is what the dynamics apply), the mixer's saturation report (kSaturated with a
// usable output), hover trim, and the geometric controller's gains, model and state. Float and
// double.
#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "liedyn/control/geometric_controller.hpp"
#include "liedyn/control/mixer.hpp"
#include "liedyn/control/trajectory.hpp"
#include "liedyn/core/status.hpp"
#include "liedyn/integrate/crouch_grossman.hpp"
#include "liedyn/integrate/rk4.hpp"
#include "liedyn/models/quadrotor.hpp"
#include "liedyn/models/quadrotor_presets.hpp"

#include "support/bytes.hpp"

namespace liedyn {
namespace test {
namespace {

template <typename S>
class QuadrotorBadInput : public ::testing::Test {
 protected:
  using Quad = Quadrotor<S>;
  using Params = typename Quad::Params;
  using State = typename Quad::State;
  using Input = typename Quad::Input;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  static constexpr S kNaN = std::numeric_limits<S>::quiet_NaN();
  static constexpr S kInf = std::numeric_limits<S>::infinity();

  QuadrotorBadInput() {
    EXPECT_EQ(Quad::make(params_, vehicle_), Status::kOk);
    EXPECT_EQ(vehicle_.hover_trim(Vec3(S(0), S(0), S(-2)), S(0.3), y_, u_), Status::kOk);
  }
  // validate() of a modified copy of the preset.
  template <typename F>
  Status validate_with(F&& modify) const {
    Params p = params_;
    modify(p);
    return p.validate();
  }

  Params params_ = crazyflie2<S>();
  Quad vehicle_;
  State y_{};
  Input u_ = Input::Zero();
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(QuadrotorBadInput, Scalars, );

TYPED_TEST(QuadrotorBadInput, ParamsValidateRejectsEachBadField) {
  using S = TypeParam;
  using P = typename TestFixture::Params;
  const S nan = TestFixture::kNaN;
  EXPECT_EQ(this->validate_with([](P&) {}), Status::kOk);
  EXPECT_EQ(this->validate_with([](P& p) { p.mass = S(0); }), Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([](P& p) { p.mass = S(-1); }), Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([nan](P& p) { p.mass = nan; }), Status::kNotFinite);
  EXPECT_EQ(this->validate_with([nan](P& p) { p.inertia(1, 1) = nan; }), Status::kNotFinite);
  EXPECT_EQ(this->validate_with([](P& p) { p.gravity = S(-9); }), Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([](P& p) { p.rotor_inertia = S(-1e-6); }),
            Status::kInvalidArgument);
  // rotors
  EXPECT_EQ(this->validate_with([](P& p) { p.rotors[1].spin = S(0.5); }), Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([](P& p) { p.rotors[2].k_f = S(0); }), Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([](P& p) { p.rotors[3].k_m = S(-1e-9); }),
            Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([nan](P& p) { p.rotors[0].position(2) = nan; }),
            Status::kNotFinite);
  // motors
  EXPECT_EQ(this->validate_with([](P& p) { p.actuator.tau_up = S(0); }), Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([](P& p) { p.actuator.tau_down = S(-0.01); }),
            Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([](P& p) { p.actuator.speed_max = p.actuator.speed_min; }),
            Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([](P& p) { p.actuator.speed_min = S(-10); }),
            Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([](P& p) { p.actuator.speed_max = TestFixture::kInf; }),
            Status::kNotFinite);
  // drag
  EXPECT_EQ(this->validate_with([](P& p) { p.rotor_drag.k_d = S(-1); }), Status::kInvalidArgument);
  EXPECT_EQ(this->validate_with([nan](P& p) { p.rotor_drag.k_z = nan; }), Status::kNotFinite);
  EXPECT_EQ(this->validate_with([](P& p) { p.body_drag.coefficients(0) = S(-1); }),
            Status::kInvalidArgument);
}

TYPED_TEST(QuadrotorBadInput, ThrustLimitsRejectEmptyOrNaNRange) {
  using S = TypeParam;
  auto p = lee2010<S>();
  EXPECT_EQ(p.validate(), Status::kOk);
  p.actuator.min = S(5);
  p.actuator.max = S(5);
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  p.actuator.max = TestFixture::kNaN;
  EXPECT_EQ(p.validate(), Status::kNotFinite);
}

TYPED_TEST(QuadrotorBadInput, MakeRejectsBadParamsAndLeavesTheVehicleUntouched) {
  using S = TypeParam;
  using Vehicle = typename TestFixture::Quad;
  const Snapshot<Vehicle> before(this->vehicle_);
  auto p = this->params_;
  p.inertia(2, 2) = -p.inertia(2, 2);  // finite, passes validate(), not positive definite
  EXPECT_EQ(Vehicle::make(p, this->vehicle_), Status::kNotPositiveDefinite);
  p = this->params_;
  p.inertia(0, 1) = p.inertia(0, 0);  // not symmetric
  EXPECT_EQ(Vehicle::make(p, this->vehicle_), Status::kNotSymmetric);
  p = this->params_;
  p.mass = S(0);
  EXPECT_EQ(Vehicle::make(p, this->vehicle_), Status::kInvalidArgument);
  ConstantWind<S> wind;
  wind.velocity(0) = TestFixture::kNaN;
  EXPECT_EQ(Vehicle::make(this->params_, wind, this->vehicle_), Status::kNotFinite);
  EXPECT_TRUE(before.same(this->vehicle_));
}

TYPED_TEST(QuadrotorBadInput, NonFiniteRotorCommandIsRejectedStateUntouched) {
  using S = TypeParam;
  using Vehicle = typename TestFixture::Quad;
  for (int i = 0; i < 4; ++i) {
    auto u = this->u_;
    u(i) = i % 2 == 0 ? TestFixture::kNaN : TestFixture::kInf;
    auto out = this->y_;
    EXPECT_EQ(RK4<Vehicle>::step(this->vehicle_, this->y_, u, S(0), S(0.002), out),
              Status::kNotFinite);
    EXPECT_TRUE(same_bytes(out.g, this->y_.g) && same_bytes(out.x, this->y_.x));
    EXPECT_EQ(CG4<Vehicle>::step(this->vehicle_, this->y_, u, S(0), S(0.002), out),
              Status::kNotFinite);
    EXPECT_TRUE(same_bytes(out.g, this->y_.g) && same_bytes(out.x, this->y_.x));
  }
}

TYPED_TEST(QuadrotorBadInput, NonFiniteRotorSpeedStateIsRejected) {
  using S = TypeParam;
  using Vehicle = typename TestFixture::Quad;
  auto y = this->y_;
  y.x(8) = TestFixture::kNaN;  // rotor 3's speed
  auto out = this->y_;
  EXPECT_EQ(CG4<Vehicle>::step(this->vehicle_, y, this->u_, S(0), S(0.002), out),
            Status::kNotFinite);
  EXPECT_TRUE(same_bytes(out.x, this->y_.x));
}

// Out-of-range rotor commands are saturated by the motor model: the step is exactly the step
// with the command clamped to [speed_min, speed_max].
TYPED_TEST(QuadrotorBadInput, OutOfRangeRotorCommandIsSaturated) {
  using S = TypeParam;
  using Vehicle = typename TestFixture::Quad;
  const auto& motor = this->params_.actuator;
  typename TestFixture::Input wild, clamped;
  wild << S(-500), motor.speed_max * S(10), S(1e30), S(100);
  clamped << motor.speed_min, motor.speed_max, motor.speed_max, S(100);
  auto a = this->y_;
  auto b = this->y_;
  ASSERT_EQ(RK4<Vehicle>::step(this->vehicle_, this->y_, wild, S(0), S(0.002), a), Status::kOk);
  ASSERT_EQ(RK4<Vehicle>::step(this->vehicle_, this->y_, clamped, S(0), S(0.002), b), Status::kOk);
  EXPECT_TRUE(same_bytes(a.g, b.g) && same_bytes(a.x, b.x));
}

// saturate() with NaN, +inf or -inf on any one rotor of `base`: kNotFinite, `out` untouched.
template <typename Vehicle>
void expect_non_finite_rejected(const Vehicle& q, const typename Vehicle::Input& base,
                                typename Vehicle::Input& out) {
  using S = typename Vehicle::Scalar;
  const Snapshot<typename Vehicle::Input> before(out);
  for (int i = 0; i < 4; ++i) {
    for (const S bad : {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity(),
                        -std::numeric_limits<S>::infinity()}) {
      typename Vehicle::Input v = base;
      v(i) = bad;
      EXPECT_EQ(q.saturate(v, out), Status::kNotFinite);
      EXPECT_TRUE(before.same(out));
    }
  }
}

// saturate() on a motor-driven vehicle with speed limits [300, speed_max] rad/s.
TYPED_TEST(QuadrotorBadInput, SaturateRotorSpeedReportsClippingAndLeavesOutOnNaN) {
  using S = TypeParam;
  using Vehicle = typename TestFixture::Quad;
  using In = typename TestFixture::Input;
  auto p = this->params_;
  p.actuator.speed_min = S(300);
  Vehicle q;
  ASSERT_EQ(Vehicle::make(p, q), Status::kOk);
  const S lo = p.actuator.speed_min;
  const S hi = p.actuator.speed_max;
  In out = In::Constant(S(-7));
  // In range (the limits themselves included): kOk, out = u bit for bit.
  In u;
  u << S(400), S(1000), lo, hi;
  EXPECT_EQ(q.saturate(u, out), Status::kOk);
  EXPECT_TRUE(same_bytes(out, u));
  // Above the maximum (one rotor): kSaturated, that rotor at speed_max, the others unchanged.
  In above = u;
  above(1) = hi * S(1.5);
  EXPECT_EQ(q.saturate(above, out), Status::kSaturated);
  In expected = u;
  expected(1) = hi;
  EXPECT_TRUE(same_bytes(out, expected));
  // Below the minimum (one rotor, and a negative command): kSaturated, at speed_min.
  In below = u;
  below(0) = S(299);
  EXPECT_EQ(q.saturate(below, out), Status::kSaturated);
  expected = u;
  expected(0) = lo;
  EXPECT_TRUE(same_bytes(out, expected));
  below(2) = S(-1e30);
  EXPECT_EQ(q.saturate(below, out), Status::kSaturated);
  EXPECT_TRUE(same_bytes(out, expected));
  // Non-finite (NaN, +inf, -inf, on any rotor): kNotFinite, out untouched.
  expect_non_finite_rejected(q, above, out);
}

// saturate() on a thrust-level vehicle (Lee 2010) with thrust limits [0.5, 20] N.
TYPED_TEST(QuadrotorBadInput, SaturateRotorThrustReportsClippingAndLeavesOutOnNaN) {
  using S = TypeParam;
  using Vehicle = ThrustQuadrotor<S>;
  using In = typename Vehicle::Input;
  auto p = lee2010<S>();
  p.actuator.min = S(0.5);
  p.actuator.max = S(20);
  Vehicle q;
  ASSERT_EQ(Vehicle::make(p, q), Status::kOk);
  In out = In::Constant(S(-7));
  In u;
  u << S(0.5), S(10), S(11), S(20);
  EXPECT_EQ(q.saturate(u, out), Status::kOk);
  EXPECT_TRUE(same_bytes(out, u));
  In wild;
  wild << S(-3), S(10), S(21), S(1e30);
  In expected;
  expected << S(0.5), S(10), S(20), S(20);
  EXPECT_EQ(q.saturate(wild, out), Status::kSaturated);
  EXPECT_TRUE(same_bytes(out, expected));
  In below = u;
  below(1) = S(0.25);
  EXPECT_EQ(q.saturate(below, out), Status::kSaturated);
  expected = u;
  expected(1) = S(0.5);
  EXPECT_TRUE(same_bytes(out, expected));
  expect_non_finite_rejected(q, u, out);
  // The preset's infinite limits clip nothing.
  Vehicle ideal;
  ASSERT_EQ(Vehicle::make(lee2010<S>(), ideal), Status::kOk);
  EXPECT_EQ(ideal.saturate(wild, out), Status::kOk);
  EXPECT_TRUE(same_bytes(out, wild));
}

// What saturate() gives is what the dynamics apply: the derivative (and the IMU) with the raw
// command equals the one with the saturated command, and differs from an in-range command's.
TYPED_TEST(QuadrotorBadInput, SaturatedCommandIsWhatTheDynamicsApply) {
  using S = TypeParam;
  using In = typename TestFixture::Input;
  // Motors: hover state, commands beyond both limits.
  {
    const auto& q = this->vehicle_;
    const auto& y = this->y_;
    In raw;
    raw << S(-500), this->params_.actuator.speed_max * S(3), S(1e30), this->u_(3);
    In sat;
    ASSERT_EQ(q.saturate(raw, sat), Status::kSaturated);
    EXPECT_FALSE(same_bytes(sat, raw));
    const auto k_raw = q.derivative(y, raw, S(0.1));
    const auto k_sat = q.derivative(y, sat, S(0.1));
    const auto k_trim = q.derivative(y, this->u_, S(0.1));
    EXPECT_TRUE(same_bytes(k_raw, k_sat));
    EXPECT_FALSE(same_bytes(k_raw, k_trim));
    EXPECT_GT((k_raw - k_trim).norm(), S(1));  // the motor rates differ by far more than noise
    In trim_out;
    EXPECT_EQ(q.saturate(this->u_, trim_out), Status::kOk);
    EXPECT_TRUE(same_bytes(trim_out, this->u_));
  }
  // Thrusts: hover state of a Lee 2010 vehicle with limits [0.5, 20] N.
  {
    using Vehicle = ThrustQuadrotor<S>;
    auto p = lee2010<S>();
    p.actuator.min = S(0.5);
    p.actuator.max = S(20);
    Vehicle q;
    ASSERT_EQ(Vehicle::make(p, q), Status::kOk);
    typename Vehicle::State y;
    In trim;
    ASSERT_EQ(q.hover_trim(typename TestFixture::Vec3(S(1), S(2), S(-3)), S(0.2), y, trim),
              Status::kOk);
    In raw;
    raw << S(-4), trim(1), S(35), S(1e20);
    In sat;
    ASSERT_EQ(q.saturate(raw, sat), Status::kSaturated);
    EXPECT_FALSE(same_bytes(sat, raw));
    const auto k_raw = q.derivative(y, raw, S(0));
    const auto k_sat = q.derivative(y, sat, S(0));
    const auto k_trim = q.derivative(y, trim, S(0));
    EXPECT_TRUE(same_bytes(k_raw, k_sat));
    EXPECT_FALSE(same_bytes(k_raw, k_trim));
    EXPECT_GT((k_raw - k_trim).norm(), S(1));
    const auto imu_raw = q.imu(y, raw, S(0));
    const auto imu_sat = q.imu(y, sat, S(0));
    EXPECT_TRUE(same_bytes(imu_raw.specific_force, imu_sat.specific_force));
    EXPECT_TRUE(same_bytes(q.rotor_thrusts(y, raw), sat));
  }
}

TYPED_TEST(QuadrotorBadInput, MixerReportsSaturationAndKeepsTheOutputUsable) {
  using S = TypeParam;
  Mixer<S, 4> mixer;
  ASSERT_EQ(make_mixer(this->params_, mixer), Status::kOk);
  using Out = typename Mixer<S, 4>::Output;
  const typename TestFixture::Vec3 zero = TestFixture::Vec3::Zero();
  const S hover = this->params_.mass * this->params_.gravity;
  Out out;
  EXPECT_EQ(mixer.mix(hover, zero, out), Status::kOk);
  // Thrust beyond 4 k_f W_max^2: clipped, reported, rotors at their bounds.
  EXPECT_EQ(mixer.mix(S(100) * hover, zero, out), Status::kSaturated);
  EXPECT_TRUE(out.thrust_clipped);
  EXPECT_TRUE(out.thrusts.allFinite() && out.speeds.allFinite());
  EXPECT_LE(out.speeds.maxCoeff(), this->params_.actuator.speed_max * (S(1) + S(16) * std::numeric_limits<S>::epsilon()));
  // A roll moment the rotors cannot give at hover thrust: scaled down, reported.
  EXPECT_EQ(mixer.mix(hover, typename TestFixture::Vec3(S(10), S(0), S(0)), out), Status::kSaturated);
  EXPECT_LT(out.roll_pitch_scale, S(1));
  EXPECT_TRUE(out.thrusts.allFinite());
  // Non-finite request: rejected, output untouched.
  const Snapshot<Out> before(out);
  EXPECT_EQ(mixer.mix(TestFixture::kNaN, zero, out), Status::kNotFinite);
  EXPECT_EQ(mixer.mix(hover, typename TestFixture::Vec3(S(0), TestFixture::kInf, S(0)), out),
            Status::kNotFinite);
  EXPECT_TRUE(before.same(out));
  // Bad bounds at build time.
  Mixer<S, 4> other;
  typename Mixer<S, 4>::Vector lo = Mixer<S, 4>::Vector::Zero(), hi = Mixer<S, 4>::Vector::Ones();
  hi(2) = S(0);
  EXPECT_EQ((Mixer<S, 4>::make(this->params_.rotors, lo, hi, other)), Status::kInvalidArgument);
  hi(2) = TestFixture::kNaN;
  EXPECT_EQ((Mixer<S, 4>::make(this->params_.rotors, lo, hi, other)), Status::kNotFinite);
}

// Fuzzer finding (tests/fuzz/corpus/regress_mixer_overflow): with bounds near the largest finite
// value, a finite request overflowed to a non-finite allocation reported as kOk/kSaturated.
TYPED_TEST(QuadrotorBadInput, MixerOverflowFromFiniteRequestIsDiverged) {
  using S = TypeParam;
  using M4 = Mixer<S, 4>;
  const S big = std::numeric_limits<S>::max() / S(4);
  M4 wide;
  ASSERT_EQ(M4::make(this->params_.rotors, M4::Vector::Constant(-big), M4::Vector::Constant(big),
                     wide),
            Status::kOk);
  typename M4::Output out;
  ASSERT_EQ(wide.mix(S(10), typename TestFixture::Vec3(S(0.1), S(0), S(0)), out), Status::kOk);
  const Snapshot<typename M4::Output> before(out);
  const typename TestFixture::Vec3 M(big, -big, big);
  EXPECT_EQ(wide.mix(big, M, out), Status::kDiverged);
  EXPECT_TRUE(before.same(out));
}

TYPED_TEST(QuadrotorBadInput, HoverTrimRejectsBadRequestOutputsUntouched) {
  using S = TypeParam;
  using V3 = typename TestFixture::Vec3;
  auto y = this->y_;
  auto u = this->u_;
  EXPECT_EQ(this->vehicle_.hover_trim(V3(TestFixture::kNaN, S(0), S(0)), S(0), y, u),
            Status::kNotFinite);
  EXPECT_EQ(this->vehicle_.hover_trim(V3::Zero(), TestFixture::kInf, y, u), Status::kNotFinite);
  // Motors too weak to hover: no solution.
  auto p = this->params_;
  p.actuator.speed_max = S(100);
  typename TestFixture::Quad weak;
  ASSERT_EQ(TestFixture::Quad::make(p, weak), Status::kOk);
  EXPECT_EQ(weak.hover_trim(V3::Zero(), S(0), y, u), Status::kNoSolution);
  EXPECT_TRUE(same_bytes(y.g, this->y_.g) && same_bytes(y.x, this->y_.x) && same_bytes(u, this->u_));
}

TYPED_TEST(QuadrotorBadInput, ControllerRejectsBadGainsModelAndState) {
  using S = TypeParam;
  using V3 = typename TestFixture::Vec3;
  const auto params = controller_params(this->params_);
  const auto gains = lee2010_gains(this->params_.mass);
  const TrajectoryPoint<S> ref = hold<S>(V3(S(0), S(0), S(-2)));
  GeometricControlOutput<S> out;
  ASSERT_EQ(geometric_control(this->y_, ref, gains, params, out), Status::kOk);
  const Snapshot<GeometricControlOutput<S>> before(out);
  auto bad_gains = gains;
  bad_gains.k_R(1) = S(0);
  EXPECT_EQ(geometric_control(this->y_, ref, bad_gains, params, out), Status::kInvalidArgument);
  bad_gains = gains;
  bad_gains.k_x(0) = TestFixture::kNaN;
  EXPECT_EQ(geometric_control(this->y_, ref, bad_gains, params, out), Status::kNotFinite);
  auto bad_params = params;
  bad_params.mass = S(-1);
  EXPECT_EQ(geometric_control(this->y_, ref, gains, bad_params, out), Status::kInvalidArgument);
  auto y = this->y_;
  y.x(1) = TestFixture::kNaN;
  EXPECT_EQ(geometric_control(y, ref, gains, params, out), Status::kNotFinite);
  auto bad_ref = ref;
  bad_ref.acceleration(0) = TestFixture::kInf;
  EXPECT_EQ(geometric_control(this->y_, bad_ref, gains, params, out), Status::kNotFinite);
  // Free fall commanded at the reference: A = 0, no thrust direction.
  auto fall = hold<S>(this->y_.g.p);
  fall.acceleration = V3(S(0), S(0), params.gravity);
  auto at_rest = this->y_;
  at_rest.x.template head<6>().setZero();
  EXPECT_EQ(geometric_control(at_rest, fall, gains, params, out), Status::kNearSingular);
  EXPECT_TRUE(before.same(out));
}

// Fuzzer finding (tests/fuzz/corpus/regress_controller_overflow): finite but extreme inputs
// overflowed inside the desired-attitude derivatives and came out as a non-finite command with
// kOk. Now kDiverged, output untouched.
TYPED_TEST(QuadrotorBadInput, ControllerOverflowFromFiniteInputsIsDiverged) {
  using S = TypeParam;
  using V3 = typename TestFixture::Vec3;
  const auto params = controller_params(this->params_);
  const auto gains = lee2010_gains(this->params_.mass);
  GeometricControlOutput<S> out;
  ASSERT_EQ(geometric_control(this->y_, hold<S>(V3(S(0), S(0), S(-2))), gains, params, out),
            Status::kOk);
  const Snapshot<GeometricControlOutput<S>> before(out);
  // A position error of sqrt(max): finite, but |A|^2 overflows.
  const S big = std::sqrt(std::numeric_limits<S>::max());
  TrajectoryPoint<S> far = hold<S>(V3(big, -big, big));
  far.jerk = V3(big, big, -big);
  EXPECT_EQ(geometric_control(this->y_, far, gains, params, out), Status::kDiverged);
  EXPECT_TRUE(before.same(out));
}

}  // namespace
}  // namespace test
}  // namespace liedyn
