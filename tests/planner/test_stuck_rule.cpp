// The stuck rule (IpoptSettings::stuck_iterations): a solve that makes no step for that many
// iterations in a row stops as "stuck", counts as giving up, and starts again when restarts are
// allowed. Its trigger, a step of at most stuck_step under a regularisation of at least
// stuck_regularization, is set here so that every iteration counts (then the rule must stop at
// exactly that many), or never (then HS071 solves as usual).
#include <gtest/gtest.h>

#include <limits>

#include "hs071.hpp"
#include "runtime/planner/ipopt_solver.hpp"

namespace safemotion::planner {
namespace {

using testing::Hs071;

IpoptSettings every_iteration_counts(int iterations, int restarts) {
  IpoptSettings s;
  s.stuck_iterations = iterations;
  s.stuck_step = std::numeric_limits<double>::infinity();
  s.stuck_regularization = 0.0;
  s.restarts = restarts;
  return s;
}

TEST(StuckRule, StopsAfterThatManyIterationsWithoutAStep) {
  Hs071 nlp;
  const SolveOutcome out =
      solve_with_ipopt(nlp, {1.0, 5.0, 5.0, 1.0}, every_iteration_counts(4, 0));
  EXPECT_EQ(out.status, "stuck");
  EXPECT_TRUE(out.stuck);
  EXPECT_FALSE(out.converged);
  // Ipopt's callback sees iterations 0, 1, 2, 3: the fourth in a row stops it.
  EXPECT_EQ(out.iterations, 3);
}

TEST(StuckRule, AStuckSolveStartsAgainFromWhereItGotTo) {
  Hs071 nlp;
  const SolveOutcome out =
      solve_with_ipopt(nlp, {1.0, 5.0, 5.0, 1.0}, every_iteration_counts(4, 2));
  EXPECT_EQ(out.status, "stuck");
  EXPECT_EQ(out.restarts, 2);
  EXPECT_EQ(out.iterations, 9);  // 3 in each of the 3 starts
}

TEST(StuckRule, ASolveThatMovesIsNotStuck) {
  Hs071 nlp;
  IpoptSettings settings;  // the defaults: a step <= 1e-9 under a regularisation >= 1e6
  const SolveOutcome out = solve_with_ipopt(nlp, {1.0, 5.0, 5.0, 1.0}, settings);
  EXPECT_EQ(out.status, "solved");
  EXPECT_FALSE(out.stuck);
  EXPECT_NEAR(out.cost, 17.0140173, 1e-6);
}

}  // namespace
}  // namespace safemotion::planner
