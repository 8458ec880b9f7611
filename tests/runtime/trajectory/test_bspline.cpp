// B-spline basis: exact knots and spans, partition of unity, the sparse basis against the dense
// evaluation, derivatives against finite differences and against the MPFR de Boor oracle, and
// the exact power coefficients against the oracle. Random degrees 1-5 and 2-10 control points;
// SAFEMOTION_SEED reruns with another seed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "runtime/trajectory/bspline.hpp"
#include "tests/runtime/trajectory/spline_oracle.hpp"

namespace safemotion {
namespace {

using test::hex;
using test::Mp;

constexpr int kCases = 300;

struct RandomSpline {
  BSpline basis;
  std::vector<double> ctrl;
};

RandomSpline random_spline(std::mt19937& rng) {
  const int p = std::uniform_int_distribution<int>(1, 5)(rng);
  const int n = std::uniform_int_distribution<int>(std::max(2, p + 1), std::max(10, p + 1))(rng);
  return {BSpline(p, n), test::random_control_points(n, rng)};
}

TEST(BSpline, RejectsBadShapes) {
  EXPECT_THROW(BSpline(0, 3), std::invalid_argument);
  EXPECT_THROW(BSpline(3, 3), std::invalid_argument);
  EXPECT_NO_THROW(BSpline(3, 4));
}

TEST(BSpline, KnotsAndBreakpointsAreExact) {
  const BSpline b(3, 6);  // N = 3: 1/3 and 2/3 are not doubles
  const std::vector<double> t = b.knots();
  ASSERT_EQ(t.size(), 10u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(t[static_cast<std::size_t>(i)], 0.0);
  for (int i = 6; i < 10; ++i) EXPECT_EQ(t[static_cast<std::size_t>(i)], 1.0);
  EXPECT_EQ(t[4], 1.0 / 3.0);
  for (int j = 0; j <= 3; ++j) {
    const Interval k = b.breakpoint(j);
    EXPECT_TRUE(Mp::ratio(j, 3).inside(k)) << j;
    EXPECT_TRUE(is_thin(k) == (j == 0 || j == 3)) << j;
    if (!is_thin(k)) {
      EXPECT_EQ(fp::next_up(k.lo), k.hi);
    }
  }
  EXPECT_TRUE(is_thin(BSpline(2, 6).breakpoint(1)));  // 1/4
  // span_of compares with the rational knots: RN(1/3) < 1/3, so it is still in span 0.
  const double third = 1.0 / 3.0;
  EXPECT_EQ(b.span_of(third), Mp(third) < Mp::ratio(1, 3) ? 0 : 1);
  EXPECT_EQ(b.span_of(fp::next_up(third)), 1);
  EXPECT_EQ(b.span_of(0.0), 0);
  EXPECT_EQ(b.span_of(1.0), 2);
  EXPECT_THROW(b.span_of(1.5), std::invalid_argument);
  EXPECT_TRUE(b.in_span(0, b.breakpoint(1).lo));
  EXPECT_FALSE(b.in_span(0, b.breakpoint(1).hi));
  EXPECT_TRUE(b.in_span(1, b.breakpoint(1).hi));
}

TEST(BSpline, PowerCoefficientsEncloseTheOracle) {
  // On span r, B_{r+a}(u) = sum_k coef[a][k] u^k (u = N s - r - 1/2): evaluating the interval
  // polynomial on the enclosure of u encloses the oracle's basis function (a unit control
  // vector) at eleven points of every span, ends included.
  for (int p = 1; p <= 6; ++p) {
    for (int n = p + 1; n <= p + 4; ++n) {
      const BSpline b(p, n);
      for (int r = 0; r < b.num_spans(); ++r) {
        for (int a = 0; a <= p; ++a) {
          std::vector<double> unit(static_cast<std::size_t>(n), 0.0);
          unit[static_cast<std::size_t>(r + a)] = 1.0;
          for (int i = 0; i <= 10; ++i) {
            const double s = (r + 0.1 * i) / b.num_spans();
            if (!b.in_span(r, s)) continue;
            const Interval u = b.local_coordinate(r, s);
            Interval v(0.0);
            for (int k = p; k >= 0; --k) v = v * u + b.power_coefficient(r, a, k);
            EXPECT_TRUE(test::oracle(p, unit, s, 0).inside(v))
                << "p " << p << " n " << n << " span " << r << " a " << a << " s " << hex(s);
          }
        }
      }
    }
  }
}

TEST(BSpline, PartitionOfUnityAndSparseBasis) {
  const unsigned seed = test::seed_for(6100);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int c = 0; c < kCases; ++c) {
    const RandomSpline sp = random_spline(rng);
    const int p = sp.basis.degree(), n = sp.basis.num_control_points();
    for (int k = 0; k < 20; ++k) {
      const double s = k == 0 ? 0.0 : (k == 1 ? 1.0 : unit(rng));
      const BasisSample bs = sp.basis.basis(s);
      ASSERT_EQ(bs.value.size(), static_cast<std::size_t>(p + 1));
      ASSERT_GE(bs.first, 0);
      ASSERT_LE(bs.first + p, n - 1);
      double sum = 0.0, sum1 = 0.0, sum2 = 0.0, q = 0.0, q1 = 0.0, q2 = 0.0;
      for (int a = 0; a <= p; ++a) {
        const auto i = static_cast<std::size_t>(a);
        EXPECT_GE(bs.value[i], -1e-15);
        sum += bs.value[i];
        sum1 += bs.d1[i];
        sum2 += bs.d2[i];
        const double pj = sp.ctrl[static_cast<std::size_t>(bs.first + a)];
        q += pj * bs.value[i];
        q1 += pj * bs.d1[i];
        q2 += pj * bs.d2[i];
      }
      const double scale = std::pow(static_cast<double>(n), 2.0) * p * p;
      worst = std::fmax(worst, std::fabs(sum - 1.0));
      EXPECT_NEAR(sum, 1.0, 1e-14) << "p " << p << " n " << n << " s " << hex(s);
      EXPECT_NEAR(sum1, 0.0, 1e-13 * scale);
      EXPECT_NEAR(sum2, 0.0, 1e-13 * scale);
      EXPECT_NEAR(q, sp.basis.evaluate(sp.ctrl.data(), s, 0), 1e-14);
      EXPECT_NEAR(q1, sp.basis.evaluate(sp.ctrl.data(), s, 1), 1e-13 * scale);
      EXPECT_NEAR(q2, sp.basis.evaluate(sp.ctrl.data(), s, 2), 1e-13 * scale);
    }
  }
  std::printf("worst |sum B - 1| = %.3g (seed %u)\n", worst, seed);
}

TEST(BSpline, ValuesAndDerivativesMatchTheOracle) {
  const unsigned seed = test::seed_for(6200);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int c = 0; c < kCases; ++c) {
    const RandomSpline sp = random_spline(rng);
    const int p = sp.basis.degree(), n = sp.basis.num_control_points();
    for (int k = 0; k < 10; ++k) {
      const double s = k == 0 ? 0.0 : (k == 1 ? 1.0 : unit(rng));
      for (int d = 0; d <= p + 1; ++d) {
        const double want = test::oracle(p, sp.ctrl, s, d).to_double();
        const double got = sp.basis.evaluate(sp.ctrl.data(), s, d);
        const double scale = std::pow(static_cast<double>(n * p), d);
        const double err = std::fabs(got - want) / scale;
        worst = std::fmax(worst, err);
        EXPECT_LE(err, 1e-13) << "p " << p << " n " << n << " d " << d << " s " << hex(s) << " got "
                              << got << " want " << want;
      }
    }
  }
  std::printf("worst scaled error against the oracle = %.3g (seed %u)\n", worst, seed);
}

TEST(BSpline, DerivativesMatchFiniteDifferences) {
  const unsigned seed = test::seed_for(6300);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  double worst = 0.0;
  for (int c = 0; c < kCases; ++c) {
    const RandomSpline sp = random_spline(rng);
    const int p = sp.basis.degree(), n = sp.basis.num_control_points();
    const int spans = sp.basis.num_spans();
    // Sample well inside a span so the central difference sees one polynomial.
    const int r = std::uniform_int_distribution<int>(0, spans - 1)(rng);
    const double s = (r + std::uniform_real_distribution<double>(0.2, 0.8)(rng)) / spans;
    const double h = 1e-5 / spans;
    for (int d = 0; d + 1 <= p; ++d) {
      const double fd = (sp.basis.evaluate(sp.ctrl.data(), s + h, d) -
                         sp.basis.evaluate(sp.ctrl.data(), s - h, d)) /
                        (2.0 * h);
      const double exact = sp.basis.evaluate(sp.ctrl.data(), s, d + 1);
      const double scale = std::pow(static_cast<double>(n * p), d + 1);
      const double err = std::fabs(fd - exact) / scale;
      worst = std::fmax(worst, err);
      EXPECT_LE(err, 1e-6) << "p " << p << " n " << n << " d " << d << " s " << hex(s);
    }
    // The sparse basis derivatives against finite differences of the basis values.
    const BasisSample b0 = sp.basis.basis(s), bp = sp.basis.basis(s + h),
                      bm = sp.basis.basis(s - h);
    ASSERT_EQ(b0.first, bp.first);
    ASSERT_EQ(b0.first, bm.first);
    for (int a = 0; a <= p; ++a) {
      const auto i = static_cast<std::size_t>(a);
      EXPECT_NEAR((bp.value[i] - bm.value[i]) / (2 * h), b0.d1[i], 1e-6 * n * p);
      if (p >= 2) {
        EXPECT_NEAR((bp.d1[i] - bm.d1[i]) / (2 * h), b0.d2[i], 1e-6 * n * n * p * p);
      }
    }
  }
  std::printf("worst scaled finite-difference error = %.3g (seed %u)\n", worst, seed);
}

TEST(BSpline, HighDegreesStayExact) {
  // The exact rational basis holds well beyond any practical degree.
  for (int p = 6; p <= 15; ++p) {
    const BSpline b(p, p + 5);
    const std::vector<double> ones(static_cast<std::size_t>(p + 5), 1.0);
    EXPECT_NEAR(b.evaluate(ones.data(), 0.37, 0), 1.0, 1e-12) << p;
  }
}

}  // namespace
}  // namespace safemotion
