// Exact ranges and Taylor series of the B-spline inputs q, q-dot, q-ddot over a sub-interval [s]
// of normalised time (docs/DESIGN.md, sections 4 and 5).
//
// Why the results enclose the exact real values
// ---------------------------------------------
// 1. Polynomials. On knot span r the joint trajectory is q(s) = P(u) with the centred local
//    coordinate u = N s - r - 1/2 in [-1/2, 1/2] and P(u) = sum_k c_k u^k. Each c_k = sum_a
//    ctrl[r+a] * M_r[a][k] is computed in interval arithmetic from the double control points and
//    interval enclosures of the exact rational basis coefficients M_r[a][k] (bspline.hpp), so the
//    exact coefficient lies in the interval. d^d q/ds^d = N^d P^(d)(u); its coefficients come from
//    the c_k by interval multiplications by integers, again enclosures. "The polynomial" below
//    means any polynomial whose coefficients lie in those intervals: every statement holds for all
//    of them, hence for the exact one.
// 2. Endpoints. An endpoint s_e of a piece is either a knot (u = -1/2 or 1/2 exactly) or a double
//    inside the span, whose u is enclosed by local_coordinate(). Interval Horner on an enclosure
//    of u encloses P(u) (inclusion isotonicity of interval arithmetic).
// 3. Interior extrema. A polynomial's extrema over the closed domain D = [u_a, u_b] are at the
//    endpoints or at interior points where P' = 0. The search covers D by pieces [v] and
//    discards a piece only when (a) the interval evaluation of P' over [v] excludes 0 (no
//    critical point there, for any polynomial in the coefficient box), (b) P'' excludes 0 on [v]
//    and the interval Newton image m - P'(m)/P''([v]) misses [v] (by the mean value theorem it
//    contains every root of P' in [v]; when it meets [v] the intersection is kept), or (c) its
//    enclosure of P over [v] already lies inside the hull computed so far (it cannot enlarge the
//    result). Every other piece contributes an enclosure of P over [v]: the mean-value form
//    P(m) + P'([v]) ([v] - m) intersected with Horner on [v], both sound. That happens once the
//    enclosure is as tight as rounding allows, or [v] is narrower than 2^-30 (the mean-value
//    excess, about |P''| width^2, is then far below rounding), or a work limit is reached (the
//    remaining pieces are taken whole). So every critical value is in the hull. The domain D
//    used is the hull of the endpoint enclosures, a superset of the exact domain: this can only
//    add values.
// 4. Knots. [s0, s1] is split at the knots it crosses (decided exactly against j/N) and the
//    results hulled; an end exactly at a knot also takes the neighbouring span's value there
//    (d^p q/ds^p jumps at knots: both one-sided values are in its range). q-dot = q'/T and q-ddot =
//    q''/T^2 divide the ranges by the double T (and T^2) in interval arithmetic.
// 5. Taylor coefficients at m. On span r, with u_m = N m - r - 1/2 enclosed, the Horner shift
//    recursion (interval arithmetic) gives b_j enclosing the coefficients of P in powers of
//    (u - u_m), and b_j N^j encloses q^(j)(m)/j! (derivatives with respect to s), since
//    u - u_m = N (s - m). The series is exact (finite) on the span of m and is NOT valid across
//    a knot: split at knots first (split_at_knots) and use each piece's span.
//
// Tightness. The computed bounds are within a few ulps, relative to sum_k |c_k| |u|^k, of the
// exact minimum and maximum: critical points are refined (interval Newton, quadratic
// convergence) until the enclosure of P around them is as tight as the rounding of the
// coefficients allows. The tests measure at most about 3e-13 relative (degrees 1 to 5, q, q'
// and q''), mostly from the cancellation in the power-basis coefficients of high derivatives.
#pragma once

#include <vector>

#include "runtime/numeric/interval.hpp"
#include "runtime/trajectory/trajectory.hpp"

