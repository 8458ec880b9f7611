// The dense damped BFGS model handed to Ipopt: secant condition, symmetry, damping.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "runtime/planner/dense_bfgs.hpp"

namespace safemotion::planner {
namespace {

std::vector<double> full(const DenseBfgs& b) {
  const size_t n = static_cast<size_t>(b.size());
  std::vector<double> lower(n * (n + 1) / 2), m(n * n);
  b.lower_triangle(lower.data());
  size_t k = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j <= i; ++j) m[i * n + j] = m[j * n + i] = lower[k++];
  return m;
}

std::vector<double> times(const std::vector<double>& m, const std::vector<double>& v) {
  const size_t n = v.size();
  std::vector<double> out(n, 0.0);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) out[i] += m[i * n + j] * v[j];
  return out;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

TEST(DenseBfgs, StartsAsTheIdentity) {
  const DenseBfgs b(3);
  EXPECT_EQ(full(b), (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
}

// On a convex quadratic (Hessian A), every pair has y = A s: the update meets B s = y exactly
// (up to rounding) for the latest pair.
TEST(DenseBfgs, MeetsTheSecantConditionOnAQuadratic) {
  const std::vector<double> a = {4, 1, 0, 1, 3, 0.5, 0, 0.5, 2};
  DenseBfgs b(3);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 6; ++k) {
    const std::vector<double> s = {u(rng), u(rng), u(rng)}, y = times(a, s);
    b.update(s, y);
    const std::vector<double> bs = times(full(b), s);
    for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(bs[i], y[i], 1e-12 * (1 + std::abs(y[i]))) << k;
  }
}

// Negative curvature (s'y < 0), as across a kink of a safe row: Powell's damping replaces y by
// r = theta y + (1 - theta) B s with s'r = 0.2 s'Bs, the update meets B s = r, and B stays
// positive definite. From B = I, s = e2, y = -5 e2: theta = 0.8 / 6, r = 0.2 e2.
TEST(DenseBfgs, DampingKeepsItPositiveDefinite) {
  DenseBfgs b(2);
  b.update({1.0, 0.0}, {1.0, 0.0});  // s'y > 0, y'y / s'y = 1: B stays I
  ASSERT_EQ(full(b), (std::vector<double>{1, 0, 0, 1}));
  b.update({0.0, 1.0}, {0.0, -5.0});
  const std::vector<double> m = full(b);
  EXPECT_NEAR(m[3], 0.2, 1e-15);  // B s = r: s'B s = 0.2 s'(I)s
  EXPECT_NEAR(m[1], 0.0, 1e-15);
  EXPECT_NEAR(m[0], 1.0, 1e-15);
  b.update({1.0, 1.0}, {-3.0, -3.0});
  const std::vector<double> p = full(b);
  EXPECT_GT(p[0], 0.0);
  EXPECT_GT(p[0] * p[3] - p[1] * p[2], 0.0);
  for (const std::vector<double>& v : {std::vector<double>{1, -1}, {0.3, 2}, {-1, 0.01}})
    EXPECT_GT(dot(v, times(p, v)), 0.0);
}

TEST(DenseBfgs, StructureListsTheLowerTriangleRowByRow) {
  int rows[6], cols[6];
  DenseBfgs::structure(3, rows, cols);
  const int want_rows[6] = {0, 1, 1, 2, 2, 2}, want_cols[6] = {0, 0, 1, 0, 1, 2};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(rows[k], want_rows[k]) << k;
    EXPECT_EQ(cols[k], want_cols[k]) << k;
  }
}

TEST(DenseBfgs, IgnoresAZeroStepAndNonFinitePairs) {
  DenseBfgs b(2);
  b.update({0.0, 0.0}, {1.0, 1.0});
  b.update({1.0, 0.0}, {std::numeric_limits<double>::quiet_NaN(), 0.0});
  EXPECT_EQ(full(b), (std::vector<double>{1, 0, 0, 1}));
}

}  // namespace
}  // namespace safemotion::planner
