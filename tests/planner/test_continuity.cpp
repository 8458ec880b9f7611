// The continuity check of `safeplan verify` (runtime/planner/continuity.hpp): the end derivatives
// from the control points against the B-spline's own evaluation, and the residuals a "problem"
// block's cyclic and rest conditions require, on trajectories that meet them and on ones that
// do not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "frontend/chain_builder.hpp"
#include "frontend/errors.hpp"
#include "frontend/mirror_signs.hpp"
#include "frontend/urdf_loader.hpp"
#include "runtime/planner/continuity.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

const std::vector<std::string> kJoints = {"l_ankle_pitch", "l_knee", "l_hip_pitch",
                                          "r_hip_pitch",   "r_knee", "r_ankle_pitch"};

Model hoap3(bool sagittal) {
  ChainOptions options;
  options.root = "l_sole";
  options.tip = "r_sole";
  options.sagittal = sagittal;
  return build_chain(load_urdf(std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/hoap3.urdf"),
                     options);
}

/// The HOAP-3's sagittal chain, whose joints kJoints names.
const Model& sagittal() {
  static const Model m = hoap3(true);
  return m;
}

TrajectoryDocument document(const CyclicMap& map, std::mt19937& rng, const Json& problem) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(static_cast<size_t>(map.num_parameters()));
  for (double& v : x) v = u(rng);
  x[CyclicMap::kDurationIndex] = 0.4;
  ModelReference model;
  model.joints = kJoints;
  Json extra = Json::object();
  extra["problem"] = problem;
  return {model, map.to_trajectory(BSpline(3, map.num_control_points()), x), extra};
}

TEST(Continuity, TheSagittalChainIsTheTestsJoints) {
  std::vector<std::string> names;
  for (const ChainJoint& j : sagittal().joints) names.push_back(j.name);
  EXPECT_EQ(names, kJoints);
}

// On the 12-joint legs the mirrored posture turns the roll and yaw joints the other way: a
// periodic spline built with the chain's signs passes, the same spline read without them (a
// plain swap of left and right values) fails.
TEST(Continuity, TheThreeDimensionalMirrorFlipsRollAndYaw) {
  const Model legs = hoap3(false);
  std::vector<std::string> names;
  for (const ChainJoint& j : legs.joints) names.push_back(j.name);
  const std::vector<int> m = mirror_permutation(names), sign = mirror_signs(legs, m);
  for (size_t i = 0; i < names.size(); ++i) {
    const bool flips =
        names[i].find("roll") != std::string::npos || names[i].find("yaw") != std::string::npos;
    EXPECT_EQ(sign[i], flips ? -1 : 1) << names[i];
  }
  const MirrorDeviation d = mirror_deviation(legs, m, sign);
  EXPECT_LE(d.position, 1e-12);
  EXPECT_LE(d.rotation, 1e-12);
  EXPECT_GT(mirror_deviation(legs, m, std::vector<int>(m.size(), 1)).position, 1e-3);

  std::mt19937 rng(7650);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const CyclicMap map(CyclicMode::Periodic, m, 6, 0, sign);
  std::vector<double> x(static_cast<size_t>(map.num_parameters()));
  for (double& v : x) v = u(rng);
  x[CyclicMap::kDurationIndex] = 0.4;
  ModelReference ref;
  ref.joints = names;
  TrajectoryDocument doc{ref, map.to_trajectory(BSpline(3, 6), x),
                         Json{{"problem", {{"cyclic", "periodic"}}}}};
  Json report;
  std::vector<std::string> problems;
  EXPECT_TRUE(check_continuity(doc, legs, "legs.json", nullptr, report, problems)) << report.dump();
  EXPECT_LE(report["residuals"]["velocity"].get<double>(), 1e-12);

  const CyclicMap plain(CyclicMode::Periodic, m, 6);
  doc.trajectory = plain.to_trajectory(BSpline(3, 6), x);
  problems.clear();
  EXPECT_FALSE(check_continuity(doc, legs, "legs.json", nullptr, report, problems));
  ASSERT_FALSE(problems.empty());
  EXPECT_GT(report["residuals"]["position"].get<double>(), 1e-3);
}

TEST(Continuity, EndDerivativesMatchTheSpline) {
  std::mt19937 rng(7500);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int degree = 1; degree <= 5; ++degree) {
    for (int n = degree + 1; n <= degree + 4; ++n) {
      std::vector<double> p(static_cast<size_t>(n));
      for (double& v : p) v = u(rng);
      const Trajectory t(BSpline(degree, n), 1.0, {p});
      for (int order = 1; order <= 3; ++order) {
        for (const bool end : {false, true}) {
          const double expect = t.value_s(0, end ? 1.0 : 0.0, order);
          EXPECT_NEAR(end_derivative(t, 0, order, end), expect, 1e-11 * (1 + std::fabs(expect)))
              << "degree " << degree << ", " << n << " control points, order " << order
              << (end ? " at 1" : " at 0");
        }
      }
    }
  }
}

