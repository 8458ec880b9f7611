#include "runtime/trajectory/bspline.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace safemotion {
namespace {

// ---- exact rationals with checked 64-bit arithmetic -----------------------------------------

struct Rational {
  std::int64_t num = 0;
  std::int64_t den = 1;  // > 0, gcd(num, den) == 1
};

// Caught by the constructor, which then falls back to interval coefficients.
[[noreturn]] void overflow() {
  throw std::overflow_error("B-spline basis: exact coefficients overflow 64-bit rationals");
}

std::int64_t checked_mul(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_mul_overflow(a, b, &r)) overflow();
  return r;
}

std::int64_t checked_add(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_add_overflow(a, b, &r)) overflow();
  return r;
}

Rational make_rational(std::int64_t num, std::int64_t den) {
  if (den < 0) {
    num = checked_mul(num, -1);
    den = checked_mul(den, -1);
  }
  const std::int64_t g = std::gcd(num, den);
  return g > 1 ? Rational{num / g, den / g} : Rational{num, den};
}

Rational operator+(Rational a, Rational b) {
  const std::int64_t g = std::gcd(a.den, b.den);
  const std::int64_t num =
      checked_add(checked_mul(a.num, b.den / g), checked_mul(b.num, a.den / g));
  return make_rational(num, checked_mul(a.den / g, b.den));
}

Rational operator*(Rational a, Rational b) {
  const std::int64_t g1 = std::gcd(a.num, b.den);
  const std::int64_t g2 = std::gcd(b.num, a.den);
  const std::int64_t num = checked_mul(g1 > 1 ? a.num / g1 : a.num, g2 > 1 ? b.num / g2 : b.num);
  const std::int64_t den = checked_mul(g2 > 1 ? a.den / g2 : a.den, g1 > 1 ? b.den / g1 : b.den);
  return make_rational(num, den);
}

// Exact coefficients as rationals; the fallback for degrees whose rationals overflow is the same
// recursion in interval arithmetic (sound, a few ulps wider).
Rational make_number(std::int64_t num, std::int64_t den, Rational*) {
  return make_rational(num, den);
}
Interval make_number(std::int64_t num, std::int64_t den, Interval*) {
  return Interval(static_cast<double>(num)) / static_cast<double>(den);  // small integers: exact
}

template <class T>
using Poly = std::vector<T>;  // coefficients of u^0, u^1, ...

// (alpha + beta u) * f
template <class T>
Poly<T> times_linear(const Poly<T>& f, T alpha, T beta) {
  Poly<T> out(f.size() + 1, make_number(0, 1, static_cast<T*>(nullptr)));
  for (std::size_t k = 0; k < f.size(); ++k) {
    out[k] = out[k] + alpha * f[k];
    out[k + 1] = out[k + 1] + beta * f[k];
  }
  return out;
}

template <class T>
void add_to(Poly<T>& f, const Poly<T>& g) {
  if (f.size() < g.size()) f.resize(g.size(), make_number(0, 1, static_cast<T*>(nullptr)));
  for (std::size_t k = 0; k < g.size(); ++k) f[k] = f[k] + g[k];
}

// |v| <= 2^53 converts exactly; beyond, the nearest double is within one step.
Interval integer_enclosure(std::int64_t v) {
  const double d = static_cast<double>(v);
  constexpr std::int64_t kExact = std::int64_t{1} << 53;
  if (v <= kExact && v >= -kExact) return Interval(d);
  return {fp::next_down(d), fp::next_up(d)};
}

Interval enclosure(Rational r) {
  if (r.den == 1) return integer_enclosure(r.num);
  return integer_enclosure(r.num) / integer_enclosure(r.den);
}
Interval enclosure(Interval x) { return x; }

double nearest(Rational r) { return static_cast<double>(r.num) / static_cast<double>(r.den); }
double nearest(Interval x) { return mid(x); }

