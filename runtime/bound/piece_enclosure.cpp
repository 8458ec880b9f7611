#include "runtime/bound/piece_enclosure.hpp"

#include <stdexcept>

#include "runtime/numeric/taylor.hpp"

namespace safemotion {

Form parse_form(const std::string& name) {
  if (name == "natural") return Form::Natural;
  if (name == "centered") return Form::Centered;
  if (name == "taylor") return Form::Taylor;
  throw std::invalid_argument("unknown form '" + name + "': expected natural, centered or taylor");
}

const char* form_name(Form form) {
  switch (form) {
    case Form::Natural:
      return "natural";
    case Form::Centered:
      return "centered";
    default:
      return "taylor";
  }
}

PieceEnclosure::PieceEnclosure(const KernelSet& kernels, const InputEnclosures& inputs)
    : kernels_(kernels), inputs_(inputs), n_(kernels.joints) {
  if (inputs.num_joints() != n_)
    throw std::invalid_argument("PieceEnclosure: trajectory and kernels differ in joints");
  natural_.resize(kernels.inputs() + kernels.outputs());
}

bool PieceEnclosure::ends_on_jump(double a, double b) const {
  // q-ddot jumps at the knots of a degree-2 spline (q-dot at degree 1). At such a knot the
  // signals take both one-sided values: the natural ranges include both, but the Taylor series of
  // one span holds only its own, so the intersection would drop the other.
  const BSpline& basis = inputs_.basis();
  if (basis.degree() > 2) return false;
  for (int j = 1; j < basis.num_spans(); ++j) {
    const Interval k = basis.breakpoint(j);
    if (contains(k, a) || contains(k, b)) return true;
  }
  return false;
}

void PieceEnclosure::evaluate(double a, double b, int span, Form form, int order) {
  ++evaluations_;
  const int n_in = kernels_.inputs(), n_out = kernels_.outputs();
  const std::vector<InputRange> ranges = inputs_.ranges(a, b);
  for (int j = 0; j < n_; ++j) {
    natural_[j] = ranges[j].q;
    natural_[n_ + j] = ranges[j].qd;
    natural_[2 * n_ + j] = ranges[j].qdd;
  }
  kernels_.interval(natural_.data(), natural_.data() + n_in);

  order_ = form == Form::Natural || span < 0 || ends_on_jump(a, b)
               ? 0
               : (form == Form::Centered ? 1 : order);
  if (order_ == 0) return;
  if (order_ > kMaxTaylorOrder || !kernels_.taylor[order_])
    throw std::invalid_argument("no Taylor kernel of order " + std::to_string(order_));
  const int k1 = order_ + 1;
  const double m = 0.5 * a + 0.5 * b;
  radius_ = fp::next_up(std::max(b - m, m - a));  // m in [a, b]; the differences rounded up
  at_m_.assign(static_cast<size_t>(n_in + n_out) * k1, Interval(0.0));
  over_.assign(at_m_.size(), Interval(0.0));
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Interval>& coeffs = pass == 0 ? at_m_ : over_;
    for (int j = 0; j < n_; ++j) {
      const InputTaylor t =
          pass == 0 ? inputs_.taylor(j, span, m, order_) : inputs_.taylor_ranges(j, a, b, order_);
      const std::vector<Interval>* series[3] = {&t.q, &t.qd, &t.qdd};
      for (int kind = 0; kind < 3; ++kind)
        for (int c = 0; c < k1; ++c)
          coeffs[static_cast<size_t>(kind * n_ + j) * k1 + c] = (*series[kind])[c];
    }
    kernels_.taylor[order_](coeffs.data(), coeffs.data() + static_cast<size_t>(n_in) * k1);
  }
}

Interval PieceEnclosure::enclose(const Affine& g) const {
  Interval natural(g.offset);
  for (const auto& [k, w] : g.terms) natural = natural + natural_[k] * w;
  if (order_ == 0) return natural;
  // Coefficients 0..K-1 at m, coefficient K over [a, b] (Lagrange remainder). The polynomial
  // part is bounded as a whole (poly::range: endpoints and proven critical points, for every
  // polynomial with coefficients in the intervals), not term by term, so the form keeps its
  // order of convergence instead of falling back to O(h^2).
  const int k1 = order_ + 1;
  std::vector<Interval> c(k1, Interval(0.0));
  c[0] = Interval(g.offset);
  for (int j = 0; j <= order_; ++j) {
    const std::vector<Interval>& src = j < order_ ? at_m_ : over_;
    for (const auto& [k, w] : g.terms) c[j] = c[j] + src[static_cast<size_t>(k) * k1 + j] * w;
  }
  const Interval remainder = c[order_] * taylor::power_range(radius_, order_);
  c.pop_back();
  const Interval value = poly::range(c, Interval(-radius_), Interval(radius_)) + remainder;
  // An empty (NaN) form is a failed computation, not a sign of disjoint forms: return empty, which
  // the bounders turn into the entire line, rather than throw below (fine_bounds does not catch)
  // or keep the other form alone (a narrower result that looks valid).
  if (is_empty(natural) || is_empty(value)) return Interval::empty();
  const Interval both = intersect(natural, value);
  // Both enclose the same set, so they meet; an empty intersection can only come from a bug.
  if (is_empty(both)) throw std::logic_error("natural and Taylor enclosures are disjoint");
  return both;
}

}  // namespace safemotion
