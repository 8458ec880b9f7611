// `safeplan plan`: one solve of a Problem, from a random initial guess, to a trajectory document
// with every block (docs/DESIGN.md, section 8): problem, method, solver (status, iterations,
// evaluation counts, cost, time, which boundary equalities were given), certificate, and the
// dense check.
//
// Outcomes (PlanResult::exit_code, what `safeplan plan` exits with):
//   0  the solver converged (status solved, solved_to_acceptable_level or solved_stalled: see
//      ipopt_solver.hpp); for the safe method
//      the certificate also holds (every guaranteed bound within its real limit, no tolerance).
//      The document is complete and should be written.
//   1  the solver failed (status infeasible, max_iterations, stuck, failed: ...): no document,
//      nothing is written; or a safe solve converged but its certificate does not hold (status
//      "not_certified"): the document is complete, marked "certified": false, and written for
//      inspection.
// Input errors (unknown joints in limits, bad targets, ...) throw UserError (exit 2).
//
// The initial guess is random from the problem's seed (initial_guess.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "runtime/kernels/model_kernels.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/certify.hpp"
#include "runtime/planner/evaluation_threads.hpp"
#include "runtime/planner/initial_guess.hpp"
#include "runtime/planner/ipopt_solver.hpp"
#include "runtime/planner/nlp.hpp"
#include "runtime/planner/step_figures.hpp"
#include "runtime/problem/problem.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::planner {

struct PlanOptions {
  bool verbose = false;                    // Ipopt's iteration log
  int dense_samples = 100000;              // the dense check after the solve
  std::vector<std::string> ipopt_options;  // IpoptSettings::extra_options
  /// Start the solve from this trajectory (its free control points and duration) instead of the
  /// random guess from the problem's seed; it must have the problem's degree, control points
  /// and the chain's joints.
  std::optional<Trajectory> initial;
  /// Another step whose rows the same solve holds: PROBLEM's rows on MK, evaluated on MAP of the
  /// trajectory (a walk's mirror image of the step on the other sole, walk.hpp). MAP must be a
  /// signed selection of the control points (a mirror), keeping the duration; the solve's cost
  /// and equalities are the planned step's alone, and the plan's certificate covers its rows
  /// only: the image is certified on its own (certify_given).
  struct Image {
    const Problem* problem = nullptr;
    const ModelWithKernels* mk = nullptr;
    std::function<Trajectory(const Trajectory&)> map;
  };
  std::optional<Image> image;
  /// Threads sharing each evaluation of a solve (EvaluationThreads); 1: the caller's alone. The
  /// plan is the same to the bit with any number.
  int threads = 1;
};

/// THREADS for a solve's evaluations, or nullptr for 1 (or fewer).
std::unique_ptr<EvaluationThreads> evaluation_threads(int threads);

struct PlanResult {
  std::string status;  // the solver's status, or "not_certified"
  int exit_code = 1;
  bool certified = false;                      // the certificate holds (safe or classical)
  std::string message;                         // one line for the user
  std::optional<TrajectoryDocument> document;  // set when there is something to write
  /// A failed solve's last iterate, when Ipopt returned one: marked "failed" (never a plan:
  /// verify refuses it), with the most violated constraints (failed_violations, also in it).
  std::optional<TrajectoryDocument> failed_document;
  struct Violation {
    std::string constraint;
    double excess = 0.0;  // g - limit > 0, the constraint's units
    double s = 0.0, t = 0.0;
  };
  std::vector<Violation> failed_violations;  // the five largest, relative to max(1, |limit|)
  SolveOutcome solve;
  std::optional<SolveOutcome> classical_start;  // solver.start: classical, for a safe solve
  /// The safe solve began with the classical start's Hessian model (a step solved alone; see
  /// plan.cpp for why not with its image's rows).
  bool hessian_handed_on = false;
  int image_inequalities = 0;  // the image's rows the solve also held (PlanOptions::image)
  NlpCounters counters;
  std::vector<double> x0;
  BoundaryChoice boundary;
  std::vector<Constraint> constraints;  // with the real limits
  std::optional<Certificate> certificate;
  std::optional<DenseCheck> dense;
  std::optional<StepFigures> figures;  // sampled at the dense check's points
  KernelOrigin kernels;                // how the kernels were obtained (not in solve.seconds)
};

/// Solves PROBLEM on MK (the model and kernels of problem.model). Throws UserError on input
/// errors; solver failures are in the result.
PlanResult plan(const Problem& problem, const ModelWithKernels& mk,
                const PlanOptions& options = {});

/// The Ipopt settings plan() solves PROBLEM with, for a program of VARIABLES variables.
IpoptSettings solver_settings(const Problem& problem, int variables, const PlanOptions& options);

/// The safe discretisation of D as the trajectory document's method block spells it:
/// intervals, form, order (Taylor form only), then tol (adaptive bisection) or splits. The
/// method block of a safe plan and the multistart settings of every batch use it.
nlohmann::ordered_json safe_discretisation_json(const Discretisation& d);

/// Certifies TRAJECTORY for PROBLEM on MK exactly as plan() certifies a solve's result (the same
/// rows, certificate, dense check and document), without solving: status "given", and SOLVER as
/// the document's solver block (where the trajectory came from). Throws UserError as plan().
PlanResult certify_given(const Problem& problem, const ModelWithKernels& mk,
                         const Trajectory& trajectory, const nlohmann::ordered_json& solver,
                         const PlanOptions& options = {});

/// DOC with its URDF path relative to the directory of PATH (where DOC will be written).
TrajectoryDocument with_urdf_relative_to(const std::string& path, TrajectoryDocument doc);

/// Writes result.document to PATH atomically, with the URDF path made relative to PATH's
/// directory. Throws UserError when there is no document or it cannot be written.
void write_plan(const std::string& path, const PlanResult& result);

/// What write_plan writes to PATH, as text (for a process that hands the file to another to
/// write: safeplan sweep's workers).
std::string plan_file_text(const std::string& path, const PlanResult& result);

/// Where a failed solve's best point goes for the output path PATH: TRAJ.json -> TRAJ.failed.json
/// (PATH.failed.json when PATH does not end in .json).
std::string failed_plan_path(const std::string& path);

/// Writes result.failed_document to failed_plan_path(PATH).
void write_failed_plan(const std::string& path, const PlanResult& result);

}  // namespace safemotion::planner
