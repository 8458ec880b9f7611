// Exact input ranges and Taylor series over [s]: every dense sample (evaluated by the MPFR oracle,
// so compared exactly) lies inside the computed range, and the range's bounds are attained to
// within sampling resolution and, after refining the extreme sample, to 1e-12 relative. Taylor
// coefficients enclose the oracle's derivatives; the full series reproduces q exactly and the
// truncated series plus its Lagrange remainder encloses q. SAFEMOTION_SEED reruns with another
// seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "runtime/trajectory/input_ranges.hpp"
#include "tests/runtime/trajectory/spline_oracle.hpp"

namespace safemotion {
namespace {

using test::hex;
using test::Mp;
using test::show;
using test::SplineOracle;

constexpr int kDenseSamples = 10000;
constexpr double kAttained = 1e-12;  // relative to max(1, |bound|)

std::vector<Interval> thin(std::initializer_list<double> c) {
  std::vector<Interval> out;
  for (double v : c) out.emplace_back(v);
  return out;
}

TEST(PolyRange, KnownPolynomials) {
  // Chebyshev T7 on [-1, 1]: six interior extrema at +-1.
  const auto t7 = thin({0, -7, 0, 56, 0, -112, 0, 64});
  const Interval r7 = poly::range(t7, Interval(-1.0), Interval(1.0));
  EXPECT_LE(r7.lo, -1.0);
  EXPECT_GE(r7.hi, 1.0);
  EXPECT_NEAR(r7.lo, -1.0, 1e-13);
  EXPECT_NEAR(r7.hi, 1.0, 1e-13);
  // u^3 on [-0.5, 1]: P' has a double root at 0 (no extremum there).
  const Interval r3 = poly::range(thin({0, 0, 0, 1}), Interval(-0.5), Interval(1.0));
  EXPECT_TRUE(contains(r3, Interval(-0.125, 1.0)));
  EXPECT_NEAR(r3.lo, -0.125, 1e-14);
  EXPECT_NEAR(r3.hi, 1.0, 1e-14);
  // (u - 1/3)^2 with interval coefficients: the minimum 0 is interior and not at a double.
  const Interval third = Interval(1.0) / Interval(3.0);
  const std::vector<Interval> sq = {square(third), -2.0 * third, Interval(1.0)};
  const Interval rs = poly::range(sq, Interval(0.0), Interval(1.0));
  EXPECT_LE(rs.lo, 0.0);
  EXPECT_GT(rs.lo, -1e-15);
  EXPECT_TRUE(contains(rs, 4.0 / 9.0));
  EXPECT_NEAR(rs.hi, 4.0 / 9.0, 1e-15);
  // A constant with uncertain higher coefficients (a constant spline) stays cheap and tight.
  const std::vector<Interval> flat = {Interval(0.5), Interval(-1e-16, 1e-16),
                                      Interval(-1e-16, 1e-16), Interval(-1e-16, 1e-16)};
  const Interval rf = poly::range(flat, Interval(0.0), Interval(1.0));
  EXPECT_LE(width(rf), 1e-15);
  // Interval endpoints enclose the domain's ends.
  const Interval re = poly::range(thin({0, 1}), Interval(0.1, 0.2), Interval(0.7, 0.8));
  EXPECT_TRUE(contains(re, Interval(0.1, 0.8)));
  // Taylor shift: x^2 around 3 is 9 + 6 (x - 3) + (x - 3)^2.
  const auto b = poly::shift(thin({0, 0, 1}), Interval(3.0));
  EXPECT_TRUE(contains(b[0], 9.0) && contains(b[1], 6.0) && contains(b[2], 1.0));
}

TEST(PolyRange, EmptyOperandGivesEmpty) {
  // A NaN anywhere is a failed computation upstream: the range must stay empty (fail closed),
  // not become the hull of what is left. Degree 1 and degree 3 (the refinement path).
  for (const auto& c : {thin({1, 2}), thin({0, -3, 0, 1})}) {
    EXPECT_TRUE(is_empty(poly::range(c, Interval::empty(), Interval(1.0))));
    EXPECT_TRUE(is_empty(poly::range(c, Interval(-1.0), Interval::empty())));
    EXPECT_TRUE(is_empty(poly::range(c, Interval(std::nan(""), -1.0), Interval(1.0))));
    std::vector<Interval> bad = c;
    bad.back() = Interval::empty();
    EXPECT_TRUE(is_empty(poly::range(bad, Interval(-1.0), Interval(1.0))));
  }
}

struct Case {
  int p = 0;
  std::vector<double> ctrl;
  double duration = 1.0;
  double s0 = 0.0, s1 = 1.0;
};

Case random_case(std::mt19937& rng, int kind) {
  Case c;
  c.p = std::uniform_int_distribution<int>(1, 5)(rng);
  const int n =
      std::uniform_int_distribution<int>(std::max(2, c.p + 1), std::max(10, c.p + 1))(rng);
  c.ctrl = test::random_control_points(n, rng);
  c.duration = std::uniform_real_distribution<double>(0.3, 2.0)(rng);
  const BSpline b(c.p, n);
  const int spans = b.num_spans();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double a = unit(rng), z = unit(rng);
  if (a > z) std::swap(a, z);
  switch (kind % 6) {
    case 0:  // everything
      a = 0.0;
      z = 1.0;
      break;
    case 1:  // random
      break;
    case 2:  // tiny
      z = std::fmin(1.0, a + 1e-6 * unit(rng));
      break;
    case 3:  // a point
      z = a;
      break;
    case 4: {  // from a knot to a knot, both exact knots enclosed by their doubles
      const int j = std::uniform_int_distribution<int>(0, spans - 1)(rng);
      const int k = std::uniform_int_distribution<int>(j + 1, spans)(rng);
      a = b.breakpoint(j).hi;
      z = b.breakpoint(k).lo;
      if (a > z) std::swap(a, z);
      break;
    }
    default: {  // straddling a knot by a few ulps
      const int j = std::uniform_int_distribution<int>(0, spans)(rng);
      a = fp::step_down(b.breakpoint(j).lo, 3);
      z = fp::step_up(b.breakpoint(j).hi, 3);
      a = std::fmax(a, 0.0);
      z = std::fmin(z, 1.0);
      break;
    }
  }
  c.s0 = a;
  c.s1 = z;
  return c;
}

// Golden-section search for the maximum of f on [a, b]; returns the best value seen.
double refine_max(const std::function<double(double)>& f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  double best = std::fmax(std::fmax(f(a), f(b)), std::fmax(f1, f2));
  for (int it = 0; it < 200 && b - a > 1e-15; ++it) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1);
    }
    best = std::fmax(best, std::fmax(f1, f2));
  }
  return best;
}

