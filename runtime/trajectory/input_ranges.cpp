#include "runtime/trajectory/input_ranges.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace safemotion {
namespace poly {
namespace {

Interval horner_n(const Interval* c, std::size_t n, Interval x) {
  if (n == 0) return Interval(0.0);
  Interval h = c[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) h = h * x + c[k];
  return h;
}

// d[0..n-2] = coefficients of the derivative of c[0..n-1] (n >= 2).
void derivative_n(const Interval* c, std::size_t n, Interval* d) {
  for (std::size_t k = 0; k + 1 < n; ++k) d[k] = c[k + 1] * static_cast<double>(k + 1);
}

// P over [v]: the mean-value form around m (dv encloses P' over [v]) intersected with Horner.
Interval enclose_on(const Interval* c, std::size_t n, Interval v, double m, Interval dv) {
  const Interval centred = horner_n(c, n, Interval(m)) + dv * (v - m);
  const Interval natural = horner_n(c, n, v);
  const Interval both = intersect(centred, natural);
  return is_empty(both) ? centred : both;
}

// Refinement stops when an enclosure is this tight relative to the coefficients' size (a few
// ulps: about what rounding in Horner costs), or to their widths; or when the piece is this
// narrow (relative to max(1, |u|)): then the mean-value form's excess, |P''| width^2, is far
// below rounding, and further splitting near a root of P' would only multiply pieces.
constexpr double kRelativeTolerance = 0x1p-50;
constexpr double kMinWidth = 0x1p-30;
// Pieces examined per range before every remaining piece is accepted as it stands (sound, only
// looser). Simple critical points need a handful of Newton steps; this is never reached in
// practice.
constexpr int kBudget = 4000;
// Pending pieces held at once (depth-first, so about the bisection depth, <= 32 on [-1/2, 1/2]).
// A piece that does not fit is accepted as it stands (sound, only looser).
constexpr std::size_t kStack = 96;
// Derivative coefficients up to this many are kept on the stack; more go to the heap.
constexpr std::size_t kInline = 24;

}  // namespace

Interval horner(const std::vector<Interval>& c, Interval x) {
  return horner_n(c.data(), c.size(), x);
}

std::vector<Interval> derivative(const std::vector<Interval>& c) {
  if (c.size() <= 1) return {Interval(0.0)};
  std::vector<Interval> d(c.size() - 1);
  derivative_n(c.data(), c.size(), d.data());
  return d;
}

Interval range(const std::vector<Interval>& c, Interval ua, Interval ub) {
  const std::size_t n = c.size();
  if (n == 0) return Interval(0.0);
  // An empty (NaN) coefficient or endpoint is a failed computation: the hulls below would ignore
  // it and return a valid-looking range of the rest.
  if (is_empty(ua) || is_empty(ub)) return Interval::empty();
  for (const Interval& ck : c)
    if (is_empty(ck)) return Interval::empty();
  Interval result = hull(horner_n(c.data(), n, ua), horner_n(c.data(), n, ub));
  if (n <= 2) return result;  // constant or linear: extremes at the endpoints
  // P' (n - 1 coefficients) and P'' (n - 2), on the stack for moderate degrees.
  std::array<Interval, 2 * kInline> inline_buffer;
  std::vector<Interval> heap_buffer;
  Interval* d1 = inline_buffer.data();
  if (2 * n > inline_buffer.size()) {
    heap_buffer.resize(2 * n);
    d1 = heap_buffer.data();
  }
  Interval* d2 = d1 + n;
  bool have_d2 = false;  // computed when first needed: most calls exclude 0 from P' at once
  derivative_n(c.data(), n, d1);
  // Stop refining where the enclosure is as tight as the coefficients allow: rounding (relative
  // to sum |c_k| |u|^k) and their own widths (Horner at a thin point is no narrower).
  const double rho = mag(hull(ua, ub));
  double scale = 0.0, spread = 0.0, power = 1.0;
  for (const Interval& ck : c) {
    scale += mag(ck) * power;
    spread += width(ck) * power;
    power *= rho;
  }
  const double tol = scale * kRelativeTolerance + 4.0 * spread;

  std::array<Interval, kStack> stack;
  std::size_t top = 0;
  stack[top++] = Interval(ua.lo, ub.hi);
  int budget = kBudget;
  while (top > 0) {
    const Interval v = stack[--top];
    const Interval dv = horner_n(d1, n - 1, v);
    if (!contains(dv, 0.0)) continue;  // no critical point in v
    const double m = mid(v);
    const Interval pv = enclose_on(c.data(), n, v, m, dv);
    if (contains(result, pv)) continue;  // cannot enlarge the result
    --budget;
    const bool narrow = width(v) <= kMinWidth * (mag(v) > 1.0 ? mag(v) : 1.0);
    if (width(pv) <= tol || narrow || budget <= 0 || top + 2 > kStack || m <= v.lo || m >= v.hi) {
      result = hull(result, pv);
      continue;
    }
    if (!have_d2) {
      derivative_n(d1, n - 1, d2);
      have_d2 = true;
    }
    const Interval d2v = horner_n(d2, n - 2, v);
    if (!contains(d2v, 0.0)) {
      // P' is strictly monotone on v: interval Newton keeps every root of P' in v.
      const Interval w = intersect(v, Interval(m) - horner_n(d1, n - 1, Interval(m)) / d2v);
      if (is_empty(w)) continue;  // no critical point in v
      if (width(w) < 0.75 * width(v)) {
        stack[top++] = w;
        continue;
      }
    }
    stack[top++] = Interval(m, v.hi);
    stack[top++] = Interval(v.lo, m);
  }
  return result;
}

std::vector<Interval> shift(const std::vector<Interval>& c, Interval x0) {
  std::vector<Interval> b = c;
  const std::size_t n = b.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (std::size_t k = n - 1; k-- > i;) b[k] = b[k] + x0 * b[k + 1];
  }
  return b;
}

}  // namespace poly

