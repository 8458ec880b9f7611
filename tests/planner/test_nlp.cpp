// The NLP against finite differences (costs, equalities, inequalities of both methods), the
// rank of the equality Jacobian, the boundary choice, and the limit overrides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "frontend/errors.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/initial_guess.hpp"
#include "runtime/planner/nlp.hpp"
#include "runtime/planner/setup.hpp"
#include "step_problem.hpp"

namespace safemotion::planner {
namespace {

using testing::step_model;
using testing::step_problem;

struct Built {
  Problem problem;
  ModelWithKernels mk;
  Model model;
  std::vector<Constraint> constraints;
  BoundaryChoice boundary;
  std::unique_ptr<PlannerNlp> nlp;
};

std::unique_ptr<Built> build(const Problem& p) {
  auto b = std::make_unique<Built>();
  b->problem = p;
  b->mk = step_model(p);
  b->model = apply_limit_overrides(b->mk.model, p.limits, p.source);
  b->constraints =
      build_constraints(b->model, *b->mk.kernels, problem_constraint_options(p, b->model));
  b->boundary = boundary_equalities(p, b->model, *b->mk.kernels);
  b->nlp = std::make_unique<PlannerNlp>(
      *b->mk.kernels,
      make_nlp_spec(p, b->model, tightened(b->constraints, p.solver.margin), b->boundary));
  return b;
}

/// A random X: the initial guess of SEED with every control point moved by up to 0.2 rad and T
/// in [0.4, 1.4] s, so the gradients are taken away from any special posture.
std::vector<double> random_x(Built& b, std::uint64_t seed) {
  std::vector<double> x = initial_guess(*b.nlp, b.model, b.problem, seed);
  std::mt19937_64 rng(seed + 1000);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  x[0] = 0.4 + u();
  for (size_t i = 1; i < x.size(); ++i) x[i] += 0.4 * (u() - 0.5);
  return x;
}

constexpr double kStep = 1e-6;

/// Central differences of F (m values) at x, column v.
template <class F>
std::vector<double> central(F f, std::vector<double> x, size_t v, size_t m) {
  const double h = kStep * std::fmax(1.0, std::fabs(x[v]));
  std::vector<double> plus(m), minus(m);
  const double x0 = x[v];
  x[v] = x0 + h;
  f(x, plus);
  x[v] = x0 - h;
  f(x, minus);
  std::vector<double> d(m);
  for (size_t i = 0; i < m; ++i) d[i] = (plus[i] - minus[i]) / (2.0 * h);
  return d;
}

void expect_cost_gradient(CostKind cost) {
  Problem p = step_problem(MethodKind::Classical, cost);
  auto b = build(p);
  for (std::uint64_t seed : {3u, 11u}) {
    const std::vector<double> x = random_x(*b, seed);
    const size_t n = x.size();
    std::vector<double> g(n);
    double value = 0.0;
    ASSERT_TRUE(b->nlp->cost(x.data(), value, g.data()));
    for (size_t v = 0; v < n; ++v) {
      const std::vector<double> fd = central(
          [&](const std::vector<double>& y, std::vector<double>& out) {
            ASSERT_TRUE(b->nlp->cost(y.data(), out[0], nullptr));
          },
          x, v, 1);
      EXPECT_NEAR(g[v], fd[0], 1e-6 * std::fmax(1.0, std::fabs(fd[0])))
          << "cost gradient, variable " << v << ", seed " << seed << ", value " << value;
    }
  }
}

TEST(Nlp, TimeCostGradient) { expect_cost_gradient(CostKind::Time); }
TEST(Nlp, EnergyCostGradient) { expect_cost_gradient(CostKind::Energy); }

TEST(Nlp, GaussLegendreIsExactForDegree2NMinus1) {
  std::vector<double> nodes, weights;
  gauss_legendre(20, nodes, weights);
  for (int k = 0; k <= 39; ++k) {
    double sum = 0.0;
    for (size_t i = 0; i < nodes.size(); ++i) sum += weights[i] * std::pow(nodes[i], k);
    EXPECT_NEAR(sum, 1.0 / (k + 1), 1e-14) << "x^" << k;
  }
}

void expect_jacobian_matches(Built& built) {
  PlannerNlp& nlp = *built.nlp;
  auto* b = &built;
  const size_t n = nlp.num_variables(), m = nlp.num_constraints();
  for (std::uint64_t seed : {5u, 17u}) {
    const std::vector<double> x = random_x(*b, seed);
    std::vector<double> jac(m * n);
    ASSERT_TRUE(nlp.jacobian(x.data(), jac.data()));
    for (size_t v = 0; v < n; ++v) {
      const std::vector<double> fd = central(
          [&](const std::vector<double>& y, std::vector<double>& out) {
            ASSERT_TRUE(nlp.constraints(y.data(), out.data()));
          },
          x, v, m);
      for (size_t r = 0; r < m; ++r)
        ASSERT_NEAR(jac[r * n + v], fd[r], 1e-6 * std::fmax(1.0, std::fabs(fd[r])))
            << "row " << r << ", variable " << v << ", seed " << seed;
    }
    // The structural pattern holds every nonzero, and the values there are the dense ones.
    std::vector<bool> in_structure(m * n, false);
    for (const auto& [r, c] : nlp.jacobian_structure()) in_structure[r * n + c] = true;
    for (size_t e = 0; e < m * n; ++e)
      if (!in_structure[e]) {
        ASSERT_EQ(jac[e], 0.0) << "row " << e / n << ", variable " << e % n;
      }
    std::vector<double> values(nlp.jacobian_structure().size());
    ASSERT_TRUE(nlp.jacobian_values(x.data(), values.data()));
    for (size_t e = 0; e < values.size(); ++e) {
      const auto [r, c] = nlp.jacobian_structure()[e];
      ASSERT_EQ(values[e], jac[r * n + c]);
    }
  }
}

TEST(Nlp, ClassicalJacobianMatchesFiniteDifferences) {
  auto b = build(step_problem(MethodKind::Classical, CostKind::Time));
  expect_jacobian_matches(*b);
  EXPECT_LT(b->nlp->jacobian_structure().size(),
            static_cast<size_t>(b->nlp->num_constraints() * b->nlp->num_variables()));
}

TEST(Nlp, SeveralSpansWithoutMirror) {
  // 7 control points (4 knot spans), no cyclic condition, energy cost; classical and safe.
  Problem p = step_problem(MethodKind::Classical, CostKind::Energy);
  p.control_points = 7;
  p.cyclic = CyclicMode::None;
  p.discretisation.grid = 9;
  auto b = build(p);
  expect_jacobian_matches(*b);
  const std::vector<double> x = random_x(*b, 9);
  std::vector<double> g(x.size());
  double value = 0.0;
  ASSERT_TRUE(b->nlp->cost(x.data(), value, g.data()));
  for (size_t v = 0; v < x.size(); ++v) {
    const std::vector<double> fd = central(
        [&](const std::vector<double>& y, std::vector<double>& out) {
          ASSERT_TRUE(b->nlp->cost(y.data(), out[0], nullptr));
        },
        x, v, 1);
    EXPECT_NEAR(g[v], fd[0], 1e-6 * std::fmax(1.0, std::fabs(fd[0]))) << "variable " << v;
  }
  p.discretisation.method = MethodKind::Safe;
  p.discretisation.form = "taylor";
  p.discretisation.splits = 4;
  auto s = build(p);
  const size_t n = s->nlp->num_variables(), m = s->nlp->num_constraints();
  std::vector<double> jac(m * n);
  ASSERT_TRUE(s->nlp->jacobian(x.data(), jac.data()));
  std::vector<bool> in_structure(m * n, false);
  for (const auto& [r, c] : s->nlp->jacobian_structure()) in_structure[r * n + c] = true;
  for (size_t e = 0; e < m * n; ++e)
    if (!in_structure[e]) {
      ASSERT_EQ(jac[e], 0.0) << "row " << e / n << ", variable " << e % n;
    }
  const std::vector<double> points = s->nlp->gradient_points();
  const size_t ne = static_cast<size_t>(s->nlp->num_equalities());
  for (size_t v = 0; v < n; ++v)
    for (size_t r = 0; r < s->nlp->rows().size(); ++r) {
      const int c = s->nlp->rows()[r].constraint;
      const std::vector<double> fd = central(
          [&](const std::vector<double>& y, std::vector<double>& out) {
            out[0] = s->nlp->point_values(y.data(), points[r])[static_cast<size_t>(c)];
          },
          x, v, 1);
      ASSERT_NEAR(jac[(ne + r) * n + v], fd[0], 1e-6 * std::fmax(1.0, std::fabs(fd[0])))
          << "safe row " << r << ", variable " << v;
    }
}

TEST(Nlp, PeriodicAndRestJacobiansMatchFiniteDifferences) {
  // The eliminated control points are combinations of parameters (periodic: 2 P0 - P1 of the
  // mirror joint): the chaining and the structure must carry them.
  for (const auto& [mode, rest] :
       {std::make_pair(CyclicMode::Periodic, 0), std::make_pair(CyclicMode::Mirror, 1),
        std::make_pair(CyclicMode::None, 1), std::make_pair(CyclicMode::Periodic, 2)}) {
    SCOPED_TRACE(::testing::Message() << cyclic_name(mode) << ", rest " << rest);
    Problem p = step_problem(MethodKind::Classical, CostKind::Time);
    p.control_points = 7;
    p.cyclic = mode;
    p.rest_order = rest;
    p.discretisation.grid = 9;
    auto b = build(p);
    EXPECT_EQ(b->nlp->num_variables(), b->nlp->map().num_parameters());
    expect_jacobian_matches(*b);
  }
}

/// The step without a cyclic condition, at rest at both ends, on a 9-point classical grid.
Problem rest_to_rest(int control_points) {
  Problem p = step_problem(MethodKind::Classical, CostKind::Time);
  p.control_points = control_points;
  p.cyclic = CyclicMode::None;
  p.rest_order = 1;
  p.discretisation.grid = 9;
  return p;
}

TEST(Nlp, JointPostureEqualitiesAndTheirJacobianMatchFiniteDifferences) {
  Problem p = rest_to_rest(6);
  p.start.joints = {{"l_knee", 0.3}};
  p.end.joints = {{"r_knee", 0.2}};
  auto b = build(p);
  std::vector<std::string> names;
  for (const PoseEquality& e : b->boundary.equalities) names.push_back(e.name);
  EXPECT_NE(std::find(names.begin(), names.end(), "start.joints.l_knee"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "end.joints.r_knee"), names.end());
  expect_jacobian_matches(*b);
  // The initial guess's start posture meets the start joint exactly.
  const std::vector<double> x = initial_guess(*b->nlp, b->model, p, 3);
  EXPECT_NEAR(b->nlp->trajectory(x.data()).sample(0.0).q[1], 0.3, 1e-12);
  p.start.joints = {{"l_kne", 0.3}};
  EXPECT_THROW(build(p), UserError);
  p.start.joints = {{"l_knee", 9.0}};  // outside the knee's range
  EXPECT_THROW(build(p), UserError);
}

TEST(Nlp, InstantRowsComeLastOneEachAndTheirJacobianMatchesFiniteDifferences) {
  // The physical step's rows: swing-sole corners over the whole motion, flat at both ends and
  // lifted at s = 0.5 (instant rows), the flat ends replacing the z and pitch equalities.
  Problem p = rest_to_rest(7);
  p.swing_sole = {{-0.04, -0.0415}, {0.068, -0.0415}, {0.068, 0.0315}, {-0.04, 0.0315}};
  p.swing_lift = 0.015;
  auto b = build(p);
  for (const PoseEquality& e : b->boundary.equalities) EXPECT_EQ(e.component, PoseComponent::X);
  const std::vector<InequalityRow>& rows = b->nlp->rows();
  ASSERT_GE(rows.size(), 12u);
  for (size_t r = rows.size() - 12; r < rows.size(); ++r) {
    const Constraint& c = b->constraints[rows[r].constraint];
    ASSERT_TRUE(c.at) << c.name;
    EXPECT_EQ(rows[r].index, -1);
    EXPECT_EQ(rows[r].s0, *c.at);
  }
  for (size_t r = 0; r + 12 < rows.size(); ++r) EXPECT_FALSE(b->constraints[rows[r].constraint].at);
  expect_jacobian_matches(*b);
  // Safe: the instant rows are still g at their instant, exactly differentiable.
  p.discretisation.method = MethodKind::Safe;
  p.discretisation.form = "taylor";
  p.discretisation.splits = 4;
  auto s = build(p);
  const std::vector<double> x = random_x(*s, 5);
  const size_t n = s->nlp->num_variables(), m = s->nlp->num_constraints();
  std::vector<double> jac(m * n);
  ASSERT_TRUE(s->nlp->jacobian(x.data(), jac.data()));
  for (size_t v = 0; v < n; ++v) {
    const std::vector<double> fd = central(
        [&](const std::vector<double>& y, std::vector<double>& out) {
          ASSERT_TRUE(s->nlp->constraints(y.data(), out.data()));
        },
        x, v, m);
    for (size_t r = m - 12; r < m; ++r)
      ASSERT_NEAR(jac[r * n + v], fd[r], 1e-6 * std::fmax(1.0, std::fabs(fd[r])))
          << "instant row " << r << ", variable " << v;
  }
}

/// Safe rows: (a) each row's gradient is exactly the gradient of its constraint at the row's
/// gradient point (eq. 21), checked against central differences of g(X, s) with s held; (b) it
/// approximates the derivative of the guaranteed bound itself, to within the relative error the
/// splitting allows.
void expect_safe_gradients(const std::string& form, int order, int splits, double bound_tol) {
  Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  p.discretisation.form = form;
  p.discretisation.order = order;
  p.discretisation.splits = splits;
  auto b = build(p);
  PlannerNlp& nlp = *b->nlp;
  const size_t n = nlp.num_variables(), m = nlp.num_constraints();
  const size_t ne = static_cast<size_t>(nlp.num_equalities());
  const std::vector<double> x = random_x(*b, 23);
  std::vector<double> g(m), jac(m * n);
  ASSERT_TRUE(nlp.constraints(x.data(), g.data()));
  ASSERT_TRUE(nlp.jacobian(x.data(), jac.data()));
  const std::vector<double> points = nlp.gradient_points();
  const std::vector<InequalityRow>& rows = nlp.rows();
  double worst_bound_error = 0.0;
  size_t worst_row = 0, worst_var = 0;
  for (size_t v = 0; v < n; ++v) {
    // (a) with the gradient points held
    for (size_t r = 0; r < rows.size(); ++r) {
      const std::vector<double> fd = central(
          [&](const std::vector<double>& y, std::vector<double>& out) {
            out[0] = nlp.point_values(y.data(), points[r])[static_cast<size_t>(rows[r].constraint)];
          },
          x, v, 1);
      ASSERT_NEAR(jac[(ne + r) * n + v], fd[0], 1e-6 * std::fmax(1.0, std::fabs(fd[0])))
          << "safe row " << r << " (" << b->constraints[rows[r].constraint].name << ", interval "
          << rows[r].index << "), variable " << v;
    }
    // (b) the bound itself, and the equalities exactly
    const std::vector<double> fd = central(
        [&](const std::vector<double>& y, std::vector<double>& out) {
          ASSERT_TRUE(nlp.constraints(y.data(), out.data()));
        },
        x, v, m);
    for (size_t r = 0; r < ne; ++r)
      ASSERT_NEAR(jac[r * n + v], fd[r], 1e-6 * std::fmax(1.0, std::fabs(fd[r])));
    for (size_t r = ne; r < m; ++r) {
      double scale = 1.0;  // the row's gradient norm
      for (size_t w = 0; w < n; ++w) scale = std::fmax(scale, std::fabs(jac[r * n + w]));
      const double e = std::fabs(jac[r * n + v] - fd[r]) / scale;
      if (e > worst_bound_error) {
        worst_bound_error = e;
        worst_row = r - ne;
        worst_var = v;
      }
    }
  }
  EXPECT_LE(worst_bound_error, bound_tol) << form << " N_b " << splits;
  std::printf(
      "[ safe %s%s N_b %d ] worst |eq.21 - d bound/dX| / |grad| = %.3g (%s, interval %d, "
      "variable %zu)\n",
      form.c_str(), form == "taylor" ? std::to_string(order).c_str() : "", splits,
      worst_bound_error, b->constraints[rows[worst_row].constraint].name.c_str(),
      rows[worst_row].index, worst_var);
}

// Part (b) is a measured property of eq. 21, not of the implementation: the natural inclusion's
// overestimation of f_z (normal_force_min) changes with X almost as fast as f_z itself (0.2 N of
// 86 N at N_b = 128, with a slope 40 % of f_z's), so its bound's derivative is far from the
// midpoint gradient; Taylor forms overestimate by O(h^3) and agree within a few per cent.
TEST(Nlp, SafeGradientsNatural16) {
  expect_safe_gradients("natural", 2, 16, std::numeric_limits<double>::infinity());
}
TEST(Nlp, SafeGradientsNatural128) { expect_safe_gradients("natural", 2, 128, 0.5); }
TEST(Nlp, SafeGradientsCentered32) { expect_safe_gradients("centered", 2, 32, 0.1); }
TEST(Nlp, SafeGradientsTaylor2) { expect_safe_gradients("taylor", 2, 8, 0.15); }
TEST(Nlp, SafeGradientsTaylor4) { expect_safe_gradients("taylor", 4, 8, 0.15); }

/// Gram-Schmidt: the smallest residual norm of a row after removing its projection on the
/// previous ones, relative to its own norm (0 for a dependent row).
double smallest_independence(std::vector<std::vector<double>> rows) {
  double worst = 1.0;
  for (size_t i = 0; i < rows.size(); ++i) {
    double norm0 = 0.0;
    for (double v : rows[i]) norm0 += v * v;
    for (size_t j = 0; j < i; ++j) {
      double dot = 0.0, nj = 0.0;
      for (size_t k = 0; k < rows[i].size(); ++k) {
        dot += rows[i][k] * rows[j][k];
        nj += rows[j][k] * rows[j][k];
      }
      for (size_t k = 0; k < rows[i].size(); ++k) rows[i][k] -= dot / nj * rows[j][k];
    }
    double norm = 0.0;
    for (double v : rows[i]) norm += v * v;
    worst = std::fmin(worst, std::sqrt(norm / norm0));
  }
  return worst;
}

std::vector<std::vector<double>> equality_rows(PlannerNlp& nlp, const std::vector<double>& x) {
  const size_t n = nlp.num_variables(), m = nlp.num_constraints();
  std::vector<double> jac(m * n);
  EXPECT_TRUE(nlp.jacobian(x.data(), jac.data()));
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < nlp.num_equalities(); ++r)
    rows.emplace_back(jac.begin() + r * n, jac.begin() + (r + 1) * n);
  return rows;
}

// A limit's two sides at one instant (q_max and q_min at a grid point) are negated rows: the
// Ipopt adapter hands each pair over as one two-sided row, which needs the value and the
// gradient negated exactly at every X. The safe method's interval rows have none.
/// The program evaluated with THREADS sharing its evaluations: the same values, gradient points,
/// Jacobian, cost and counters, to the bit, as on one thread.
void expect_same_with_threads(const Problem& p, int threads) {
  auto serial = build(p), shared = build(p);
  EvaluationThreads pool(threads);
  shared->nlp->set_threads(&pool);
  PlannerNlp &a = *serial->nlp, &b = *shared->nlp;
  const size_t n = a.num_variables(), m = a.num_constraints();
  for (std::uint64_t seed : {5u, 29u}) {
    const std::vector<double> x = random_x(*serial, seed);
    std::vector<double> ga(m), gb(m), ja(m * n), jb(m * n), ca(n), cb(n);
    double va = 0.0, vb = 0.0;
    ASSERT_TRUE(a.constraints(x.data(), ga.data()));
    ASSERT_TRUE(b.constraints(x.data(), gb.data()));
    ASSERT_TRUE(a.jacobian(x.data(), ja.data()));
    ASSERT_TRUE(b.jacobian(x.data(), jb.data()));
    ASSERT_TRUE(a.cost(x.data(), va, ca.data()));
    ASSERT_TRUE(b.cost(x.data(), vb, cb.data()));
    EXPECT_EQ(ga, gb);
    EXPECT_EQ(a.gradient_points(), b.gradient_points());
    EXPECT_EQ(ja, jb);
    EXPECT_EQ(va, vb);
    EXPECT_EQ(ca, cb);
  }
  const NlpCounters &ka = a.counters(), &kb = b.counters();
  EXPECT_EQ(ka.constraint_evaluations, kb.constraint_evaluations);
  EXPECT_EQ(ka.jacobian_evaluations, kb.jacobian_evaluations);
  EXPECT_EQ(ka.cost_evaluations, kb.cost_evaluations);
  EXPECT_EQ(ka.interval_evaluations, kb.interval_evaluations);
  EXPECT_EQ(ka.point_evaluations, kb.point_evaluations);
}

TEST(Nlp, ThreadsChangeNothingSafeTaylorSplits) {
  Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  p.discretisation.form = "taylor";
  p.discretisation.order = 4;
  p.discretisation.splits = 8;
  expect_same_with_threads(p, 2);
  expect_same_with_threads(p, 3);
}

TEST(Nlp, SafeGradientPointIsTheFirstLargestSample) {
  Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  p.discretisation.form = "taylor";
  p.discretisation.order = 4;
  p.discretisation.splits = 3;
  auto b = build(p);
  PlannerNlp& nlp = *b->nlp;
  EvaluationThreads pool(2);
  nlp.set_threads(&pool);
  const std::vector<double> x = random_x(*b, 41);
  std::vector<double> g(static_cast<size_t>(nlp.num_constraints()));
  ASSERT_TRUE(nlp.constraints(x.data(), g.data()));
  const int samples = 2 * p.discretisation.splits;
  for (size_t r = 0; r < nlp.rows().size(); ++r) {
    const InequalityRow& row = nlp.rows()[r];
    if (row.index < 0) continue;  // an instant row
    double best = -std::numeric_limits<double>::infinity(), at = -1.0;
    for (int i = 0; i <= samples; ++i) {
      const double s = split_point(row.s0, row.s1, i, samples);
      const double v = nlp.point_values(x.data(), s)[static_cast<size_t>(row.constraint)];
      if (i == 0 || v > best) {
        best = v;
        at = s;
      }
    }
    EXPECT_EQ(nlp.gradient_points()[r], at) << "row " << r;
  }
}

TEST(Nlp, ThreadsChangeNothingSafeAdaptive) {
  Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  p.discretisation.form = "centered";
  p.discretisation.tol = 1e-3;
  expect_same_with_threads(p, 2);
}

TEST(Nlp, ThreadsChangeNothingClassicalEnergy) {
  expect_same_with_threads(step_problem(MethodKind::Classical, CostKind::Energy), 2);
}

TEST(Nlp, NegatedRowsAreExactlyNegatedAndOnlyAtOneInstant) {
  auto b = build(step_problem(MethodKind::Classical, CostKind::Time));
  PlannerNlp& nlp = *b->nlp;
  const std::vector<int> negated = nlp.negated_rows();
  ASSERT_EQ(negated.size(), static_cast<size_t>(nlp.num_constraints()));
  const std::vector<double> x = random_x(*b, 5);
  std::vector<double> g(negated.size()), jac(nlp.jacobian_structure().size());
  ASSERT_TRUE(nlp.constraints(x.data(), g.data()));
  ASSERT_TRUE(nlp.jacobian_values(x.data(), jac.data()));
  std::vector<std::vector<std::pair<int, double>>> rows(negated.size());
  for (size_t e = 0; e < jac.size(); ++e)
    rows[static_cast<size_t>(nlp.jacobian_structure()[e].first)].emplace_back(
        nlp.jacobian_structure()[e].second, jac[e]);
  const int ne = nlp.num_equalities();
  int pairs = 0;
  std::vector<int> partners(negated.size(), 0);
  for (size_t r = 0; r < negated.size(); ++r) {
    const int q = negated[r];
    if (q < 0) continue;
    ++pairs;
    ASSERT_LT(q, static_cast<int>(r));
    ASSERT_GE(q, ne);
    EXPECT_EQ(++partners[static_cast<size_t>(q)], 1) << "row " << q << " pairs twice";
    EXPECT_EQ(g[r], -g[static_cast<size_t>(q)]) << "row " << r;
    const InequalityRow &a = nlp.rows()[r - static_cast<size_t>(ne)],
                        &c = nlp.rows()[static_cast<size_t>(q - ne)];
    EXPECT_EQ(a.s0, c.s0);
    ASSERT_EQ(rows[r].size(), rows[static_cast<size_t>(q)].size());
    for (size_t k = 0; k < rows[r].size(); ++k) {
      EXPECT_EQ(rows[r][k].first, rows[static_cast<size_t>(q)][k].first);
      EXPECT_EQ(rows[r][k].second, -rows[static_cast<size_t>(q)][k].second) << "row " << r;
    }
    std::string upper = b->constraints[static_cast<size_t>(c.constraint)].name;
    const std::string lower = b->constraints[static_cast<size_t>(a.constraint)].name;
    ASSERT_NE(upper.find("_max"), std::string::npos) << upper;
    EXPECT_EQ(upper.replace(upper.find("_max"), 4, "_min"), lower);
  }
  // Position, velocity and torque limits of every joint at every grid point.
  const int joints = b->mk.kernels->joints;
  EXPECT_EQ(pairs, 3 * joints * b->problem.discretisation.grid);

  auto safe = build(step_problem(MethodKind::Safe, CostKind::Time));
  for (const int q : safe->nlp->negated_rows()) EXPECT_LT(q, 0);
}

TEST(Nlp, EqualityJacobianHasFullRowRank) {
  auto b = build(step_problem(MethodKind::Classical, CostKind::Time));
  ASSERT_TRUE(b->boundary.end_implied);
  ASSERT_EQ(b->nlp->num_equalities(), 3);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const double r = smallest_independence(equality_rows(*b->nlp, random_x(*b, seed)));
    EXPECT_GT(r, 1e-3) << "seed " << seed;
  }
}

