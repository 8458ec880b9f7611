// `safeplan multistart`: many solves of one problem from seeded random initial guesses, on worker
// processes or the ranks of an MPI job, streamed to a resumable CSV, then summarised
// (runtime/multistart/multistart.hpp).
#include <unistd.h>

#include <iostream>
#include <memory>

#include "frontend/errors.hpp"
#include "runtime/cli/batch_flags.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/model_warnings.hpp"
#include "runtime/cli/problem_flags.hpp"
#include "runtime/multistart/multistart.hpp"

namespace safemotion {
namespace {

ModelWithKernels load_model(const Problem& p) {
  return load_model_with_kernels(p.model, ".", p.source, shipped_kernels(), kernel_needs(p));
}

}  // namespace

Command add_multistart_command(CLI::App& app) {
  struct Flags {
    ProblemFlags problem;
    BatchFlags batch;
    multistart::MultistartOptions options;
    bool summary_only = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand(
      "multistart", "solve a problem from many random initial guesses and summarise the costs");
  f->problem.add_to(*cmd);
  cmd->get_option("PROBLEM")->required(false);  // not needed with --summary-only
  cmd->add_option("--runs", f->options.runs, "runs N (seeds: the problem's seed + 0 .. N-1)")
      ->check(CLI::Range(1L, 1L << 30));
  f->batch.add_to(*cmd);
  cmd->add_option("-o,--output", f->options.results, "results CSV (resumed when it exists)")
      ->required();
  cmd->add_option("--resolution", f->options.resolution,
                  "relative resolution at which the summary clusters costs")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--summary-only", f->summary_only,
                "summarise the results CSV again without running anything");
  return {cmd, [f] {
            multistart::MultistartOptions& o = f->options;
            o.problem_file = f->problem.problem_file;
            o.dense_samples = f->batch.dense_samples;
            if (f->summary_only) {
              if (f->batch.mpi)
                throw UserError("--summary-only: runs nothing, so it takes no --mpi");
              if (o.problem_file.empty())
                return multistart::summarise_results_file(o.results, o.resolution, std::nullopt,
                                                          std::cout);
            } else if (o.problem_file.empty() || o.runs <= 0) {
              std::cerr << "safeplan multistart: PROBLEM and --runs are required (unless "
                           "--summary-only)\nRun with --help for more information.\n";
              return 2;
            }
            if (!f->summary_only) o.jobs = f->batch.worker_processes();
            // Another MPI rank: the problem and the model, quietly (rank 0 warns), and the job.
            auto setup = [f] {
              auto p = std::make_shared<const Problem>(
                  single_step(f->problem.read(), "safeplan multistart"));
              auto mk = std::make_shared<const ModelWithKernels>(load_model(*p));
              const multistart::Job job =
                  multistart::multistart_job(*p, *mk, f->options.dense_samples);
              return multistart::Job([p, mk, job](std::uint64_t seed) { return job(seed); });
            };
            return f->batch.run(setup, [f](multistart::RemoteWorkers* remote) {
              multistart::MultistartOptions& o = f->options;
              const Problem p = single_step(f->problem.read(), "safeplan multistart");
              const ModelWithKernels mk = load_model(p);
              print_model_warnings(mk.model, "safeplan");
              if (f->summary_only)
                return multistart::summarise_results_file(
                    o.results, o.resolution, multistart::multistart_settings(p, mk, o), std::cout);
              o.remote = remote;
              return multistart::run_multistart(p, mk, o, std::cout, std::cerr,
                                                ::isatty(STDERR_FILENO) == 1);
            });
          }};
}

}  // namespace safemotion
