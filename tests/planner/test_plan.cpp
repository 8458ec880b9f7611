// End to end: the paper's 5 cm step by both methods and both costs, certification, the dense
// check, the written file (boundary pose, independent verification), repeatability, and
// solver failures. Safe tests use N_b = 16 natural sub-intervals (or Taylor order 2 with
// N_b = 8), not the paper's 128, to keep each test within a second or two.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "frontend/errors.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/plan.hpp"
#include "runtime/trajectory/trajectory_file.hpp"
#include "step_problem.hpp"

namespace safemotion::planner {
namespace {

namespace fs = std::filesystem;
using testing::step_model;
using testing::step_problem;

struct TempDir {
  fs::path path;
  TempDir() {
    path =
        fs::temp_directory_path() /
        ("safemotion_planner_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

Problem small(MethodKind method, CostKind cost) {
  Problem p = step_problem(method, cost);
  p.discretisation.splits = 16;
  p.seed = 7;
  return p;
}

/// The tip pose of a trajectory file at s, from the runtime alone (file, model, double kernel).
double pose_residual_at(const TrajectoryDocument& doc, const ModelWithKernels& mk, double s,
                        PoseComponent c, double target) {
  const KernelSet& k = *mk.kernels;
  const TrajectorySample x = doc.trajectory.sample(s);
  std::vector<double> in = x.q, out(static_cast<size_t>(k.outputs()));
  in.insert(in.end(), x.qd.begin(), x.qd.end());
  in.insert(in.end(), x.qdd.begin(), x.qdd.end());
  k.values(in.data(), out.data());
  return pose_residual(c, pose_component(c, true, k.layout, out.data(), nullptr), target);
}

/// Writes the result, reads it back and checks the boundary pose at both ends to 1e-8 and the
/// independent verification. Returns the verification.
Verification check_file(const PlanResult& r, const Problem& p, const TempDir& dir,
                        const Problem* trusted = nullptr) {
  const std::string path = (dir.path / "traj.json").string();
  write_plan(path, r);
  const TrajectoryDocument doc = read_trajectory_file(path);
  EXPECT_EQ(doc.model.urdf, fs::path(p.model.urdf).lexically_relative(dir.path).string());
  const ModelWithKernels file_mk =
      load_model_with_kernels(doc.model, dir.path.string(), path, shipped_kernels());
  const PoseTarget* targets[2] = {&p.start, &p.end};
  for (int e = 0; e < 2; ++e) {
    const double s = e == 0 ? 0.0 : 1.0;
    EXPECT_LE(std::fabs(pose_residual_at(doc, file_mk, s, PoseComponent::X, *targets[e]->x)), 1e-8)
        << "x at s = " << s;
    EXPECT_LE(std::fabs(pose_residual_at(doc, file_mk, s, PoseComponent::Z, *targets[e]->z)), 1e-8)
        << "z at s = " << s;
    EXPECT_LE(
        std::fabs(pose_residual_at(doc, file_mk, s, PoseComponent::Pitch, *targets[e]->pitch)),
        1e-8)
        << "pitch at s = " << s;
  }
  for (const char* block : {"problem", "method", "solver", "certificate", "dense_check"})
    EXPECT_TRUE(doc.extra.contains(block)) << block;
  EXPECT_EQ(doc.extra["solver"]["status"], r.solve.status);
  EXPECT_EQ(doc.extra["solver"]["end_equalities_implied"], true);
  return verify_trajectory(doc, file_mk, path, 100000, {}, trusted);
}

void expect_solved(const PlanResult& r) {
  EXPECT_TRUE(r.solve.converged) << r.message;
  EXPECT_TRUE(r.solve.status == "solved" || r.solve.status == "solved_to_acceptable_level" ||
              r.solve.status == "solved_stalled")
      << r.solve.status;
  EXPECT_EQ(r.exit_code, 0) << r.message;
  ASSERT_TRUE(r.document.has_value());
  ASSERT_TRUE(r.certificate.has_value());
  ASSERT_TRUE(r.dense.has_value());
  EXPECT_GT(r.solve.iterations, 0);
  EXPECT_GT(r.counters.constraint_evaluations, 0);
}

TEST(Plan, ClassicalTimeSolves) {
  const Problem p = small(MethodKind::Classical, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  const PlanResult r = plan(p, mk);
  expect_solved(r);
  EXPECT_NEAR(r.solve.cost, r.document->trajectory.duration(), 1e-12);
  TempDir dir;
  check_file(r, p, dir);
}

TEST(Plan, SafeTimeSolvesCertifiesAndVerifies) {
  Problem p = small(MethodKind::Safe, CostKind::Time);
  // Looser than the URDF's 5 rad/s: the plan keeps it, and so does verify when it is given the
  // problem file, but verify on its own checks the URDF's limit and refuses the loosening.
  p.limits["*"].velocity = 6.0;
  const ModelWithKernels mk = step_model(p);
  const PlanResult r = plan(p, mk);
  expect_solved(r);
  EXPECT_TRUE(r.certified) << r.certificate->failure;
  EXPECT_FALSE(r.dense->violated);
  for (const CertificateEntry& e : r.certificate->entries) EXPECT_LE(e.bound, e.limit);
  EXPECT_EQ(r.certificate->entries.size(), 5 * r.constraints.size());
  EXPECT_GT(r.counters.interval_evaluations, 0);
  TempDir dir;
  const Verification v = check_file(r, p, dir, &p);
  EXPECT_TRUE(v.certified) << v.report.dump(2);
  EXPECT_FALSE(v.dense.violated);
  EXPECT_EQ(v.dense.samples, 100000);
  bool saw_velocity = false;
  for (const Constraint& c : v.constraints)
    if (c.kind == "velocity") {
      EXPECT_EQ(c.limit, 6.0) << c.name;
      saw_velocity = true;
    }
  EXPECT_TRUE(saw_velocity);

  const Verification untrusted = check_file(r, p, dir);
  EXPECT_FALSE(untrusted.certified) << untrusted.report.dump(2);
  EXPECT_EQ(untrusted.report["integrity"]["loosened"].size(), mk.model.joints.size());
  for (const Constraint& c : untrusted.constraints)
    if (c.kind == "velocity") {
      EXPECT_EQ(c.limit, 5.0) << c.name;
    }
}

// The energy-minimum of T in [1, 5] is the shortest step, T = 1, with E = 0.114765 for both
// methods (docs/RESULTS.md): a solve that stops early (as a broken stall rule did, at 0.133)
// misses it.
constexpr double kEnergyMinimum = 0.114765;

TEST(Plan, ClassicalEnergySolves) {
  const Problem p = small(MethodKind::Classical, CostKind::Energy);
  const ModelWithKernels mk = step_model(p);
  const PlanResult r = plan(p, mk);
  expect_solved(r);
  EXPECT_NEAR(r.solve.cost, kEnergyMinimum, 1e-5);
  TempDir dir;
  const Verification v = check_file(r, p, dir);
  // The paper's point: the classical optimum meets the limits at the grid points only.
  EXPECT_TRUE(r.dense->violated);
  EXPECT_FALSE(v.certified);
}

TEST(Plan, SafeEnergySolvesCertifiesAndVerifies) {
  Problem p = small(MethodKind::Safe, CostKind::Energy);
  p.discretisation.form = "taylor";
  p.discretisation.order = 2;
  p.discretisation.splits = 8;
  const ModelWithKernels mk = step_model(p);
  const PlanResult r = plan(p, mk);
  expect_solved(r);
  // Within 0.2 %: the safe rows' enclosures (Taylor order 2, N_b = 8 here) overestimate, so the
  // safe feasible set is a little smaller than the classical one.
  EXPECT_GE(r.solve.cost, kEnergyMinimum - 1e-5);
  EXPECT_LT(r.solve.cost, kEnergyMinimum * 1.002);
  EXPECT_TRUE(r.certified) << r.certificate->failure;
  EXPECT_FALSE(r.dense->violated);
  TempDir dir;
  const Verification v = check_file(r, p, dir);
  EXPECT_TRUE(v.certified) << v.report.dump(2);
}

// The paper's phenomenon (figures 2 and 5): a classical time-minimum 7 cm step on a 10-point
// grid meets every limit at the nodes and breaks one between them. With the assumed 5 rad/s
// (models/hoap3/README.md) the optimum is velocity-bound, and a one-segment cubic's velocity
// peaks at s = 0 and 1, which are nodes of every grid: no violation (docs/RESULTS.md). With
// 50 rad/s the torque and ZMP rows bind inside the step and the dense check finds a violation
// between two nodes.
TEST(Plan, ClassicalSevenCmOnTenNodesViolatesBetweenThem) {
  Problem p = step_problem(MethodKind::Classical, CostKind::Time, 0.07);
  p.duration = {0.01, 3.0};
  p.discretisation.grid = 10;
  p.limits["*"].velocity = 50.0;  // "all" in a problem file
  p.seed = 1;
  const ModelWithKernels mk = step_model(p);
  const PlanResult r = plan(p, mk);
  ASSERT_TRUE(r.solve.converged) << r.message;
  ASSERT_TRUE(r.dense.has_value());
  EXPECT_TRUE(r.dense->violated);
  EXPECT_FALSE(r.certified);
  double excess = 0.0, at = 0.0;
  std::string name;
  for (size_t i = 0; i < r.constraints.size(); ++i)
    if (r.dense->items[i].worst - r.constraints[i].limit > excess) {
      excess = r.dense->items[i].worst - r.constraints[i].limit;
      at = r.dense->items[i].at;
      name = r.constraints[i].name;
    }
  ASSERT_GT(excess, 0.0);
  const double node = std::round(at * 9.0) / 9.0;
  EXPECT_GT(std::abs(at - node), 1e-3) << name << " exceeds its limit at a node, s = " << at;
  std::printf("classical 7 cm, 10 nodes: T = %.6f s; worst violation %s by %.4g at s = %.4f\n",
              r.document->trajectory.duration(), name.c_str(), excess, at);
}

TEST(Plan, SameSeedRepeatsBitForBit) {
  const Problem p = small(MethodKind::Safe, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  const PlanResult a = plan(p, mk), b = plan(p, mk);
  ASSERT_TRUE(a.document && b.document);
  EXPECT_EQ(a.x0, b.x0);
  EXPECT_EQ(a.solve.x, b.solve.x);
  EXPECT_EQ(a.solve.iterations, b.solve.iterations);
  EXPECT_EQ(a.counters.interval_evaluations, b.counters.interval_evaluations);
  Problem q = p;
  q.seed = 8;
  EXPECT_NE(plan(q, mk).x0, a.x0);
}

TEST(Plan, SolverFailureGivesAStatusAndNoFile) {
  Problem p = small(MethodKind::Safe, CostKind::Time);
  p.solver.max_iterations = 1;
  const ModelWithKernels mk = step_model(p);
  const PlanResult r = plan(p, mk);
  EXPECT_EQ(r.status, "max_iterations");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(r.document.has_value());
  EXPECT_NE(r.message.find("max_iterations"), std::string::npos) << r.message;
  EXPECT_EQ(r.solve.restarts, 1) << "the default: one more start after Ipopt gives up";
  EXPECT_EQ(r.solve.iterations, 2) << "iterations add up over the starts";
  EXPECT_NE(r.message.find("after 2 iterations in 2 starts"), std::string::npos) << r.message;
  TempDir dir;
  const fs::path path = dir.path / "traj.json";
  EXPECT_THROW(write_plan(path.string(), r), UserError);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(Plan, RestartsCountAndAddUp) {
  Problem p = small(MethodKind::Safe, CostKind::Time);
  p.solver.max_iterations = 1;
  const ModelWithKernels mk = step_model(p);
  for (int restarts : {0, 3}) {
    p.solver.restarts = restarts;
    const PlanResult r = plan(p, mk);
    EXPECT_EQ(r.status, "max_iterations");
    EXPECT_EQ(r.solve.restarts, restarts);
    EXPECT_EQ(r.solve.iterations, 1 + restarts);
  }
}

TEST(Plan, ARestartGoesOnFromWhereTheLastStartStopped) {
  // 25 iterations per start cannot reach the optimum from the seed's guess; starting over
  // from it each time would never converge.
  Problem p = small(MethodKind::Safe, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  const PlanResult whole = plan(p, mk);
  ASSERT_TRUE(whole.solve.converged) << whole.status;
  ASSERT_GT(whole.solve.iterations, 25);
  p.solver.max_iterations = 25;
  p.solver.restarts = 30;
  const PlanResult pieces = plan(p, mk);
  ASSERT_TRUE(pieces.solve.converged) << pieces.status << " after " << pieces.solve.iterations;
  EXPECT_GE(pieces.solve.restarts, 1);
  EXPECT_TRUE(pieces.certified) << pieces.message;
  EXPECT_NEAR(pieces.solve.cost, whole.solve.cost, 1e-6 * whole.solve.cost);
}

TEST(Plan, BadLimitNameIsAUserError) {
  Problem p = small(MethodKind::Classical, CostKind::Time);
  p.source = "step.yaml";
  p.limits["r_knees"].effort = 1.0;
  const ModelWithKernels mk = step_model(p);
  try {
    plan(p, mk);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("step.yaml: limits.r_knees"), std::string::npos)
        << e.what();
  }
}

TEST(Verify, WorksOnAFileWithoutPlannerBlocks) {
  const std::string path = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/reference_step.json";
  const TrajectoryDocument doc = read_trajectory_file(path);
  const ModelWithKernels mk = load_model_with_kernels(
      doc.model, fs::path(path).parent_path().string(), path, shipped_kernels());
  const Verification v = verify_trajectory(doc, mk, path, 20000);
  EXPECT_EQ(v.dense.samples, 20000);
  ASSERT_EQ(v.report["constraints"].size(), v.constraints.size());
  EXPECT_FALSE(v.report.contains("file_certificate"));
  // Its notes: ZMP in [-0.0001, 0.0252], |qd| <= 4.01, |torque| <= 2.99: inside the limits.
  EXPECT_TRUE(v.certified) << v.report.dump(2);
}

}  // namespace
}  // namespace safemotion::planner