TEST(Nlp, KeptEndEqualitiesWouldBeRankDeficient) {
  // The same rows with the end equalities forced in: numerically dependent on the start ones.
  auto b = build(step_problem(MethodKind::Classical, CostKind::Time));
  NlpSpec spec = b->nlp->spec();
  for (PoseComponent c : {PoseComponent::X, PoseComponent::Z, PoseComponent::Pitch})
    spec.equalities.push_back(
        {std::string("end.") + component_name(c), 1.0, c, c == PoseComponent::X ? 0.05 : 0.0});
  PlannerNlp nlp(*b->mk.kernels, spec);
  const double r = smallest_independence(equality_rows(nlp, random_x(*b, 4)));
  EXPECT_LT(r, 1e-8);
}

TEST(Boundary, ChainIsMirrorSymmetric) {
  auto b = build(step_problem(MethodKind::Classical, CostKind::Time));
  const MirrorPairing m = problem_mirror_pairing(b->problem, b->model);
  EXPECT_EQ(m.sign, std::vector<int>(m.partner.size(), 1));  // pitch joints keep their sense
  const MirrorDeviation d = mirror_deviation(b->model, m.partner, m.sign);
  EXPECT_LT(d.position, 1e-12);
  EXPECT_LT(d.rotation, 1e-12);
  EXPECT_TRUE(b->boundary.planar);
}

