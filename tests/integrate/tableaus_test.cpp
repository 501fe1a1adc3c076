// tests/integrate/tableaus_test.cpp: the coefficient tables of
// include/liedyn/integrate/tableaus.hpp, checked from the very constexpr tables the integrators use
// (docs/integrators.md#verification-of-the-tableaus):
//   * row sums: c_i = sum_j a_ij, with a the vector-part matrix the engine derives from its
//   factors;
//   * the classical order conditions (8 trees up to order 4) for CG4, CF4's underlying RK and RK4,
//     up to order 3 for CG3, to 1e-15;
//   * the Crouch-Grossman order-3 condition sum b_i^2 c_i + 2 sum_{i<j} b_i c_i b_j = 1/3, taken
//     over the final product in the order the engine applies it;
//   * negative controls: the same condition on the reversed product (residual 1/3), the row sum
//     with the a54 = ...3565 typo (1e-14), a pairing of the rows in reverse (sum b a c = 7/12).
#include "liedyn/integrate/tableaus.hpp"

#include <cmath>
#include <cstddef>

#include <gtest/gtest.h>

#include "support/integrators_problems.hpp"

namespace liedyn {
namespace {

constexpr double kOrderTol = 1e-15;  // the bound on the order-condition residuals

// The underlying RK method of a table, as the engine computes it.
template <int S>
struct Rk {
  static constexpr std::size_t kN = static_cast<std::size_t>(S);  // array bound
  double a[kN][kN];
  double b[kN];
  double c[kN];
};
template <int S, int F>
Rk<S> underlying(const ExponentialTableau<S, F>& t) {
  Rk<S> rk{};
  for (int i = 0; i < S; ++i) {
    for (int j = 0; j < S; ++j) rk.a[i][j] = t.a(i, j);
    rk.b[i] = t.b(i);
    rk.c[i] = t.c[i];
  }
  return rk;
}
template <int S>
Rk<S> underlying(const ButcherTableau<S>& t) {
  Rk<S> rk{};
  for (int i = 0; i < S; ++i) {
    for (int j = 0; j < S; ++j) rk.a[i][j] = t.a[i][j];
    rk.b[i] = t.b[i];
    rk.c[i] = t.c[i];
  }
  return rk;
}

template <int S>
double max_row_sum_error(const Rk<S>& rk) {
  double worst = 0;
  for (int i = 0; i < S; ++i) {
    double sum = 0;
    for (int j = 0; j < S; ++j) sum += rk.a[i][j];
    worst = std::fmax(worst, std::fabs(sum - rk.c[i]));
  }
  return worst;
}

// Residuals of the classical order conditions, trees of order 1..4 (Butcher): index 0..7 =
// b, bc, bc^2, bac, bc^3, bcac, bac^2, baac.
template <int S>
void order_residuals(const Rk<S>& rk, double (&r)[8]) {
  double ac[Rk<S>::kN] = {}, ac2[Rk<S>::kN] = {}, aac[Rk<S>::kN] = {};
  for (int i = 0; i < S; ++i) {
    for (int j = 0; j < S; ++j) {
      ac[i] += rk.a[i][j] * rk.c[j];
      ac2[i] += rk.a[i][j] * rk.c[j] * rk.c[j];
    }
  }
  for (int i = 0; i < S; ++i) {
    for (int j = 0; j < S; ++j) aac[i] += rk.a[i][j] * ac[j];
  }
  double s[8] = {};
  for (int i = 0; i < S; ++i) {
    const double b = rk.b[i], c = rk.c[i];
    s[0] += b;
    s[1] += b * c;
    s[2] += b * c * c;
    s[3] += b * ac[i];
    s[4] += b * c * c * c;
    s[5] += b * c * ac[i];
    s[6] += b * ac2[i];
    s[7] += b * aac[i];
  }
  const double exact[8] = {1.0, 1.0 / 2, 1.0 / 3, 1.0 / 6, 1.0 / 4, 1.0 / 8, 1.0 / 12, 1.0 / 24};
  for (int k = 0; k < 8; ++k) r[k] = s[k] - exact[k];
}

template <int S>
void expect_order(const Rk<S>& rk, int order, const char* name) {
  SCOPED_TRACE(name);
  double r[8];
  order_residuals(rk, r);
  const int trees[5] = {0, 1, 2, 4, 8};  // number of trees up to order p
  for (int k = 0; k < trees[order]; ++k) {
    EXPECT_LE(std::fabs(r[k]), kOrderTol) << "tree " << k;
  }
}

// The CG order-3 condition over the final product, in the order the engine applies it: factor f
// is E(b_f K_j(f)) with j(f) its one nonzero stage; sum_f b_f^2 c_j(f) + 2 sum_{f<g} b_f c_j(f)
// b_g.
template <int S, int F>
double cg_order3_residual(const ExponentialTableau<S, F>& t) {
  double bf[ExponentialTableau<S, F>::kF] = {}, cf[ExponentialTableau<S, F>::kF] = {};
  for (int f = 0; f < t.final_factors; ++f) {
    int nonzero = 0;
    for (int j = 0; j < S; ++j) {
      if (!tableau_is_zero(t.beta[f][j])) {
        bf[f] = t.beta[f][j];
        cf[f] = t.c[j];
        ++nonzero;
      }
    }
    EXPECT_EQ(nonzero, 1) << "a Crouch-Grossman factor holds one stage velocity";
  }
  double sum = 0;
  for (int f = 0; f < t.final_factors; ++f) {
    sum += bf[f] * bf[f] * cf[f];
    for (int g = f + 1; g < t.final_factors; ++g) sum += 2 * bf[f] * cf[f] * bf[g];
  }
  return sum - 1.0 / 3.0;
}

TEST(TableausTest, RowSumsEqualStageTimes) {
  EXPECT_LE(max_row_sum_error(underlying(LieEulerTableau::kTable)), kOrderTol);
  EXPECT_LE(max_row_sum_error(underlying(CG3Tableau::kTable)), kOrderTol);
  EXPECT_LE(max_row_sum_error(underlying(CG4Tableau::kTable)), kOrderTol);
  EXPECT_LE(max_row_sum_error(underlying(CF4Tableau::kTable)), kOrderTol);
  EXPECT_LE(max_row_sum_error(underlying(RK4Tableau::kButcher)), kOrderTol);
}

// negative control (docs/differences.md#cg4-coefficient-a54)
TEST(TableausTest, Cg4TypoInA54BreaksTheRowSum) {
  ButcherTableau<5> typo = CG4Tableau::kButcher;
  typo.a[4][3] = -1.1092979392113565;
  const double err = max_row_sum_error(underlying(crouch_grossman(typo)));
  EXPECT_GT(err, 5e-15);
  EXPECT_LT(err, 2e-14);  // 1.0e-14 in docs/integrators.md#verification-of-the-tableaus
}

TEST(TableausTest, ClassicalOrderConditions) {
  expect_order(underlying(LieEulerTableau::kTable), 1, "LieEuler");
  expect_order(underlying(CG3Tableau::kTable), 3, "CG3");
  expect_order(underlying(CG4Tableau::kTable), 4, "CG4");
  expect_order(underlying(CF4Tableau::kTable), 4, "CF4 underlying RK");
  expect_order(underlying(RK4Tableau::kButcher), 4, "RK4");
}

TEST(TableausTest, Cg3IsNotOrderFour) {  // the order-4 trees must be able to fail
  double r[8];
  order_residuals(underlying(CG3Tableau::kTable), r);
  double worst = 0;
  for (int k = 4; k < 8; ++k) worst = std::fmax(worst, std::fabs(r[k]));
  EXPECT_GT(worst, 1e-3);
}

TEST(TableausTest, CrouchGrossmanOrderThreeCondition) {
  EXPECT_LE(std::fabs(cg_order3_residual(CG3Tableau::kTable)), kOrderTol);
  EXPECT_LE(std::fabs(cg_order3_residual(CG4Tableau::kTable)), kOrderTol);  // 7.4e-17 (§2.6)
}

TEST(TableausTest, ReversedProductFailsTheCrouchGrossmanCondition) {  // negative control
  // docs/integrators.md#product-order-for-body-frame-kinematics: mirrored to i > j the residual
  // is 1/3 (CG3) and 3.3e-01 (CG4a).
  EXPECT_NEAR(cg_order3_residual(test::reversed_products(CG3Tableau::kTable)), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(cg_order3_residual(test::reversed_products(CG4Tableau::kTable)), 0.33, 0.005);
}

TEST(TableausTest, RowsPairedInReverseFailTheThirdOrderTree) {  // negative control (§7 pitfall)
  ButcherTableau<3> paired = CG3Tableau::kButcher;
  paired.a[2][0] = CG3Tableau::kButcher.a[2][1];
  paired.a[2][1] = CG3Tableau::kButcher.a[2][0];
  double r[8];
  order_residuals(underlying(paired), r);
  EXPECT_NEAR(r[3], 7.0 / 12.0 - 1.0 / 6.0, 1e-15);  // sum b a c = 7/12 instead of 1/6
}

TEST(TableausTest, CrouchGrossmanTablesPairRowCoefficientsWithTheirStages) {
  const auto& t = CG4Tableau::kTable;
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(t.base[i], -1);
    EXPECT_EQ(t.factors[i], i);
    for (int f = 0; f < i; ++f) {
      for (int j = 0; j < 5; ++j) {
        const double expected = j == f ? CG4Tableau::kButcher.a[i][j] : 0.0;
        EXPECT_DOUBLE_EQ(t.alpha[i][f][j], expected) << i << " " << f << " " << j;
      }
    }
  }
  EXPECT_EQ(t.final_factors, 5);
}

TEST(TableausTest, Cf4IsRk4OnTheVectorPart) {
  const auto cf4 = underlying(CF4Tableau::kTable);
  const auto rk4 = underlying(RK4Tableau::kButcher);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(cf4.b[i], rk4.b[i], 1e-16);
    EXPECT_NEAR(cf4.c[i], rk4.c[i], 0.0);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(cf4.a[i][j], rk4.a[i][j], 0.0) << i << " " << j;
  }
  // G4 = G2 E(K3 - K1/2): stage 4 extends stage 2 and its exponent coefficients sum to c_4 = 1.
  EXPECT_EQ(CF4Tableau::kTable.base[3], 1);
  EXPECT_TRUE(CF4Tableau::kTable.is_base(1));
  EXPECT_FALSE(CF4Tableau::kTable.is_base(2));
}

// docs/integrators.md#cg4; a54 as in docs/differences.md#cg4-coefficient-a54
TEST(TableausTest, PublishedCg4Digits) {
  EXPECT_DOUBLE_EQ(CG4Tableau::kButcher.a[4][3], -1.1092979392113465);
  EXPECT_DOUBLE_EQ(CG4Tableau::kButcher.b[0], 0.1370831520630755);
  EXPECT_DOUBLE_EQ(CG4Tableau::kButcher.c[4], 0.8768903263420429);
  EXPECT_DOUBLE_EQ(CG3Tableau::kButcher.b[2], 24.0 / 17.0);
}

}  // namespace
}  // namespace liedyn
