// The paper's figure 4 (`safeplan experiment zmp-enclosure`): the guaranteed enclosure of the
// ZMP x = -n_y / f_z over K = 6 equal intervals of a trajectory, for several N_b (uniform
// splitting) and every inclusion form (natural, centred, Taylor of order 2..4; runtime/
// experiments/table1.hpp), drawn as boxes over the densely sampled ZMP: splitting, and the
// higher-order forms, tighten the boxes towards the sampled range.
//
// Outputs in output_dir: NAME.dat (gnuplot blocks, described in its header), NAME.md (eps of
// paper eq. 19 per form and N_b, against the actual widths of runtime/experiments/table1.hpp),
// NAME.gp, NAME.png, NAME.svg.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace safemotion::experiments {

struct ZmpEnclosureOptions {
  std::string trajectory = "models/hoap3/reference_step.json";
  std::string output_dir;
  std::string name = "zmp_enclosure";
  int intervals = 6;                          // K
  std::vector<int> splits = {1, 4, 16, 128};  // N_b
  std::vector<std::string> forms;             // form labels; empty: every form
  int samples = 2000;                         // dense samples of the ZMP
  int reference_splits = 1 << 15;             // sub-intervals of the actual widths
};

/// Runs the experiment, prints its figures to OUT, writes the outputs. Throws UserError on a bad
/// file or option.
int run_zmp_enclosure(const ZmpEnclosureOptions& options, std::ostream& out);

}  // namespace safemotion::experiments
