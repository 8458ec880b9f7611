// Bounding constraint functions over an interval of normalised time: uniform splitting into N_b
// sub-intervals (the paper), or adaptive best-first bisection. Sub-intervals are cut at the
// spline's knots as well, so every Taylor form sees one polynomial piece.
#pragma once

#include <vector>

#include "runtime/bound/piece_enclosure.hpp"

namespace safemotion {

struct BoundSettings {
  Form form = Form::Natural;
  int order = 2;   // Taylor order for Form::Taylor (Centered is order 1)
  int splits = 1;  // N_b, uniform sub-intervals
};

// Both bounders fail closed: an empty (NaN) enclosure of g on any piece, which only a NaN from a
// kernel or the trajectory can give, makes the bound [-inf, inf] (upper bound +inf), so it proves
// no limit; it is never merged away.
struct Bound {
  Interval enclosure;     // contains g(s) for every s in [s0, s1]
  double worst_lo = 0.0;  // the sub-interval whose upper bound is the largest
  double worst_hi = 0.0;
};

class IntervalBounder {
 public:
  IntervalBounder(const KernelSet& kernels, const InputEnclosures& inputs);

  /// Encloses each function of GS over [s0, s1] by splitting it into settings.splits equal
  /// sub-intervals (and at knots). The hull of the sub-interval enclosures contains the range.
  std::vector<Bound> uniform(const std::vector<Affine>& gs, double s0, double s1,
                             const BoundSettings& settings);
  /// The same over sub-intervals FIRST .. FIRST + COUNT - 1 of that splitting only. Parts merged
  /// in order (merge_bounds) give uniform's bounds to the bit, worst sub-interval included.
  std::vector<Bound> uniform(const std::vector<Affine>& gs, double s0, double s1,
                             const BoundSettings& settings, int first, int count);

  /// Best-first bisection on one function: stops when the guaranteed upper bound of max g over
  /// [s0, s1] is within TOL of a guaranteed lower bound of it (an enclosure at a point), when it
  /// proves g <= LIMIT, or after MAX_EVALUATIONS. Returns the guaranteed upper bound (+inf at
  /// once when an enclosure of g on a piece, or at its midpoint, is empty).
  struct Adaptive {
    double upper = 0.0;  // max g <= upper, guaranteed
    double lower = 0.0;  // max g >= lower, guaranteed (a point value's lower bound)
    double worst_lo = 0.0, worst_hi = 0.0;
    long evaluations = 0;
  };
  Adaptive adaptive(const Affine& g, double s0, double s1, const BoundSettings& settings,
                    double tol, double limit, long max_evaluations = 100000);

  long evaluations() const { return piece_.evaluations(); }
  PieceEnclosure& piece() { return piece_; }

 private:
  /// [a, b] cut at knots: (lo, hi, span) pieces covering it.
  std::vector<SplinePiece> pieces(double a, double b) const { return inputs_.split_at_knots(a, b); }

  const InputEnclosures& inputs_;
  PieceEnclosure piece_;
};

/// INTO, the bounds over some sub-intervals, with PART, over the ones that follow: the hull,
/// and the first sub-interval whose upper bound is the largest, as uniform takes them.
void merge_bounds(std::vector<Bound>& into, const std::vector<Bound>& part);

/// The I-th of N equal sub-intervals of [s0, s1]: consecutive ones share their endpoint exactly
/// and the last ends at s1, so together they cover [s0, s1].
double split_point(double s0, double s1, int i, int n);

}  // namespace safemotion
