// The paper's figures 2 and 5 (`safeplan experiment zmp-history`): the ZMP time history of a
// classical plan, its grid nodes marked (figure 2: the constraint holds at the nodes, not
// necessarily between them), beside a safe plan's, with the guaranteed enclosure of the ZMP over
// each of its K intervals drawn as a box (figure 5), and the sole's bounds.
//
// The curves are the double kernel sampled densely in s; the grid nodes are the classical
// planner's s_k = k / (N - 1) (runtime/planner/nlp.hpp); the boxes are IntervalBounder::uniform
// of the ZMP x = -n_y / f_z over each interval [k/K, (k+1)/K] with N_b sub-intervals. N, K, N_b
// and the form come from each file's "method" block unless given.
//
// Outputs in output_dir: NAME.dat (gnuplot blocks, described in its header), NAME.md (the
// figures: ZMP range, time outside the sole, box hull), NAME.gp, NAME.png, NAME.svg.
#pragma once

#include <iosfwd>
#include <string>

namespace safemotion::experiments {

struct ZmpHistoryOptions {
  std::string classical, safe;  // trajectory files; at least one
  std::string output_dir;
  std::string name = "zmp_history";
  int samples = 2000;  // dense samples of each curve
  int grid = 0;        // classical grid points N (0: the file's method.grid)
  int intervals = 0;   // safe intervals K (0: the file's method.intervals)
  int splits = 0;      // N_b (0: the file's method.splits)
  std::string form;    // natural | centered | taylor ("": the file's method.form, else natural)
  int order = 0;       // Taylor order (0: the file's method.order, else 2)
};

/// Runs the experiment, prints its figures to OUT, writes the outputs. Throws UserError on a bad
/// file or option.
int run_zmp_history(const ZmpHistoryOptions& options, std::ostream& out);

}  // namespace safemotion::experiments
