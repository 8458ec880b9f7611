#include "runtime/planner/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "codegen/model_hash.hpp"
#include "frontend/errors.hpp"
#include "runtime/planner/joined_nlp.hpp"
#include "runtime/planner/setup.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

// Stop once the objective has stalled this many iterations at a feasible point (both methods, so
// that they are compared under one termination rule; the classical rows are smooth and usually
// converge before).
constexpr int kStallIterations = 10;

const char* method_name(MethodKind m) { return m == MethodKind::Safe ? "safe" : "classical"; }
const char* cost_name(CostKind c) { return c == CostKind::Time ? "time" : "energy"; }

Json method_json(const Problem& p) {
  const Discretisation& d = p.discretisation;
  Json j = {{"name", method_name(d.method)}, {"cost", cost_name(p.cost)}};
  if (d.method == MethodKind::Classical)
    j["grid"] = d.grid;
  else
    j.update(safe_discretisation_json(d));
  if (p.cost == CostKind::Energy) j["quadrature_points"] = NlpSpec().quadrature_points;
  j["margin"] = p.solver.margin;
  j["margin_rule"] = "limit - margin * max(1, |limit|)";
  j["seed"] = p.seed;
  j["initial_guess"] =
      "mt19937_64(seed): T ~ U(middle third of the duration bounds); posture ~ U(middle half of "
      "each joint's range), projected onto the start pose and a centred static ZMP; control "
      "points blend it to its mirror, interior ones + U[-0.05, 0.05] rad";
  return j;
}

/// How the kernels were obtained: linked into the program, or just in time with each part's
/// compile (or cache load) time, which the solver's seconds do not include.
Json kernels_json(const KernelOrigin& o) {
  if (o.linked) return {{"origin", "linked"}};
  Json parts = Json::array();
  for (const KernelOrigin::Part& p : o.parts)
    parts.push_back({{"part", p.name},
                     {"from_cache", p.from_cache},
                     {"compile_seconds", p.compile_seconds},
                     {"load_seconds", p.load_seconds}});
  return {{"origin", "just in time"}, {"seconds", o.seconds}, {"parts", parts}};
}

Json solver_json(const PlanResult& r, const Problem& problem, const PlannerNlp& nlp,
                 const IpoptSettings& settings) {
  const NlpCounters& n = r.counters;
  Json eq = Json::array();
  for (const PoseEquality& e : r.boundary.equalities) eq.push_back(e.name);
  Json j = {{"name", ipopt_version()},
            {"status", r.solve.status},
            {"iterations", r.solve.iterations},
            {"restarts", r.solve.restarts},
            {"restarts_allowed", settings.restarts},
            {"cost", r.solve.cost},
            {"seconds", r.solve.seconds},
            {"cpu_seconds", r.solve.cpu_seconds},
            {"kernels", kernels_json(r.kernels)},
            {"evaluations",
             {{"cost", n.cost_evaluations},
              {"constraints", n.constraint_evaluations},
              {"jacobians", n.jacobian_evaluations},
              {"interval_kernel", n.interval_evaluations},
              {"point_kernel", n.point_evaluations}}},
            {"variables", nlp.num_variables()},
            {"equalities", eq},
            {"end_equalities_implied", r.boundary.end_implied},
            {"boundary_notes", r.boundary.notes},
            {"inequalities", nlp.num_inequalities()},
            {"linear_solver", kkt_solver_name(settings)},
            {"options", ipopt_options_json(settings)},
            {"stall_rule",
             {{"iterations", settings.stall_iterations},
              {"change", settings.stall_change},
              {"hover", settings.stall_hover},
              {"hover_below", settings.stall_hover_below},
              {"mu", settings.stall_mu},
              {"slowed_factors", settings.slowed_factors},
              {"slowed_violation", settings.slowed_violation},
              {"slowed_candidates", r.solve.slowed_candidates}}},
            {"stuck_rule",
             {{"iterations", settings.stuck_iterations},
              {"step", settings.stuck_step},
              {"regularization", settings.stuck_regularization}}}};
  if (r.image_inequalities > 0)
    j["image_inequalities"] = {
        {"rows", r.image_inequalities},
        {"note", "the rows of the step's mirror image on the other sole, held by the same solve"}};
  if (r.classical_start) {
    const SolveOutcome& c = *r.classical_start;
    j["start"] = {{"method", "classical"},
                  {"grid", problem.discretisation.grid},
                  {"status", c.status},
                  {"iterations", c.iterations},
                  {"seconds", c.seconds},
                  {"used", c.converged && !c.x.empty()},
                  {"hessian_handed_on", r.hessian_handed_on}};
  }
  return j;
}

