// Truncated Taylor series in one variable h (here h = s - m, normalised time about a point m)
// with interval coefficients: Series<K> holds c_0..c_K of f(m + h) = sum c_j h^j + O(h^(K+1)).
// The emitted Taylor kernels apply these operations instruction by instruction.
//
// Every coefficient is computed with sound interval arithmetic from the arguments'
// coefficients, and coefficient j of a result depends only on the arguments' coefficients
// 0..j. So if the arguments' coefficients enclose the exact Taylor coefficients of the
// argument functions, expanded at ANY point of a set, the result's coefficients enclose the
// result function's coefficients expanded at that same point. Evaluated once with
// coefficients at m (thin) and once with coefficients enclosed over [s], this gives the
// Taylor form: f([s]) in sum_{j<K} c_j(m) h^j + c_K([s]) h^K with h = [s] - m (Lagrange
// remainder).
#pragma once

#include "runtime/numeric/interval.hpp"

// Precise IEEE semantics under clang's unrevealed fast-math parts, as in interval.hpp.
#if defined(__clang__)
#pragma float_control(precise, on, push)
#pragma clang fp contract(off)
#endif

// Every operation that loops over the coefficients stays a call. An emitted kernel applies
// some 1,500 of them per instantiation; inlined, the optimiser spends tens of seconds on each
// kernel (41 s at -O2 for the 12-joint HOAP-3 legs, 1.8 s with calls) and the code runs no
// faster (docs/PERFORMANCE.md, "JIT"). The bits are the same either way: no contraction.
#define SAFEMOTION_SERIES_OP [[gnu::noinline]]

