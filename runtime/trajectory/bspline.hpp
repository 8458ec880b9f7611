// Clamped uniform B-spline basis on normalised time s in [0, 1] (docs/DESIGN.md, section 3).
//
// Degree p >= 1, n >= p + 1 control points, N = n - p knot spans. The full knot vector is
//   t_0 = ... = t_p = 0,  t_{p+j} = j / N  (j = 0..N),  t_n = ... = t_{n+p} = 1,
// and the knots are the exact rationals j / N: 1/3 is not a double, so nothing exact is computed
// from a rounded knot. On span r (s in [r/N, (r+1)/N], r = 0..N-1) the p + 1 basis functions
// B_r .. B_{r+p} that can be nonzero are polynomials in the centred local coordinate
// u = N s - r - 1/2 in [-1/2, 1/2] with rational coefficients (centring keeps sum_k |c_k| |u|^k
// close to the values themselves: 2 to 25 times less cancellation than u in [0, 1] for degrees
// 3 to 5, hence tighter enclosures). They are computed once, exactly, by the Cox-de Boor recursion
// over the integer knots N t_j in checked 64-bit rational arithmetic; where those rationals would
// overflow (degree >= 13 or so) the same recursion runs in interval arithmetic instead, which
// encloses the exact rationals (a few ulps wider). Every interval result below is derived from
// those enclosures by sound interval arithmetic, so it encloses the exact real value for
// the given double control points.
//
// Double-precision evaluation (values and derivatives with respect to s, the sparse basis) uses
// the same coefficients rounded to the nearest double; it is accurate, not guaranteed.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/numeric/interval.hpp"

namespace safemotion {

/// The basis functions that can be nonzero at one s: B_first .. B_first+p and their first and
/// second derivatives with respect to s. Every other basis function (and its derivatives) is 0
/// at s.
struct BasisSample {
  int first = 0;
  std::vector<double> value;  // p + 1 entries: B_{first+a}(s)
  std::vector<double> d1;     // B'_{first+a}(s)
  std::vector<double> d2;     // B''_{first+a}(s)
};

class BSpline {
 public:
  /// Throws std::invalid_argument unless degree >= 1 and num_control_points >= degree + 1.
  BSpline(int degree, int num_control_points);

  int degree() const { return p_; }
  int num_control_points() const { return n_; }
  int num_spans() const { return n_ - p_; }

  /// The full clamped knot vector (n + p + 1 values), each knot rounded to the nearest double.
  /// This is what the trajectory file stores; computations use the exact knots.
  std::vector<double> knots() const;

  /// The exact breakpoint j / N (j = 0..N) between the consecutive doubles enclosing it: a thin
  /// interval when j / N is a double, else [RD(j/N), RU(j/N)] with the two bounds adjacent.
  Interval breakpoint(int j) const;

  /// The span r with r/N <= s < (r+1)/N, decided exactly against the rational knots; s = 1 gives
  /// the last span. Throws std::invalid_argument unless 0 <= s <= 1.
  int span_of(double s) const;

  /// True when s lies in the closed span r, [r/N, (r+1)/N] (exact).
  bool in_span(int span, double s) const;

  /// An enclosure of the local coordinate u = N s - r - 1/2, intersected with [-1/2, 1/2].
  /// Requires s in the closed span r (then the exact u is in [-1/2, 1/2], so the intersection is
  /// sound). The span's left end is u = -1/2 and its right end u = 1/2, exactly.
  Interval local_coordinate(int span, double s) const;

  /// The exact coefficient of u^k in B_{span+a} on that span (a, k = 0..p), enclosed (thin when
  /// the rational is a double).
  Interval power_coefficient(int span, int a, int k) const { return coef_[index(span, a, k)]; }

  /// Power-basis coefficients c_0..c_p (in u) of sum_j ctrl[j] B_j on the span: each interval
  /// encloses the exact coefficient for the double control points ctrl[0..n-1].
  void span_polynomial(const double* ctrl, int span, Interval* coeffs) const;

  /// The sparse basis at s (0 <= s <= 1), in double. At a knot the span on its right is used
  /// (on its left at s = 1), so derivatives of order p, which jump there, are one-sided.
  void basis(double s, BasisSample& out) const;
  BasisSample basis(double s) const;

  /// d^deriv/ds^deriv of sum_j ctrl[j] B_j at s, in double (0 for deriv > p).
  double evaluate(const double* ctrl, double s, int deriv = 0) const;

 private:
  int index(int span, int a, int k) const { return (span * (p_ + 1) + a) * (p_ + 1) + k; }

  int p_;
  int n_;
  std::vector<Interval> coef_;  // exact rationals enclosed, [span][a][k]
  std::vector<double> coef_d_;  // the same, rounded to nearest
};

}  // namespace safemotion
