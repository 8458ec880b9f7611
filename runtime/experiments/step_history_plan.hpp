// What step_history.cpp measures on one plan and step_history_plot.cpp draws: the four
// quantities at dense samples and at the grid nodes (classical) or as guaranteed enclosures over
// the certificate intervals (safe), with the file's limit on each. Internal to the experiment.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "runtime/numeric/interval.hpp"

namespace safemotion::experiments::step_history {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The quantities, in panel order (a) to (d).
enum Quantity { kCorner, kNormal, kFriction, kZmp, kQuantities };

struct QuantityText {
  const char* name;    // in tables, titles and legends
  const char* unit;    // "" for the ratio
  const char* column;  // in the data file
  int digits;          // decimals in tables and legends
};
inline constexpr QuantityText kText[kQuantities] = {
    {"lowest swing-sole corner z", "m", "corner_z", 6},
    {"normal force f_z", "N", "f_z", 2},
    {"friction ratio |f_x| / f_z", "", "ratio", 4},
    {"ZMP x", "m", "zmp_x", 4},
};

/// The file's limit on a quantity: it must lie in [lo, hi] (an infinite end: no limit there);
/// each finite end with its legend.
struct Range {
  double lo = -kInf, hi = kInf;
  std::string lo_text, hi_text;
};

/// How far [LO, HI] reaches beyond RANGE: > 0 when some point is outside (the largest distance),
/// <= 0 when all are inside (minus the smallest margin). NaN counts as outside (+inf).
double beyond(const Range& r, double lo, double hi);

struct Sample {
  double t = 0.0, s = 0.0;
  std::array<double, kQuantities> v{};  // ratio +inf when f_z <= 0
  double fx = 0.0;                      // its sign names the nearer friction row
  int corner = 0;                       // the lowest corner (index of its swing_clearance row)
};

struct Box {
  double t0 = 0.0, t1 = 0.0, s0 = 0.0, s1 = 0.0;
  std::array<Interval, kQuantities> v;  // contains each quantity at every s in [s0, s1]
};

struct Plan {
  bool safe = false;
  std::string file, setting;  // setting: "N = 10 grid points" / "K = 5 intervals, N_b = 8, ..."
  double duration = 0.0;
  std::array<Range, kQuantities> limits;
  std::vector<std::string> corner_rows;  // the swing_clearance rows, corner order
  std::optional<double> lift;            // the lowest corner must reach it at s = lift_at
  double lift_at = 0.5;
  Sample at_lift;                    // the sample at s = lift_at
  Interval lift_enclosure;           // safe: the lowest corner at s = lift_at, guaranteed
  std::vector<Sample> dense, nodes;  // nodes: classical only
  std::vector<Box> boxes;            // safe only
};

/// The sample of PLAN's DENSE (or NODES) furthest beyond the limit on Q (the first of equals).
const Sample& worst_sample(const std::vector<Sample>& samples, const Plan& plan, Quantity q);

/// The gnuplot script of the figure NAME: four rows of panels (the quantities), one column per
/// plan, from the data file written by step_history.cpp (two blocks per plan: the dense samples,
/// then the nodes or the boxes).
std::string plot_script(const std::vector<Plan>& plans, const std::string& name, int samples);

}  // namespace safemotion::experiments::step_history
