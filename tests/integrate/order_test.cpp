// tests/integrate/order_test.cpp: empirical order of every integrator
// (docs/integrators.md#empirical-order) on (a) the free asymmetric body, (b) the heavy top,
// (c) the SE(3) body with gravity, against the independent quaternion reference of
// tests/support/integrators_problems.hpp:
//   slope of log2(error) over dt = 0.1, 0.05, 0.025, 0.0125 (T = 10) on the finest pair is the
//   method's order within 0.2 (configuration and velocity), and the error at 0.0125 is within 5%
//   of the table of docs/integrators.md#empirical-order (same methods, independent
//   implementation).
// Negative controls: the same engine with every product reversed drops to order ~2 on (b) and
// (c). Float (docs/differences.md#float-order-tests): slopes only for Lie-Euler and CG3 at
// dt 0.4 -> 0.05; for every method one float step agrees with the double step from the same
// (float) state within 64 eps_f.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <gtest/gtest.h>

#include "liedyn/liedyn.hpp"

#include "support/integrators_problems.hpp"

namespace liedyn {
namespace {

using test::Convergence;
using test::Problem;
using test::Reference;

constexpr double kSlopeTol = 0.2;   // the bound on the finest-pair slope
constexpr double kTableTol = 0.05;  // relative agreement with docs/integrators.md#empirical-order

// The tables with every product reversed (the pitfall of
// docs/integrators.md#product-order-for-body-frame-kinematics), run by the engine.
struct ReversedCG3 {
  static constexpr int kOrder = 2;
  static constexpr auto kTable = test::reversed_products(CG3Tableau::kTable);
};
struct ReversedCG4 {
  static constexpr int kOrder = 2;
  static constexpr auto kTable = test::reversed_products(CG4Tableau::kTable);
};
struct ReversedCF4 {
  static constexpr int kOrder = 2;
  static constexpr auto kTable = test::reversed_products(CF4Tableau::kTable);
};
template <typename System>
using CG3Reversed = ExponentialProduct<ReversedCG3, System>;
template <typename System>
using CG4Reversed = ExponentialProduct<ReversedCG4, System>;
template <typename System>
using CF4Reversed = ExponentialProduct<ReversedCF4, System>;

class OrderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    refs_[0] = test::reference_solution(Problem::kFreeBody);
    refs_[1] = test::reference_solution(Problem::kHeavyTop);
    refs_[2] = test::reference_solution(Problem::kSe3Body);
  }
  static const Reference& ref(Problem p) { return refs_[static_cast<int>(p)]; }

  // Runs Method on problem p in double at dt0 = 0.1 and checks slopes and the table value.
  template <template <typename> class Method>
  static Convergence run(Problem p, const char* name) {
    Convergence c{};
    if (p == Problem::kFreeBody) {
      c = test::convergence<Method>(test::make_free_body<double>(), test::free_body_start<double>(),
                                    Eigen::Vector3d::Zero().eval(), ref(p), 0.1);
    } else if (p == Problem::kHeavyTop) {
      c = test::convergence<Method>(test::make_heavy_top<double>(), test::heavy_top_start<double>(),
                                    NoInput{}, ref(p), 0.1);
    } else {
      c = test::convergence<Method>(test::make_se3_body<double>(), test::se3_body_start<double>(),
                                    test::se3_body_wrench<double>(), ref(p), 0.1);
    }
    std::printf(
        "%-14s (%c) e(0.1..0.0125) = %.2e %.2e %.2e %.2e  slopes cfg %.2f %.2f %.2f  vel %.2f"
        " (e_vel(0.0125) %.2e)\n",
        name, "abc"[static_cast<int>(p)], c.config[0], c.config[1], c.config[2], c.config[3],
        c.config_slope(0), c.config_slope(1), c.config_slope(2), c.finest_velocity_slope(),
        c.velocity[3]);
    return c;
  }
  template <template <typename> class Method>
  static void expect_order(Problem p, const char* name, double order, double table_error) {
    SCOPED_TRACE(name);
    const Convergence c = run<Method>(p, name);
    EXPECT_NEAR(c.finest_config_slope(), order, kSlopeTol);
    EXPECT_NEAR(c.finest_velocity_slope(), order, kSlopeTol);
    EXPECT_NEAR(c.config[3] / table_error, 1.0, kTableTol) << "e(0.0125) = " << c.config[3];
  }

