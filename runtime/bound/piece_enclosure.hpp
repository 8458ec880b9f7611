// Enclosing the planner's signals over one piece [a, b] of normalised time: the inputs q, q-dot,
// q-ddot (exact ranges) and every kernel output, by the natural inclusion and, on request, a
// Taylor form in time intersected with it (docs/DESIGN.md, section 4).
//
// Signals are numbered: [0, n) q, [n, 2n) q-dot, [2n, 3n) q-ddot, then the kernel outputs in
// the manifest order. A constraint function is an affine combination of signals; combining the
// Taylor coefficients before evaluating keeps the correlation between, say, f_z and n_y in the
// ratio-free ZMP constraint, which separate enclosures would lose.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "runtime/kernels/kernel_set.hpp"
#include "runtime/trajectory/input_ranges.hpp"

namespace safemotion {

enum class Form { Natural, Centered, Taylor };

/// "natural", "centered" or "taylor"; throws std::invalid_argument otherwise.
Form parse_form(const std::string& name);
const char* form_name(Form form);

/// sum_k weight_k * signal_k + offset.
struct Affine {
  std::vector<std::pair<int, double>> terms;
  double offset = 0.0;
};

class PieceEnclosure {
 public:
  PieceEnclosure(const KernelSet& kernels, const InputEnclosures& inputs);

  /// Encloses the signals over [a, b] (0 <= a <= b <= 1). A Taylor form (order 1 for Centered,
  /// ORDER for Taylor) needs [a, b] inside knot span SPAN; with span < 0 only the natural
  /// inclusion is used. Counts one evaluation.
  void evaluate(double a, double b, int span, Form form, int order);

  /// An enclosure of {g(s) : s in [a, b]} for the piece last evaluated; empty (NaN) when a kernel
  /// or input gave NaN in either form (never the other form alone).
  Interval enclose(const Affine& g) const;

  int signal_count() const { return static_cast<int>(natural_.size()); }
  long evaluations() const { return evaluations_; }

 private:
  /// True when [a, b] ends on an interior knot where a signal jumps (degree <= 2).
  bool ends_on_jump(double a, double b) const;

  const KernelSet& kernels_;
  const InputEnclosures& inputs_;
  int n_ = 0;
  std::vector<Interval> natural_;      // one per signal
  int order_ = 0;                      // 0: natural only
  double radius_ = 0.0;                // [a, b] - m within [-radius, radius]
  std::vector<Interval> at_m_, over_;  // Taylor coefficients: signal * (order + 1) + j
  std::vector<Interval> in_, out_;     // scratch
  long evaluations_ = 0;
};

}  // namespace safemotion