namespace {

std::vector<Interval> scaled(std::vector<Interval> c, double factor) {
  for (Interval& x : c) x = mul_pos(x, factor);
  return c;
}

}  // namespace

InputEnclosures::InputEnclosures(const Trajectory& trajectory)
    : basis_(trajectory.basis()),
      duration_(trajectory.duration()),
      num_joints_(trajectory.num_joints()) {
  const int spans = basis_.num_spans();
  const double big_n = spans;
  const std::size_t m = static_cast<std::size_t>(basis_.degree() + 1);
  for (auto& p : poly_) p.reserve(static_cast<std::size_t>(num_joints_ * spans));
  for (int i = 0; i < num_joints_; ++i) {
    for (int r = 0; r < spans; ++r) {
      std::vector<Interval> c(m);
      basis_.span_polynomial(trajectory.control_points(i).data(), r, c.data());
      std::vector<Interval> c1 = scaled(poly::derivative(c), big_n);
      std::vector<Interval> c2 = scaled(poly::derivative(c1), big_n);
      poly_[0].push_back(std::move(c));
      poly_[1].push_back(std::move(c1));
      poly_[2].push_back(std::move(c2));
    }
  }
}

const std::vector<Interval>& InputEnclosures::coeffs(int joint, int deriv, int span) const {
  return poly_[deriv][static_cast<std::size_t>(joint * basis_.num_spans() + span)];
}

void InputEnclosures::check_interval(double s0, double s1) const {
  if (!(0.0 <= s0 && s0 <= s1 && s1 <= 1.0)) {
    throw std::invalid_argument("input ranges: expected 0 <= s0 <= s1 <= 1, got [" +
                                std::to_string(s0) + ", " + std::to_string(s1) + "]");
  }
}

namespace {

// The spans [first, last] met by [s0, s1]: s0 in [k_first, k_first+1) and s1 in
// (k_last, k_last+1] (or last == first).
std::pair<int, int> spans_met(const BSpline& b, double s0, double s1) {
  const int first = b.span_of(s0);
  int last = b.span_of(s1);
  if (last > first && s1 <= b.breakpoint(last).lo) --last;  // s1 is exactly the knot k_last
  return {first, last};
}

// Every span whose closed interval meets [s0, s1]: like spans_met, but an end exactly at a knot
// also takes the span on the far side of it. The p-th derivative jumps at knots, and its value
// at a knot is either one-sided limit; the range takes both.
std::pair<int, int> closed_spans_met(const BSpline& b, double s0, double s1) {
  int first = b.span_of(s0);
  if (first > 0 && s0 <= b.breakpoint(first).lo) --first;  // s0 is exactly the knot k_first
  return {first, b.span_of(s1)};
}

}  // namespace

std::vector<SplinePiece> InputEnclosures::split_at_knots(double s0, double s1) const {
  check_interval(s0, s1);
  const auto [first, last] = spans_met(basis_, s0, s1);
  std::vector<SplinePiece> pieces;
  for (int r = first; r <= last; ++r) {
    const Interval left = basis_.breakpoint(r);
    if (r > first && !is_thin(left)) pieces.push_back({left.lo, left.hi, -1});
    const double lo = r == first ? s0 : left.hi;
    const double hi = r == last ? s1 : basis_.breakpoint(r + 1).lo;
    pieces.push_back({lo, hi, r});
  }
  return pieces;
}

