// `safeplan multistart`: many solves of one problem from seeded random initial guesses, on worker
// processes, streamed to a resumable CSV, then summarised (runtime/multistart/multistart.hpp).
#include <unistd.h>

#include <iostream>
#include <memory>
#include <thread>

#include "frontend/errors.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/model_warnings.hpp"
#include "runtime/cli/problem_flags.hpp"
#include "runtime/multistart/multistart.hpp"

namespace safemotion {

Command add_multistart_command(CLI::App& app) {
  struct Flags {
    ProblemFlags problem;
    multistart::MultistartOptions options;
    bool summary_only = false;
  };
  auto f = std::make_shared<Flags>();
  f->options.jobs = std::max(1u, std::thread::hardware_concurrency());
  CLI::App* cmd = app.add_subcommand(
      "multistart", "solve a problem from many random initial guesses and summarise the costs");
  f->problem.add_to(*cmd);
  cmd->get_option("PROBLEM")->required(false);  // not needed with --summary-only
  cmd->add_option("--runs", f->options.runs, "runs N (seeds: the problem's seed + 0 .. N-1)")
      ->check(CLI::Range(1L, 1L << 30));
  cmd->add_option("--jobs", f->options.jobs, "worker processes J (default: the CPUs)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("-o,--output", f->options.results, "results CSV (resumed when it exists)")
      ->required();
  cmd->add_option("--resolution", f->options.resolution,
                  "relative resolution at which the summary clusters costs")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--samples", f->options.dense_samples, "dense check samples per run")
      ->capture_default_str()
      ->check(CLI::Range(2, 1 << 24));
  cmd->add_flag("--summary-only", f->summary_only,
                "summarise the results CSV again without running anything");
  return {cmd, [f] {
            multistart::MultistartOptions& o = f->options;
            o.problem_file = f->problem.problem_file;
            if (f->summary_only) {
              if (o.problem_file.empty())
                return multistart::summarise_results_file(o.results, o.resolution, std::nullopt,
                                                          std::cout);
            } else if (o.problem_file.empty() || o.runs <= 0) {
              std::cerr << "safeplan multistart: PROBLEM and --runs are required (unless "
                           "--summary-only)\nRun with --help for more information.\n";
              return 2;
            }
            const Problem p = f->problem.read();
            const ModelWithKernels mk =
                load_model_with_kernels(p.model, ".", p.source, shipped_kernels(), kernel_needs(p));
            print_model_warnings(mk.model, "safeplan");
            if (f->summary_only)
              return multistart::summarise_results_file(
                  o.results, o.resolution, multistart::multistart_settings(p, mk, o), std::cout);
            return multistart::run_multistart(p, mk, o, std::cout, std::cerr,
                                              ::isatty(STDERR_FILENO) == 1);
          }};
}

}  // namespace safemotion