/// The five constraints most violated at a failed solve's last point X: the dense check's rows
/// (g - limit > 0) and the boundary equalities the solver did not meet (|value - target|, an
/// unreachable end pose among them), compared relative to max(1, |limit|) as the summary
/// compares margins (an equality's limit is 0).
std::vector<PlanResult::Violation> worst_violations(const DenseCheck& d,
                                                    const std::vector<Constraint>& constraints,
                                                    PlannerNlp& nlp, const BoundaryChoice& boundary,
                                                    const std::vector<double>& x, double duration,
                                                    double equality_tolerance) {
  std::vector<std::pair<double, PlanResult::Violation>> all;
  for (size_t c = 0; c < constraints.size(); ++c) {
    const double excess = d.items[c].worst - constraints[c].limit;
    if (!(excess > 0.0) && !std::isnan(excess)) continue;
    const double scale = std::max(1.0, std::fabs(constraints[c].limit));
    all.push_back({std::isnan(excess) ? INFINITY : excess / scale,
                   {constraints[c].name, excess, d.items[c].at, d.items[c].at * duration}});
  }
  std::vector<double> g(static_cast<size_t>(nlp.num_constraints()));
  if (nlp.constraints(x.data(), g.data()))
    for (size_t e = 0; e < boundary.equalities.size(); ++e) {
      const double off = std::fabs(g[e]);
      const PoseEquality& eq = boundary.equalities[e];
      if (off > equality_tolerance)
        all.push_back({off, {eq.name + " (boundary equality)", off, eq.s, eq.s * duration}});
    }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<PlanResult::Violation> out;
  for (size_t i = 0; i < all.size() && i < 5; ++i) out.push_back(all[i].second);
  return out;
}

Json failed_json(const PlanResult& r) {
  Json worst = Json::array();
  for (const PlanResult::Violation& v : r.failed_violations)
    worst.push_back({{"constraint", v.constraint}, {"excess", v.excess}, {"s", v.s}, {"t", v.t}});
  return {{"status", r.solve.status},
          {"note", "the last point of a solve that did not converge: not a plan, not certified"},
          {"most_violated", worst}};
}

/// The rest of a plan once its trajectory is known: the certificate, the dense check, the step
/// figures, the status and the document (with SOLVER as its solver block). R.message becomes
/// "certified" or why not.
void finish_plan(PlanResult& r, const Problem& problem, const ModelWithKernels& mk,
                 const Model& model, const Trajectory& trajectory, const Json& solver,
                 const PlanOptions& options) {
  const KernelSet& kernels = *mk.kernels;
  r.certificate = certify(kernels, trajectory, r.constraints, problem.discretisation);
  StepFigureSampler sampler(mk.model, kernels, r.constraints);
  r.dense =
      dense_check(kernels, trajectory, r.constraints, options.dense_samples, sampler.observer());
  r.figures = sampler.finish(trajectory);
  r.certified = r.certificate->certified;
  const bool safe = problem.discretisation.method == MethodKind::Safe;
  if (safe && !r.certified) {
    r.status = "not_certified";
    r.exit_code = 1;
    r.message = "the certificate does not hold: " + r.certificate->failure;
  } else {
    r.exit_code = 0;
    r.message = r.certified ? "certified" : "not certified (" + r.certificate->failure + ")";
  }
  ModelReference ref = problem.model;
  ref.joints.clear();
  for (const ChainJoint& j : mk.model.joints) ref.joints.push_back(j.name);
  TrajectoryDocument doc{ref, trajectory, Json::object()};
  Json& extra = doc.extra;
  extra["problem"] = problem_json(problem, model);
  extra["method"] = method_json(problem);
  extra["solver"] = solver;
  Json cert = certificate_json(*r.certificate, r.constraints);
  cert["model_hash"] = codegen::model_hash(mk.model);
  cert["constraints_hash"] = constraint_set_hash(r.constraints, extra["problem"]);
  if (!safe) cert["note"] = "computed for a classical plan; not required for its status";
  extra["certificate"] = cert;
  extra["dense_check"] = dense_json(*r.dense, r.constraints);
  const Json figures = step_figures_json(*r.figures);
  if (!figures.empty()) extra["step_figures"] = figures;
  extra["certified"] = r.certified;
  r.document = std::move(doc);
}

