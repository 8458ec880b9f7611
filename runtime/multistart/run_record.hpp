// One multi-start run as it is stored: a row of the results CSV (docs/MULTISTART.md).
//
// Columns, in this order:
//   seed              the initial guess's seed (the problem's seed + the run index)
//   method            classical | safe
//   cost_function     time | energy
//   status            the planner's status (runtime/planner/plan.hpp): solved,
//                     solved_to_acceptable_level, solved_stalled, not_certified (a safe solve
//                     that converged without a certificate), infeasible, max_iterations,
//                     stuck, failed: ..., error: ... (the run threw; a short message), or
//                     crashed: ... (the worker process died)
//   converged         1 when the solver converged (the planner's own verdict, so a status the
//                     planner adds later needs no change here), else 0
//   cost              the cost of the solver's last iterate (empty when it returned none)
//   iterations        Ipopt iterations, over all starts (solver.restarts) and the classical
//                     start (solver.start: classical)
//   solve_seconds     the solve's wall time, the classical start included; run_seconds adds
//                     set-up, certificate, dense check
//   certified         1 when the certificate over the safe discretisation holds, else 0
//   worst_violation   dense check (converged runs only, else empty): the largest g - limit over
//                     every sample and constraint, against the real limits; > 0 is a violation
//   worst_constraint  the constraint that gave it
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "runtime/planner/plan.hpp"

namespace safemotion::multistart {

struct RunRecord {
  std::uint64_t point = 0;  // safeplan sweep: the grid point's index (results_file.hpp); else 0
  std::uint64_t seed = 0;
  std::string method, cost_function, status;
  bool solver_converged = false;
  std::optional<double> cost;
  int iterations = 0;
  double solve_seconds = 0.0, run_seconds = 0.0;
  bool certified = false;
  std::optional<double> worst_violation;
  std::string worst_constraint;

  /// The solver converged (column converged), certified or not.
  bool converged() const { return solver_converged; }
  /// Converged and, for a safe plan, certified: `safeplan plan` would exit 0. Every other run is
  /// a failure.
  bool succeeded() const;
  /// The worker died during the run (status crashed: ...): no solve time, and a resume runs the
  /// seed again.
  bool crashed() const { return status.rfind("crashed", 0) == 0; }
  /// A converged run whose dense check found a sample above a limit.
  bool dense_violation() const { return worst_violation && *worst_violation > 0.0; }
};

/// The record of one plan() of PROBLEM (whose seed is the run's) that took RUN_SECONDS.
RunRecord record_from_plan(const Problem& problem, const planner::PlanResult& result,
                           double run_seconds);

/// The CSV column header line (no newline).
std::string csv_header();
/// RECORD as one CSV line (no newline); numbers round-trip exactly.
std::string csv_row(const RunRecord& record);
/// Parses one CSV line; throws UserError naming FILE and the line on malformed content.
RunRecord parse_csv_row(const std::string& line, const std::string& file, long line_number);

/// FIELD as one CSV field: quoted when it holds a comma or a quote (RFC 4180), control
/// characters as spaces, bytes that are not UTF-8 as U+FFFD.
std::string csv_field(const std::string& field);

}  // namespace safemotion::multistart
