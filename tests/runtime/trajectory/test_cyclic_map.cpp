// The cyclic map's end conditions beyond the paper's mirror: periodic (q(1) = M q(0) and
// q'(1) = M q'(0)) and rest (q' = 0, with order 2 also q'' = 0, at both ends), each exact by
// elimination; the number of free parameters; the minimum number of control points; the
// gradient chaining against finite differences. SAFEMOTION_SEED reruns with another seed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "runtime/trajectory/trajectory.hpp"
#include "tests/runtime/trajectory/spline_oracle.hpp"

namespace safemotion {
namespace {

const std::vector<std::string> kHoap3Sagittal = {"l_ankle_pitch", "l_knee", "l_hip_pitch",
                                                 "r_hip_pitch",   "r_knee", "r_ankle_pitch"};
// A joint without a partner (waist) maps to itself.
const std::vector<std::string> kWithWaist = {"l_hip", "waist", "r_hip", "l_knee", "r_knee"};

Trajectory random_trajectory(const CyclicMap& map, int degree, std::mt19937& rng) {
  std::vector<double> x = test::random_control_points(map.num_parameters(), rng);
  x[CyclicMap::kDurationIndex] = 0.7;
  return map.to_trajectory(BSpline(degree, map.num_control_points()), x);
}

TEST(CyclicMap, FreeParameterCounts) {
  const std::vector<int> m = mirror_permutation(kHoap3Sagittal);
  EXPECT_EQ(CyclicMap(CyclicMode::Mirror, m, 4).num_parameters(), 1 + 6 * 3);
  EXPECT_EQ(CyclicMap(CyclicMode::Periodic, m, 4).num_parameters(), 1 + 6 * 2);
  EXPECT_EQ(CyclicMap(CyclicMode::Periodic, m, 6).num_parameters(), 1 + 6 * 4);
  EXPECT_EQ(CyclicMap(CyclicMode::Periodic, m, 7, 1).num_parameters(), 1 + 6 * 4);
  EXPECT_EQ(CyclicMap(CyclicMode::Mirror, m, 7, 1).num_parameters(), 1 + 6 * 4);
  EXPECT_EQ(CyclicMap(CyclicMode::None, m, 7, 1).num_parameters(), 1 + 6 * 5);
  EXPECT_EQ(CyclicMap(CyclicMode::Periodic, m, 8, 2).num_parameters(), 1 + 6 * 3);
  EXPECT_EQ(CyclicMap(CyclicMode::None, m, 8, 2).num_parameters(), 1 + 6 * 4);
}

TEST(CyclicMap, TooFewControlPointsAreRefused) {
  const std::vector<int> m = mirror_permutation(kHoap3Sagittal);
  EXPECT_EQ(CyclicMap::minimum_control_points(CyclicMode::Mirror, 0), 2);
  EXPECT_EQ(CyclicMap::minimum_control_points(CyclicMode::None, 0), 2);
  EXPECT_EQ(CyclicMap::minimum_control_points(CyclicMode::Periodic, 0), 4);
  for (const CyclicMode mode : {CyclicMode::Mirror, CyclicMode::Periodic, CyclicMode::None}) {
    EXPECT_EQ(CyclicMap::minimum_control_points(mode, 1), 5) << cyclic_name(mode);
    EXPECT_EQ(CyclicMap::minimum_control_points(mode, 2), 7) << cyclic_name(mode);
    for (int rest = 0; rest <= 2; ++rest) {
      const int least = CyclicMap::minimum_control_points(mode, rest);
      EXPECT_THROW(CyclicMap(mode, m, least - 1, rest), std::invalid_argument);
      // At the minimum, rest and periodic leave exactly one control point free to move besides
      // the start posture (and, under none, the end posture).
      const int postures = mode == CyclicMode::None ? 2 : 1;
      const int moving = rest > 0 || mode == CyclicMode::Periodic ? 1 : 0;
      EXPECT_EQ(CyclicMap(mode, m, least, rest).num_free(), postures + moving);
    }
  }
  // Cubic, 4 control points, rest and periodic: P0 = P1 and P2 = P3 = M P0 leave nothing.
  EXPECT_THROW(CyclicMap(CyclicMode::Periodic, m, 4, 1), std::invalid_argument);
  EXPECT_THROW(CyclicMap(CyclicMode::Mirror, m, 5, 3), std::invalid_argument);
}

TEST(CyclicMap, PeriodicMirrorsPositionsAndVelocities) {
  const unsigned seed = test::seed_for(7100);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  const std::vector<int> m = mirror_permutation(kWithWaist);
  for (int degree = 2; degree <= 5; ++degree) {
    for (int n = std::max(4, degree + 1); n <= 9; ++n) {
      SCOPED_TRACE(::testing::Message() << "degree " << degree << ", " << n << " control points");
      const CyclicMap map(CyclicMode::Periodic, m, n);
      ASSERT_EQ(map.num_free(), n - 2);
      const Trajectory t = random_trajectory(map, degree, rng);
      const double pn = degree * static_cast<double>(n - degree);  // q'(0) = p N (P1 - P0)
      for (int i = 0; i < map.num_joints(); ++i) {
        const int k = m[static_cast<std::size_t>(i)];
        const std::vector<double>& p = t.control_points(i);
        const std::vector<double>& pk = t.control_points(k);
        EXPECT_EQ(p[static_cast<std::size_t>(n - 1)], pk[0]);
        EXPECT_NEAR(p[static_cast<std::size_t>(n - 1)] - p[static_cast<std::size_t>(n - 2)],
                    pk[1] - pk[0], 1e-15);
        EXPECT_NEAR(t.q(i, 1.0), t.q(k, 0.0), 1e-15);
        // Velocities in rad/s: the rounding of 2 P0 - P1 (half an ulp), times p N / T.
        EXPECT_NEAR(t.qd(i, 1.0), t.qd(k, 0.0), 1e-15 * pn / t.duration()) << i;
      }
      // The condition is not a tautology: without it the velocities differ.
      const Trajectory mirror = random_trajectory(CyclicMap(CyclicMode::Mirror, m, n), degree, rng);
      EXPECT_GT(std::fabs(mirror.qd(0, 1.0) - mirror.qd(m[0], 0.0)), 1e-6);
    }
  }
}

TEST(CyclicMap, RestStartsAndEndsStill) {
  const unsigned seed = test::seed_for(7200);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  const std::vector<int> m = mirror_permutation(kWithWaist);
  for (const CyclicMode mode : {CyclicMode::Mirror, CyclicMode::Periodic, CyclicMode::None}) {
    for (int rest = 1; rest <= 2; ++rest) {
      for (int degree = 3; degree <= 4; ++degree) {
        const int n = std::max(degree + 1, CyclicMap::minimum_control_points(mode, rest)) + 1;
        SCOPED_TRACE(::testing::Message() << cyclic_name(mode) << ", rest " << rest << ", degree "
                                          << degree << ", " << n << " control points");
        const CyclicMap map(mode, m, n, rest);
        const Trajectory t = random_trajectory(map, degree, rng);
        for (int i = 0; i < map.num_joints(); ++i) {
          // The fixed control points repeat the end ones exactly ...
          const std::vector<double>& p = t.control_points(i);
          const double last = mode == CyclicMode::None
                                  ? p[static_cast<std::size_t>(n - 1)]
                                  : t.control_points(m[static_cast<std::size_t>(i)])[0];
          for (int j = 1; j <= rest; ++j) {
            EXPECT_EQ(p[static_cast<std::size_t>(j)], p[0]) << j;
            EXPECT_EQ(p[static_cast<std::size_t>(n - 1 - j)], last) << n - 1 - j;
          }
          EXPECT_EQ(p[static_cast<std::size_t>(n - 1)], last);
          EXPECT_NE(p[static_cast<std::size_t>(rest + 1)], p[0]);
          // ... so q'(0) = p N (P1 - P0) = 0 and q'(1) = 0 exactly (planner/continuity.hpp
          // computes them so); the spline evaluator sums several basis weights and is exact up
          // to their rounding, as for q'' (rest order 2) and q.
          EXPECT_NEAR(t.qd(i, 0.0), 0.0, 1e-14);
          EXPECT_NEAR(t.qd(i, 1.0), 0.0, 1e-14);
          if (rest == 2) {
            EXPECT_NEAR(t.qdd(i, 0.0), 0.0, 1e-13);
            EXPECT_NEAR(t.qdd(i, 1.0), 0.0, 1e-13);
          } else {
            EXPECT_GT(std::fabs(t.qdd(i, 0.0)), 1e-6);
          }
          if (mode != CyclicMode::None) {
            EXPECT_NEAR(t.q(i, 1.0), t.q(m[static_cast<std::size_t>(i)], 0.0), 1e-15);
          }
          EXPECT_NE(t.qd(i, 0.5), 0.0);  // it moves in between
        }
      }
    }
  }
}

TEST(CyclicMap, MirrorIsUnchanged) {
  // The paper's map: X = (T, P[i][0 .. n-2] joint by joint), P[i][n-1] = X of P[m(i)][0].
  const std::vector<int> m = mirror_permutation(kHoap3Sagittal);
  const CyclicMap map(CyclicMode::Mirror, m, 5);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_EQ(map.parameter_index(i, j), 1 + i * 4 + j);
    EXPECT_EQ(map.parameter_index(i, 4), 1 + m[static_cast<std::size_t>(i)] * 4);
  }
}

TEST(CyclicMap, ParametersRoundTripAndEveryOneIsUsed) {
  const unsigned seed = test::seed_for(7300);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  const std::vector<int> m = mirror_permutation(kWithWaist);
  for (const CyclicMode mode : {CyclicMode::Mirror, CyclicMode::Periodic, CyclicMode::None}) {
    for (int rest = 0; rest <= 2; ++rest) {
      const int n = CyclicMap::minimum_control_points(mode, rest) + 2;
      const CyclicMap map(mode, m, n, rest);
      const BSpline basis(3, n);
      std::vector<double> x = test::random_control_points(map.num_parameters(), rng);
      x[0] = 0.9;
      EXPECT_EQ(map.to_parameters(map.to_trajectory(basis, x)), x);
      std::vector<int> uses(static_cast<std::size_t>(map.num_parameters()), 0);
      for (int i = 0; i < map.num_joints(); ++i)
        for (int j = 0; j < n; ++j)
          for (const CyclicMap::Term& t : map.terms(i, j))
            ++uses[static_cast<std::size_t>(t.parameter)];
      EXPECT_EQ(uses[0], 0);
      for (int k = 1; k < map.num_parameters(); ++k) {
        EXPECT_GE(uses[static_cast<std::size_t>(k)], 1) << k;
        const auto [i, j] = map.free_point(k);
        EXPECT_EQ(map.parameter_index(i, j), k);
      }
    }
  }
}

TEST(CyclicMap, ChainGradientMatchesFiniteDifferences) {
  const unsigned seed = test::seed_for(7400);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  const std::vector<int> m = mirror_permutation(kWithWaist);
  for (const CyclicMode mode : {CyclicMode::Periodic, CyclicMode::Mirror, CyclicMode::None}) {
    for (int rest = 0; rest <= 1; ++rest) {
      const int n = 7;
      const CyclicMap map(mode, m, n, rest);
      const BSpline basis(3, n);
      std::vector<double> x = test::random_control_points(map.num_parameters(), rng);
      x[0] = 0.8;
      // F = sum_i qd_i(s)^2 + qdd_i(s) at an s on the last span, where the fixed points act.
      const double s = 0.9;
      auto objective = [&](const std::vector<double>& xx) {
        const TrajectorySample y = map.to_trajectory(basis, xx).sample(s);
        double f = 0.0;
        for (std::size_t i = 0; i < y.qd.size(); ++i) f += y.qd[i] * y.qd[i] + y.qdd[i];
        return f;
      };
      TrajectorySample y;
      TrajectoryDerivatives d;
      map.to_trajectory(basis, x).sample_with_derivatives(s, y, d);
      std::vector<std::vector<double>> df_dp(kWithWaist.size(), std::vector<double>(n, 0.0));
      double df_dt = 0.0;
      for (std::size_t i = 0; i < kWithWaist.size(); ++i) {
        for (std::size_t a = 0; a < d.dq_dp.size(); ++a)
          df_dp[i][static_cast<std::size_t>(d.first) + a] =
              2.0 * y.qd[i] * d.dqd_dp[a] + d.dqdd_dp[a];
        df_dt += 2.0 * y.qd[i] * d.dqd_dT[i] + d.dqdd_dT[i];
      }
      const std::vector<double> g = map.chain_gradient(df_dp, df_dt);
      ASSERT_EQ(g.size(), x.size());
      for (std::size_t k = 0; k < x.size(); ++k) {
        const double h = 1e-6;
        auto xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        const double fd = (objective(xp) - objective(xm)) / (2 * h);
        EXPECT_NEAR(g[k], fd, 1e-5 * (1 + std::fabs(fd)))
            << cyclic_name(mode) << ", rest " << rest << ", parameter " << k;
      }
    }
  }
}

}  // namespace
}  // namespace safemotion