TEST(Boundary, KeepsAnEndThatIsNotTheMirrorImage) {
  Problem p = step_problem(MethodKind::Classical, CostKind::Time);
  p.end.x = 0.06;
  auto b = build(p);
  EXPECT_FALSE(b->boundary.end_implied);
  ASSERT_EQ(b->boundary.equalities.size(), 4u);  // start x, z, pitch; end x (z, pitch implied)
  EXPECT_EQ(b->boundary.equalities.back().name, "end.x");
}

TEST(Boundary, KeepsEveryEndWithoutTheMirror) {
  Problem p = step_problem(MethodKind::Classical, CostKind::Time);
  p.cyclic = CyclicMode::None;
  auto b = build(p);
  EXPECT_FALSE(b->boundary.end_implied);
  EXPECT_EQ(b->boundary.equalities.size(), 6u);
  const double r = smallest_independence(equality_rows(*b->nlp, random_x(*b, 6)));
  EXPECT_GT(r, 1e-3);
}

TEST(Boundary, PlanarConstantsAreCheckedAndDropped) {
  Problem p = step_problem(MethodKind::Classical, CostKind::Time);
  p.start.yaw = 0.0;
  auto b = build(p);
  EXPECT_EQ(b->boundary.equalities.size(), 3u);
  p.start.y = 0.0;  // the sagittal chain's tip y is the hip separation, not 0
  try {
    build(p);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("start.y"), std::string::npos) << e.what();
  }
}