// Dense samples of [s0, s1]: a uniform grid with both ends, plus the doubles either side of every
// knot inside (so a piecewise-constant derivative is sampled on every piece).
std::vector<double> dense_samples(const InputEnclosures& enc, double s0, double s1) {
  std::vector<double> s;
  for (int k = 0; k < kDenseSamples; ++k) {
    s.push_back(k == kDenseSamples - 1 ? s1 : s0 + (s1 - s0) * k / (kDenseSamples - 1));
  }
  for (const Interval& knot : enc.knots_inside(s0, s1)) {
    s.push_back(knot.lo);
    s.push_back(knot.hi);
  }
  return s;
}

TEST(InputRanges, ContainDenseSamplesAndAreAttained) {
  const unsigned seed = test::seed_for(6400);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::printf("seed %u\n", seed);
  std::mt19937 rng(seed);
  double worst_sampled = 0.0, worst_refined = 0.0;
  int checked = 0;
  for (int c = 0; c < 48; ++c) {
    const Case k = random_case(rng, c);
    const BSpline basis(k.p, static_cast<int>(k.ctrl.size()));
    const InputEnclosures enc(Trajectory(basis, k.duration, {k.ctrl}));
    const std::vector<double> samples = dense_samples(enc, k.s0, k.s1);
    const double h = (k.s1 - k.s0) / (kDenseSamples - 1);
    for (int d = 0; d <= std::min(k.p, 2); ++d) {
      SCOPED_TRACE(::testing::Message()
                   << "case " << c << " p " << k.p << " n " << k.ctrl.size() << " d " << d << " ["
                   << hex(k.s0) << ", " << hex(k.s1) << "]");
      const Interval r = enc.range_s(0, d, k.s0, k.s1);
      const SplineOracle f(k.p, k.ctrl, d);
      double lo = INFINITY, hi = -INFINITY, arg_lo = k.s0, arg_hi = k.s0;
      for (const double s : samples) {
        // d = p jumps at knots: take both one-sided values there.
        for (const bool from_left : {false, true}) {
          if (from_left && d < k.p) break;
          const Mp& v = f(s, from_left);
          ASSERT_TRUE(v.inside(r)) << "s " << hex(s) << (from_left ? " (left)" : "") << " value "
                                   << v.to_double() << " range " << show(r);
          const double x = v.to_double();
          if (x < lo) lo = x, arg_lo = s;
          if (x > hi) hi = x, arg_hi = s;
        }
      }
      // Sampling resolution: within h of every point there is a sample, and f moves by at most
      // h * max|f'| in between (f is continuous for d < p; for d = p every piece is sampled).
      const double slope = d < k.p ? mag(enc.range_s(0, d + 1, k.s0, k.s1)) : 0.0;
      const double scale = std::fmax(1.0, mag(r));
      const double resolution = slope * h + kAttained * scale;
      EXPECT_LE(hi - r.hi, 0.0);
      EXPECT_LE(r.hi - hi, resolution) << show(r);
      EXPECT_LE(r.lo - lo, resolution) << show(r);
      worst_sampled = std::fmax(worst_sampled, std::fmax(r.hi - hi, lo - r.lo) / scale);
      // Refine the extreme samples: the bounds are attained to 1e-12 relative.
      auto value = [&](double s) { return f(s).to_double(); };
      auto neg = [&](double s) { return -f(s).to_double(); };
      const double true_hi = std::fmax(
          hi, refine_max(value, std::fmax(k.s0, arg_hi - h), std::fmin(k.s1, arg_hi + h)));
      const double true_lo =
          std::fmin(lo, -refine_max(neg, std::fmax(k.s0, arg_lo - h), std::fmin(k.s1, arg_lo + h)));
      EXPECT_LE(r.hi - true_hi, kAttained * scale) << show(r) << " max " << true_hi;
      EXPECT_LE(true_lo - r.lo, kAttained * scale) << show(r) << " min " << true_lo;
      worst_refined = std::fmax(worst_refined, std::fmax(r.hi - true_hi, true_lo - r.lo) / scale);
      ++checked;
    }
  }
  std::printf("%d ranges x %d samples: worst (bound - extreme)/scale sampled %.3g, refined %.3g\n",
              checked, kDenseSamples, worst_sampled, worst_refined);
}

