// The paper's Table I, reproduced and extended (`safeplan experiment table1`): the accuracy eps
// (paper eq. 19) and the time of enclosing the ZMP over K = 5 equal intervals of [0, 1] by
// uniform splitting into N_b = 1, 2, 4, ..., 256 sub-intervals, for every inclusion form
// (natural, centred, Taylor of order 2..4), beside the paper's natural-inclusion row; the same
// for the ratio-free ZMP constraints and for every constraint function of the motion.
//
// Definitions (docs/TABLE1.md):
//   - enclosure of f over interval k for a setting: the hull of its N_b sub-interval enclosures
//     (IntervalBounder::uniform), width w_k;
//   - actual width a_k: the tightest outer enclosure at hand, the hull of 2^15 sub-intervals by
//     the natural inclusion (the paper's reference) intersected with the hull of 2^15 Taylor
//     order-4 sub-intervals. The exact range contains an inner enclosure (the point enclosures at
//     the 2^15 + 1 grid points) and is contained in that outer one, and the gap between the two is
//     reported, so a_k is known to that precision;
//   - eps_k = (w_k - a_k) / a_k; per function, the mean over the K intervals (Table I's figure)
//     and the maximum; for a set of functions, the worst function of each;
//   - time: the median over repetitions of the wall time to enclose every function of the set
//     over all K intervals.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "runtime/bound/constraints.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/kernels/model_kernels.hpp"
#include "runtime/trajectory/input_ranges.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion {

struct Table1Options {
  std::string trajectory = "models/hoap3/reference_step.json";
  std::string output_dir;            // table1.dat and table1_results.md go there; empty: print only
  int intervals = 5;                 // K
  int max_splits = 256;              // N_b = 1, 2, 4, ..., max_splits
  int reference_splits = 1 << 15;    // sub-intervals of the actual width
  int max_natural_splits = 1 << 18;  // natural inclusion at equal accuracy: N_b up to this
  double target = 0.0034;            // eps to reach (the paper's 0.34 %), as a fraction
  int repetitions = 7;               // timing: median of this many repetitions,
  double min_repetition_seconds = 0.02;  // each at least this long
};

/// Runs the experiment, prints the tables and the figures to OUT, and writes the data and the
/// tables to options.output_dir. Throws UserError on a bad trajectory or option.
int run_table1(const Table1Options& options, const std::vector<KernelSet>& available,
               std::ostream& out);

// The pieces, shared with tests/performance/bench_bounds.cpp.

/// An inclusion form with its Taylor order: natural (order 0), centred (the mean-value form,
/// order 1), Taylor of order 2..kMaxTaylorOrder.
struct FormSpec {
  Form form = Form::Natural;
  int order = 0;
};
std::string form_label(const FormSpec& f);  // "natural", "centered", "taylor2", ...
BoundSettings bound_settings(const FormSpec& f, int splits);
/// natural, centered, taylor2 .. taylor4.
std::vector<FormSpec> table1_forms();

/// Functions measured together.
struct FunctionSet {
  std::string name;                // "zmp", "zmp_ratio_free", "all"
  std::vector<std::string> names;  // one per function
  std::vector<Affine> gs;
};

/// The trajectory, its model and kernels, its input enclosures (the bounder refers to them, so
/// they stay put) and the three function sets: the ZMP x = -n_y / f_z (Table I), the ZMP
/// constraints in the ratio-free form with f_z > 0, and every constraint of the problem block.
struct Table1Problem {
  TrajectoryDocument doc;
  ModelWithKernels mk;
  std::unique_ptr<InputEnclosures> inputs;
  FunctionSet zmp, ratio_free, all;
};
Table1Problem load_table1_problem(const std::string& trajectory_file,
                                  const std::vector<KernelSet>& available);

/// [function][interval].
using Enclosures = std::vector<std::vector<Interval>>;

/// Each function of GS over each of K equal intervals of [0, 1], by uniform splitting.
Enclosures enclose_intervals(IntervalBounder& bounder, const std::vector<Affine>& gs, int k,
                             const BoundSettings& settings);

/// The reference for eps. actual = natural ∩ best (both outer enclosures of the exact range);
/// inner is contained in the exact range ([min of the upper ends, max of the lower ends] of the
/// point enclosures at the grid points).
struct ActualRanges {
  Enclosures natural, best, actual, inner;
};
ActualRanges actual_ranges(IntervalBounder& bounder, const std::vector<Affine>& gs, int k,
                           int splits);

struct Accuracy {
  double mean = 0.0;   // worst function's mean eps over the intervals
  double max = 0.0;    // worst function and interval
  int worst = -1;      // the function with the largest mean
  int worst_max = -1;  // the function with the largest eps on one interval
};
/// eps of COMPUTED against the widths of ACTUAL (infinite for an unbounded enclosure).
Accuracy accuracy(const Enclosures& computed, const Enclosures& actual);

/// The smallest N_b in 1, 2, 4, ..., MAX_SPLITS at which every function of GS has eps <= TARGET
/// on every interval (the strict reading), or 0 when none does.
int smallest_splits(IntervalBounder& bounder, const std::vector<Affine>& gs,
                    const Enclosures& actual, const FormSpec& form, int max_splits, double target);

/// Seconds per call of some work: the medians over repetitions of the wall time and of the
/// process's CPU time (equal on an idle machine; wall > cpu when other processes compete).
struct Timing {
  double wall = 0.0, cpu = 0.0;
};
/// Each of REPETITIONS repetitions loops WORK for at least MIN_SECONDS (after one warm-up call).
Timing median_time(const std::function<void()>& work, int repetitions, double min_seconds);

}  // namespace safemotion