TEST(Continuity, WhatTheMapFixesPasses) {
  std::mt19937 rng(7600);
  const std::vector<int> m = mirror_permutation(kJoints);
  const Json periodic = {{"cyclic", "periodic"}, {"rest", false}};
  const TrajectoryDocument a = document(CyclicMap(CyclicMode::Periodic, m, 6), rng, periodic);
  Json report;
  std::vector<std::string> problems;
  EXPECT_TRUE(check_continuity(a, sagittal(), "a.json", nullptr, report, problems))
      << report.dump();
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(report["residuals"]["position"].get<double>(), 0.0);
  EXPECT_LE(report["residuals"]["velocity"].get<double>(), 1e-13);
  EXPECT_GT(report["residuals"]["rest_velocity"].get<double>(), 1e-3);  // reported, not required
  EXPECT_EQ(report["required"], Json::array({"position", "velocity"}));

  const Json rest = {{"cyclic", "periodic"}, {"rest", true}, {"rest_acceleration", true}};
  const TrajectoryDocument b = document(CyclicMap(CyclicMode::Periodic, m, 8, 2), rng, rest);
  EXPECT_TRUE(check_continuity(b, sagittal(), "b.json", nullptr, report, problems))
      << report.dump();
  EXPECT_EQ(report["stated"], rest);
  EXPECT_EQ(report["residuals"]["rest_velocity"].get<double>(), 0.0);
  EXPECT_EQ(report["residuals"]["rest_acceleration"].get<double>(), 0.0);
  EXPECT_EQ(report["residuals"]["velocity"].get<double>(), 0.0);
  EXPECT_TRUE(problems.empty());
}

TEST(Continuity, AClaimTheControlPointsDoNotMeetFails) {
  std::mt19937 rng(7700);
  const std::vector<int> m = mirror_permutation(kJoints);
  const CyclicMap mirror(CyclicMode::Mirror, m, 6);
  for (const auto& [claim, residual] : std::vector<std::pair<Json, std::string>>{
           {{{"cyclic", "periodic"}}, "velocity"},
           {{{"cyclic", "mirror"}, {"rest", true}}, "rest_velocity"},
           {{{"cyclic", "mirror"}, {"rest", true}, {"rest_acceleration", true}},
            "rest_acceleration"}}) {
    TrajectoryDocument d = document(mirror, rng, claim);
    Json report;
    std::vector<std::string> problems;
    EXPECT_FALSE(check_continuity(d, sagittal(), "d.json", nullptr, report, problems))
        << claim.dump();
    ASSERT_FALSE(problems.empty()) << claim.dump();
    EXPECT_NE(problems.back().find("continuity: the problem block states"), std::string::npos)
        << problems.back();
    EXPECT_GT(report["residuals"][residual].get<double>(), kContinuityTolerance) << claim.dump();
  }
  // A last control point moved by 1e-6 rad breaks the mirror condition itself.
  TrajectoryDocument d = document(mirror, rng, {{"cyclic", "mirror"}});
  std::vector<std::vector<double>> p = d.trajectory.control_points();
  p[2][5] += 1e-6;
  d.trajectory = Trajectory(d.trajectory.basis(), d.trajectory.duration(), p);
  Json report;
  std::vector<std::string> problems;
  EXPECT_FALSE(check_continuity(d, sagittal(), "d.json", nullptr, report, problems));
  EXPECT_NEAR(report["residuals"]["position"].get<double>(), 1e-6, 1e-12);
  // Stated as none, nothing is required.
  d.extra["problem"]["cyclic"] = "none";
  problems.clear();
  EXPECT_TRUE(check_continuity(d, sagittal(), "d.json", nullptr, report, problems));
  EXPECT_EQ(report["required"], Json::array());
}

TEST(Continuity, ATrustedProblemFileAddsItsConditions) {
  std::mt19937 rng(7900);
  const TrajectoryDocument d =
      document(CyclicMap(CyclicMode::Periodic, mirror_permutation(kJoints), 6), rng,
               {{"cyclic", "periodic"}, {"rest", false}});
  Problem trusted;
  trusted.source = "step.yaml";
  trusted.cyclic = CyclicMode::Periodic;
  Json report;
  std::vector<std::string> problems;
  EXPECT_TRUE(check_continuity(d, sagittal(), "d.json", &trusted, report, problems))
      << report.dump();
  trusted.rest_order = 1;
  EXPECT_FALSE(check_continuity(d, sagittal(), "d.json", &trusted, report, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("continuity: step.yaml states rest but max |q'(0)|", 0), 0u)
      << problems[0];
  EXPECT_EQ(report["problem_file"]["rest"], true);
  EXPECT_EQ(report["stated"]["rest"], false);
}

TEST(Continuity, MalformedKeysAreUserErrors) {
  std::mt19937 rng(7800);
  const CyclicMap map(CyclicMode::Mirror, mirror_permutation(kJoints), 4);
  Json report;
  std::vector<std::string> problems;
  for (const Json& bad :
       {Json{{"cyclic", "cyclic"}}, Json{{"rest", "yes"}}, Json{{"rest_acceleration", 1}}}) {
    const TrajectoryDocument d = document(map, rng, bad);
    try {
      check_continuity(d, sagittal(), "bad.json", nullptr, report, problems);
      ADD_FAILURE() << bad.dump() << " was accepted";
    } catch (const UserError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("bad.json: problem.", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace safemotion::planner