namespace safemotion {

namespace poly {

/// Interval Horner: encloses sum_k c[k] x^k for every x in the interval and every polynomial
/// with coefficients in c.
Interval horner(const std::vector<Interval>& c, Interval x);

/// Coefficients of the derivative: (k + 1) c[k + 1].
std::vector<Interval> derivative(const std::vector<Interval>& c);

/// An enclosure of {P(u) : P with coefficients in c, u in [ua*, ub*]} for every ua* in ua and
/// ub* in ub with ua* <= ub*: a tight enclosure of the exact range over the exact domain when
/// ua and ub are tight enclosures of its endpoints. See the header comment, point 3. Empty when
/// a coefficient, ua or ub is empty (a NaN upstream), so that it fails closed.
Interval range(const std::vector<Interval>& c, Interval ua, Interval ub);

/// Taylor shift: coefficients b with sum_j b[j] (x - x0)^j = sum_k c[k] x^k, for every x0 in the
/// interval (each b[j] encloses the exact shifted coefficient).
std::vector<Interval> shift(const std::vector<Interval>& c, Interval x0);

}  // namespace poly

/// A piece of [s0, s1] within one knot span. span == -1 marks a one-ulp gap [lo, hi] (adjacent
/// doubles) around a knot that is not a double: it belongs to two spans, so no single polynomial
/// (and no Taylor series) is valid on it; use the ranges (which split it exactly) there.
struct SplinePiece {
  double lo = 0.0;
  double hi = 0.0;
  int span = -1;
};

/// Ranges of one joint's inputs over [s0, s1].
struct InputRange {
  Interval q, qd, qdd;
};

/// Taylor series in (s - m) of one joint's inputs, as functions of s: entry j encloses
/// f^(j)(m)/j! for f = q, q-dot, q-ddot (q-dot = q'/T, q-ddot = q''/T^2; derivatives in s).
struct InputTaylor {
  std::vector<Interval> q, qd, qdd;
};

/// The interval polynomials of a trajectory, computed once, and the range and Taylor queries on
/// them. Holds a copy of what it needs; the Trajectory may go away.
class InputEnclosures {
 public:
  explicit InputEnclosures(const Trajectory& trajectory);

  int num_joints() const { return num_joints_; }
  const BSpline& basis() const { return basis_; }
  double duration() const { return duration_; }

  /// The pieces of [s0, s1] (0 <= s0 <= s1 <= 1) between the knots it crosses, in order; their
  /// union is [s0, s1]. Each piece with span >= 0 lies in that closed span.
  std::vector<SplinePiece> split_at_knots(double s0, double s1) const;

  /// The exact knots j/N strictly inside (s0, s1), enclosed (see BSpline::breakpoint).
  std::vector<Interval> knots_inside(double s0, double s1) const;

  /// Range of d^deriv q_joint / ds^deriv over [s0, s1] (any deriv >= 0; crosses knots).
  Interval range_s(int joint, int deriv, double s0, double s1) const;

  /// Ranges of q, q-dot, q-ddot of one joint, or of every joint (chain order), over [s0, s1].
  InputRange range(int joint, double s0, double s1) const;
  std::vector<InputRange> ranges(double s0, double s1) const;

  /// Taylor coefficients 0..order of d^deriv q_joint / ds^deriv at m, valid on span `span`, which
  /// must contain m (std::invalid_argument otherwise). Entries above the degree are exactly 0.
  std::vector<Interval> taylor_s(int joint, int deriv, int span, double m, int order) const;

  /// Taylor series of q, q-dot and q-ddot at m, valid on span `span`.
  InputTaylor taylor(int joint, int span, double m, int order) const;

  /// Coefficient ranges: entry j encloses f^(j)(s)/j! for every s in [s0, s1] (f = q, q-dot,
  /// q-ddot), for the remainder term of a Taylor form. Crosses knots (each entry is a range).
  InputTaylor taylor_ranges(int joint, double s0, double s1, int order) const;

 private:
  const std::vector<Interval>& coeffs(int joint, int deriv, int span) const;
  void check_interval(double s0, double s1) const;

  BSpline basis_;
  double duration_;
  int num_joints_;
  // Coefficients in u of d^d q / ds^d, d = 0..2, [d][joint * spans + span].
  std::vector<std::vector<Interval>> poly_[3];
};

}  // namespace safemotion