TEST(InputRanges, TimeDerivativesAndHigherDegrees) {
  // q-dot = q'/T and q-ddot = q''/T^2 over [s]; degrees up to 9 for the general critical-point
  // search.
  const unsigned seed = test::seed_for(6500);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int c = 0; c < 24; ++c) {
    const int p = 1 + c % 9;
    const int n = p + 1 + c % 4;
    const std::vector<double> ctrl = test::random_control_points(n, rng);
    const double t = 0.2 + unit(rng);
    const InputEnclosures enc(Trajectory(BSpline(p, n), t, {ctrl, ctrl}));
    double s0 = unit(rng), s1 = unit(rng);
    if (s0 > s1) std::swap(s0, s1);
    const InputRange r = enc.range(1, s0, s1);
    const SplineOracle f0(p, ctrl, 0), f1(p, ctrl, 1), f2(p, ctrl, 2);
    const Mp mt(t), mt2 = Mp(t) * Mp(t);
    for (int k = 0; k <= 2000; ++k) {
      const double s = k == 2000 ? s1 : s0 + (s1 - s0) * k / 2000;
      ASSERT_TRUE(f0(s).inside(r.q)) << "p " << p << " s " << hex(s);
      ASSERT_TRUE((f1(s) / mt).inside(r.qd)) << "p " << p << " s " << hex(s);
      ASSERT_TRUE((f2(s) / mt2).inside(r.qdd)) << "p " << p << " s " << hex(s);
    }
  }
}