  static Reference refs_[3];
};
Reference OrderTest::refs_[3];

TEST_F(OrderTest, ReferenceIsConverged) {
  // 2^15 against 2^16 RK4 steps (long double): the difference bounds the finer run's error by
  // about 1/15 of it; it must sit far below the smallest error measured here (~4e-10).
  const Problem problems[3] = {Problem::kFreeBody, Problem::kHeavyTop, Problem::kSe3Body};
  for (const Problem p : problems) {
    const Reference coarse = test::reference_solution(p, std::int64_t(1) << 15);
    const Reference& fine = ref(p);
    const double d_cfg =
        SO3<double>::log(fine.R.transpose() * coarse.R).norm() + (fine.p - coarse.p).norm();
    const double d_vel = (fine.x - coarse.x).norm();
    std::printf("reference (%c): |2^15 - 2^16 steps| config %.1e velocity %.1e\n",
                "abc"[static_cast<int>(p)], d_cfg, d_vel);
    EXPECT_LT(d_cfg, 1e-11);
    EXPECT_LT(d_vel, 1e-11);
  }
}

// Errors at dt = 0.0125 from docs/integrators.md#empirical-order.
TEST_F(OrderTest, FreeBody) {
  expect_order<LieEuler>(Problem::kFreeBody, "LieEuler", 1, 4.34e-02);
  expect_order<CG3>(Problem::kFreeBody, "CG3", 3, 1.55e-07);
  expect_order<CG4>(Problem::kFreeBody, "CG4", 4, 3.57e-10);
  expect_order<CF4>(Problem::kFreeBody, "CF4", 4, 3.63e-10);
  expect_order<RKMK4>(Problem::kFreeBody, "RKMK4", 4, 3.75e-10);
  expect_order<test::RK4Unprojected>(Problem::kFreeBody, "RK4", 4, 2.92e-09);
  expect_order<RK4Projected>(Problem::kFreeBody, "RK4Projected", 4, 2.92e-09);
}

TEST_F(OrderTest, HeavyTop) {
  expect_order<LieEuler>(Problem::kHeavyTop, "LieEuler", 1, 7.94e-02);
  expect_order<CG3>(Problem::kHeavyTop, "CG3", 3, 2.12e-06);
  expect_order<CG4>(Problem::kHeavyTop, "CG4", 4, 2.40e-09);
  expect_order<CF4>(Problem::kHeavyTop, "CF4", 4, 2.41e-09);
  expect_order<RKMK4>(Problem::kHeavyTop, "RKMK4", 4, 1.78e-09);
  expect_order<test::RK4Unprojected>(Problem::kHeavyTop, "RK4", 4, 5.05e-09);
  expect_order<RK4Projected>(Problem::kHeavyTop, "RK4Projected", 4, 4.36e-09);
}

TEST_F(OrderTest, Se3Body) {
  expect_order<LieEuler>(Problem::kSe3Body, "LieEuler", 1, 2.01e+00);
  expect_order<CG3>(Problem::kSe3Body, "CG3", 3, 4.99e-06);
  expect_order<CG4>(Problem::kSe3Body, "CG4", 4, 8.91e-09);
  expect_order<CF4>(Problem::kSe3Body, "CF4", 4, 7.77e-09);
  expect_order<RKMK4>(Problem::kSe3Body, "RKMK4", 4, 8.35e-09);
  expect_order<test::RK4Unprojected>(Problem::kSe3Body, "RK4", 4, 1.58e-08);
  expect_order<RK4Projected>(Problem::kSe3Body, "RK4Projected", 4, 1.56e-08);
}

TEST_F(OrderTest, RK4RefusesItsOwnDriftAtCoarseSteps) {
  // plain RK4 (entry check at kOnGroup) on the heavy top: refused within 100 steps of 0.1,
  // accepted over T = 10 at 0.05 and with the same result as the loosened engine
  const auto top = test::make_heavy_top<double>();
  using TopD = test::HeavyTop<double>;
  for (const double dt : {0.1, 0.05}) {
    TopD::State y = test::heavy_top_start<double>(), z = y;
    Status refused = Status::kOk;
    for (int i = 0; i < int(std::lround(10.0 / dt)) && ok(refused); ++i) {
      refused = RK4<TopD>::step(top, y, NoInput{}, i * dt, dt, y);
      EXPECT_EQ(test::RK4Unprojected<TopD>::step(top, z, NoInput{}, i * dt, dt, z), Status::kOk);
      if (ok(refused)) {
        EXPECT_LE(test::relative_difference(y.g, z.g), 0.0);
      }
    }
    EXPECT_EQ(refused, dt > 0.075 ? Status::kNotOnManifold : Status::kOk) << dt;
  }
}