/// IMAGE's variables as a signed selection of STEP's: for each, the variable of STEP (and its
/// sign) that MAP of STEP's trajectory makes it. Found from unit vectors, which the map (a signed
/// permutation of control points) carries exactly; anything else is refused, as is an image
/// whose own end conditions would not reproduce the mapped control points.
JoinedPart image_part(PlannerNlp& step, PlannerNlp& image,
                      const std::function<Trajectory(const Trajectory&)>& map) {
  const size_t n = static_cast<size_t>(step.num_variables());
  const size_t m = static_cast<size_t>(image.num_variables());
  std::vector<double> x(n, 0.0);
  x[CyclicMap::kDurationIndex] = 1.0;
  const auto image_of = [&] {
    const Trajectory t = map(step.trajectory(x.data()));
    std::vector<double> p = image.map().to_parameters(t);
    std::vector<std::vector<double>> points;
    for (int i = 0; i < t.num_joints(); ++i) points.push_back(t.control_points(i));
    if (image.map().control_points(p) != points || t.duration() != x[CyclicMap::kDurationIndex])
      throw InternalError("plan: the image's end conditions do not hold on the mapped step");
    return p;
  };
  const std::vector<double> base = image_of();
  for (size_t k = 1; k < m; ++k)
    if (base[k] != 0.0) throw InternalError("plan: the image map moves the zero trajectory");
  JoinedPart part{&image, std::vector<int>(m, -1), std::vector<double>(m, 0.0), 0.0, false};
  part.index[CyclicMap::kDurationIndex] = CyclicMap::kDurationIndex;
  part.sign[CyclicMap::kDurationIndex] = 1.0;
  for (size_t j = 1; j < n; ++j) {
    x[j] = 1.0;
    const std::vector<double> moved = image_of();
    x[j] = 0.0;
    for (size_t k = 1; k < m; ++k) {
      const double d = moved[k] - base[k];
      if (d == 0.0) continue;
      if ((d != 1.0 && d != -1.0) || part.index[k] != -1)
        throw InternalError("plan: the image is not a signed selection of the step's variables");
      part.index[k] = static_cast<int>(j);
      part.sign[k] = d;
    }
  }
  if (std::find(part.index.begin(), part.index.end(), -1) != part.index.end())
    throw InternalError("plan: an image variable follows from none of the step's");
  return part;
}

/// The image's rows for the solver (planning_nlp) that depend on the dynamics: torques, the ZMP,
/// the contact force, where a robot that is not its own mirror image differs between the two
/// soles. The image's kinematic rows are the step's own rows again when the legs mirror each
/// other: duplicated active rows would leave the solver's multipliers undetermined (tried: the
/// classical start then wandered for 600 iterations).
std::unique_ptr<PlannerNlp> image_nlp(const PlanOptions::Image& image, const Problem& step) {
  Problem p = *image.problem;
  p.solver.margin = step.solver.margin;
  return planning_nlp(p, *image.mk, p.discretisation.method, [](const Constraint& c) {
    return c.kind == "torque" || c.kind == "zmp" || c.kind == "contact";
  });
}

/// Solves NLP from START, with the image's rows (PlanOptions::image) held beside its own when
/// IMAGE is set: one joined program over the step's variables.
SolveOutcome solve_step(PlannerNlp& nlp, PlannerNlp* image,
                        const std::function<Trajectory(const Trajectory&)>& map,
                        const std::vector<double>& start, const IpoptSettings& settings,
                        const DenseBfgs* initial_hessian) {
  if (!image) return solve_with_ipopt(nlp, start, settings, initial_hessian);
  std::vector<int> all(static_cast<size_t>(nlp.num_variables()));
  for (size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  JoinedNlp joined(
      nlp.num_variables(),
      {{&nlp, all, std::vector<double>(all.size(), 1.0), 1.0, true}, image_part(nlp, *image, map)});
  return solve_with_ipopt(joined, start, settings, initial_hessian);
}

}  // namespace

