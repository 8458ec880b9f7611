#include "runtime/bound/interval_bound.hpp"

#include <limits>
#include <queue>
#include <stdexcept>

namespace safemotion {
namespace {

/// The enclosure of g on the piece last evaluated, failing closed: g is a real function defined on
/// every s, so an empty (NaN) enclosure, or one with lo > hi, can only mean that a kernel or the
/// trajectory produced NaN. The bound is then the entire line, which proves no finite limit, and
/// it is not merged away by hull (which ignores an empty operand, as a set union must).
Interval enclosure_or_entire(const PieceEnclosure& piece, const Affine& g) {
  const Interval e = piece.enclose(g);
  return is_empty(e) ? Interval::entire() : e;
}

}  // namespace

double split_point(double s0, double s1, int i, int n) {
  if (i <= 0) return s0;
  if (i >= n) return s1;
  return s0 + (s1 - s0) * (static_cast<double>(i) / n);
}

IntervalBounder::IntervalBounder(const KernelSet& kernels, const InputEnclosures& inputs)
    : inputs_(inputs), piece_(kernels, inputs) {}

std::vector<Bound> IntervalBounder::uniform(const std::vector<Affine>& gs, double s0, double s1,
                                            const BoundSettings& settings) {
  return uniform(gs, s0, s1, settings, 0, settings.splits);
}

std::vector<Bound> IntervalBounder::uniform(const std::vector<Affine>& gs, double s0, double s1,
                                            const BoundSettings& settings, int first, int count) {
  if (settings.splits < 1) throw std::invalid_argument("splits must be >= 1");
  if (first < 0 || count < 0 || first + count > settings.splits)
    throw std::invalid_argument("sub-intervals outside the splitting");
  std::vector<Bound> out(gs.size(), Bound{Interval::empty(), s0, s1});
  std::vector<Bound> piece_bounds(gs.size());
  for (int i = first; i < first + count; ++i) {
    const double a = split_point(s0, s1, i, settings.splits),
                 b = split_point(s0, s1, i + 1, settings.splits);
    for (const SplinePiece& p : pieces(a, b)) {
      piece_.evaluate(p.lo, p.hi, p.span, settings.form, settings.order);
      for (size_t g = 0; g < gs.size(); ++g)
        piece_bounds[g] = Bound{enclosure_or_entire(piece_, gs[g]), p.lo, p.hi};
      merge_bounds(out, piece_bounds);
    }
  }
  return out;
}

void merge_bounds(std::vector<Bound>& into, const std::vector<Bound>& part) {
  if (into.size() != part.size()) throw std::invalid_argument("merge_bounds: sizes differ");
  for (size_t g = 0; g < into.size(); ++g) {
    if (is_empty(part[g].enclosure)) continue;  // no sub-interval in the part
    if (is_empty(into[g].enclosure) || part[g].enclosure.hi > into[g].enclosure.hi) {
      into[g].worst_lo = part[g].worst_lo;
      into[g].worst_hi = part[g].worst_hi;
    }
    into[g].enclosure = hull(into[g].enclosure, part[g].enclosure);
  }
}

IntervalBounder::Adaptive IntervalBounder::adaptive(const Affine& g, double s0, double s1,
                                                    const BoundSettings& settings, double tol,
                                                    double limit, long max_evaluations) {
  // Keys are never NaN (an empty enclosure is keyed +inf), so operator< is a strict weak order.
  struct Item {
    double upper, lo, hi;
    int span;
    bool failed;  // an enclosure on the piece was empty: g cannot be bounded there
    bool operator<(const Item& o) const { return upper < o.upper; }
  };
  const long start = piece_.evaluations();
  std::priority_queue<Item> queue;
  Adaptive r;
  r.lower = -std::numeric_limits<double>::infinity();
  auto push = [&](double lo, double hi, int span) {
    piece_.evaluate(lo, hi, span, settings.form, settings.order);
    const Interval e = piece_.enclose(g);
    const double mid = 0.5 * lo + 0.5 * hi;  // a point of the piece: its enclosure's lo <= g(mid)
    piece_.evaluate(mid, mid, span, Form::Natural, 0);
    const Interval at_mid = piece_.enclose(g);
    const bool failed = is_empty(e) || is_empty(at_mid);
    queue.push({failed ? std::numeric_limits<double>::infinity() : e.hi, lo, hi, span, failed});
    if (!failed) r.lower = std::max(r.lower, at_mid.lo);
  };
  for (const SplinePiece& p : pieces(s0, s1)) push(p.lo, p.hi, p.span);
  while (true) {
    const Item top = queue.top();
    r.upper = top.upper;
    r.worst_lo = top.lo;
    r.worst_hi = top.hi;
    const double mid = 0.5 * top.lo + 0.5 * top.hi;
    const bool cannot_split = !(top.lo < mid && mid < top.hi);
    // A failed piece stays on top (+inf) and splitting cannot repair it: stop with upper = +inf.
    if (top.failed || r.upper <= limit || r.upper - r.lower <= tol || cannot_split ||
        piece_.evaluations() - start >= max_evaluations)
      break;
    queue.pop();
    push(top.lo, mid, top.span);
    push(mid, top.hi, top.span);
  }
  r.evaluations = piece_.evaluations() - start;
  return r;
}

}  // namespace safemotion
