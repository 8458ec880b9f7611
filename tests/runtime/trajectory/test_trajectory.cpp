// Joint trajectories and the cyclic map: q, q-dot, q-ddot and their derivatives with respect to
// the control points and T against finite differences; the mirror permutation; the cyclic map's
// parameter count (19 for the HOAP-3 sagittal chain), its mirrored final posture, and its
// gradient chaining against finite differences. SAFEMOTION_SEED reruns with another seed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "frontend/mirror_pairs.hpp"
#include "runtime/trajectory/trajectory.hpp"
#include "tests/runtime/trajectory/spline_oracle.hpp"

namespace safemotion {
namespace {

const std::vector<std::string> kHoap3Sagittal = {"l_ankle_pitch", "l_knee", "l_hip_pitch",
                                                 "r_hip_pitch",   "r_knee", "r_ankle_pitch"};

TEST(Trajectory, RejectsBadInputs) {
  const BSpline b(3, 4);
  EXPECT_THROW(Trajectory(b, 0.0, {{0, 0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(Trajectory(b, -1.0, {{0, 0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(Trajectory(b, NAN, {{0, 0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(Trajectory(b, 1.0, {{0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(Trajectory(b, 1.0, {{0, 0, INFINITY, 0}}), std::invalid_argument);
}

TEST(Trajectory, SampleAndDerivativesMatchFiniteDifferences) {
  const unsigned seed = test::seed_for(6800);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::printf("seed %u\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int c = 0; c < 200; ++c) {
    const int p = 1 + c % 5;
    const int n = std::uniform_int_distribution<int>(std::max(2, p + 1), std::max(10, p + 1))(rng);
    const int nj = 1 + c % 4;
    std::vector<std::vector<double>> ctrl;
    for (int i = 0; i < nj; ++i) ctrl.push_back(test::random_control_points(n, rng));
    const double t = 0.3 + unit(rng);
    const BSpline basis(p, n);
    const Trajectory traj(basis, t, ctrl);
    const double s = unit(rng);
    TrajectorySample x;
    TrajectoryDerivatives d;
    traj.sample_with_derivatives(s, x, d);
    for (int i = 0; i < nj; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      EXPECT_NEAR(x.q[ii], traj.q(i, s), 1e-14);
      EXPECT_NEAR(x.qd[ii], traj.qd(i, s), 1e-12 * n * n);
      EXPECT_NEAR(x.qdd[ii], traj.qdd(i, s), 1e-11 * n * n * n);
      EXPECT_NEAR(x.q[ii], test::oracle(p, ctrl[ii], s, 0).to_double(), 1e-14);
    }
    // Control points: q is linear in them, so a difference quotient is exact up to rounding.
    const double h = 1e-6;
    for (int i = 0; i < nj; ++i) {
      for (int j = 0; j < n; ++j) {
        auto bumped = ctrl;
        bumped[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] += h;
        const TrajectorySample y = Trajectory(basis, t, bumped).sample(s);
        const int a = j - d.first;
        const bool active = a >= 0 && a <= p;
        const auto aa = static_cast<std::size_t>(active ? a : 0);
        for (int k = 0; k < nj; ++k) {
          const auto kk = static_cast<std::size_t>(k);
          const double wq = k == i && active ? d.dq_dp[aa] : 0.0;
          const double wqd = k == i && active ? d.dqd_dp[aa] : 0.0;
          const double wqdd = k == i && active ? d.dqdd_dp[aa] : 0.0;
          EXPECT_NEAR((y.q[kk] - x.q[kk]) / h, wq, 1e-8);
          EXPECT_NEAR((y.qd[kk] - x.qd[kk]) / h, wqd, 1e-7 * n * n);
          EXPECT_NEAR((y.qdd[kk] - x.qdd[kk]) / h, wqdd, 1e-6 * n * n * n * n);
        }
      }
    }
    // Duration: central differences.
    const double ht = 1e-6 * t;
    const TrajectorySample yp = Trajectory(basis, t + ht, ctrl).sample(s);
    const TrajectorySample ym = Trajectory(basis, t - ht, ctrl).sample(s);
    for (int i = 0; i < nj; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      EXPECT_EQ(yp.q[ii], x.q[ii]);
      const double fd_qd = (yp.qd[ii] - ym.qd[ii]) / (2 * ht);
      const double fd_qdd = (yp.qdd[ii] - ym.qdd[ii]) / (2 * ht);
      EXPECT_NEAR(fd_qd, d.dqd_dT[ii], 1e-6 * (1 + std::fabs(d.dqd_dT[ii])));
      EXPECT_NEAR(fd_qdd, d.dqdd_dT[ii], 1e-6 * (1 + std::fabs(d.dqdd_dT[ii])));
    }
  }
}

TEST(Cyclic, MirrorPairingSaysWhichJointsHaveNoPartner) {
  const MirrorPairing p = pair_mirror_joints({"left_knee", "waist", "l_ankle", "r_ankle"});
  EXPECT_EQ(p.partner, (std::vector<int>{0, 1, 3, 2}));
  EXPECT_EQ(p.how, (std::vector<std::string>{"unpaired", "central", "name", "name"}));
  EXPECT_EQ(p.unpaired, (std::vector<std::string>{"left_knee (no right_knee)"}));
  EXPECT_EQ(mirrored_name("LEFT_HIP"), "RIGHT_HIP");
  EXPECT_EQ(mirrored_name("waist"), std::nullopt);
  EXPECT_EQ(mirrored_name("Lhip"), std::nullopt);  // L + lower case: not a side marker
}

TEST(Cyclic, MirrorPermutation) {
  EXPECT_EQ(mirror_permutation(kHoap3Sagittal), (std::vector<int>{5, 4, 3, 2, 1, 0}));
  // No partner, or no prefix: the joint maps to itself.
  EXPECT_EQ(mirror_permutation({"l_knee", "waist", "r_knee", "l_elbow", "left_x"}),
            (std::vector<int>{2, 1, 0, 3, 4}));
  EXPECT_THROW(mirror_permutation({"a", "a"}), std::invalid_argument);
  // The conventions of real robots (Unitree H1 and G1, TALOS, NAO-style), and an explicit map.
  EXPECT_EQ(mirror_permutation({"left_hip_pitch_joint", "right_hip_pitch_joint", "torso_joint"}),
            (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(mirror_permutation({"leg_left_4_joint", "leg_right_4_joint"}),
            (std::vector<int>{1, 0}));
  EXPECT_EQ(mirror_permutation({"knee_r", "knee_l", "hip_L_pitch", "hip_R_pitch"}),
            (std::vector<int>{1, 0, 3, 2}));
  EXPECT_EQ(mirror_permutation({"RKneePitch", "LKneePitch", "LeftAnkle", "RightAnkle"}),
            (std::vector<int>{1, 0, 3, 2}));
  EXPECT_EQ(mirror_permutation({"a_joint", "b_joint", "l_knee"}, {{"b_joint", "a_joint"}}),
            (std::vector<int>{1, 0, 2}));
  EXPECT_THROW(mirror_permutation({"a", "b"}, {{"a", "c"}}), std::invalid_argument);
  EXPECT_THROW(mirror_permutation({"a", "b"}, {{"a", "a"}}), std::invalid_argument);
  EXPECT_THROW(CyclicMap(CyclicMode::Mirror, {1, 1}, 4), std::invalid_argument);
  EXPECT_THROW(CyclicMap(CyclicMode::Mirror, {0, 1}, 1), std::invalid_argument);
}

TEST(Cyclic, Hoap3HasNineteenParametersAndAMirroredFinalPosture) {
  const unsigned seed = test::seed_for(6900);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  const CyclicMap map(CyclicMode::Mirror, mirror_permutation(kHoap3Sagittal), 4);
  EXPECT_EQ(map.num_parameters(), 19);
  EXPECT_EQ(CyclicMap(CyclicMode::None, mirror_permutation(kHoap3Sagittal), 4).num_parameters(),
            25);
  const BSpline basis(3, 4);
  std::vector<double> x = test::random_control_points(19, rng);
  x[CyclicMap::kDurationIndex] = 0.6;
  const Trajectory traj = map.to_trajectory(basis, x);
  EXPECT_EQ(traj.duration(), 0.6);
  EXPECT_EQ(map.cyclic_residual(traj), 0.0);
  const TrajectorySample start = traj.sample(0.0), end = traj.sample(1.0);
  for (int i = 0; i < 6; ++i) {
    const int k = 5 - i;  // l_ankle <-> r_ankle, l_knee <-> r_knee, l_hip <-> r_hip
    EXPECT_EQ(traj.control_points(i)[3], traj.control_points(k)[0]) << kHoap3Sagittal[i];
    EXPECT_NEAR(end.q[static_cast<std::size_t>(i)], start.q[static_cast<std::size_t>(k)], 1e-14)
        << kHoap3Sagittal[i];
  }
  EXPECT_EQ(map.to_parameters(traj), x);
  // Every parameter is used; each control point is exactly one parameter.
  std::vector<int> uses(19, 0);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 4; ++j) ++uses[static_cast<std::size_t>(map.parameter_index(i, j))];
  }
  EXPECT_EQ(uses[0], 0);
  for (int k = 1; k < 19; ++k) EXPECT_GE(uses[static_cast<std::size_t>(k)], 1) << k;
}

TEST(Cyclic, ChainGradientMatchesFiniteDifferences) {
  const unsigned seed = test::seed_for(7000);
  SCOPED_TRACE(::testing::Message() << "seed " << seed);
  std::mt19937 rng(seed);
  for (const CyclicMode mode : {CyclicMode::None, CyclicMode::Mirror}) {
    const std::vector<std::string> joints = {"l_hip", "waist", "r_hip", "l_knee", "r_knee"};
    const int n = 5;
    const CyclicMap map(mode, mirror_permutation(joints), n);
    const BSpline basis(3, n);
    std::vector<double> x = test::random_control_points(map.num_parameters(), rng);
    x[0] = 0.8;
    // F = sum_i qd_i(s)^2 + qdd_i(s) at a fixed s: a smooth function of T and the control points.
    const double s = 0.37;
    auto objective = [&](const std::vector<double>& xx) {
      const TrajectorySample y = map.to_trajectory(basis, xx).sample(s);
      double f = 0.0;
      for (std::size_t i = 0; i < y.qd.size(); ++i) f += y.qd[i] * y.qd[i] + y.qdd[i];
      return f;
    };
    TrajectorySample y;
    TrajectoryDerivatives d;
    map.to_trajectory(basis, x).sample_with_derivatives(s, y, d);
    std::vector<std::vector<double>> df_dp(joints.size(), std::vector<double>(n, 0.0));
    double df_dt = 0.0;
    for (std::size_t i = 0; i < joints.size(); ++i) {
      for (std::size_t a = 0; a < d.dq_dp.size(); ++a) {
        df_dp[i][static_cast<std::size_t>(d.first) + a] =
            2.0 * y.qd[i] * d.dqd_dp[a] + d.dqdd_dp[a];
      }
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
      EXPECT_NEAR(g[k], fd, 1e-5 * (1 + std::fabs(fd))) << "parameter " << k;
    }
  }
}

}  // namespace
}  // namespace safemotion
