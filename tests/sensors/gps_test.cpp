// tests/sensors/gps_test.cpp: sensors/gps.hpp. Latency through the delay line, noise levels,
// the fix-loss chain's outage fraction and duration, the correlated (Gauss-Markov) position
// error's variance and autocorrelation, its constant-offset and off cases, forced outages,
// determinism, bad input.
#include "liedyn/sensors/gps.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace liedyn {
namespace gps_test {
namespace {

template <typename Scalar>
class GpsTypedTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(GpsTypedTest, Scalars, );

// 10 Hz, latency 0.25 s, plant at 1 kHz (t = n h): the reading of t_k appears at the first
// plant step >= t_k + 0.25 s, with its time of validity t_k and the truth of t_k.
TYPED_TEST(GpsTypedTest, LatencyDelaysEachReading) {
  using S = TypeParam;
  using V = Eigen::Matrix<S, 3, 1>;
  GpsParams<S> p;
  p.latency = S(0.25);
  Gps<S> gps;
  ASSERT_EQ(Gps<S>::make(p, 1, 0, gps), Status::kOk);
  int got = 0;
  for (int step = 0; step <= 2000; ++step) {
    const S t = S(step) * S(0.001);
    if (gps.due(t)) {
      ASSERT_EQ(gps.measure(V(t, S(2) * t, S(-1)), V(S(1), S(2), S(0))), Status::kOk);
    }
    GpsReading<S> r;
    while (gps.pop(t, r)) {
      EXPECT_TRUE(r.fix);
      EXPECT_NEAR(t - r.t, S(0.25), S(1e-3) * S(0.5));
      EXPECT_NEAR(r.position.x(), r.t, S(1e-5));
      EXPECT_EQ(r.velocity, V(S(1), S(2), S(0)));
      ++got;
    }
  }
  EXPECT_EQ(got, 18);  // t_k = 0 ... 1.7 s have appeared by t = 2 s
  EXPECT_EQ(gps.pending(), 3);  // 1.8, 1.9, 2.0 s still in flight
  p.latency = S(2);  // 21 readings in flight > 16
  EXPECT_EQ(Gps<S>::make(p, 1, 0, gps), Status::kInvalidArgument);
  Gps<S, 32> longer;
  EXPECT_EQ((Gps<S, 32>::make(p, 1, 0, longer)), Status::kOk);
}

TEST(GpsStatsTest, NoiseLevelsAndOutageChain) {
  GpsParams<double> p;
  p.horizontal_std = 1.5;
  p.vertical_std = 3.0;
  p.horizontal_velocity_std = 0.1;
  p.vertical_velocity_std = 0.2;
  p.mean_time_to_loss = 10.0;
  p.mean_outage = 2.0;
  Gps<double, 4> gps;
  ASSERT_EQ((Gps<double, 4>::make(p, 77, 5, gps)), Status::kOk);
  const int n = 200000;
  double sh = 0;
  double sv = 0;
  double svh = 0;
  int fixed = 0;
  int outages = 0;
  int lost = 0;
  bool previous = true;
  for (int k = 0; k < n; ++k) {
    const double t = 0.1 * k;
    ASSERT_TRUE(gps.due(t));
    ASSERT_EQ(gps.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), Status::kOk);
    GpsReading<double> r;
    ASSERT_TRUE(gps.pop(t, r));
    if (r.fix) {
      ++fixed;
      sh += 0.5 * (r.position.x() * r.position.x() + r.position.y() * r.position.y());
      sv += r.position.z() * r.position.z();
      svh += 0.5 * r.velocity.head<2>().squaredNorm();
    } else {
      ++lost;
      if (previous) ++outages;
    }
    previous = r.fix;
  }
  EXPECT_NEAR(std::sqrt(sh / fixed) / 1.5, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sv / fixed) / 3.0, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(svh / fixed) / 0.1, 1.0, 0.02);
  // Stationary fraction without fix 2 / (10 + 2); mean outage 2 s (20 samples). About 1700
  // outages: standard errors about 3 % (fraction) and 2.5 % (duration).
  const double fraction = static_cast<double>(lost) / n;
  const double duration = 0.1 * lost / outages;
  std::printf("GPS: no-fix fraction %.4f (expected %.4f), mean outage %.3f s (expected 2)\n",
              fraction, 2.0 / 12.0, duration);
  EXPECT_NEAR(fraction / (2.0 / 12.0), 1.0, 0.12);
  EXPECT_NEAR(duration / 2.0, 1.0, 0.10);
}