// The p + 1 basis functions B_{r..r+p} on span r as polynomials in u = x - r - 1/2, where
// x = N s and the knots tau_j = clamp(j - p, 0, N) are integers (Cox-de Boor, 0/0 = 0).
template <class T>
std::vector<Poly<T>> span_basis(int p, int num_spans, int r) {
  auto tau = [&](int j) { return j - p < 0 ? 0 : (j - p > num_spans ? num_spans : j - p); };
  auto number = [](std::int64_t num, std::int64_t den) {
    return make_number(num, den, static_cast<T*>(nullptr));
  };
  const int mu = r + p;  // tau_mu = r, tau_{mu+1} = r + 1
  // level[j - (mu - k)] holds B_{j,k} for j = mu-k .. mu.
  std::vector<Poly<T>> level{Poly<T>{number(1, 1)}};
  for (int k = 1; k <= p; ++k) {
    std::vector<Poly<T>> next(static_cast<std::size_t>(k + 1));
    for (int j = mu - k; j <= mu; ++j) {
      Poly<T> b(static_cast<std::size_t>(k + 1), number(0, 1));
      const int i_left = j - (mu - k + 1);  // index of B_{j,k-1} in level, if in range
      if (i_left >= 0 && tau(j + k) != tau(j)) {
        const std::int64_t d = tau(j + k) - tau(j);
        // (x - tau_j) / d = ((r + 1/2 - tau_j) + u) / d
        add_to(b, times_linear(level[static_cast<std::size_t>(i_left)],
                               number(2 * (r - tau(j)) + 1, 2 * d), number(1, d)));
      }
      const int i_right = i_left + 1;  // B_{j+1,k-1}
      if (i_right < k && tau(j + k + 1) != tau(j + 1)) {
        const std::int64_t d = tau(j + k + 1) - tau(j + 1);
        // (tau_{j+k+1} - x) / d = ((tau_{j+k+1} - r - 1/2) - u) / d
        add_to(b, times_linear(level[static_cast<std::size_t>(i_right)],
                               number(2 * (tau(j + k + 1) - r) - 1, 2 * d), number(-1, d)));
      }
      b.resize(static_cast<std::size_t>(k + 1));
      next[static_cast<std::size_t>(j - (mu - k))] = std::move(b);
    }
    level = std::move(next);
  }
  return level;
}

}  // namespace

BSpline::BSpline(int degree, int num_control_points) : p_(degree), n_(num_control_points) {
  if (degree < 1) {
    throw std::invalid_argument("B-spline: degree must be >= 1, got " + std::to_string(degree));
  }
  if (num_control_points < degree + 1) {
    throw std::invalid_argument("B-spline: degree " + std::to_string(degree) + " needs at least " +
                                std::to_string(degree + 1) + " control points, got " +
                                std::to_string(num_control_points));
  }
  const int spans = n_ - p_;
  const std::size_t size = static_cast<std::size_t>(spans) * (p_ + 1) * (p_ + 1);
  coef_.resize(size);
  coef_d_.resize(size);
  auto store = [&](int r, const auto& basis) {
    for (int a = 0; a <= p_; ++a) {
      for (int k = 0; k <= p_; ++k) {
        const auto& c = basis[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)];
        const auto i = static_cast<std::size_t>(index(r, a, k));
        coef_[i] = enclosure(c);
        coef_d_[i] = nearest(c);
      }
    }
  };
  for (int r = 0; r < spans; ++r) {
    try {
      store(r, span_basis<Rational>(p_, spans, r));
    } catch (const std::overflow_error&) {
      store(r, span_basis<Interval>(p_, spans, r));
    }
  }
}

std::vector<double> BSpline::knots() const {
  const int spans = num_spans();
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(n_ + p_ + 1));
  for (int i = 0; i < p_; ++i) t.push_back(0.0);
  for (int j = 0; j <= spans; ++j) t.push_back(static_cast<double>(j) / spans);
  for (int i = 0; i < p_; ++i) t.push_back(1.0);
  return t;
}

Interval BSpline::breakpoint(int j) const {
  const double big_n = num_spans();
  const double k = static_cast<double>(j) / big_n;  // correctly rounded
  // The remainder of a correctly rounded quotient is a double, so fma gives it exactly.
  const double e = std::fma(k, big_n, -static_cast<double>(j));
  if (e > 0.0) return {fp::next_down(k), k};
  if (e < 0.0) return {k, fp::next_up(k)};
  return Interval(k);
}