// The figures of "RK4's drift and the entry check" in docs/integrators.md: at
// h = 0.1 on the heavy top, max |R^T R - I| is 8.1e-7 after 3 unprojected steps and 1.05e-6
// after 4, beyond kOnGroup (9.5e-7), so RK4's 5th step is the one refused.
TEST_F(OrderTest, RK4DriftAtTenthOfASecondIsRefusedAtTheFifthStep) {
  const auto top = test::make_heavy_top<double>();
  using TopD = test::HeavyTop<double>;
  const double dt = 0.1;
  TopD::State y = test::heavy_top_start<double>(), z = y;
  double drift[5] = {};
  int refused_at = -1;
  for (int i = 0; i < 5; ++i) {
    const Status st = RK4<TopD>::step(top, y, NoInput{}, i * dt, dt, y);
    ASSERT_EQ(test::RK4Unprojected<TopD>::step(top, z, NoInput{}, i * dt, dt, z), Status::kOk);
    drift[i] = (z.g.transpose() * z.g - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (!ok(st) && refused_at < 0) refused_at = i + 1;
  }
  std::printf("[ drift ] RK4 h = 0.1 heavy top: max |R^T R - I| after 3 steps %.3g, after 4 "
              "%.3g; refused at step %d\n", drift[2], drift[3], refused_at);
  EXPECT_NEAR(drift[2], 8.1e-7, 0.05e-7);
  EXPECT_NEAR(drift[3], 1.05e-6, 0.005e-6);
  EXPECT_LT(drift[2], Tolerance<double>::kOnGroup);
  EXPECT_GT(drift[3], Tolerance<double>::kOnGroup);
  EXPECT_EQ(refused_at, 5);
}

// negative control (docs/integrators.md#product-order-for-body-frame-kinematics)
TEST_F(OrderTest, ReversedProductsDropToOrderTwo) {
  for (const Problem p : {Problem::kHeavyTop, Problem::kSe3Body}) {
    EXPECT_NEAR(run<CG3Reversed>(p, "CG3 reversed").finest_config_slope(), 2.0, kSlopeTol);
    EXPECT_NEAR(run<CG4Reversed>(p, "CG4 reversed").finest_config_slope(), 2.0, kSlopeTol);
    EXPECT_NEAR(run<CF4Reversed>(p, "CF4 reversed").finest_config_slope(), 2.0, kSlopeTol);
  }
}

// ---- float (docs/differences.md#float-order-tests) ---------------------------------------------

template <template <typename> class Method, typename System, typename U>
Convergence float_convergence(const System& system,
                              const typename System::Space::State& y0,
                              const U& u,
                              const Reference& ref) {
  return test::convergence<Method>(system, y0, u, ref, 0.4);  // dt = 0.4, 0.2, 0.1, 0.05
}

TEST_F(OrderTest, FloatSlopesOfLieEulerAndCg3) {
  // Lie-Euler on (a) and (c) (on (b) it is pre-asymptotic at these steps even in double: 1.28),
  // CG3 on (a) and (b) (on (c) float rounding of the 10 m-scale position swamps it at 0.05).
  // CG3 on (a) is measured on the pair 0.2 -> 0.1: at 0.05 its error (9.90e-6 in double) is only
  // five times the float rounding accumulated over the run (about 2e-6), so that pair's slope
  // moves by 0.3 when J^-1 changes by one ulp (2.99 with J^-1 from Eigen's LLT, 3.28 with that
  // of SmallCholesky, which differs from it by an ulp in 1/2 and 1/3); 0.2 -> 0.1 is 3.0 in both.
  const auto a = test::make_free_body<float>();
  const auto b = test::make_heavy_top<float>();
  const auto c = test::make_se3_body<float>();
  const Convergence le_a = float_convergence<LieEuler>(
      a, test::free_body_start<float>(), Eigen::Vector3f::Zero().eval(), ref(Problem::kFreeBody));
  const Convergence le_c = float_convergence<LieEuler>(
      c, test::se3_body_start<float>(), test::se3_body_wrench<float>(), ref(Problem::kSe3Body));
  const Convergence cg_a = float_convergence<CG3>(
      a, test::free_body_start<float>(), Eigen::Vector3f::Zero().eval(), ref(Problem::kFreeBody));
  const Convergence cg_b =
      float_convergence<CG3>(b, test::heavy_top_start<float>(), NoInput{}, ref(Problem::kHeavyTop));
  std::printf("float slopes (0.1 -> 0.05): LieEuler (a) %.2f (c) %.2f, CG3 (b) %.2f; "
              "(0.2 -> 0.1): CG3 (a) %.2f\n",
              le_a.finest_config_slope(), le_c.finest_config_slope(), cg_b.finest_config_slope(),
              cg_a.config_slope(1));
  EXPECT_NEAR(le_a.finest_config_slope(), 1.0, kSlopeTol);
  EXPECT_NEAR(le_c.finest_config_slope(), 1.0, kSlopeTol);
  EXPECT_NEAR(cg_a.config_slope(1), 3.0, kSlopeTol);
  EXPECT_NEAR(cg_b.finest_config_slope(), 3.0, kSlopeTol);
}

// One float step against one double step from the same (float) state: relative agreement.
template <template <typename> class Method,
          typename SystemF,
          typename SystemD,
          typename UF,
          typename UD>
void expect_float_step_matches(const SystemF& sf,
                               const SystemD& sd,
                               const typename SystemF::Space::State& yf,
                               const UF& uf,
                               const UD& ud,
                               const char* name) {
  SCOPED_TRACE(name);
  using GroupF = typename SystemF::Space::Group;
  using GroupD = typename SystemD::Space::Group;
  const double bound = 64.0 * double(Tolerance<float>::kEps);
  for (const double h : {0.1, 0.0125}) {
    typename SystemD::Space::State yd;
    yd.g = GroupD::identity();
    if constexpr (std::is_same_v<GroupF, SO3<float>>) {
      yd.g = yf.g.template cast<double>();
    } else {
      yd.g.R = yf.g.R.template cast<double>();
      yd.g.p = yf.g.p.template cast<double>();
    }
    yd.x = yf.x.template cast<double>();
    typename SystemF::Space::State outf;
    typename SystemD::Space::State outd;
    ASSERT_TRUE(ok(Method<SystemF>::step(sf, yf, uf, 0.5f, float(h), outf)));
    ASSERT_TRUE(ok(Method<SystemD>::step(sd, yd, ud, 0.5, h, outd)));
    EXPECT_LE((test::relative_element_difference<GroupF, GroupD>(outf.g, outd.g)), bound) << h;
    EXPECT_LE(test::relative_difference(outf.x, outd.x), bound) << h;
  }
}

template <template <typename> class Method>
void expect_float_steps_match(const char* name) {
  expect_float_step_matches<Method>(test::make_free_body<float>(), test::make_free_body<double>(),
                                    test::free_body_start<float>(), Eigen::Vector3f(0.1f, 0, 0.2f),
                                    Eigen::Vector3f(0.1f, 0, 0.2f).cast<double>().eval(), name);
  expect_float_step_matches<Method>(test::make_heavy_top<float>(), test::make_heavy_top<double>(),
                                    test::heavy_top_start<float>(), NoInput{}, NoInput{}, name);
  expect_float_step_matches<Method>(test::make_se3_body<float>(), test::make_se3_body<double>(),
                                    test::se3_body_start<float>(), test::se3_body_wrench<float>(),
                                    test::se3_body_wrench<float>().cast<double>().eval(), name);
}

TEST(FloatStepTest, OneFloatStepAgreesWithTheDoubleStep) {
  expect_float_steps_match<LieEuler>("LieEuler");
  expect_float_steps_match<CG3>("CG3");
  expect_float_steps_match<CG4>("CG4");
  expect_float_steps_match<CF4>("CF4");
  expect_float_steps_match<RKMK4>("RKMK4");
  expect_float_steps_match<RK4>("RK4");
  expect_float_steps_match<RK4Projected>("RK4Projected");
}

}  // namespace
}  // namespace liedyn
