#include "runtime/planner/step_pair.hpp"

#include <map>
#include <memory>

#include "frontend/errors.hpp"
#include "runtime/planner/joined_nlp.hpp"
#include "runtime/planner/setup.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

/// One step's programs for either method (planning_nlp) and its model with the real limits.
struct StepNlps {
  std::unique_ptr<PlannerNlp> safe, classical;
  Model model;
};

StepNlps step_nlps(const Problem& p, const ModelWithKernels& mk) {
  return {planning_nlp(p, mk, MethodKind::Safe), planning_nlp(p, mk, MethodKind::Classical),
          apply_limit_overrides(mk.model, p.limits, p.source)};
}

/// The joined variables: A's, then B's duration and its interior control points; B's first
/// control point of each joint is A's last of the same joint, and its last is A's first.
struct PairMap {
  int variables = 0;
  JoinedPart a, b;
};

PairMap pair_map(PlannerNlp& a, const Model& ma, PlannerNlp& b, const Model& mb) {
  const CyclicMap &am = a.map(), &bm = b.map();
  const int n = am.num_control_points();
  if (am.mode() != CyclicMode::None || bm.mode() != CyclicMode::None || am.rest_order() < 1 ||
      bm.rest_order() < 1 || bm.num_control_points() != n || ma.nq() != mb.nq())
    throw InternalError("plan_step_pair: two rest-to-rest steps without cyclic conditions");
  std::map<std::string, int> in_a;
  for (int i = 0; i < ma.nq(); ++i) in_a[ma.joints[static_cast<size_t>(i)].name] = i;
  PairMap m;
  m.variables = a.num_variables();
  const size_t na = static_cast<size_t>(a.num_variables()),
               nb = static_cast<size_t>(b.num_variables());
  m.a = {&a, std::vector<int>(na), std::vector<double>(na, 1.0), 1.0, true};
  for (size_t k = 0; k < na; ++k) m.a.index[k] = static_cast<int>(k);
  m.b = {&b, std::vector<int>(nb), std::vector<double>(nb, 1.0), 1.0, true};
  m.b.index[CyclicMap::kDurationIndex] = m.variables++;
  for (size_t k = 1; k < nb; ++k) {
    const auto [joint, point] = bm.free_point(static_cast<int>(k));
    const auto it = in_a.find(mb.joints[static_cast<size_t>(joint)].name);
    if (it == in_a.end()) throw InternalError("plan_step_pair: the chains' joints differ");
    if (point == 0 || point == n - 1) {
      const int shared = am.parameter_index(it->second, point == 0 ? n - 1 : 0);
      if (shared < 0) throw InternalError("plan_step_pair: an end control point is not free");
      m.b.index[k] = shared;
    } else {
      m.b.index[k] = m.variables++;
    }
  }
  return m;
}

}  // namespace

StepPairResult plan_step_pair(const Problem& a, const ModelWithKernels& ma, const Problem& b,
                              const ModelWithKernels& mb, const PlanOptions& options,
                              const std::vector<double>* given_start) {
  if (!ma.kernels || !mb.kernels) throw InternalError("plan_step_pair: no kernels");
  StepNlps sa = step_nlps(a, ma), sb = step_nlps(b, mb);
  const std::unique_ptr<EvaluationThreads> threads = evaluation_threads(options.threads);
  for (PlannerNlp* nlp : {sa.safe.get(), sa.classical.get(), sb.safe.get(), sb.classical.get()})
    nlp->set_threads(threads.get());
  PairMap safe = pair_map(*sa.safe, sa.model, *sb.safe, sb.model);
  PairMap grid = pair_map(*sa.classical, sa.model, *sb.classical, sb.model);
  // The classical start's point seeds the safe solve: the same variables in the same places.
  if (grid.variables != safe.variables || grid.b.index != safe.b.index)
    throw InternalError("plan_step_pair: the classical and safe programs' variables differ");
  JoinedNlp joined(safe.variables, {safe.a, safe.b});
  JoinedNlp joined_grid(grid.variables, {grid.a, grid.b});

  // The start: each step's own initial guess, B's shared control points taken from A's.
  const std::vector<double> xa = initial_guess(*sa.safe, sa.model, a, a.seed);
  const std::vector<double> xb = initial_guess(*sb.safe, sb.model, b, b.seed);
  std::vector<double> y(static_cast<size_t>(safe.variables), 0.0);
  for (size_t k = 0; k < xa.size(); ++k) y[k] = xa[k];
  for (size_t k = 0; k < xb.size(); ++k)
    if (safe.b.index[k] >= static_cast<int>(xa.size()))
      y[static_cast<size_t>(safe.b.index[k])] = xb[k];

  StepPairResult r;
  const IpoptSettings settings = solver_settings(a, safe.variables, options);
  const bool safe_method = a.discretisation.method == MethodKind::Safe;
  if (given_start && given_start->size() != y.size())
    throw InternalError("plan_step_pair: a start of another size than the joined variables");
  std::vector<double> start = given_start ? *given_start : y;
  if (!given_start && a.solver.classical_start && safe_method) {
    r.classical_start = solve_with_ipopt(joined_grid, y, settings);
    if (r.classical_start->converged && !r.classical_start->x.empty()) start = r.classical_start->x;
  }
  // Not the classical start's Hessian model (plan.cpp's reason): with it the 0.02 rad turn's
  // steps came out 0.905 s long instead of 0.554 s.
  r.solve = solve_with_ipopt(safe_method ? joined : joined_grid, start, settings);
  if (!r.solve.converged || r.solve.x.empty()) {
    r.message = "steps 1 and 2, solved together: the solver stopped with status " + r.solve.status +
                " after " + std::to_string(r.solve.iterations) + " iterations";
    return r;
  }
  const Json solver = {{"status", "given"},
                       {"given",
                        "steps 1 and 2 of a turning walk solved as one program "
                        "(runtime/planner/step_pair.hpp)"},
                       {"joined_solve",
                        {{"status", r.solve.status},
                         {"iterations", r.solve.iterations},
                         {"restarts", r.solve.restarts},
                         {"seconds", r.solve.seconds},
                         {"slowed_candidates", r.solve.slowed_candidates},
                         {"hessian_handed_on", false},
                         {"variables", safe.variables},
                         {"rows", joined.num_constraints()}}}};
  const std::vector<double> pa = joined.part_variables(0, r.solve.x.data());
  const std::vector<double> pb = joined.part_variables(1, r.solve.x.data());
  r.a = certify_given(a, ma, sa.safe->trajectory(pa.data()), solver, options);
  r.b = certify_given(b, mb, sb.safe->trajectory(pb.data()), solver, options);
  return r;
}

}  // namespace safemotion::planner