int BSpline::span_of(double s) const {
  if (!(s >= 0.0 && s <= 1.0)) {
    throw std::invalid_argument("B-spline: s must lie in [0, 1], got " + std::to_string(s));
  }
  const int spans = num_spans();
  int r = static_cast<int>(s * spans);
  r = r < 0 ? 0 : (r > spans - 1 ? spans - 1 : r);
  // s >= j/N exactly iff s >= the smallest double >= j/N.
  while (r > 0 && s < breakpoint(r).hi) --r;
  while (r < spans - 1 && s >= breakpoint(r + 1).hi) ++r;
  return r;
}

bool BSpline::in_span(int span, double s) const {
  return span >= 0 && span < num_spans() && s >= breakpoint(span).hi &&
         s <= breakpoint(span + 1).lo;
}

Interval BSpline::local_coordinate(int span, double s) const {
  const Interval x = mul_pos(Interval(s), static_cast<double>(num_spans())) - (span + 0.5);
  const Interval u = intersect(x, Interval(-0.5, 0.5));
  return is_empty(u) ? x : u;
}

void BSpline::span_polynomial(const double* ctrl, int span, Interval* coeffs) const {
  for (int k = 0; k <= p_; ++k) {
    Interval c(0.0);
    for (int a = 0; a <= p_; ++a) {
      c += Interval(ctrl[span + a]) * coef_[static_cast<std::size_t>(index(span, a, k))];
    }
    coeffs[k] = c;
  }
}

void BSpline::basis(double s, BasisSample& out) const {
  const int r = span_of(s);
  const double big_n = num_spans();
  double u = s * big_n - (r + 0.5);
  u = u < -0.5 ? -0.5 : (u > 0.5 ? 0.5 : u);
  const auto m = static_cast<std::size_t>(p_ + 1);
  out.first = r;
  out.value.assign(m, 0.0);
  out.d1.assign(m, 0.0);
  out.d2.assign(m, 0.0);
  for (int a = 0; a <= p_; ++a) {
    const double* c = &coef_d_[static_cast<std::size_t>(index(r, a, 0))];
    double v = 0.0, d1 = 0.0, d2 = 0.0;
    for (int k = p_; k >= 0; --k) {
      d2 = d2 * u + 2.0 * d1;
      d1 = d1 * u + v;
      v = v * u + c[k];
    }
    out.value[static_cast<std::size_t>(a)] = v;
    out.d1[static_cast<std::size_t>(a)] = d1 * big_n;
    out.d2[static_cast<std::size_t>(a)] = d2 * big_n * big_n;
  }
}

BasisSample BSpline::basis(double s) const {
  BasisSample out;
  basis(s, out);
  return out;
}

double BSpline::evaluate(const double* ctrl, double s, int deriv) const {
  const int r = span_of(s);
  if (deriv > p_) return 0.0;
  const double big_n = num_spans();
  double u = s * big_n - (r + 0.5);
  u = u < -0.5 ? -0.5 : (u > 0.5 ? 0.5 : u);
  // Coefficients of the span polynomial, differentiated deriv times, then Horner.
  std::vector<double> c(static_cast<std::size_t>(p_ + 1), 0.0);
  for (int a = 0; a <= p_; ++a) {
    for (int k = 0; k <= p_; ++k) {
      c[static_cast<std::size_t>(k)] +=
          ctrl[r + a] * coef_d_[static_cast<std::size_t>(index(r, a, k))];
    }
  }
  double scale = 1.0;
  for (int d = 0; d < deriv; ++d) scale *= big_n;
  double v = 0.0;
  for (int k = p_; k >= deriv; --k) {
    double falling = 1.0;  // k (k-1) ... (k-deriv+1)
    for (int i = 0; i < deriv; ++i) falling *= k - i;
    v = v * u + falling * c[static_cast<std::size_t>(k)];
  }
  return v * scale;
}

}  // namespace safemotion
