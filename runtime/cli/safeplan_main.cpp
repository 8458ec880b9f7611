// safeplan: the planner's command line (docs/DESIGN.md, section 8). Each subcommand lives in
// runtime/cli/.
#include <vector>

#include "codegen/cli_common.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/kernels/jit/jit_kernels.hpp"

using namespace safemotion;

int main(int argc, char** argv) {
  CLI::App app{"safeplan: plan, certify and inspect safe motions", "safeplan"};
  app.require_subcommand(1);
  jit::install_jit_kernel_provider();  // models with no kernels linked in: compile them now
  const std::vector<Command> commands = {
      add_plan_command(app),  add_verify_command(app),     add_eval_command(app),
      add_bound_command(app), add_experiment_command(app), add_multistart_command(app),
      add_sweep_command(app),
  };
  if (int code = parse_command_line(app, argc, argv); code >= 0) return code;
  return run_guarded("safeplan", [&] {
    for (const Command& c : commands)
      if (c.app->parsed()) return c.run();
    return 2;
  });
}