IpoptSettings solver_settings(const Problem& problem, int variables, const PlanOptions& options) {
  IpoptSettings settings;
  settings.tol = problem.solver.tol;
  settings.max_iterations = problem.solver.max_iterations;
  settings.memory = std::min(100, std::max(6, 2 * variables));
  settings.stall_iterations = kStallIterations;
  settings.stall_change = problem.solver.stall_change;
  settings.stall_hover = problem.solver.stall_hover;
  settings.stall_hover_below = problem.solver.stall_hover_below.value_or(settings.stall_hover);
  settings.restarts = problem.solver.restarts;
  settings.slowed_factors = {1.0001, 1.0003, 1.001, 1.003};
  settings.verbose = options.verbose;
  settings.extra_options = options.ipopt_options;
  return settings;
}

Json safe_discretisation_json(const Discretisation& d) {
  Json j = {{"intervals", d.intervals}, {"form", d.form}};
  if (d.form == "taylor") j["order"] = d.order;
  if (d.tol > 0.0)
    j["tol"] = d.tol;
  else
    j["splits"] = d.splits;
  return j;
}

std::unique_ptr<EvaluationThreads> evaluation_threads(int threads) {
  return threads > 1 ? std::make_unique<EvaluationThreads>(threads) : nullptr;
}

PlanResult plan(const Problem& problem, const ModelWithKernels& mk, const PlanOptions& options) {
  if (!mk.kernels) throw InternalError("plan: no kernels for the model");
  const KernelSet& kernels = *mk.kernels;
  PlanResult r;
  r.kernels = mk.origin;
  check_problem_against_model(problem, kernels);
  const Model model = apply_limit_overrides(mk.model, problem.limits, problem.source);
  const ConstraintOptions rows = problem_constraint_options(problem, model);
  r.constraints = build_constraints(model, kernels, rows);
  check_constraint_set(r.constraints, model, kernels, rows, problem.degree, problem.source,
                       "trajectory.degree");
  r.boundary = boundary_equalities(problem, model, kernels);
  PlannerNlp nlp(
      kernels,
      make_nlp_spec(problem, model, tightened(r.constraints, problem.solver.margin), r.boundary));
  const std::unique_ptr<EvaluationThreads> threads = evaluation_threads(options.threads);
  nlp.set_threads(threads.get());
  r.x0 = options.initial ? nlp.map().to_parameters(*options.initial)
                         : initial_guess(nlp, model, problem, problem.seed);
  const IpoptSettings settings = solver_settings(problem, nlp.num_variables(), options);
  std::vector<double> start = r.x0;
  const std::optional<PlanOptions::Image>& image = options.image;
  const auto map = image ? image->map : std::function<Trajectory(const Trajectory&)>();
  if (problem.solver.classical_start && problem.discretisation.method == MethodKind::Safe) {
    Problem classical = problem;
    classical.discretisation.method = MethodKind::Classical;
    PlannerNlp grid(kernels,
                    make_nlp_spec(classical, model, tightened(r.constraints, problem.solver.margin),
                                  r.boundary));
    grid.set_threads(threads.get());
    r.classical_start = solve_with_ipopt(grid, r.x0, settings);
    if (r.classical_start->converged && !r.classical_start->x.empty()) start = r.classical_start->x;
  }
  const std::unique_ptr<PlannerNlp> image_rows = image ? image_nlp(*image, problem) : nullptr;
  if (image_rows) image_rows->set_threads(threads.get());
  // The classical start's Hessian model, for a step solved alone: with the image's rows beside
  // the step's (and in the turning walk's pair, step_pair.cpp) it led the safe solve to worse
  // local optima (walk seed 1: steps of 0.534 s instead of 0.483 s; the 0.02 rad turn: 0.905 s
  // instead of 0.554 s; docs/PERFORMANCE.md).
  const DenseBfgs* learnt = learnt_hessian(r.classical_start);
  r.hessian_handed_on = learnt && !image_rows;
  r.solve = solve_step(nlp, image_rows.get(), map, start, settings,
                       r.hessian_handed_on ? learnt : nullptr);
  r.image_inequalities = image_rows ? image_rows->num_inequalities() : 0;
  r.counters = nlp.counters();
  r.status = r.solve.status;
  ModelReference ref = problem.model;
  ref.joints.clear();
  for (const ChainJoint& j : mk.model.joints) ref.joints.push_back(j.name);
  if (!r.solve.converged || r.solve.x.empty()) {
    r.exit_code = 1;
    r.message = "no trajectory: the solver stopped with status " + r.solve.status + " after " +
                std::to_string(r.solve.iterations) + " iterations" +
                (r.solve.restarts > 0 ? " in " + std::to_string(r.solve.restarts + 1) + " starts"
                                      : std::string());
    if (!r.solve.x.empty()) {
      try {
        const Trajectory last = nlp.trajectory(r.solve.x.data());
        r.dense = dense_check(kernels, last, r.constraints, options.dense_samples);
        r.failed_violations = worst_violations(*r.dense, r.constraints, nlp, r.boundary, r.solve.x,
                                               last.duration(), settings.constr_viol_tol);
        TrajectoryDocument doc{ref, last, Json::object()};
        doc.extra["failed"] = failed_json(r);
        doc.extra["problem"] = problem_json(problem, model);
        doc.extra["method"] = method_json(problem);
        doc.extra["solver"] = solver_json(r, problem, nlp, settings);
        doc.extra["dense_check"] = dense_json(*r.dense, r.constraints);
        doc.extra["certified"] = false;
        r.failed_document = std::move(doc);
      } catch (const std::invalid_argument&) {
        // The last iterate gives no trajectory (T <= 0): nothing to inspect.
      }
    }
    return r;
  }

  finish_plan(r, problem, mk, model, nlp.trajectory(r.solve.x.data()),
              solver_json(r, problem, nlp, settings), options);
  r.message = std::string(method_name(problem.discretisation.method)) + " plan " + r.solve.status +
              ": cost " + std::to_string(r.solve.cost) + ", " + std::to_string(r.solve.iterations) +
              " iterations, " + r.message;
  return r;
}