TEST(InputRanges, SplitAtKnots) {
  const InputEnclosures enc(Trajectory(BSpline(2, 5), 1.0, {{0, 1, 0, 1, 0}}));  // N = 3
  const std::vector<SplinePiece> all = enc.split_at_knots(0.0, 1.0);
  ASSERT_EQ(all.size(), 5u);  // span 0, gap at 1/3, span 1, gap at 2/3, span 2
  EXPECT_EQ(all[0].span, 0);
  EXPECT_EQ(all[1].span, -1);
  EXPECT_EQ(all[2].span, 1);
  EXPECT_EQ(all[3].span, -1);
  EXPECT_EQ(all[4].span, 2);
  EXPECT_EQ(all.front().lo, 0.0);
  EXPECT_EQ(all.back().hi, 1.0);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i > 0) {
      EXPECT_EQ(all[i].lo, all[i - 1].hi);
    }
    if (all[i].span >= 0) {
      EXPECT_TRUE(enc.basis().in_span(all[i].span, all[i].lo));
      EXPECT_TRUE(enc.basis().in_span(all[i].span, all[i].hi));
    } else {
      EXPECT_EQ(fp::next_up(all[i].lo), all[i].hi);
    }
  }
  EXPECT_EQ(enc.knots_inside(0.0, 1.0).size(), 2u);
  EXPECT_EQ(enc.split_at_knots(0.1, 0.2).size(), 1u);
  // Ending exactly at a knot that is a double: no empty piece after it.
  const InputEnclosures quarter(Trajectory(BSpline(2, 6), 1.0, {{0, 1, 0, 1, 0, 1}}));  // N = 4
  const std::vector<SplinePiece> two = quarter.split_at_knots(0.1, 0.5);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].hi, 0.25);
  EXPECT_EQ(two[1].lo, 0.25);
  EXPECT_EQ(two[1].span, 1);
  EXPECT_TRUE(quarter.knots_inside(0.25, 0.5).empty());
  EXPECT_THROW(enc.split_at_knots(0.5, 0.4), std::invalid_argument);
}

TEST(InputRanges, PiecewiseConstantTopDerivativeAcrossKnots) {
  // q'' of a quadratic spline is constant per span and jumps at knots: the range holds both.
  const std::vector<double> ctrl = {0.0, 1.0, -1.0, 2.0};  // N = 2
  const InputEnclosures enc(Trajectory(BSpline(2, 4), 1.0, {ctrl}));
  const Interval left = enc.range_s(0, 2, 0.1, 0.2), right = enc.range_s(0, 2, 0.7, 0.8);
  const Interval across = enc.range_s(0, 2, 0.4, 0.6);
  EXPECT_TRUE(contains(across, left));
  EXPECT_TRUE(contains(across, right));
  EXPECT_LE(width(left), 1e-13);
  EXPECT_EQ(enc.range_s(0, 3, 0.0, 1.0), Interval(0.0));
}