namespace safemotion::taylor {

template <int K>
struct Series {
  Interval c[K + 1];
  Interval& operator[](int j) { return c[j]; }
  const Interval& operator[](int j) const { return c[j]; }
};

template <int K>
Series<K> constant(double c) {
  Series<K> r;
  r[0] = Interval(c);
  for (int j = 1; j <= K; ++j) r[j] = Interval(0.0);
  return r;
}
template <int K>
Series<K> constant(Interval c) {
  Series<K> r;
  r[0] = c;
  for (int j = 1; j <= K; ++j) r[j] = Interval(0.0);
  return r;
}

template <int K>
SAFEMOTION_SERIES_OP Series<K> operator+(const Series<K>& a, const Series<K>& b) {
  Series<K> r;
  for (int j = 0; j <= K; ++j) r[j] = a[j] + b[j];
  return r;
}
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator-(const Series<K>& a, const Series<K>& b) {
  Series<K> r;
  for (int j = 0; j <= K; ++j) r[j] = a[j] - b[j];
  return r;
}
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator-(const Series<K>& a) {
  Series<K> r;
  for (int j = 0; j <= K; ++j) r[j] = -a[j];
  return r;
}
/// A constant only moves the value coefficient.
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator+(const Series<K>& a, double c) {
  Series<K> r = a;
  r[0] = a[0] + c;
  return r;
}
template <int K>
Series<K> operator+(double c, const Series<K>& a) {
  return a + c;
}
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator-(const Series<K>& a, double c) {
  Series<K> r = a;
  r[0] = a[0] - c;
  return r;
}
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator-(double c, const Series<K>& a) {
  Series<K> r = -a;
  r[0] = c - a[0];
  return r;
}

/// Scaling by a constant of known sign (no sign test per coefficient).
template <int K>
SAFEMOTION_SERIES_OP Series<K> mul_pos(const Series<K>& a, double c) {
  Series<K> r;
  for (int j = 0; j <= K; ++j) r[j] = safemotion::mul_pos(a[j], c);
  return r;
}
template <int K>
SAFEMOTION_SERIES_OP Series<K> mul_neg(const Series<K>& a, double c) {
  Series<K> r;
  for (int j = 0; j <= K; ++j) r[j] = safemotion::mul_neg(a[j], c);
  return r;
}
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator*(const Series<K>& a, double c) {
  Series<K> r;
  for (int j = 0; j <= K; ++j) r[j] = a[j] * c;
  return r;
}
template <int K>
Series<K> operator*(double c, const Series<K>& a) {
  return a * c;
}

/// Cauchy product, truncated: r_k = sum_{j=0..k} a_j b_{k-j}.
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator*(const Series<K>& a, const Series<K>& b) {
  Series<K> r;
  for (int k = 0; k <= K; ++k) {
    Interval s = a[0] * b[k];
    for (int j = 1; j <= k; ++j) s = s + a[j] * b[k - j];
    r[k] = s;
  }
  return r;
}

/// r_k = sum a_j a_{k-j}, using the symmetry and an interval square for the middle term.
template <int K>
SAFEMOTION_SERIES_OP Series<K> square(const Series<K>& a) {
  Series<K> r;
  for (int k = 0; k <= K; ++k) {
    Interval s(0.0);
    for (int j = 0; 2 * j < k; ++j) s = s + a[j] * a[k - j];
    s = mul_pos(s, 2.0);
    if (k % 2 == 0) s = s + safemotion::square(a[k / 2]);
    r[k] = s;
  }
  return r;
}

/// r = a / b: r_k = (a_k - sum_{j=1..k} b_j r_{k-j}) / b_0; b_0 containing 0 gives entire.
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator/(const Series<K>& a, const Series<K>& b) {
  Series<K> r;
  for (int k = 0; k <= K; ++k) {
    Interval s = a[k];
    for (int j = 1; j <= k; ++j) s = s - b[j] * r[k - j];
    r[k] = s / b[0];
  }
  return r;
}
template <int K>
SAFEMOTION_SERIES_OP Series<K> operator/(const Series<K>& a, double c) {
  Series<K> r;
  for (int j = 0; j <= K; ++j) r[j] = a[j] / c;
  return r;
}
template <int K>
Series<K> operator/(double c, const Series<K>& b) {
  return constant<K>(c) / b;
}

/// sin and cos of a series together: with u the argument, s' = u' c and c' = -u' s give
/// s_k = (1/k) sum_{j=1..k} j u_j c_{k-j} and c_k = -(1/k) sum_{j=1..k} j u_j s_{k-j}.
template <int K>
struct SeriesSinCos {
  Series<K> sin, cos;
};
template <int K>
SAFEMOTION_SERIES_OP SeriesSinCos<K> sincos(const Series<K>& u) {
  SeriesSinCos<K> r;
  const SinCos sc0 = safemotion::sincos(u[0]);
  r.sin[0] = sc0.sin;
  r.cos[0] = sc0.cos;
  for (int k = 1; k <= K; ++k) {
    Interval ss(0.0), cs(0.0);
    for (int j = 1; j <= k; ++j) {
      const Interval ju = safemotion::mul_pos(u[j], static_cast<double>(j));  // exact j
      ss = ss + ju * r.cos[k - j];
      cs = cs + ju * r.sin[k - j];
    }
    r.sin[k] = ss / static_cast<double>(k);
    r.cos[k] = -(cs / static_cast<double>(k));
  }
  return r;
}
template <int K>
Series<K> sin(const Series<K>& u) {
  return sincos(u).sin;
}
template <int K>
Series<K> cos(const Series<K>& u) {
  return sincos(u).cos;
}

/// {h^j : h in [-r, r]} for r >= 0: [-r^j, r^j] for odd j, [0, r^j] for even j (r^j rounded up).
inline Interval power_range(double r, int j) {
  double p = 1.0;
  for (int i = 0; i < j; ++i) p = fp::next_up(p * r);
  return j % 2 == 1 ? Interval(-p, p) : Interval(0.0, p);
}

/// An enclosure of {sum_{j<=n} c_j h^j : h in [-r, r]}.
template <int K>
Interval evaluate_centred(const Series<K>& c, int n, double r) {
  Interval result = c[0];
  for (int j = 1; j <= n; ++j) result = result + c[j] * power_range(r, j);
  return result;
}

}  // namespace safemotion::taylor

#undef SAFEMOTION_SERIES_OP

#if defined(__clang__)
#pragma float_control(pop)
#endif