std::vector<Interval> InputEnclosures::knots_inside(double s0, double s1) const {
  check_interval(s0, s1);
  const auto [first, last] = spans_met(basis_, s0, s1);
  std::vector<Interval> out;
  for (int j = first + 1; j <= last; ++j) out.push_back(basis_.breakpoint(j));
  return out;
}

Interval InputEnclosures::range_s(int joint, int deriv, double s0, double s1) const {
  check_interval(s0, s1);
  if (deriv < 0) throw std::invalid_argument("input ranges: negative derivative order");
  if (deriv > basis_.degree()) return Interval(0.0);
  const auto [first, last] = closed_spans_met(basis_, s0, s1);
  Interval result = Interval::empty();
  for (int r = first; r <= last; ++r) {
    const Interval ua = r == first ? basis_.local_coordinate(r, s0) : Interval(-0.5);
    const Interval ub = r == last ? basis_.local_coordinate(r, s1) : Interval(0.5);
    Interval part;
    if (deriv <= 2) {
      part = poly::range(coeffs(joint, deriv, r), ua, ub);
    } else {
      std::vector<Interval> c = coeffs(joint, 2, r);
      for (int d = 2; d < deriv; ++d) c = scaled(poly::derivative(c), basis_.num_spans());
      part = poly::range(c, ua, ub);
    }
    // An empty span range is a NaN upstream: hull would drop it, so fail closed instead.
    if (is_empty(part)) return Interval::empty();
    result = hull(result, part);
  }
  return result;
}

InputRange InputEnclosures::range(int joint, double s0, double s1) const {
  const Interval t(duration_);
  return {range_s(joint, 0, s0, s1), range_s(joint, 1, s0, s1) / t,
          range_s(joint, 2, s0, s1) / square(t)};
}

std::vector<InputRange> InputEnclosures::ranges(double s0, double s1) const {
  std::vector<InputRange> out;
  out.reserve(static_cast<std::size_t>(num_joints_));
  for (int i = 0; i < num_joints_; ++i) out.push_back(range(i, s0, s1));
  return out;
}

std::vector<Interval> InputEnclosures::taylor_s(int joint, int deriv, int span, double m,
                                                int order) const {
  if (!basis_.in_span(span, m)) {
    throw std::invalid_argument("taylor: m = " + std::to_string(m) + " is not in span " +
                                std::to_string(span));
  }
  if (order < 0 || deriv < 0) throw std::invalid_argument("taylor: negative order");
  std::vector<Interval> out(static_cast<std::size_t>(order + 1), Interval(0.0));
  if (deriv > basis_.degree()) return out;
  std::vector<Interval> c = coeffs(joint, deriv <= 2 ? deriv : 2, span);
  for (int d = 2; d < deriv; ++d) c = scaled(poly::derivative(c), basis_.num_spans());
  const std::vector<Interval> b = poly::shift(c, basis_.local_coordinate(span, m));
  Interval n_power(1.0);
  for (std::size_t j = 0; j < b.size() && j < out.size(); ++j) {
    out[j] = b[j] * n_power;
    n_power = mul_pos(n_power, basis_.num_spans());
  }
  return out;
}

InputTaylor InputEnclosures::taylor(int joint, int span, double m, int order) const {
  const Interval t(duration_);
  const Interval t2 = square(t);
  InputTaylor out;
  out.q = taylor_s(joint, 0, span, m, order);
  out.qd = taylor_s(joint, 1, span, m, order);
  out.qdd = taylor_s(joint, 2, span, m, order);
  for (Interval& x : out.qd) x = x / t;
  for (Interval& x : out.qdd) x = x / t2;
  return out;
}

InputTaylor InputEnclosures::taylor_ranges(int joint, double s0, double s1, int order) const {
  if (order < 0) throw std::invalid_argument("taylor: negative order");
  const Interval t(duration_);
  const Interval t2 = square(t);
  InputTaylor out;
  Interval factorial(1.0);
  for (int j = 0; j <= order; ++j) {
    if (j > 0) factorial = mul_pos(factorial, j);
    out.q.push_back(range_s(joint, j, s0, s1) / factorial);
    out.qd.push_back(range_s(joint, j + 1, s0, s1) / factorial / t);
    out.qdd.push_back(range_s(joint, j + 2, s0, s1) / factorial / t2);
  }
  return out;
}

}  // namespace safemotion