// The correlated error over 1e6 samples at 10 Hz (c_h = 2 m, c_v = 3 m, tau = 10 s: 1e4
// correlation times), no white noise: the variance of each axis within 5 % of c^2 (standard
// error about 1.4 %), the lag-1 autocorrelation within 0.002 of phi = exp(-0.01) (standard
// error 1.4e-4), the lag-100 one (one correlation time) within 0.04 of 1/e.
TEST(GpsStatsTest, CorrelatedErrorIsFirstOrderGaussMarkov) {
  GpsParams<double> p;
  p.correlated_horizontal_std = 2.0;
  p.correlated_vertical_std = 3.0;
  p.correlation_time = 10.0;
  Gps<double, 4> gps;
  ASSERT_EQ((Gps<double, 4>::make(p, 21, 3, gps)), Status::kOk);
  constexpr int n = 1000000;
  constexpr int lag = 100;
  std::vector<double> north(n);
  std::vector<double> down(n);
  for (int k = 0; k < n; ++k) {
    const double t = 0.1 * k;
    ASSERT_EQ(gps.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), Status::kOk);
    GpsReading<double> r;
    ASSERT_TRUE(gps.pop(t, r));
    north[static_cast<std::size_t>(k)] = r.position.x();
    down[static_cast<std::size_t>(k)] = r.position.z();
  }
  const auto moments = [](const std::vector<double>& x, int k, double& variance) {
    double mean = 0;
    for (const double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    double c0 = 0;
    double ck = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      c0 += (x[i] - mean) * (x[i] - mean);
      if (i + static_cast<std::size_t>(k) < x.size()) {
        ck += (x[i] - mean) * (x[i + static_cast<std::size_t>(k)] - mean);
      }
    }
    variance = c0 / static_cast<double>(x.size());
    return ck / c0;
  };
  double var_n = 0;
  double var_d = 0;
  const double rho1 = moments(north, 1, var_n);
  const double rho_tau = moments(north, lag, var_n);
  const double rho1_d = moments(down, 1, var_d);
  std::printf("GPS correlated error: std %.4f / %.4f m (expected 2 / 3), rho(1) %.5f (%.5f), "
              "rho(tau) %.4f (%.4f)\n",
              std::sqrt(var_n), std::sqrt(var_d), rho1, std::exp(-0.01), rho_tau,
              std::exp(-1.0));
  EXPECT_NEAR(var_n / 4.0, 1.0, 0.05);
  EXPECT_NEAR(var_d / 9.0, 1.0, 0.05);
  EXPECT_NEAR(rho1, std::exp(-0.01), 0.002);
  EXPECT_NEAR(rho1_d, std::exp(-0.01), 0.002);
  EXPECT_NEAR(rho_tau, std::exp(-1.0), 0.04);
}

// tau = +infinity: a constant offset, the same in every reading (and between seeds about
// c in size); c = 0: no error, and the white noise's stream is the same as without the option.
TYPED_TEST(GpsTypedTest, CorrelatedErrorConstantOffsetAndOff) {
  using S = TypeParam;
  using V = Eigen::Matrix<S, 3, 1>;
  GpsParams<S> p;
  p.correlated_horizontal_std = S(1.5);
  p.correlated_vertical_std = S(2.5);
  p.correlation_time = std::numeric_limits<S>::infinity();
  Gps<S> gps;
  ASSERT_EQ(Gps<S>::make(p, 4, 0, gps), Status::kOk);
  const V offset = gps.correlated_error();
  EXPECT_GT(offset.norm(), S(0));
  const V truth(S(10), S(-20), S(-5));
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(gps.measure(truth, V::Zero()), Status::kOk);
    GpsReading<S> r;
    ASSERT_TRUE(gps.pop(S(0.1) * S(k), r));
    EXPECT_EQ(r.position, V(truth + offset)) << k;
  }
  EXPECT_EQ(gps.correlated_error(), offset);
  // Off: white noise only, bit for bit the readings of a receiver built without the fields.
  GpsParams<S> white;
  white.horizontal_std = S(0.7);
  GpsParams<S> off = white;
  off.correlation_time = S(5);  // no effect while both standard deviations are 0
  Gps<S> a;
  Gps<S> b;
  ASSERT_EQ(Gps<S>::make(white, 9, 2, a), Status::kOk);
  ASSERT_EQ(Gps<S>::make(off, 9, 2, b), Status::kOk);
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(a.measure(truth, V::Zero()), Status::kOk);
    ASSERT_EQ(b.measure(truth, V::Zero()), Status::kOk);
    GpsReading<S> ra;
    GpsReading<S> rb;
    ASSERT_TRUE(a.pop(S(0.1) * S(k), ra));
    ASSERT_TRUE(b.pop(S(0.1) * S(k), rb));
    EXPECT_EQ(std::memcmp(ra.position.data(), rb.position.data(), sizeof(S) * 3), 0) << k;
  }
  EXPECT_EQ(b.correlated_error(), V::Zero());
}