PlanResult certify_given(const Problem& problem, const ModelWithKernels& mk,
                         const Trajectory& trajectory, const Json& solver,
                         const PlanOptions& options) {
  if (!mk.kernels) throw InternalError("certify_given: no kernels for the model");
  PlanResult r;
  r.kernels = mk.origin;
  check_problem_against_model(problem, *mk.kernels);
  const Model model = apply_limit_overrides(mk.model, problem.limits, problem.source);
  const ConstraintOptions rows = problem_constraint_options(problem, model);
  r.constraints = build_constraints(model, *mk.kernels, rows);
  check_constraint_set(r.constraints, model, *mk.kernels, rows, problem.degree, problem.source,
                       "trajectory.degree");
  r.boundary = boundary_equalities(problem, model, *mk.kernels);
  r.solve.status = r.status = "given";
  r.solve.converged = true;
  r.solve.cost = trajectory.duration();
  finish_plan(r, problem, mk, model, trajectory, solver, options);
  r.message = "given trajectory " + r.message;
  return r;
}

namespace {

/// DOC written to PATH with its URDF path relative to PATH's folder.
void write_document(const std::string& path, const TrajectoryDocument& doc) {
  write_trajectory_file(path, with_urdf_relative_to(path, doc));
}

}  // namespace

TrajectoryDocument with_urdf_relative_to(const std::string& path, TrajectoryDocument doc) {
  namespace fs = std::filesystem;
  const fs::path urdf = fs::absolute(fs::path(doc.model.urdf)).lexically_normal();
  const fs::path dir = fs::absolute(fs::path(path)).lexically_normal().parent_path();
  const fs::path relative = urdf.lexically_relative(dir);
  doc.model.urdf = relative.empty() ? urdf.string() : relative.string();
  return doc;
}

void write_plan(const std::string& path, const PlanResult& result) {
  if (!result.document)
    throw UserError(
        describe(path, "(file)", "a trajectory to write", "none (" + result.status + ")"));
  write_document(path, *result.document);
}

std::string plan_file_text(const std::string& path, const PlanResult& result) {
  if (!result.document)
    throw UserError(
        describe(path, "(file)", "a trajectory to write", "none (" + result.status + ")"));
  return trajectory_file_text(with_urdf_relative_to(path, *result.document));
}

std::string failed_plan_path(const std::string& path) {
  const std::string suffix = ".json";
  if (path.size() > suffix.size() &&
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return path.substr(0, path.size() - suffix.size()) + ".failed.json";
  return path + ".failed.json";
}

void write_failed_plan(const std::string& path, const PlanResult& result) {
  if (!result.failed_document)
    throw UserError(describe(path, "(file)", "a failed solve's last point to write", "none"));
  write_document(failed_plan_path(path), *result.failed_document);
}

}  // namespace safemotion::planner
