// How a safe solve of the main job (models/hoap3/step5cm_physical.yaml) starts and stops
// (runtime/planner/ipopt_solver.hpp): it begins with the classical start's Hessian model; the
// stall rule finds slowed candidates (the same motion a little slower) that meet every planning
// row; and a hover window below the best candidate stops it sooner, near the same duration.
// One plan of the shipped file, shared, and a few solves beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "runtime/planner/plan.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/problem/problem_file.hpp"
#include "step_problem.hpp"

namespace safemotion::planner {
namespace {

class StallRule : public ::testing::Test {
 protected:
  static Problem problem;
  static std::unique_ptr<ModelWithKernels> mk;
  static std::unique_ptr<PlanResult> shipped;

  static void SetUpTestSuite() {
    problem = read_problem_file(std::string(SAFEMOTION_SOURCE_DIR) +
                                "/models/hoap3/step5cm_physical.yaml");
    mk = std::make_unique<ModelWithKernels>(testing::step_model(problem));
    shipped = std::make_unique<PlanResult>(plan(problem, *mk));
  }
  static void TearDownTestSuite() {
    shipped.reset();
    mk.reset();
  }

  /// The safe solve of the shipped plan again from its classical start's point.
  static SolveOutcome safe_solve(const IpoptSettings& settings, const DenseBfgs* hessian) {
    const std::unique_ptr<PlannerNlp> nlp = planning_nlp(problem, *mk, MethodKind::Safe);
    return solve_with_ipopt(*nlp, shipped->classical_start->x, settings, hessian);
  }
};

Problem StallRule::problem;
std::unique_ptr<ModelWithKernels> StallRule::mk;
std::unique_ptr<PlanResult> StallRule::shipped;

TEST_F(StallRule, TheSafeSolveBeginsWithTheClassicalStartsHessian) {
  ASSERT_TRUE(shipped->certified) << shipped->message;
  ASSERT_TRUE(shipped->classical_start.has_value());
  ASSERT_TRUE(shipped->classical_start->hessian.has_value());
  const DenseBfgs* learnt = learnt_hessian(shipped->classical_start);
  ASSERT_EQ(learnt, &*shipped->classical_start->hessian);
  EXPECT_EQ(shipped->document->extra["solver"]["start"]["hessian_handed_on"], true);

  // The same solve again, with that model and with the identity: the first is the plan's.
  const IpoptSettings settings = solver_settings(problem, learnt->size(), {});
  const SolveOutcome again = safe_solve(settings, learnt), fresh = safe_solve(settings, nullptr);
  EXPECT_EQ(again.x, shipped->solve.x);
  EXPECT_EQ(again.iterations, shipped->solve.iterations);
  EXPECT_NE(fresh.x, shipped->solve.x);

  // A start that did not converge hands nothing on.
  std::optional<SolveOutcome> failed = shipped->classical_start;
  failed->converged = false;
  EXPECT_EQ(learnt_hessian(failed), nullptr);
  EXPECT_EQ(learnt_hessian(std::nullopt), nullptr);
}

TEST_F(StallRule, SlowedCandidatesMeetEveryPlanningRow) {
  ASSERT_EQ(shipped->solve.status, "solved_stalled");
  EXPECT_GT(shipped->solve.slowed_candidates, 0);
  EXPECT_EQ(shipped->document->extra["solver"]["stall_rule"]["slowed_candidates"],
            shipped->solve.slowed_candidates);

  // The plan returned is a slowed candidate: it meets every row the solver was given (with the
  // margin) to the stall rule's tolerance, every equality, and the variable bounds.
  EXPECT_TRUE(shipped->solve.x_slowed);
  const std::unique_ptr<PlannerNlp> nlp = planning_nlp(problem, *mk, MethodKind::Safe);
  std::vector<double> g(static_cast<size_t>(nlp->num_constraints())), lo, hi;
  ASSERT_TRUE(nlp->constraints(shipped->solve.x.data(), g.data()));
  nlp->variable_bounds(lo, hi);
  for (size_t k = 0; k < lo.size(); ++k) {
    EXPECT_GE(shipped->solve.x[k], lo[k]) << "variable " << k;
    EXPECT_LE(shipped->solve.x[k], hi[k]) << "variable " << k;
  }
  nlp->constraint_bounds(lo, hi);
  const IpoptSettings settings = solver_settings(problem, nlp->num_variables(), {});
  for (size_t i = 0; i < g.size(); ++i) {
    if (lo[i] == hi[i])
      EXPECT_LE(std::abs(g[i] - hi[i]), settings.constr_viol_tol) << "row " << i;
    else
      EXPECT_LE(g[i], hi[i] + settings.stall_constr_viol * std::max(1.0, std::abs(hi[i])))
          << "row " << i;
  }

  // Without slowed factors, none is found.
  IpoptSettings none = settings;
  none.slowed_factors.clear();
  none.max_iterations = shipped->solve.iterations;
  none.restarts = 0;
  const SolveOutcome plain = safe_solve(none, learnt_hessian(shipped->classical_start));
  EXPECT_EQ(plain.slowed_candidates, 0);
  EXPECT_FALSE(plain.x_slowed);
  // It either does not stop in as many iterations or stops at a costlier plan: the slowed
  // candidates are what the shipped plan gains.
  EXPECT_TRUE(plain.status == "max_iterations" || plain.cost > shipped->solve.cost)
      << plain.status << ", cost " << plain.cost << " against " << shipped->solve.cost;
}

TEST_F(StallRule, AWindowBelowTheBestStopsSoonerNearTheSameDuration) {
  Problem symmetric = problem;
  symmetric.solver.stall_hover_below.reset();  // as stall_hover, 1e-4
  const PlanResult r = plan(symmetric, *mk);
  ASSERT_TRUE(r.certified) << r.message;
  EXPECT_EQ(r.document->extra["solver"]["stall_rule"]["hover_below"], 1e-4);
  EXPECT_EQ(shipped->document->extra["solver"]["stall_rule"]["hover_below"], 1e-3);
  EXPECT_LT(shipped->solve.iterations, r.solve.iterations);
  EXPECT_LE(shipped->solve.cost, r.solve.cost * (1.0 + 2e-3));
}

}  // namespace
}  // namespace safemotion::planner
