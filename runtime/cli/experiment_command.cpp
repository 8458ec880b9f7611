// `safeplan experiment NAME`: the paper's experiments, reproduced. Each experiment registers
// itself here as a subcommand of `experiment`.
#include <iostream>
#include <memory>
#include <vector>

#include "runtime/cli/command.hpp"
#include "runtime/cli/figure_commands.hpp"
#include "runtime/experiments/table1.hpp"

namespace safemotion {
namespace {

Command add_table1_experiment(CLI::App& experiment) {
  auto o = std::make_shared<Table1Options>();
  CLI::App* cmd = experiment.add_subcommand(
      "table1", "Table I: accuracy and time of the ZMP enclosure against N_b, for every form");
  cmd->add_option("--trajectory", o->trajectory, "trajectory file (JSON)")->capture_default_str();
  cmd->add_option("-o", o->output_dir, "write table1.dat and table1_results.md here");
  cmd->add_option("--reference-splits", o->reference_splits, "sub-intervals of the actual width")
      ->capture_default_str()
      ->check(CLI::Range(256, 1 << 20));
  cmd->add_option("--repetitions", o->repetitions, "timing repetitions (median)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  return {cmd, [o] { return run_table1(*o, shipped_kernels(), std::cout); }};
}

}  // namespace

Command add_experiment_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("experiment", "the paper's experiments, reproduced");
  cmd->require_subcommand(1);
  const std::vector<Command> experiments = {
      add_table1_experiment(*cmd),
      safemotion::experiments::add_zmp_history_experiment(*cmd),
      safemotion::experiments::add_zmp_enclosure_experiment(*cmd),
      safemotion::experiments::add_stick_experiment(*cmd),
      safemotion::experiments::add_step_history_experiment(*cmd),
      safemotion::experiments::add_view_experiment(*cmd),
      safemotion::experiments::add_walk_map_experiment(*cmd)};
  return {cmd, [experiments] {
            for (const Command& e : experiments)
              if (e.app->parsed()) return e.run();
            return 2;
          }};
}

}  // namespace safemotion
