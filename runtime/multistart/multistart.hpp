// `safeplan multistart` (docs/DESIGN.md section 8, docs/MULTISTART.md): N solves of one problem
// from seeded random initial guesses, on J worker processes (worker_pool.hpp), each finished
// run appended to the results CSV at once (results_file.hpp), then the repeatability summary
// (summary.hpp) printed and written beside the CSV.
//
// Seeds: run i (0 <= i < N) uses the problem's seed + i (the problem file's `seed`, or --seed).
// A seed already in the CSV is not run again, so the same command resumes an interrupted batch;
// a larger N extends it. A seed whose run crashed (the worker died) is the exception: a resume
// runs it again, and the new line supersedes the crashed one. A run that throws (an exception
// other than an input error) is recorded with status "error: <message>" and is not run again.
//
// With --mpi (docs/MPI.md) the same batch runs on MPI rank 0, the other ranks as remote workers
// (MultistartOptions::remote) running multistart_job; the CSV, its rows and the summary are the
// same.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "runtime/kernels/model_kernels.hpp"
#include "runtime/multistart/job_reply.hpp"
#include "runtime/multistart/remote_workers.hpp"
#include "runtime/planner/plan.hpp"
#include "runtime/problem/problem.hpp"

namespace safemotion::multistart {

struct MultistartOptions {
  std::string problem_file;  // as given, for the record
  long runs = 0;
  int jobs = 1;                     // worker processes (0: only the remote workers)
  RemoteWorkers* remote = nullptr;  // the other MPI ranks (mpi_world.hpp), or none
  std::string results;              // the CSV
  double resolution = 1e-3;         // relative, for the clusters
  int dense_samples = 100000;
};

/// What a results file records and a resume must match: the problem (without its seed), the
/// model's hash, method, cost, discretisation, solver settings and dense samples; and, not
/// compared, the problem file's name.
nlohmann::ordered_json multistart_settings(const Problem& problem, const ModelWithKernels& mk,
                                           const MultistartOptions& options);

/// What a worker runs for each seed: planner::plan (a test may pass another).
using PlanRunner = std::function<planner::PlanResult(const Problem&, const ModelWithKernels&,
                                                     const planner::PlanOptions&)>;

/// The job a worker runs for each seed: PLAN of PROBLEM with that seed, as its CSV row.
Job multistart_job(const Problem& problem, const ModelWithKernels& mk, int dense_samples,
                   const PlanRunner& plan = planner::plan);

/// An exception's message as a run's status: "error: " and the message on one line, cut to 120
/// bytes.
std::string error_status(const std::string& what);

/// For a batch's last line: "; rank 0 spent N us of CPU a row ..." (its time per row from the
/// remote workers), or "" without them.
std::string rank0_overhead_note(const RemoteWorkers* remote);

/// Runs the batch; progress on ERR (a bar when ERR_TERMINAL), the summary on OUT. Returns 0 when
/// every run is in the CSV, 128 + the signal when interrupted (what it finished is kept).
int run_multistart(const Problem& problem, const ModelWithKernels& mk,
                   const MultistartOptions& options, std::ostream& out, std::ostream& err,
                   bool err_terminal, const PlanRunner& plan = planner::plan);

/// `--summary-only`: summarises every run in RESULTS (after checking its settings against
/// EXPECTED when given), prints the summary on OUT and writes it beside RESULTS.
int summarise_results_file(const std::string& results, double resolution,
                           const std::optional<nlohmann::ordered_json>& expected,
                           std::ostream& out);

/// RESULTS without a ".csv" ending: the summary goes to BASE.summary.md and BASE.summary.json.
std::string summary_base(const std::string& results);

}  // namespace safemotion::multistart