TEST(Setup, LimitOverrides) {
  Problem p = step_problem(MethodKind::Classical, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  p.limits["*"].velocity = 2.0;
  p.limits["r_knee"].velocity = 3.0;
  p.limits["r_knee"].effort = 1.0;
  const Model m = apply_limit_overrides(mk.model, p.limits, "step.yaml");
  for (const ChainJoint& j : m.joints) {
    EXPECT_EQ(j.limits.velocity, j.name == "r_knee" ? 3.0 : 2.0) << j.name;
    if (j.name == "r_knee") {
      EXPECT_EQ(j.limits.effort, 1.0);
    }
  }
  p.limits["r_kne"].effort = 1.0;
  try {
    apply_limit_overrides(mk.model, p.limits, "step.yaml");
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("step.yaml: limits.r_kne"), std::string::npos) << e.what();
  }
}

TEST(Setup, MarginTightensEveryLimit) {
  EXPECT_EQ(tightened_limit(4.5, 1e-6), 4.5 - 4.5e-6);
  EXPECT_EQ(tightened_limit(0.0, 1e-6), -1e-6);
  EXPECT_EQ(tightened_limit(-0.5, 1e-6), -0.5 - 1e-6);
}

TEST(InitialGuess, RepeatsExactlyAndMeetsTheStartPose) {
  auto b = build(step_problem(MethodKind::Classical, CostKind::Time));
  const std::vector<double> a = initial_guess(*b->nlp, b->model, b->problem, 42);
  const std::vector<double> c = initial_guess(*b->nlp, b->model, b->problem, 42);
  const std::vector<double> d = initial_guess(*b->nlp, b->model, b->problem, 43);
  EXPECT_EQ(a, c);
  EXPECT_NE(a, d);
  std::vector<double> g(b->nlp->num_constraints());
  ASSERT_TRUE(b->nlp->constraints(a.data(), g.data()));
  for (int e = 0; e < b->nlp->num_equalities(); ++e) EXPECT_NEAR(g[e], 0.0, 1e-12);
}

}  // namespace
}  // namespace safemotion::planner
