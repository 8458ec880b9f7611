// A turning walk's steps (walk.turn, runtime/planner/walk.hpp and step_pair.hpp): step 1 turns
// the swing sole from -turn to +turn and lands it as far ahead as it started behind; step 2 is on
// the other sole with no targets of its own; both are exchanges of feet at both ends (flat rows
// at both, the ground band); the walk's structure check takes such steps and refuses a step
// without cyclic conditions that does not state its exchanges; a lone file stating exchanges
// gets no ground band. (The planned turning walk is checked by the KDL oracle, tests/correctness
// walk_turn_oracle; an unsolved pair, by test_walk_turn_cli.cpp.)
#include <gtest/gtest.h>

#include "runtime/bound/constraints.hpp"
#include "runtime/bound/trajectory_report.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/planner/walk.hpp"
#include "step_problem.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

Problem turning_walk(double turn) {
  Problem p = testing::step_problem(MethodKind::Safe, CostKind::Time);
  p.start = {};
  p.start.x = -0.05;
  p.start.y = -0.078;
  p.start.z = 0.0;
  p.start.roll = p.start.pitch = p.start.yaw = 0.0;
  p.end = {};
  p.rest_order = 1;
  p.sole = {{-0.04, -0.0315}, {0.068, -0.0315}, {0.068, 0.0415}, {-0.04, 0.0415}};
  p.swing_sole = {{-0.04, -0.0415}, {0.068, -0.0415}, {0.068, 0.0315}, {-0.04, 0.0315}};
  p.walk = WalkSettings{4, turn};
  return p;
}

TEST(WalkTurn, StepOneTurnsTheSwingSoleAndStepTwoFollowsIt) {
  const Problem walk = turning_walk(0.1);
  const Problem a = walk_step_problem(walk, 0), b = walk_step_problem(walk, 1);
  EXPECT_EQ(a.cyclic, CyclicMode::None);
  EXPECT_TRUE(a.exchange_ends);
  EXPECT_EQ(a.model.root, "l_sole");
  EXPECT_DOUBLE_EQ(*a.start.yaw, -0.1);
  EXPECT_DOUBLE_EQ(*a.end.yaw, 0.1);
  EXPECT_DOUBLE_EQ(*a.start.x, -0.05);
  EXPECT_DOUBLE_EQ(*a.end.x, 0.05);
  EXPECT_DOUBLE_EQ(*a.end.y, -0.078);
  EXPECT_EQ(*a.end.z, 0.0);

  EXPECT_EQ(b.cyclic, CyclicMode::None);
  EXPECT_TRUE(b.exchange_ends);
  EXPECT_EQ(b.model.root, "r_sole");
  EXPECT_EQ(b.model.tip, "l_sole");
  EXPECT_EQ(b.sole, walk.swing_sole);
  EXPECT_EQ(b.swing_sole, walk.sole);
  EXPECT_FALSE(b.start.x || b.start.yaw || b.end.x || b.end.yaw);  // its ends are A's postures
  EXPECT_EQ(walk_step_problem(walk, 2).start.yaw, a.start.yaw);    // step 3 repeats step 1

  // A straight walk keeps the mirrored steps.
  const Problem straight = walk_step_problem(turning_walk(0.0), 1);
  EXPECT_EQ(straight.cyclic, walk.cyclic);
  EXPECT_FALSE(straight.exchange_ends);
  EXPECT_DOUBLE_EQ(*straight.start.y, 0.078);
}