TEST(Taylor, CoefficientsEncloseTheDerivatives) {
  const unsigned seed = test::seed_for(6600);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_width = 0.0;
  for (int c = 0; c < 200; ++c) {
    const int p = 1 + c % 6;
    const int n = std::uniform_int_distribution<int>(p + 1, p + 6)(rng);
    const std::vector<double> ctrl = test::random_control_points(n, rng);
    const double t = 0.5 + unit(rng);
    const InputEnclosures enc(Trajectory(BSpline(p, n), t, {ctrl}));
    const double m = unit(rng);
    const int span = enc.basis().span_of(m);
    const int order = p + 2;
    const InputTaylor ser = enc.taylor(0, span, m, order);
    ASSERT_EQ(ser.q.size(), static_cast<std::size_t>(order + 1));
    Mp factorial(1.0);
    for (int j = 0; j <= order; ++j) {
      if (j > 0) factorial = factorial * Mp(j);
      const Mp want = test::oracle(p, ctrl, m, j) / factorial;
      EXPECT_TRUE(want.inside(ser.q[static_cast<std::size_t>(j)]))
          << "p " << p << " j " << j << " m " << hex(m) << " "
          << show(ser.q[static_cast<std::size_t>(j)]) << " want " << want.to_double();
      // q-dot's coefficient j is (j+1) q's coefficient j+1 over T.
      const Mp want_qd = test::oracle(p, ctrl, m, j + 1) / factorial / Mp(t);
      EXPECT_TRUE(want_qd.inside(ser.qd[static_cast<std::size_t>(j)])) << "p " << p << " j " << j;
      const Mp want_qdd = test::oracle(p, ctrl, m, j + 2) / factorial / (Mp(t) * Mp(t));
      EXPECT_TRUE(want_qdd.inside(ser.qdd[static_cast<std::size_t>(j)])) << "p " << p << " j " << j;
      const double scale = std::pow(static_cast<double>(n * p), j) + 1.0;
      worst_width = std::fmax(worst_width, width(ser.q[static_cast<std::size_t>(j)]) / scale);
      if (j > p) {
        EXPECT_EQ(ser.q[static_cast<std::size_t>(j)], Interval(0.0));
      }
    }
  }
  EXPECT_LE(worst_width, 1e-13);
  std::printf("worst Taylor coefficient width (scaled) %.3g\n", worst_width);
  const InputEnclosures enc(Trajectory(BSpline(3, 6), 1.0, {{0, 1, 2, 3, 4, 5}}));
  EXPECT_THROW(enc.taylor(0, 0, 0.9, 3), std::invalid_argument);  // 0.9 is not in span 0
}

TEST(Taylor, SeriesReconstructsQ) {
  const unsigned seed = test::seed_for(6700);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int c = 0; c < 200; ++c) {
    const int p = 1 + c % 5;
    const int n = std::uniform_int_distribution<int>(p + 1, p + 5)(rng);
    const std::vector<double> ctrl = test::random_control_points(n, rng);
    const InputEnclosures enc(Trajectory(BSpline(p, n), 1.0, {ctrl}));
    const int spans = enc.basis().num_spans();
    const int r = std::uniform_int_distribution<int>(0, spans - 1)(rng);
    const double lo = enc.basis().breakpoint(r).hi, hi = enc.basis().breakpoint(r + 1).lo;
    const double m = 0.5 * (lo + hi);
    const SplineOracle q(p, ctrl, 0);
    // Full order: the series is the polynomial itself, on the whole span.
    const std::vector<Interval> full = enc.taylor_s(0, 0, r, m, p);
    for (int k = 0; k <= 50; ++k) {
      const double s = lo + (hi - lo) * k / 50;
      const Interval x = Interval(s) - m;
      Interval sum(0.0);
      for (std::size_t j = full.size(); j-- > 0;) sum = sum * x + full[j];
      ASSERT_TRUE(q(s).inside(sum)) << "p " << p << " s " << hex(s) << " " << show(sum);
      EXPECT_LE(width(sum), 1e-13);
    }
    // Truncated at order k < p: q(s) lies in the series plus the Lagrange remainder
    // taylor_ranges(k+1) (s - m)^(k+1), and the remainder shrinks like |s - m|^(k+1).
    for (int order = 0; order < p; ++order) {
      const double half = (hi - lo) * 0.5 * unit(rng);
      const double s0 = m - half, s1 = m + half;
      const std::vector<Interval> series = enc.taylor_s(0, 0, r, m, order);
      const InputTaylor rem = enc.taylor_ranges(0, s0, s1, order + 1);
      for (const double s : {s0, s1, m + 0.3 * half, m - 0.7 * half}) {
        const Interval x = Interval(s) - m;
        Interval sum(0.0), power(1.0);
        for (int j = 0; j <= order; ++j) {
          sum += series[static_cast<std::size_t>(j)] * power;
          power *= x;
        }
        const Interval model = sum + rem.q[static_cast<std::size_t>(order + 1)] * power;
        ASSERT_TRUE(q(s).inside(model)) << "p " << p << " order " << order << " s " << hex(s);
        EXPECT_LE(std::fabs(mid(sum) - q(s).to_double()),
                  mag(rem.q[static_cast<std::size_t>(order + 1)]) * mag(power) + 1e-14);
      }
    }
  }
}

}  // namespace
}  // namespace safemotion
