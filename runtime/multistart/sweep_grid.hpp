// The grid of `safeplan sweep`: one dimension per --set, its points every combination of the
// dimensions' values, the first --set varying slowest (nested loops in the order given). Point i
// of the grid is its index in that order, from 0. A --with varies another key along with the
// --set before it, value for value (the same number of values): a step's start and end together.
//
//   --set KEY=FROM:TO:STEP   FROM, FROM + STEP, ... up to TO (TO included when a step lands on
//                            it, to within a millionth of STEP); STEP < 0 counts down
//   --set KEY=A,B,...        the values as given (one value: KEY fixed for every point)
//   --with KEY=VALUES        as --set, zipped with the --set before it
//
// A range's values are written with as many decimals as FROM, TO and STEP have, so that the
// problem file gets the number a person would have written (0.02:0.1:0.01 gives 0.03, not
// 0.030000000000000002). KEY is a path into the problem file (runtime/problem/key_override.hpp).
#pragma once

#include <string>
#include <vector>

namespace safemotion::multistart {

struct SweepAxis {
  std::string flag;                 // as given, for messages: --set boundary.end.x=0.02:0.1:0.01
  std::string key;                  // boundary.end.x
  std::vector<std::string> values;  // 0.02, 0.03, ...
  bool with_previous = false;       // --with: zipped with the axis before it
};

/// The grid is refused above this many points (a typing error, not a library).
inline constexpr std::size_t kMaxSweepPoints = 1000000;

/// Parses TEXT (KEY=FROM:TO:STEP or KEY=A,B,...) of --set, or of --with when WITH; throws
/// UserError naming the flag.
SweepAxis parse_sweep_axis(const std::string& text, bool with = false);

/// The number of points of AXES; throws UserError above kMaxSweepPoints, for a key given twice,
/// a --with first or with another number of values than its --set.
std::size_t grid_size(const std::vector<SweepAxis>& axes);

/// Point INDEX of the grid of AXES: one value per axis.
std::vector<std::string> grid_point(const std::vector<SweepAxis>& axes, std::size_t index);

}  // namespace safemotion::multistart
