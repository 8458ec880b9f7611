// The physical step's conditions over time (`safeplan experiment step-history`): for a classical
// plan (its grid nodes marked: the rows hold there, not necessarily between them) beside a safe
// plan (the guaranteed enclosure over each of its K certificate intervals drawn as a box), one
// panel each of
//   (a) the lowest swing-sole corner's height, with the ground and the lift the file asks for;
//   (b) the normal force f_z at the stance sole, with the file's minimum (a share of the weight);
//   (c) the friction ratio |f_x| / f_z, with the Coulomb coefficient mu;
//   (d) the ZMP x, with the sole's x extent.
// It is zmp-history (zmp_history.hpp) for every condition of models/hoap3/step5cm_physical.yaml.
//
// The corner heights are -g of the file's swing_clearance rows, f_z and f_x the kernel's ground
// wrench, the ZMP its ZMP output; the limits come from the file's problem block. The curves are
// the double kernel sampled densely in s; the grid nodes are s_k = k / (N - 1); the boxes are
// IntervalBounder::uniform over [k/K, (k+1)/K] (N_b sub-intervals, the file's form), combined
// soundly with interval arithmetic: the lowest corner is the interval min over the corners, the
// ratio |[f_x]| / [f_z]. N, K, N_b and the form come from each file's "method" block unless given.
//
// Outputs in output_dir: NAME.dat (gnuplot blocks, described in its header), NAME.md (per plan
// and quantity: the worst dense value and where, at the nodes or over the boxes, and whether a
// classical plan breaks a limit between nodes that hold; also printed), NAME.gp, NAME.png,
// NAME.svg.
#pragma once

#include <iosfwd>
#include <string>

namespace safemotion::experiments {

struct StepHistoryOptions {
  std::string classical, safe;  // trajectory files of a physical step; at least one
  std::string output_dir;
  std::string name = "step_history";
  int samples = 2001;  // dense samples of each curve (odd: s = 0.5, the usual lift instant, is one)
  int grid = 0;        // classical grid points N (0: the file's method.grid)
  int intervals = 0;   // safe intervals K (0: the file's method.intervals)
  int splits = 0;      // N_b (0: the file's method.splits)
  std::string form;    // natural | centered | taylor ("": the file's method.form, else natural)
  int order = 0;       // Taylor order (0: the file's method.order, else 2)
};

/// Runs the experiment, prints its figures to OUT, writes the outputs. Throws UserError on a bad
/// file or option, or a file that is not of a physical step (no swing sole or contact rows, or a
/// 3-D chain).
int run_step_history(const StepHistoryOptions& options, std::ostream& out);

}  // namespace safemotion::experiments
