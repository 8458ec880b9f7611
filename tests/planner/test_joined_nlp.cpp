// JoinedNlp (runtime/planner/joined_nlp.hpp): one part joined is the part itself; two parts on a
// signed selection have the Jacobian and cost gradient of central differences (classical rows,
// whose gradients are exact), the bounds of both and the rows of both in part order; maps that
// are not signed selections are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "frontend/errors.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/initial_guess.hpp"
#include "runtime/planner/joined_nlp.hpp"
#include "runtime/planner/setup.hpp"
#include "step_problem.hpp"

namespace safemotion::planner {
namespace {

using testing::step_model;
using testing::step_problem;

struct Step {
  // Classical rows (g at grid points) have exact gradients, so every row can be checked.
  Problem problem = step_problem(MethodKind::Classical, CostKind::Energy);
  ModelWithKernels mk = step_model(problem);
  Model model = apply_limit_overrides(mk.model, problem.limits, problem.source);
  std::unique_ptr<PlannerNlp> nlp;

  Step() {
    problem.discretisation.grid = 5;
    const std::vector<Constraint> rows =
        build_constraints(model, *mk.kernels, problem_constraint_options(problem, model));
    nlp = std::make_unique<PlannerNlp>(
        *mk.kernels, make_nlp_spec(problem, model, tightened(rows, problem.solver.margin),
                                   boundary_equalities(problem, model, *mk.kernels)));
  }
};

std::vector<int> identity(int n) {
  std::vector<int> v(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) v[static_cast<size_t>(k)] = k;
  return v;
}

/// The second part's map: T kept, the control points in reverse order, every other one negated.
JoinedPart reversed(PlannerNlp& nlp) {
  const int n = nlp.num_variables();
  JoinedPart part{&nlp, identity(n), std::vector<double>(static_cast<size_t>(n), 1.0), 0.5, false};
  for (int k = 1; k < n; ++k) {
    part.index[static_cast<size_t>(k)] = n - k;
    part.sign[static_cast<size_t>(k)] = k % 2 ? -1.0 : 1.0;
  }
  return part;
}

/// A with every variable as it is, then B reversed(), on A's variables.
JoinedNlp a_then_reversed(PlannerNlp& a, PlannerNlp& b) {
  const int n = a.num_variables();
  return JoinedNlp(n,
                   {{&a, identity(n), std::vector<double>(static_cast<size_t>(n), 1.0), 1.0, true},
                    reversed(b)});
}

std::vector<double> point(PlannerNlp& nlp, const Step& s) {
  std::vector<double> x = initial_guess(nlp, s.model, s.problem, 7);
  x[0] = 0.8;
  return x;
}

TEST(JoinedNlp, OnePartIsThePart) {
  Step s;
  PlannerNlp& a = *s.nlp;
  const int n = a.num_variables();
  JoinedNlp joined(
      n, {{&a, identity(n), std::vector<double>(static_cast<size_t>(n), 1.0), 1.0, true}});
  ASSERT_EQ(joined.num_constraints(), a.num_constraints());
  EXPECT_EQ(joined.jacobian_structure(), a.jacobian_structure());
  const std::vector<double> x = point(a, s);
  std::vector<double> g1(static_cast<size_t>(a.num_constraints())), g2 = g1;
  ASSERT_TRUE(a.constraints(x.data(), g1.data()));
  ASSERT_TRUE(joined.constraints(x.data(), g2.data()));
  EXPECT_EQ(g1, g2);
  std::vector<double> lo1, hi1, lo2, hi2;
  a.variable_bounds(lo1, hi1);
  joined.variable_bounds(lo2, hi2);
  EXPECT_EQ(lo1, lo2);
  EXPECT_EQ(hi1, hi2);
}

TEST(JoinedNlp, SignedSelectionMatchesFiniteDifferences) {
  Step s, t;
  PlannerNlp &a = *s.nlp, &b = *t.nlp;
  const int n = a.num_variables();
  JoinedNlp joined = a_then_reversed(a, b);
  // Part b's rows without its equalities, after part a's.
  ASSERT_EQ(joined.num_constraints(), a.num_constraints() + b.num_inequalities());
  EXPECT_EQ(joined.row_offset(1), a.num_constraints());
  EXPECT_EQ(joined.rows_of(1), b.num_inequalities());

  const std::vector<double> y = point(a, s);
  const size_t m = static_cast<size_t>(joined.num_constraints());
  std::vector<double> g(m);
  ASSERT_TRUE(joined.constraints(y.data(), g.data()));
  // The rows are the parts' own at their own variables.
  std::vector<double> gb(static_cast<size_t>(b.num_constraints()));
  const std::vector<double> xb = joined.part_variables(1, y.data());
  ASSERT_TRUE(b.constraints(xb.data(), gb.data()));
  for (int r = 0; r < b.num_inequalities(); ++r)
    EXPECT_EQ(g[static_cast<size_t>(a.num_constraints() + r)],
              gb[static_cast<size_t>(b.num_equalities() + r)]);

  // The Jacobian against central differences of the joined rows, entry by entry.
  std::vector<double> values(joined.jacobian_structure().size());
  ASSERT_TRUE(joined.jacobian_values(y.data(), values.data()));
  std::vector<double> dense(m * static_cast<size_t>(n), 0.0);
  for (size_t e = 0; e < values.size(); ++e) {
    const auto [r, c] = joined.jacobian_structure()[e];
    dense[static_cast<size_t>(r) * static_cast<size_t>(n) + static_cast<size_t>(c)] += values[e];
  }
  for (int v = 0; v < n; ++v) {
    std::vector<double> plus = y, minus = y;
    const double h = 1e-6 * std::fmax(1.0, std::fabs(y[static_cast<size_t>(v)]));
    plus[static_cast<size_t>(v)] += h;
    minus[static_cast<size_t>(v)] -= h;
    std::vector<double> gp(m), gm(m);
    ASSERT_TRUE(joined.constraints(plus.data(), gp.data()));
    ASSERT_TRUE(joined.constraints(minus.data(), gm.data()));
    for (size_t r = 0; r < m; ++r) {
      const double fd = (gp[r] - gm[r]) / (2.0 * h);
      EXPECT_NEAR(dense[r * static_cast<size_t>(n) + static_cast<size_t>(v)], fd,
                  1e-5 * std::fmax(1.0, std::fabs(fd)))
          << "row " << r << ", variable " << v;
    }
  }

  // The cost: a's plus half of b's, with the gradient of finite differences.
  double value = 0.0, va = 0.0, vb = 0.0;
  std::vector<double> grad(static_cast<size_t>(n));
  ASSERT_TRUE(joined.cost(y.data(), value, grad.data()));
  ASSERT_TRUE(a.cost(y.data(), va, nullptr));
  ASSERT_TRUE(b.cost(xb.data(), vb, nullptr));
  EXPECT_DOUBLE_EQ(value, va + 0.5 * vb);
  for (int v = 0; v < n; ++v) {
    std::vector<double> plus = y, minus = y;
    const double h = 1e-6 * std::fmax(1.0, std::fabs(y[static_cast<size_t>(v)]));
    plus[static_cast<size_t>(v)] += h;
    minus[static_cast<size_t>(v)] -= h;
    double cp = 0.0, cm = 0.0;
    ASSERT_TRUE(joined.cost(plus.data(), cp, nullptr));
    ASSERT_TRUE(joined.cost(minus.data(), cm, nullptr));
    const double fd = (cp - cm) / (2.0 * h);
    EXPECT_NEAR(grad[static_cast<size_t>(v)], fd, 1e-5 * std::fmax(1.0, std::fabs(fd)))
        << "variable " << v;
  }

  // Bounds: both parts', a negated variable's bounds turned round.
  std::vector<double> lo, hi, alo, ahi;
  joined.variable_bounds(lo, hi);
  a.variable_bounds(alo, ahi);
  const JoinedPart map = reversed(b);
  for (int k = 0; k < n; ++k) {
    const size_t j = static_cast<size_t>(map.index[static_cast<size_t>(k)]);
    const bool up = map.sign[static_cast<size_t>(k)] > 0.0;
    EXPECT_EQ(lo[j],
              std::max(alo[j], up ? alo[static_cast<size_t>(k)] : -ahi[static_cast<size_t>(k)]));
    EXPECT_EQ(hi[j],
              std::min(ahi[j], up ? ahi[static_cast<size_t>(k)] : -alo[static_cast<size_t>(k)]));
  }
}

// Every part's negated pairs, on the joined rows: part b's after part a's rows, without b's
// equalities; each pair's joined values exactly negated.
TEST(JoinedNlp, NegatedRowsAreThePartsOnTheJoinedRows) {
  Step s, t;
  PlannerNlp &a = *s.nlp, &b = *t.nlp;
  JoinedNlp joined = a_then_reversed(a, b);
  const std::vector<int> na = a.negated_rows(), nb = b.negated_rows(), nj = joined.negated_rows();
  ASSERT_FALSE(na.empty());
  ASSERT_EQ(nj.size(), static_cast<size_t>(joined.num_constraints()));
  const int off = joined.row_offset(1), skip = b.num_equalities();
  for (size_t r = 0; r < na.size(); ++r) EXPECT_EQ(nj[r], na[r]) << "row " << r;
  for (int r = skip; r < b.num_constraints(); ++r) {
    const int expected =
        nb[static_cast<size_t>(r)] < 0 ? -1 : off + nb[static_cast<size_t>(r)] - skip;
    EXPECT_EQ(nj[static_cast<size_t>(off + r - skip)], expected) << "row " << r;
  }
  const std::vector<double> y = point(a, s);
  std::vector<double> g(nj.size());
  ASSERT_TRUE(joined.constraints(y.data(), g.data()));
  for (size_t r = 0; r < nj.size(); ++r)
    if (nj[r] >= 0) {
      EXPECT_EQ(g[r], -g[static_cast<size_t>(nj[r])]) << "row " << r;
    }
}

TEST(JoinedNlp, RefusesWhatIsNotASignedSelection) {
  Step s;
  PlannerNlp& a = *s.nlp;
  const int n = a.num_variables();
  const std::vector<double> plus(static_cast<size_t>(n), 1.0);
  std::vector<int> twice = identity(n);
  twice[2] = 1;  // two variables of the part on one entry, and entry 2 in no part
  EXPECT_THROW(JoinedNlp(n, {{&a, twice, plus, 1.0, true}}), InternalError);
  std::vector<double> scaled = plus;
  scaled[3] = 2.0;
  EXPECT_THROW(JoinedNlp(n, {{&a, identity(n), scaled, 1.0, true}}), InternalError);
  EXPECT_THROW(JoinedNlp(n + 1, {{&a, identity(n), plus, 1.0, true}}), InternalError);
  EXPECT_THROW(JoinedNlp(n, {{&a, identity(n - 1), plus, 1.0, true}}), InternalError);
  std::vector<int> outside = identity(n);
  outside[1] = n;
  EXPECT_THROW(JoinedNlp(n, {{&a, outside, plus, 1.0, true}}), InternalError);
}

TEST(PlannerNlp, SlowedIsTheSamePathAtALongerDuration) {
  Step s;
  PlannerNlp& a = *s.nlp;
  const std::vector<double> x = point(a, s);
  std::vector<double> slow;
  ASSERT_TRUE(a.slowed(x.data(), 1.25, slow));
  const Trajectory t = a.trajectory(x.data()), u = a.trajectory(slow.data());
  EXPECT_DOUBLE_EQ(u.duration(), 1.25 * t.duration());
  for (double sv : {0.0, 0.3, 0.77, 1.0}) {
    const TrajectorySample p = t.sample(sv), q = u.sample(sv);
    for (size_t i = 0; i < p.q.size(); ++i) {
      EXPECT_EQ(q.q[i], p.q[i]) << "joint " << i << " at s = " << sv;
      EXPECT_NEAR(q.qd[i], p.qd[i] / 1.25, 1e-12 * (1.0 + std::abs(p.qd[i])));
      EXPECT_NEAR(q.qdd[i], p.qdd[i] / (1.25 * 1.25), 1e-12 * (1.0 + std::abs(p.qdd[i])));
    }
  }
}

TEST(JoinedNlp, SlowedSlowsEveryPartsDuration) {
  Step s, t;
  PlannerNlp &a = *s.nlp, &b = *t.nlp;
  const int n = a.num_variables();
  const std::vector<double> plus(static_cast<size_t>(n), 1.0);
  // Part b's duration is the last joined variable, negated; its control points are a's.
  JoinedPart second{&b, identity(n), plus, 1.0, true};
  second.index[0] = n;
  second.sign[0] = -1.0;
  for (int k = 1; k < n; ++k) second.index[static_cast<size_t>(k)] = k;
  JoinedNlp joined(n + 1, {{&a, identity(n), plus, 1.0, true}, second});
  std::vector<double> y = point(a, s);
  y.push_back(-0.6);
  std::vector<double> slow;
  ASSERT_TRUE(joined.slowed(y.data(), 1.5, slow));
  ASSERT_EQ(slow.size(), y.size());
  EXPECT_EQ(slow[0], 1.5 * y[0]);
  EXPECT_EQ(slow[static_cast<size_t>(n)], 1.5 * y[static_cast<size_t>(n)]);
  for (int k = 1; k < n; ++k) EXPECT_EQ(slow[static_cast<size_t>(k)], y[static_cast<size_t>(k)]);

  // Both parts' durations on one joined variable: an answer. A joined variable that is one part's
  // duration and another's control point: none.
  JoinedNlp shared(n, {{&a, identity(n), plus, 1.0, true}, reversed(b)});
  JoinedPart swapped = reversed(b);
  std::swap(swapped.index[0], swapped.index[1]);
  JoinedNlp mixed(n, {{&a, identity(n), plus, 1.0, true}, swapped});
  const std::vector<double> x = point(a, s);
  EXPECT_TRUE(shared.slowed(x.data(), 1.5, slow));
  EXPECT_FALSE(mixed.slowed(x.data(), 1.5, slow));
}

}  // namespace
}  // namespace safemotion::planner
