// The summary of a multi-start batch, like the paper's Tables II-V (docs/MULTISTART.md):
//
//  - failure: a run whose solver did not converge (column converged 0: infeasible,
//    max_iterations, failed: ..., error: ..., crashed: ...) or, for the safe method, whose
//    certificate does not hold (status not_certified). This is the run `safeplan plan` would
//    exit 1 for. A converged status (solved, solved_to_acceptable_level, solved_stalled) is the
//    planner's verdict, recorded in the CSV, not a list kept here.
//  - clusters: the costs of the other runs, sorted; a cluster starts at its lowest cost c0 and
//    holds every cost c <= c0 + resolution * |c0| (relative resolution, 1e-3 by default), so no
//    cluster is wider than the resolution however the costs are spread. Each cluster's share
//    (repeatability, %) is of all runs, so the clusters and the failures add up to 100 %.
//  - converged runs (the solver converged, certified or not): how many the dense check finds
//    violating a constraint (a sample above its real limit, i.e. between the grid nodes for a
//    classical plan) and how many are certified over the safe discretisation.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/multistart/run_record.hpp"

namespace safemotion::multistart {

struct CostCluster {
  double value = 0.0;  // the median cost of its runs
  double low = 0.0, high = 0.0;
  long runs = 0;
  long dense_violations = 0;
};

struct Summary {
  double resolution = 1e-3;
  long runs = 0;
  long failures = 0;
  std::map<std::string, long> failures_by_status;
  std::vector<CostCluster> clusters;                          // by increasing cost
  long converged = 0, dense_violations = 0, certified = 0;    // of the converged runs
  double solve_median = 0.0, solve_q1 = 0.0, solve_q3 = 0.0;  // seconds, runs not crashed
  double run_seconds_total = 0.0;
};

/// RESOLUTION > 0 (relative).
Summary summarise(const std::vector<RunRecord>& records, double resolution);

/// The summary as markdown: a title and the settings from SETTINGS (the results file's), the
/// repeatability table, then the failures, dense check, certificates and solve times.
std::string summary_markdown(const Summary& s, const nlohmann::ordered_json& settings);
/// The same as JSON (format safemotion-multistart-summary/1), naming RESULTS (the CSV).
nlohmann::ordered_json summary_json(const Summary& s, const nlohmann::ordered_json& settings,
                                    const std::string& results);

}  // namespace safemotion::multistart