TEST(WalkTurn, BothEndsOfEitherStepAreFlatExchanges) {
  const Problem walk = turning_walk(0.1);
  const ModelWithKernels mk = testing::step_model(walk);
  for (int k = 0; k < 2; ++k) {
    const ConstraintOptions o = problem_constraint_options(walk_step_problem(walk, k), mk.model);
    EXPECT_TRUE(o.swing_flat_start) << "step " << k + 1;
    EXPECT_TRUE(o.swing_flat_end) << "step " << k + 1;
    EXPECT_EQ(o.swing_ground_band, kFlatBand) << "step " << k + 1;
  }
  // The file states it, and the verifier's reading of the file rebuilds the same options.
  for (int k = 0; k < 2; ++k) {
    const Problem step = walk_step_problem(walk, k);
    const Json doc = {{"problem", problem_json(step, mk.model)}};
    EXPECT_EQ(doc["problem"]["exchange_ends"], true);
    const ConstraintOptions read = constraint_options(doc, "test");
    const ConstraintOptions planned = problem_constraint_options(step, mk.model);
    EXPECT_EQ(read.swing_flat_start, planned.swing_flat_start) << "step " << k + 1;
    EXPECT_EQ(read.swing_flat_end, planned.swing_flat_end) << "step " << k + 1;
    EXPECT_EQ(read.swing_ground_band, planned.swing_ground_band) << "step " << k + 1;
  }
}

// The band of exchange_ends is backed by a walk (its structure and continuity); a lone file that
// states it is reported as loosened and checked without the band.
TEST(WalkTurn, ALoneFileStatingExchangesGetsNoBand) {
  const Problem step = walk_step_problem(turning_walk(0.1), 0);
  const ModelWithKernels mk = testing::step_model(step);
  std::vector<std::vector<double>> points(static_cast<size_t>(mk.model.nq()),
                                          std::vector<double>(4, 0.0));
  TrajectoryDocument doc{step.model, Trajectory(BSpline(3, 4), 1.0, points), Json::object()};
  doc.extra["problem"] = problem_json(step, mk.model);
  const auto mentions_band = [](const DocumentConstraints& d) {
    for (const std::string& l : d.loosened)
      if (l.find("exchange_ends") != std::string::npos) return true;
    return false;
  };
  const DocumentConstraints lone = document_constraints(doc, mk, "lone.json");
  EXPECT_TRUE(mentions_band(lone));
  EXPECT_EQ(lone.options.swing_ground_band, 0.0);
  const DocumentConstraints in_walk = document_constraints(doc, mk, "walk.json", true);
  EXPECT_FALSE(mentions_band(in_walk));
  EXPECT_EQ(in_walk.options.swing_ground_band, kFlatBand);
}

TrajectoryDocument step_document(const std::string& root, const std::string& tip, Json problem) {
  ModelReference m;
  m.urdf = "hoap3.urdf";
  m.root = root;
  m.tip = tip;
  TrajectoryDocument d{m, Trajectory(BSpline(3, 4), 1.0, {{0, 0, 0, 0}}), Json::object()};
  d.extra["problem"] = std::move(problem);
  return d;
}

TEST(WalkTurn, StructureTakesExchangeStepsAndRefusesOthers) {
  const Json left = {{-0.04, -0.0315}, {0.068, -0.0315}, {0.068, 0.0415}, {-0.04, 0.0415}};
  const Json right = {{-0.04, -0.0415}, {0.068, -0.0415}, {0.068, 0.0315}, {-0.04, 0.0315}};
  const auto block = [&](const Json& stance, const Json& swing, bool exchange) {
    Json p = {{"cyclic", "none"},
              {"rest", true},
              {"contact", {{"sole", stance}}},
              {"swing", {{"sole", swing}, {"flat", {{"start", true}, {"end", true}}}}}};
    if (exchange) p["exchange_ends"] = true;
    return p;
  };
  std::vector<std::string> problems;
  check_walk_structure({step_document("l_sole", "r_sole", block(left, right, true)),
                        step_document("r_sole", "l_sole", block(right, left, true))},
                       problems);
  EXPECT_TRUE(problems.empty()) << problems.front();
  check_walk_structure({step_document("l_sole", "r_sole", block(left, right, true)),
                        step_document("r_sole", "l_sole", block(right, left, false))},
                       problems);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("step 2: not a walk's step"), std::string::npos) << problems[0];
}

}  // namespace
}  // namespace safemotion::planner