TYPED_TEST(GpsTypedTest, ForcedOutageHoldsLastFixAndStreamsStayAligned) {
  using S = TypeParam;
  using V = Eigen::Matrix<S, 3, 1>;
  GpsParams<S> p;
  p.horizontal_std = S(1);
  Gps<S> a;
  Gps<S> b;
  ASSERT_EQ(Gps<S>::make(p, 4, 1, a), Status::kOk);
  ASSERT_EQ(Gps<S>::make(p, 4, 1, b), Status::kOk);
  GpsReading<S> ra;
  GpsReading<S> rb;
  ASSERT_EQ(a.measure(V(S(1), S(2), S(3)), V::Zero()), Status::kOk);
  ASSERT_EQ(b.measure(V(S(1), S(2), S(3)), V::Zero()), Status::kOk);
  ASSERT_TRUE(a.pop(S(0), ra));
  ASSERT_TRUE(b.pop(S(0), rb));
  const V held = ra.position;
  a.force_outage(true);
  ASSERT_EQ(a.measure(V(S(9), S(9), S(9)), V::Zero()), Status::kOk);
  ASSERT_EQ(b.measure(V(S(9), S(9), S(9)), V::Zero()), Status::kOk);
  ASSERT_TRUE(a.pop(S(0.1), ra));
  ASSERT_TRUE(b.pop(S(0.1), rb));
  EXPECT_FALSE(ra.fix);
  EXPECT_EQ(ra.position, held);
  EXPECT_TRUE(rb.fix);
  a.force_outage(false);
  ASSERT_EQ(a.measure(V::Zero(), V::Zero()), Status::kOk);
  ASSERT_EQ(b.measure(V::Zero(), V::Zero()), Status::kOk);
  ASSERT_TRUE(a.pop(S(0.2), ra));
  ASSERT_TRUE(b.pop(S(0.2), rb));
  EXPECT_EQ(std::memcmp(ra.position.data(), rb.position.data(), 3 * sizeof(S)), 0);
}

TYPED_TEST(GpsTypedTest, BadInputRejectedNothingChanges) {
  using S = TypeParam;
  using V = Eigen::Matrix<S, 3, 1>;
  Gps<S> gps;
  GpsParams<S> p;
  p.horizontal_std = S(-1);
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kInvalidArgument);
  p = GpsParams<S>();
  p.rate_hz = S(0);
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kInvalidArgument);
  p = GpsParams<S>();
  p.latency = S(-0.1);
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kInvalidArgument);
  p = GpsParams<S>();
  p.mean_outage = S(0.01);  // shorter than a 0.1 s sample
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kInvalidArgument);
  p = GpsParams<S>();
  p.vertical_std = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kNotFinite);
  p = GpsParams<S>();
  p.correlated_horizontal_std = S(-1);
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kInvalidArgument);
  p = GpsParams<S>();
  p.correlation_time = S(0);
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kInvalidArgument);
  p = GpsParams<S>();
  p.correlated_vertical_std = std::numeric_limits<S>::infinity();
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kNotFinite);
  p = GpsParams<S>();
  p.correlation_time = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(Gps<S>::make(p, 0, 0, gps), Status::kNotFinite);
  EXPECT_EQ(gps.params().rate_hz, S(10));
  EXPECT_EQ(gps.measure(V(std::numeric_limits<S>::quiet_NaN(), S(0), S(0)), V::Zero()),
            Status::kNotFinite);
  EXPECT_EQ(gps.pending(), 0);
  GpsReading<S> r;
  r.t = S(-5);
  EXPECT_FALSE(gps.pop(S(100), r));
  EXPECT_EQ(r.t, S(-5));
}

}  // namespace
}  // namespace gps_test
}  // namespace liedyn
