// The figure experiments as subcommands of `safeplan experiment` (runtime/cli/
// experiment_command.cpp lists them): zmp-history (figures 2 and 5), zmp-enclosure (figure 4),
// stick (figures 3, 6 and 7), step-history (the physical step's conditions over time), view (the
// motion in 3-D in the browser), walk-map (a walk from above, and its margins per step).
#pragma once

#include "runtime/cli/command.hpp"

namespace safemotion::experiments {

Command add_zmp_history_experiment(CLI::App& experiment);
Command add_zmp_enclosure_experiment(CLI::App& experiment);
Command add_stick_experiment(CLI::App& experiment);
Command add_step_history_experiment(CLI::App& experiment);
Command add_view_experiment(CLI::App& experiment);
Command add_walk_map_experiment(CLI::App& experiment);

}  // namespace safemotion::experiments
