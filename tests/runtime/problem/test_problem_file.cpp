// The problem file: the shipped HOAP-3 steps parse to the paper's set-up, overrides of "all" and
// per-joint limits land in Problem::limits, the URDF path resolves relative to the file, and
// every malformed file in tests/runtime/problem/problems/ gives a UserError naming the file and the
// key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <iterator>
#include <string>
#include <utility>

#include "frontend/errors.hpp"
#include "runtime/problem/problem_file.hpp"
#include "tests/user_error.hpp"

namespace safemotion {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SAFEMOTION_SOURCE_DIR;
const std::string kHoap3Dir = kSource + "/models/hoap3";
const std::string kProblemsDir = kSource + "/tests/runtime/problem/problems";

// A problem from YAML text, with the URDF path relative to models/hoap3.
Problem parse_text(const std::string& text) {
  return parse_problem(YAML::Load(text), "inline.yaml", kHoap3Dir);
}

const char* const kModel = "model: {urdf: hoap3.urdf, root: l_sole, tip: r_sole}\n";

using safemotion::test_support::user_error;

void expect_paper_step(const Problem& p, double step, int intervals) {
  EXPECT_EQ(p.model.urdf, (fs::path(kHoap3Dir) / "hoap3.urdf").lexically_normal().string());
  EXPECT_EQ(p.model.root, "l_sole");
  EXPECT_EQ(p.model.tip, "r_sole");
  EXPECT_EQ(p.model.plane, "sagittal");
  EXPECT_TRUE(p.model.locks.empty());
  EXPECT_TRUE(p.model.joints.empty());  // filled in once the model is built
  EXPECT_EQ(p.degree, 3);
  EXPECT_EQ(p.control_points, 4);
  EXPECT_EQ(p.cyclic, CyclicMode::Mirror);
  ASSERT_TRUE(p.start.x && p.start.z && p.start.pitch);
  EXPECT_EQ(*p.start.x, -step);
  EXPECT_EQ(*p.start.z, 0.0);
  EXPECT_EQ(*p.start.pitch, 0.0);
  EXPECT_FALSE(p.start.y || p.start.roll || p.start.yaw);
  ASSERT_TRUE(p.end.x && p.end.z && p.end.pitch);
  EXPECT_EQ(*p.end.x, step);
  EXPECT_EQ(*p.end.z, 0.0);
  EXPECT_EQ(*p.end.pitch, 0.0);
  EXPECT_FALSE(p.end.y || p.end.roll || p.end.yaw);
  EXPECT_EQ(p.duration, std::make_pair(0.01, 3.0));
  EXPECT_TRUE(p.limits.empty());  // the URDF's limits (models/hoap3/README.md)
  ASSERT_TRUE(p.zmp_x);
  EXPECT_EQ(*p.zmp_x, std::make_pair(-0.04, 0.068));
  EXPECT_FALSE(p.zmp_y);
  EXPECT_TRUE(p.zmp_ratio_free);
  EXPECT_FALSE(p.clearance);
  EXPECT_EQ(p.cost, CostKind::Time);
  EXPECT_EQ(p.discretisation.method, MethodKind::Safe);
  EXPECT_EQ(p.discretisation.grid, 15);
  EXPECT_EQ(p.discretisation.intervals, intervals);
  EXPECT_EQ(p.discretisation.splits, 128);
  EXPECT_EQ(p.discretisation.form, "natural");
  EXPECT_EQ(p.solver.tol, 1e-8);
  EXPECT_EQ(p.solver.max_iterations, 500);
  EXPECT_EQ(p.solver.restarts, 1);
  EXPECT_EQ(p.solver.margin, 1e-6);
  EXPECT_EQ(p.seed, 1u);
}

TEST(ProblemFile, ShippedFiveCentimetreStep) {
  const std::string path = kHoap3Dir + "/step5cm.yaml";
  const Problem p = read_problem_file(path);
  EXPECT_EQ(p.source, path);
  expect_paper_step(p, 0.05, 5);
}

TEST(ProblemFile, ShippedSevenCentimetreStep) {
  // Section IV-D of the paper: the 7 cm step was planned over 10 intervals.
  expect_paper_step(read_problem_file(kHoap3Dir + "/step7cm.yaml"), 0.07, 10);
}

TEST(ProblemFile, ShippedPhysicalStep) {
  const Problem p = read_problem_file(kHoap3Dir + "/step5cm_physical.yaml");
  EXPECT_EQ(p.cyclic, CyclicMode::None);
  EXPECT_EQ(p.rest_order, 1);
  EXPECT_EQ(p.friction, 0.5);
  ASSERT_TRUE(p.normal_min);
  EXPECT_TRUE(p.normal_min->fraction_of_weight);
  EXPECT_EQ(p.normal_min->value, 0.5);
  EXPECT_EQ(p.swing_sole.size(), 4u);
  EXPECT_EQ(p.swing_clearance, 0.0);
  EXPECT_EQ(p.swing_lift, 0.015);
  EXPECT_EQ(p.swing_lift_at(), 0.5);
  EXPECT_TRUE(p.solver.classical_start);
  EXPECT_EQ(p.solver.stall_change, 1e-5);
  EXPECT_EQ(p.solver.stall_hover, 1e-4);
  EXPECT_EQ(p.solver.stall_hover_below, 1e-3);
}

TEST(ProblemFile, StallHoverBelowIsUnsetUnlessStated) {
  EXPECT_FALSE(parse_text(std::string(kModel) + "solver: {stall_hover: 0.001}")
                   .solver.stall_hover_below.has_value());
}

TEST(ProblemFile, JointPositionsAtTheEnds) {
  const Problem p = parse_text(std::string(kModel) +
                               "boundary: {start: {x: 0.1, joints: {l_knee: 0.3, r_knee: 0.2}}}");
  EXPECT_EQ(p.start.joints, (std::map<std::string, double>{{"l_knee", 0.3}, {"r_knee", 0.2}}));
  EXPECT_TRUE(p.end.joints.empty());
}

TEST(ProblemFile, OnlyTheModelIsRequiredAndTheRestDefaults) {
  const Problem p = parse_text(kModel);
  const Problem defaults;
  EXPECT_EQ(p.model.plane, "none");
  EXPECT_EQ(p.degree, defaults.degree);
  EXPECT_EQ(p.control_points, defaults.control_points);
  EXPECT_EQ(p.cyclic, defaults.cyclic);
  EXPECT_EQ(p.duration, defaults.duration);
  EXPECT_FALSE(p.zmp_x || p.zmp_y || p.clearance);
  EXPECT_EQ(p.discretisation.splits, defaults.discretisation.splits);
  EXPECT_EQ(p.discretisation.order, defaults.discretisation.order);
  EXPECT_EQ(p.solver.max_iterations, defaults.solver.max_iterations);
  EXPECT_EQ(p.seed, defaults.seed);
}

TEST(ProblemFile, EveryKeyIsRead) {
  const Problem p = parse_text(std::string(kModel) + R"(
trajectory: {degree: 4, control_points: 7, cyclic: none}
boundary:
  start: {x: 1, y: 2, z: 3, roll: 4, pitch: 5, yaw: 6}
  end: {}
duration: [0.5, 2.5]
zmp: {x: [-0.1, 0.1], y: [-0.02, 0.03], form: ratio}
contact: {normal_min: 42.5}
clearance: 0.01
cost: energy
discretisation: {method: classical, grid: 30, intervals: 8, splits: 64, form: taylor, order: 3,
                 tol: 1.0e-4}
solver: {tol: 1.0e-6, max_iterations: 50, restarts: 0, margin: 0}
seed: 18446744073709551615
)");
  EXPECT_EQ(p.degree, 4);
  EXPECT_EQ(p.control_points, 7);
  EXPECT_EQ(p.cyclic, CyclicMode::None);
  EXPECT_EQ(p.start.x, 1.0);
  EXPECT_EQ(p.start.y, 2.0);
  EXPECT_EQ(p.start.z, 3.0);
  EXPECT_EQ(p.start.roll, 4.0);
  EXPECT_EQ(p.start.pitch, 5.0);
  EXPECT_EQ(p.start.yaw, 6.0);
  EXPECT_FALSE(p.end.x || p.end.y || p.end.z || p.end.roll || p.end.pitch || p.end.yaw);
  EXPECT_EQ(p.duration, std::make_pair(0.5, 2.5));
  EXPECT_EQ(p.zmp_x, std::make_pair(-0.1, 0.1));
  EXPECT_EQ(p.zmp_y, std::make_pair(-0.02, 0.03));
  EXPECT_FALSE(p.zmp_ratio_free);
  ASSERT_TRUE(p.normal_min.has_value());
  EXPECT_EQ(p.normal_min->value, 42.5);
  EXPECT_FALSE(p.normal_min->fraction_of_weight);
  EXPECT_EQ(p.clearance, 0.01);
  EXPECT_EQ(p.cost, CostKind::Energy);
  EXPECT_EQ(p.discretisation.method, MethodKind::Classical);
  EXPECT_EQ(p.discretisation.grid, 30);
  EXPECT_EQ(p.discretisation.intervals, 8);
  EXPECT_EQ(p.discretisation.splits, 64);
  EXPECT_EQ(p.discretisation.form, "taylor");
  EXPECT_EQ(p.discretisation.order, 3);
  EXPECT_EQ(p.discretisation.tol, 1e-4);
  EXPECT_EQ(p.solver.tol, 1e-6);
  EXPECT_EQ(p.solver.max_iterations, 50);
  EXPECT_EQ(p.solver.restarts, 0);
  EXPECT_EQ(p.solver.margin, 0.0);
  EXPECT_EQ(p.seed, 18446744073709551615u);
}

TEST(ProblemFile, NormalForceMinimumAsAPercentageOfTheWeight) {
  const Problem p = parse_text(std::string(kModel) + "zmp: {x: [-0.04, 0.068]}\n" +
                               "contact: {normal_min: 50%}\n");
  ASSERT_TRUE(p.normal_min.has_value());
  EXPECT_EQ(p.normal_min->value, 0.5);
  EXPECT_TRUE(p.normal_min->fraction_of_weight);
  EXPECT_FALSE(parse_text(kModel).normal_min.has_value());
}

TEST(ProblemFile, LimitOverridesForAllJointsAndPerJoint) {
  const Problem p = parse_text(std::string(kModel) + R"(
limits:
  all: {velocity: 4, effort: 1.5}
  l_knee: {effort: 2, lower: -0.01}
  r_knee: {lower: -0.5, upper: 2.5, velocity: 6, effort: 2}
)");
  ASSERT_EQ(p.limits.size(), 3u);
  const LimitOverride& all = p.limits.at("*");
  EXPECT_FALSE(all.lower || all.upper);
  EXPECT_EQ(all.velocity, 4.0);
  EXPECT_EQ(all.effort, 1.5);
  const LimitOverride& l_knee = p.limits.at("l_knee");
  EXPECT_EQ(l_knee.lower, -0.01);
  EXPECT_FALSE(l_knee.upper || l_knee.velocity);  // from "all" or the URDF, by the caller
  EXPECT_EQ(l_knee.effort, 2.0);
  const LimitOverride& r_knee = p.limits.at("r_knee");
  EXPECT_EQ(r_knee.lower, -0.5);
  EXPECT_EQ(r_knee.upper, 2.5);
  EXPECT_EQ(r_knee.velocity, 6.0);
  EXPECT_EQ(r_knee.effort, 2.0);
  // A joint's own bound replaces the one from "all": only the combination must be ordered.
  const Problem q = parse_text(
      std::string(kModel) + "limits: {all: {lower: 1, upper: 2}, l_knee: {lower: 0, upper: 0.5}}");
  EXPECT_EQ(q.limits.at("l_knee").upper, 0.5);
}

TEST(ProblemFile, LocksKeepFileOrder) {
  const Problem p = parse_text(
      "model: {urdf: hoap3.urdf, root: l_sole, tip: r_sole, "
      "locks: {r_hip_yaw: 0.1, l_hip_yaw: -0.2, a_joint: 0}}");
  ASSERT_EQ(p.model.locks.size(), 3u);
  EXPECT_EQ(p.model.locks[0], std::make_pair(std::string("r_hip_yaw"), 0.1));
  EXPECT_EQ(p.model.locks[1], std::make_pair(std::string("l_hip_yaw"), -0.2));
  EXPECT_EQ(p.model.locks[2], std::make_pair(std::string("a_joint"), 0.0));
}

TEST(ProblemFile, AcceptedInertiasAreAListOfLinksInFileOrder) {
  const Problem p = parse_text(
      "model: {urdf: hoap3.urdf, root: l_sole, tip: r_sole, accept_inertia: [r_hand, l_hand]}");
  EXPECT_EQ(p.model.accept_inertia, (std::vector<std::string>{"r_hand", "l_hand"}));
  EXPECT_TRUE(parse_text(kModel).model.accept_inertia.empty());
  const std::string prefix =
      "model: {urdf: hoap3.urdf, root: l_sole, tip: r_sole, accept_inertia: ";
  EXPECT_NE(user_error([&] {
              parse_text(prefix + "r_hand}");
            }).find("model.accept_inertia: expected a list of link names"),
            std::string::npos);
  EXPECT_NE(user_error([&] {
              parse_text(prefix + "[r_hand, r_hand]}");
            }).find("model.accept_inertia[1]: expected a link name not listed before"),
            std::string::npos);
  EXPECT_NE(user_error([&] {
              parse_text(prefix + "[[r_hand]]}");
            }).find("model.accept_inertia[0]: expected a link name"),
            std::string::npos);
}

TEST(ProblemFile, UrdfResolvesRelativeToTheFileAndIsNormal) {
  const Problem p =
      parse_problem(YAML::Load("model: {urdf: ../hoap3/./hoap3.urdf, root: l_sole, tip: r_sole}"),
                    "x.yaml", kHoap3Dir);
  EXPECT_EQ(p.model.urdf, (fs::path(kHoap3Dir) / "hoap3.urdf").lexically_normal().string());
  // An absolute path is kept; the base directory does not matter.
  const std::string absolute = kSource + "/models/test/pendulum2.urdf";
  const Problem q = parse_problem(YAML::Load("model: {urdf: '" + absolute + "', root: a, tip: b}"),
                                  "x.yaml", "/nonexistent");
  EXPECT_EQ(q.model.urdf, fs::path(absolute).lexically_normal().string());
  // Read from a file, the base is the file's directory (tests/runtime/problem/problems here).
  const std::string message =
      user_error([] { read_problem_file(kProblemsDir + "/model_urdf_not_found.yaml"); });
  EXPECT_NE(message.find((fs::path(kProblemsDir) / "no_such_robot.urdf").string()),
            std::string::npos)
      << message;
}

TEST(ProblemFile, MessagesGiveLineAndColumn) {
  const std::string path = kProblemsDir + "/duration_inverted.yaml";
  EXPECT_EQ(user_error([&] { read_problem_file(path); }),
            path + ":6:11: duration: expected [min, max] with 0 < min < max (seconds), got [2, 1]");
  const std::string nested = kProblemsDir + "/unknown_nested_key.yaml";
  EXPECT_EQ(user_error([&] { read_problem_file(nested); }),
            nested + ":8:3: discretisation.splts: unknown key; hint: did you mean splits?");
}

TEST(ProblemFile, UnknownKeyWithoutANearMissListsTheKeys) {
  const std::string message =
      user_error([] { parse_text(std::string(kModel) + "solver: {fancy: 1}"); });
  EXPECT_NE(message.find("inline.yaml:2:10: solver.fancy: unknown key; hint: the keys in solver "
                         "are tol, max_iterations, restarts, margin, start, stall_change, "
                         "stall_hover and stall_hover_below"),
            std::string::npos)
      << message;
}

TEST(ProblemFile, DefaultControlPointsTooFewForTheDegree) {
  const std::string message =
      user_error([] { parse_text(std::string(kModel) + "trajectory: {degree: 5}"); });
  EXPECT_NE(message.find("trajectory.control_points: expected at least degree + 1 = 6, got 4 "
                         "(the default)"),
            std::string::npos)
      << message;
}

TEST(ProblemFile, ContinuityConditions) {
  const Problem p = parse_text(std::string(kModel) +
                               "trajectory: {control_points: 6, cyclic: periodic}\n"
                               "boundary: {rest: true}\n");
  EXPECT_EQ(p.cyclic, CyclicMode::Periodic);
  EXPECT_EQ(p.rest_order, 1);
  EXPECT_EQ(parse_text(kModel).rest_order, 0);
  const Problem q = parse_text(std::string(kModel) +
                               "trajectory: {control_points: 7, cyclic: none}\n"
                               "boundary: {rest: true, rest_acceleration: true}\n");
  EXPECT_EQ(q.cyclic, CyclicMode::None);
  EXPECT_EQ(q.rest_order, 2);
  EXPECT_EQ(parse_text(std::string(kModel) + "boundary: {rest: false}\n").rest_order, 0);
}

TEST(ProblemFile, DefaultControlPointsTooFewForRest) {
  const std::string message =
      user_error([] { parse_text(std::string(kModel) + "boundary: {rest: true}"); });
  EXPECT_NE(message.find("trajectory.control_points: expected at least 5 for cyclic mirror and "
                         "boundary.rest"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("got 4 (the default)"), std::string::npos) << message;
  const std::string acceleration = user_error([] {
    parse_text(std::string(kModel) +
               "trajectory: {control_points: 6}\nboundary: {rest: true, rest_acceleration: true}");
  });
  EXPECT_NE(acceleration.find("trajectory.control_points: expected at least 7"), std::string::npos)
      << acceleration;
}

// frames: in file order, xyz and rpy 0 unless given; the key path they came from is kept for the
// chain builder's messages (a parent that is not a link is only known once the URDF is read).
TEST(ProblemFile, FramesAreReadInOrderWithDefaults) {
  const Problem p = parse_text(
      "model: {urdf: hoap3.urdf, root: stance, tip: swing}\n"
      "frames:\n"
      "  swing: {parent: r_foot, xyz: [0.01, -0.0, -0.04], rpy: [0.1, -0.2, 0.3]}\n"
      "  stance: {parent: l_foot}\n");
  ASSERT_EQ(p.model.frames.size(), 2u);
  EXPECT_EQ(p.model.frames[0].name, "swing");
  EXPECT_EQ(p.model.frames[0].parent, "r_foot");
  EXPECT_EQ(p.model.frames[0].xyz, (std::array<double, 3>{0.01, -0.0, -0.04}));
  EXPECT_EQ(p.model.frames[0].rpy, (std::array<double, 3>{0.1, -0.2, 0.3}));
  EXPECT_EQ(p.model.frames[1].name, "stance");
  EXPECT_EQ(p.model.frames[1].xyz, (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_EQ(p.model.frames[1].rpy, (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_EQ(p.model.frames_key, "frames");
  EXPECT_EQ(p.model.source, "inline.yaml");
  EXPECT_TRUE(parse_text(kModel).model.frames.empty());
}

TEST(ProblemFile, FileThatCannotBeRead) {
  const std::string missing = kProblemsDir + "/does_not_exist.yaml";
  const std::string message = user_error([&] { read_problem_file(missing); });
  EXPECT_EQ(
      message.rfind(missing + ": (file): expected a readable problem file, got cannot open", 0), 0u)
      << message;
  EXPECT_NE(user_error([] { read_problem_file(kProblemsDir); }).find("a directory"),
            std::string::npos);
}

// Found by fuzzing (tests/fuzz/corpus/problem/finding-*): yaml-cpp 0.7's LoadAll never returns
// on a ',' at a document's top level; the reader stops there with a message instead (issue 17).
TEST(ProblemFile, AStrayCommaIsAnErrorNotAHang) {
  for (const char* text : {",\n", ", modip: r_solat\n", "model: {urdf: a}\n[a], b\n"}) {
    const std::string message = user_error([&] { parse_problem_text(text, "c.yaml", kHoap3Dir); });
    EXPECT_NE(message.find("c.yaml:"), std::string::npos) << text << ": " << message;
    EXPECT_NE(message.find("expected valid YAML"), std::string::npos) << text << ": " << message;
  }
  const std::string two = user_error([] { parse_problem_text("a: 1\n---\nb: 2\n", "t.yaml", ""); });
  EXPECT_NE(two.find("t.yaml:2:1: (document): expected one YAML document, got 2 documents"),
            std::string::npos)
      << two;
}

// Values built from aliases are quoted no further than a message shows (docs/LIMITS.md): ten
// levels of ten aliases would otherwise render 10^10 scalars.
TEST(ProblemFile, AliasesAreNotExpandedIntoMessages) {
  std::string value = "&a0 [x, x, x, x, x, x, x, x, x, x]";
  for (int i = 1; i < 10; ++i) {
    std::string level = "&a" + std::to_string(i) + " [" + value;
    for (int j = 1; j < 10; ++j) level += ", *a" + std::to_string(i - 1);
    value = level + "]";
  }
  const std::string text = std::string(kModel) + "duration: " + value + "\n";
  const std::string message = user_error([&] { parse_problem_text(text, "a.yaml", kHoap3Dir); });
  EXPECT_NE(message.find("a.yaml"), std::string::npos) << message;
  EXPECT_LT(message.size(), 400u) << message;
}

struct Malformed {
  const char* file;  // in tests/runtime/problem/problems, without .yaml
  const char* text;  // part of the message, starting with the key path
};

class MalformedProblem : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedProblem, GivesUserErrorNamingFileAndKey) {
  const Malformed& m = GetParam();
  const std::string path = kProblemsDir + "/" + m.file + ".yaml";
  const std::string message = user_error([&] { read_problem_file(path); });
  ASSERT_FALSE(message.empty()) << path << " was accepted";
  EXPECT_EQ(message.rfind(path, 0), 0u) << message;  // the file name first
  EXPECT_NE(message.find(std::string(": ") + m.text), std::string::npos)
      << "message: " << message << "\nwanted:  " << m.text;
}

// clang-format off
const Malformed kMalformed[] = {
    {"unknown_top_key", "discretization: unknown key; hint: did you mean discretisation?"},
    {"unknown_nested_key", "discretisation.splts: unknown key; hint: did you mean splits?"},
    {"unknown_pose_key", "boundary.start.pich: unknown key; hint: did you mean pitch?"},
    {"duplicate_key", "cost: duplicate key (first given at line 6)"},
    {"duration_inverted", "duration: expected [min, max] with 0 < min < max (seconds), got [2, 1]"},
    {"duration_scalar", "duration: expected [min, max] with 0 < min < max (seconds), got '3'"},
    {"duration_zero_min", "duration: expected [min, max] with 0 < min < max (seconds), got [0, 1]"},
    {"clearance_not_number", "clearance: expected a number (metres), got 'abc'"},
    {"infinite_number",
     "clearance: expected a number (metres), got '.inf'; hint: numbers must be finite"},
    {"boundary_quoted_number",
     "boundary.end.x: expected a number, got '0.05'; hint: quoted values are strings"},
    {"degree_zero", "trajectory.degree: expected an integer from 1 to 20, got '0'"},
    {"control_points_too_few",
     "trajectory.control_points: expected at least degree + 1 = 4, got '3'"},
    {"cyclic_unknown",
     "trajectory.cyclic: expected one of mirror, periodic or none, got 'mirrored'; hint: did you "
     "mean mirror?"},
    {"periodic_too_few",
     "trajectory.control_points: expected at least 4 for cyclic periodic (the end conditions fix "
     "3 per joint, one must be free), got 3; hint: raise trajectory.control_points to 4"},
    {"rest_periodic_too_few",
     "trajectory.control_points: expected at least 5 for cyclic periodic and boundary.rest (the "
     "end conditions fix 4 per joint, one must be free), got 4; hint: raise "
     "trajectory.control_points to 5"},
    {"rest_not_boolean", "boundary.rest: expected one of false or true, got 'yes'"},
    {"rest_acceleration_without_rest",
     "boundary.rest_acceleration: expected rest_acceleration together with boundary.rest: true, "
     "got true without it"},
    {"model_missing_urdf",
     "model.urdf: expected a path to the URDF file, got nothing (the key is missing)"},
    {"model_urdf_not_found",
     "model.urdf: expected an existing URDF file (relative to the problem file's directory), "
     "got 'no_such_robot.urdf'"},
    {"model_plane_unknown", "model.plane: expected one of sagittal or none, got 'coronal'"},
    {"model_not_mapping", "model: expected a mapping, got '../../../../models/hoap3/hoap3.urdf'"},
    {"model_lock_not_number", "model.locks.l_hip_yaw: expected a number, got 'straight'"},
    {"frames_not_mapping",
     "frames: expected a mapping from frame names to {parent, xyz, rpy}, got [stance_sole]"},
    {"frames_missing_parent",
     "frames.stance_sole.parent: expected a link or frame name, got nothing (the key is missing)"},
    {"frames_unknown_key", "frames.stance_sole.xzy: unknown key; hint: did you mean xyz?"},
    {"frames_xyz_two_numbers",
     "frames.stance_sole.xyz: expected [x, y, z] (metres), got [0.0, -0.04]"},
    {"frames_rpy_not_finite",
     "frames.stance_sole.rpy[1]: expected a number, got '.nan'; hint: numbers must be finite"},
    {"limits_lower_above_upper", "limits.l_knee: expected lower < upper, got lower 1, upper 0.5"},
    {"limits_negative_velocity", "limits.all.velocity: expected a number > 0 (rad/s or m/s), got -5"},
    {"limits_unknown_field", "limits.l_knee.efort: unknown key; hint: did you mean effort?"},
    {"limits_conflict_with_all",
     "limits.l_knee: expected lower < upper (with the values from limits.all), got lower 0, "
     "upper -0.5"},
    {"limits_star", "limits.*: expected a joint name or all, got '*'; hint: write all"},
    {"zmp_inverted",
     "zmp.x: expected [min, max] with min < max (metres, root frame), got [0.068, -0.04]"},
    {"zmp_no_bounds", "zmp: expected bounds x, y or both, got neither"},
    {"zmp_form_unknown",
     "zmp.form: expected one of ratio or ratio_free, got 'ratio-free'; hint: did you mean "
     "ratio_free?"},
    {"contact_normal_min_zero",
     "contact.normal_min: expected a force > 0 in newtons, or a percentage of the robot's weight "
     "in (0%, 100%], got 0"},
    {"contact_normal_min_percent_over",
     "contact.normal_min: expected a force > 0 in newtons, or a percentage of the robot's weight "
     "in (0%, 100%], got 150"},
    {"contact_normal_min_text",
     "contact.normal_min: expected a force > 0 in newtons, or a percentage of the robot's weight "
     "in (0%, 100%], got 'half'"},
    {"cost_unknown", "cost: expected one of time or energy, got 'speed'"},
    {"method_unknown", "discretisation.method: expected one of classical or safe, got 'exact'"},
    {"grid_too_small", "discretisation.grid: expected an integer from 2 to 10000, got '1'"},
    {"splits_not_integer", "discretisation.splits: expected an integer from 1 to 1048576, got '12.5'"},
    {"order_too_high", "discretisation.order: expected an integer from 1 to 4, got '5'"},
    {"discretisation_tol_negative", "discretisation.tol: expected a number >= 0, got -0.001"},
    {"solver_tol_zero", "solver.tol: expected a number > 0, got 0"},
    {"solver_iterations_text", "solver.max_iterations: expected an integer >= 1, got 'many'"},
    {"solver_restarts_negative", "solver.restarts: expected an integer >= 0, got '-1'"},
    {"solver_start_unknown", "solver.start: expected one of random or classical, got 'grid'"},
    {"solver_stall_change_too_large", "solver.stall_change: expected a number in (0, 0.01], got 0.5"},
    {"solver_stall_hover_below_zero",
     "solver.stall_hover_below: expected a number in (0, 0.01], got 0"},
    {"swing_lift_below_clearance",
     "swing.lift: expected a height above the clearance (metres), got 0.25"},
    {"swing_lift_window_inverted",
     "swing.lift_window: expected [from, to] with 0 <= from <= to <= 1 (normalised time), got "
     "[0.7, 0.3]"},
    {"seed_negative", "seed: expected a non-negative integer, got '-1'"},
    {"top_level_list", "(document): expected a mapping (the problem's keys), got [model, cost]"},
    {"syntax_error", "(document): expected valid YAML, got "},
    {"empty", "(document): expected a mapping (the problem's keys), got nothing"},
    {"two_documents", "(document): expected one YAML document, got 2 documents"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Files, MalformedProblem, ::testing::ValuesIn(kMalformed),
                         [](const ::testing::TestParamInfo<Malformed>& info) {
                           return std::string(info.param.file);
                         });

TEST(ProblemFile, EveryMalformedFileIsTested) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kProblemsDir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string stem = entry.path().stem().string();
    bool listed = false;
    for (const Malformed& m : kMalformed) listed = listed || stem == m.file;
    EXPECT_TRUE(listed) << entry.path() << " has no expected message";
  }
  EXPECT_EQ(files, std::size(kMalformed));
}

}  // namespace
}  // namespace safemotion
