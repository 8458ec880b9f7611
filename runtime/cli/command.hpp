// One `safeplan` subcommand: add_*_command registers its flags on the tool's CLI::App and returns
// the body to run once the command line has been parsed. safeplan_main.cpp lists them all; each
// lives in its own file here.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace safemotion {

struct Command {
  CLI::App* app = nullptr;   // the subcommand (parsed() tells whether it was chosen)
  std::function<int()> run;  // its body; user errors throw UserError (exit 2)
};

Command add_plan_command(CLI::App& app);
Command add_verify_command(CLI::App& app);
Command add_eval_command(CLI::App& app);
Command add_bound_command(CLI::App& app);
Command add_experiment_command(CLI::App& app);
Command add_multistart_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);

}  // namespace safemotion
