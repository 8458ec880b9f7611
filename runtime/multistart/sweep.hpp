// `safeplan sweep` (docs/MULTISTART.md, "Motion libraries"): every point of a grid of problems
// (sweep_grid.hpp) planned from K seeded random initial guesses, on the worker pool and, with
// --mpi, the other MPI ranks, exactly as a multistart batch (multistart.hpp). LIBRARY/ holds
//
//   runs.csv         every run, as a multistart results file with a point column
//                    (results_file.hpp, kSweepResults): streamed, resumed, locked the same way
//   point-NNNN.json  the best certified plan of point NNNN (a trajectory file, docs/DESIGN.md
//                    section 8, its URDF path relative to LIBRARY)
//   index.csv        one row per point: its values, runs, certified runs, and its best plan's
//                    seed, cost, duration and file (empty when no run of it is certified);
//                    written when every run is in
//
// Point i's runs use the seeds seed .. seed + K - 1 of its problem (the problem file's seed, or
// --seed), so a point's runs are those of `safeplan multistart` on its problem. A point's best
// plan is, of its runs that converged with a certificate (computed for classical plans too), the
// one of lowest cost; of equal costs the lowest seed, so the library does not depend on the order
// the runs finished in. A worker sends a certified run's trajectory with its row; rank 0 writes
// the file when it beats the point's best so far, and then appends the row, so that every row
// naming a best plan has it on disk (a resume checks that it does).
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "runtime/kernels/model_kernels.hpp"
#include "runtime/multistart/multistart.hpp"
#include "runtime/multistart/remote_workers.hpp"
#include "runtime/multistart/sweep_grid.hpp"
#include "runtime/problem/problem.hpp"

namespace safemotion::multistart {

struct SweepPoint {
  std::vector<std::string> values;       // one per axis
  Problem problem;                       // the problem file with those values, then the flags
  const ModelWithKernels* mk = nullptr;  // its model (shared by the points of one model)
};

struct SweepOptions {
  std::string problem_file;  // as given, for the record
  std::vector<SweepAxis> axes;
  long runs_per_point = 0;
  int jobs = 1;                     // worker processes (0: only the remote workers)
  RemoteWorkers* remote = nullptr;  // the other MPI ranks (mpi_world.hpp), or none
  std::string library;              // the directory
  int dense_samples = 100000;
};

/// At most this many runs per point (a run's key holds its index in 32 bits).
inline constexpr long kMaxRunsPerPoint = 1L << 20;

/// LIBRARY's files.
std::string library_runs_path(const std::string& library);
std::string library_index_path(const std::string& library);
std::string point_file_name(std::size_t point);

/// What runs.csv records and a resume must match: multistart_settings of the first point (the
/// problem with every axis at its first value) and the axes with their values (and which are
/// --with).
nlohmann::ordered_json sweep_settings(const std::vector<SweepPoint>& points,
                                      const SweepOptions& options);

/// What a worker runs for each run key (the point in the high 32 bits, the run's index in the
/// low ones): PLAN of the point's problem with that run's seed, as its row of runs.csv, followed
/// by the plan's duration and trajectory file when it is certified.
Job sweep_job(const std::vector<SweepPoint>& points, const SweepOptions& options,
              const PlanRunner& plan = planner::plan);

/// Runs the sweep; progress on ERR (a bar when ERR_TERMINAL), the index as a table on OUT.
/// Returns 0 when every run is in runs.csv, 128 + the signal when interrupted.
int run_sweep(const std::vector<SweepPoint>& points, const SweepOptions& options, std::ostream& out,
              std::ostream& err, bool err_terminal, const PlanRunner& plan = planner::plan);

}  // namespace safemotion::multistart
