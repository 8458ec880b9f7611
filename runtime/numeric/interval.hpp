// Sound interval arithmetic on doubles whose results do not depend on the processor's rounding
// mode. Every operation computes in whatever mode is current (round to nearest in practice) and
// then steps each bound outward through the doubles with integer arithmetic on the IEEE-754 bit
// pattern. docs/INTERVALS.md gives the soundness argument, the edge cases and the test.
//
// Representation and edge cases (the same rules, with reasons, are in docs/INTERVALS.md):
//  - A nonempty interval is [lo, hi] with lo <= hi, lo < +inf and hi > -inf: a closed set of reals;
//    an infinite bound means unbounded on that side. ±inf are never members.
//  - The empty set is [NaN, NaN] (Interval::empty()). Every operation maps an empty operand to the
//    empty set (except hull, which ignores it), and every "certainly" predicate is false on it, so
//    an empty or NaN result can never certify a bound. Interval(NaN) is empty.
//  - Construct intervals only through the constructors below with lo <= hi (or Interval::empty()):
//    an interval with lo > hi, or a thin interval at ±inf, breaks the invariant and is not checked.
//  - Thin intervals [x, x] are exact doubles, the inputs to the real functions being enclosed.
//  - Multiplication uses 0 * (anything, even unbounded) = 0: [0,0] * [-inf,inf] = [0,0].
//  - Division by an interval that contains 0 (including [0,0]) gives [-inf, inf].
//  - sqrt is restricted to the domain [0, inf): sqrt([-1, 4]) = [0, 2], sqrt([-2, -1]) = empty.
//  - A bound that is exactly zero may come back as the next double outward (±2^-1074), or as a
//    zero of the other sign. With SSE2 (the default on x86-64) a product with a zero factor is
//    exact: [-1, 0] * [1, 2] = [-2^+, 0].
//  - sin and cos assume libm's sin/cos err by at most 1 ulp (glibc documents this on x86_64) and
//    widen by 4 steps; results are clamped to [-1, 1] and include ±1 when an extremum may lie
//    inside. Arguments beyond 2^51 * pi/2 (about 3.5e15) in magnitude give [-1, 1].
//
// Build with -ffp-contract=off and never with -ffast-math or any of its parts (see
// docs/INTERVALS.md).
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

// The SSE2 path (x86-64 always has SSE2) computes both bounds of +, -, * and mul_pos/mul_neg in
// one 128-bit register; define SAFEMOTION_INTERVAL_SCALAR to use the portable scalar code, which
// is also the reference the SSE2 code is tested against (docs/INTERVALS.md, "Two code paths").
#if defined(__SSE2__) && !defined(SAFEMOTION_INTERVAL_SCALAR)
#define SAFEMOTION_INTERVAL_SSE2 1
#include <emmintrin.h>
#else
#define SAFEMOTION_INTERVAL_SSE2 0
#endif

// The SSE2 operations are forced inline: gcc otherwise keeps them out of line in a kernel of
// hundreds of statements, and every call makes it spill all live values (no callee-saved XMM).
#if defined(__GNUC__)
#define SAFEMOTION_IV_INLINE __attribute__((always_inline)) inline
#else
#define SAFEMOTION_IV_INLINE inline
#endif

// Value-changing floating-point options are refused wherever the compiler says they are on
// (tests/enclosure/check_fp_flags.cmake; docs/INTERVALS.md lists what each compiler reveals).
// gcc 12 defines a macro for each; clang 14 only for -ffast-math and -ffinite-math-only (or both
// -fno-honor-nans and -fno-honor-infinities), so under clang -freciprocal-math,
// -fassociative-math, -fno-signed-zeros, -fapprox-func and the like pass unseen: the kernel
// targets and the JIT end their flags with -fno-fast-math, which turns every one of them off.
#if defined(__FAST_MATH__)
#error "runtime/numeric/interval.hpp is not sound under -ffast-math (or -Ofast)"
#endif
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error \
    "runtime/numeric/interval.hpp is not sound under -ffinite-math-only: empty is NaN, unbounded is inf"
#endif
#if defined(__RECIPROCAL_MATH__)
#error "runtime/numeric/interval.hpp is not sound under -freciprocal-math: x / c would round twice"
#endif
#if defined(__ASSOCIATIVE_MATH__)
#error "runtime/numeric/interval.hpp is not sound under -fassociative-math: sums would be reordered"
#endif
#if defined(__NO_SIGNED_ZEROS__)
#error \
    "runtime/numeric/interval.hpp is not sound under -fno-signed-zeros: -0 and +0 bound differently"
#endif
#if defined(__GNUC__) && !defined(__clang__) && defined(__GCC_IEC_559) && __GCC_IEC_559 == 0
#error \
    "runtime/numeric/interval.hpp needs IEEE 754 arithmetic: gcc says an option (-f...-math) breaks it"
#endif
static_assert(FLT_EVAL_METHOD == 0,
              "interval bounds need double arithmetic without excess precision");
static_assert(std::numeric_limits<double>::is_iec559, "interval bounds need IEEE-754 doubles");

// clang reveals -freciprocal-math, -fassociative-math, -fno-signed-zeros, -fapprox-func and
// -fno-honor-nans to no macro, so they cannot be refused like the options above: this header's
// code is compiled with precise IEEE semantics under them instead (float_control, closed at the
// end of the file; tests/enclosure/check_fp_flags.cmake runs a containment probe under each).
#if defined(__clang__)
#pragma float_control(precise, on, push)
#pragma clang fp contract(off)
#endif

namespace safemotion {

/// Bit-level stepping through the doubles. The order is IEEE-754 totalOrder restricted to
/// non-NaN values, in which -0 sits just below +0: next_down(+0) == -0 and next_up(-0) == +0.
/// That is what a bound needs: a product, quotient, sum or square root that rounds to +0 is never
/// negative (it is exact, or a positive number that underflowed), so 0 is a valid lower bound for
/// it; a result of -0 may be a negative number that underflowed, so its lower bound is -2^-1074.
namespace fp {

inline std::uint64_t to_bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

inline double from_bits(std::uint64_t u) {
  double x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

/// A monotone integer key: for non-NaN doubles x < y (with -0 < +0) iff key(x) < key(y) as
/// signed 64-bit integers. Negative doubles have their magnitude bits flipped. It is its own
/// inverse, so from_key == to_key.
inline std::uint64_t order_key(std::uint64_t bits) {
  return bits ^ ((std::uint64_t{0} - (bits >> 63)) >> 1);
}

/// The next double above x; +inf and NaN are returned unchanged, -inf gives -DBL_MAX.
inline double next_up(double x) {
  const std::uint64_t step = x < std::numeric_limits<double>::infinity() ? 1 : 0;
  return from_bits(order_key(order_key(to_bits(x)) + step));
}

/// The next double below x; -inf and NaN are returned unchanged, +inf gives DBL_MAX.
inline double next_down(double x) {
  const std::uint64_t step = x > -std::numeric_limits<double>::infinity() ? 1 : 0;
  return from_bits(order_key(order_key(to_bits(x)) - step));
}

/// next_up applied n times (n small), stopping at +inf; NaN unchanged.
inline double step_up(double x, unsigned n) {
  constexpr std::int64_t kInf = 0x7ff0000000000000;  // order key of +inf
  const auto k = static_cast<std::int64_t>(order_key(to_bits(x)) + n);
  const double up = from_bits(order_key(static_cast<std::uint64_t>(k < kInf ? k : kInf)));
  return x < std::numeric_limits<double>::infinity() ? up : x;
}

/// next_down applied n times (n small), stopping at -inf; NaN unchanged.
inline double step_down(double x, unsigned n) {
  constexpr std::int64_t kNegInf = -0x7ff0000000000000 - 1;  // order key of -inf
  const auto k = static_cast<std::int64_t>(order_key(to_bits(x)) - n);
  const double down = from_bits(order_key(static_cast<std::uint64_t>(k > kNegInf ? k : kNegInf)));
  return x > -std::numeric_limits<double>::infinity() ? down : x;
}

}  // namespace fp

/// A closed interval of reals [lo, hi], or the empty set [NaN, NaN]. See the header comment for
/// the invariant and the edge cases.
struct Interval {
  double lo;
  double hi;

  constexpr Interval() : lo(0.0), hi(0.0) {}
  /// The thin interval [x, x]; x must be finite, or NaN (which gives the empty set).
  constexpr Interval(double x) : lo(x), hi(x) {}  // NOLINT(google-explicit-constructor)
  /// [l, h]; requires l <= h, l < +inf, h > -inf.
  constexpr Interval(double l, double h) : lo(l), hi(h) {}

  static constexpr Interval empty() {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  static constexpr Interval entire() {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }
};

/// sin and cos of one argument, from sincos().
struct SinCos {
  Interval sin;
  Interval cos;
};

// ---- predicates and measures ---------------------------------------------------------------

inline bool is_empty(Interval x) { return !(x.lo <= x.hi); }
inline bool is_entire(Interval x) {
  return x.lo == -std::numeric_limits<double>::infinity() &&
         x.hi == std::numeric_limits<double>::infinity();
}
/// Nonempty with both bounds finite.
inline bool is_bounded(Interval x) {
  return -std::numeric_limits<double>::infinity() < x.lo &&
         x.hi < std::numeric_limits<double>::infinity();
}
/// Exactly one real number.
inline bool is_thin(Interval x) { return x.lo == x.hi; }

/// v is a member (false for NaN v and for the empty set).
inline bool contains(Interval x, double v) { return x.lo <= v && v <= x.hi; }
/// inner is a subset of outer (the empty set is a subset of everything).
inline bool contains(Interval outer, Interval inner) {
  return is_empty(inner) || (outer.lo <= inner.lo && inner.hi <= outer.hi);
}

/// Set equality: same bounds, or both empty.
inline bool operator==(Interval a, Interval b) {
  return (a.lo == b.lo && a.hi == b.hi) || (is_empty(a) && is_empty(b));
}
inline bool operator!=(Interval a, Interval b) { return !(a == b); }

/// Certainly: every member of a compares so with every member of b. False when either is empty,
/// so an empty (or NaN) enclosure never certifies a constraint.
inline bool certainly_lt(Interval a, Interval b) { return a.hi < b.lo; }
inline bool certainly_le(Interval a, Interval b) { return a.hi <= b.lo; }
inline bool certainly_gt(Interval a, Interval b) { return a.lo > b.hi; }
inline bool certainly_ge(Interval a, Interval b) { return a.lo >= b.hi; }
/// Possibly: some member of a compares so with some member of b. False when either is empty.
inline bool possibly_lt(Interval a, Interval b) { return a.lo < b.hi; }
inline bool possibly_le(Interval a, Interval b) { return a.lo <= b.hi; }

/// An upper bound on hi - lo (rounded up); 0 when thin, +inf when unbounded, NaN when empty.
inline double width(Interval x) {
  const double d = x.hi - x.lo;  // a difference that rounds to 0 is exactly 0
  return d == 0.0 ? 0.0 : fp::next_up(d);
}

/// A double inside x, close to its centre: 0 for the entire line, ±DBL_MAX when unbounded on one
/// side, NaN when empty.
inline double mid(Interval x) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kMax = std::numeric_limits<double>::max();
  if (is_empty(x)) return x.lo;
  if (x.lo == -kInf) return x.hi == kInf ? 0.0 : -kMax;
  if (x.hi == kInf) return kMax;
  const double m = 0.5 * x.lo + 0.5 * x.hi;  // no overflow; clamped in case of rounding
  return m < x.lo ? x.lo : (m > x.hi ? x.hi : m);
}

/// max |v| over x (exact); NaN when empty.
inline double mag(Interval x) {
  const double a = std::fabs(x.lo), b = std::fabs(x.hi);
  return a < b ? b : a;
}

// ---- set operations (exact, no rounding) ---------------------------------------------------

/// The smallest interval containing both; an empty operand is ignored (set union). Where an empty
/// value means a failed computation (a NaN from a kernel) rather than the empty set, test
/// is_empty before merging, or the failure vanishes (runtime/bound/interval_bound.cpp fails
/// closed).
inline Interval hull(Interval a, Interval b) {
  if (is_empty(a)) return b;
  if (is_empty(b)) return a;
  return {a.lo < b.lo ? a.lo : b.lo, a.hi > b.hi ? a.hi : b.hi};
}

/// Set intersection; empty when disjoint or when either is empty.
inline Interval intersect(Interval a, Interval b) {
  const double lo = a.lo > b.lo ? a.lo : b.lo;
  const double hi = a.hi < b.hi ? a.hi : b.hi;
  if (!(lo <= hi) || is_empty(a) || is_empty(b)) return Interval::empty();
  return {lo, hi};
}

/// {min(u, v) : u in a, v in b}; empty when either is empty.
inline Interval min(Interval a, Interval b) {
  if (is_empty(a) || is_empty(b)) return Interval::empty();
  return {a.lo < b.lo ? a.lo : b.lo, a.hi < b.hi ? a.hi : b.hi};
}

/// {max(u, v) : u in a, v in b}; empty when either is empty.
inline Interval max(Interval a, Interval b) {
  if (is_empty(a) || is_empty(b)) return Interval::empty();
  return {a.lo > b.lo ? a.lo : b.lo, a.hi > b.hi ? a.hi : b.hi};
}

/// {|v| : v in x} (exact).
inline Interval abs(Interval x) {
  const double a = std::fabs(x.lo), b = std::fabs(x.hi);
  const double lo = x.lo < 0.0 && x.hi > 0.0 ? 0.0 : (a < b ? a : b);
  return {lo, a < b ? b : a};
}

// ---- arithmetic ------------------------------------------------------------------------------

inline Interval operator-(Interval x) { return {-x.hi, -x.lo}; }  // exact
inline Interval operator+(Interval x) { return x; }

namespace detail {
// A sum or difference of two doubles that comes out as zero is exact: a nonzero exact sum is a
// multiple of 2^-1074, so it is representable (as a subnormal) wherever it is that small, and no
// rounding mode turns it into zero. Such bounds are not stepped, so exact cancellations stay
// exactly zero instead of becoming subnormal noise that slows every later operation.
inline double sum_down(double x) { return x == 0.0 ? x : fp::next_down(x); }
inline double sum_up(double x) { return x == 0.0 ? x : fp::next_up(x); }

inline std::int64_t key_of(double x) {
  return static_cast<std::int64_t>(fp::order_key(fp::to_bits(x)));
}
inline double from_key(std::int64_t k) {
  return fp::from_bits(fp::order_key(static_cast<std::uint64_t>(k)));
}
constexpr std::int64_t kKeyPosInf = 0x7ff0000000000000;
constexpr std::int64_t kKeyNegInf = -0x7ff0000000000000 - 1;

/// [min, max] of four endpoint products (none NaN), each bound stepped outward. The min and max
/// are taken on order keys, branch-free, and so in totalOrder: a plain min could prefer a +0 to a
/// -0 standing for a negative product that underflowed, and that +0 steps down only to -0.
inline Interval outward_hull4(double p1, double p2, double p3, double p4) {
  const std::int64_t k1 = key_of(p1), k2 = key_of(p2), k3 = key_of(p3), k4 = key_of(p4);
  const std::int64_t lo12 = k1 < k2 ? k1 : k2, lo34 = k3 < k4 ? k3 : k4;
  const std::int64_t hi12 = k1 < k2 ? k2 : k1, hi34 = k3 < k4 ? k4 : k3;
  const std::int64_t lo = lo12 < lo34 ? lo12 : lo34, hi = hi12 < hi34 ? hi34 : hi12;
  return {from_key(lo - (lo != kKeyNegInf ? 1 : 0)), from_key(hi + (hi != kKeyPosInf ? 1 : 0))};
}

/// An endpoint product with 0 * ±inf = 0, the only NaN two nonempty intervals' bounds can give.
inline double bound_product(double x, double y) {
  const double p = x * y;
  return p == p ? p : 0.0;
}

/// Multiplication when an operand is empty, unbounded or [0, 0].
inline Interval mul_special(Interval a, Interval b) {
  if (is_empty(a) || is_empty(b)) return Interval::empty();
  if ((a.lo == 0.0 && a.hi == 0.0) || (b.lo == 0.0 && b.hi == 0.0)) return Interval(0.0);
  return outward_hull4(bound_product(a.lo, b.lo), bound_product(a.lo, b.hi),
                       bound_product(a.hi, b.lo), bound_product(a.hi, b.hi));
}

// The scalar reference operations. They are the public operations when SSE2 is not used, and
// the test checks the SSE2 operations against them (same sets, same bounds up to the sign of 0).
inline Interval add_scalar(Interval a, Interval b) {
  return {sum_down(a.lo + b.lo), sum_up(a.hi + b.hi)};
}
inline Interval add_scalar(Interval a, double c) { return {sum_down(a.lo + c), sum_up(a.hi + c)}; }
inline Interval sub_scalar(Interval a, Interval b) {
  return {sum_down(a.lo - b.hi), sum_up(a.hi - b.lo)};
}
inline Interval sub_scalar(Interval a, double c) { return {sum_down(a.lo - c), sum_up(a.hi - c)}; }
inline Interval sub_scalar(double c, Interval a) { return {sum_down(c - a.hi), sum_up(c - a.lo)}; }
inline Interval mul_pos_scalar(Interval x, double c) {
  return {fp::next_down(x.lo * c), fp::next_up(x.hi * c)};
}
inline Interval mul_neg_scalar(Interval x, double c) {
  return {fp::next_down(x.hi * c), fp::next_up(x.lo * c)};
}

/// The scalar multiplication: the hull of the four endpoint products.
inline Interval mul_scalar(Interval a, Interval b) {
  // One predictable branch sends empty, unbounded and [0, 0] operands to the slow path: v - v is
  // 0 for finite v and NaN for ±inf and NaN.
  const double finite = ((a.lo - a.lo) + (a.hi - a.hi)) + ((b.lo - b.lo) + (b.hi - b.hi));
  const bool zero = mag(a) == 0.0 || mag(b) == 0.0;
  if (!(finite == 0.0) || zero) return mul_special(a, b);
  return outward_hull4(a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi);
}

#if SAFEMOTION_INTERVAL_SSE2
/// The SSE2 operations keep an interval [lo, hi] in one register. Lane 0 holds the lower bound
/// and lane 1 the upper; the kernels of the steps below work on the pair (lo, -hi), in which
/// both lanes need rounding *down*, so one integer add/subtract steps both bounds.
namespace sse {

SAFEMOTION_IV_INLINE __m128d pack(Interval x) {
  return _mm_unpacklo_pd(_mm_set_sd(x.lo), _mm_set_sd(x.hi));
}
SAFEMOTION_IV_INLINE Interval unpack(__m128d v) {
  return {_mm_cvtsd_f64(v), _mm_cvtsd_f64(_mm_unpackhi_pd(v, v))};
}
SAFEMOTION_IV_INLINE __m128d swap(__m128d v) { return _mm_shuffle_pd(v, v, 1); }
/// (x0, x1) -> (x0, -x1): exact.
SAFEMOTION_IV_INLINE __m128d negate_hi(__m128d v) { return _mm_xor_pd(v, _mm_set_pd(-0.0, 0.0)); }

/// Lanewise, for sums and differences r (rounded in any mode): the next double below r, except
/// that ±0 (an exact sum, see sum_down) and -inf are kept and NaN stays NaN. In bits: a positive
/// r (+inf included) loses 1, a finite negative r gains 1 (its magnitude grows).
SAFEMOTION_IV_INLINE __m128d sum_down(__m128d r) {
  const __m128d zero = _mm_setzero_pd();
  const __m128d neg_inf = _mm_set1_pd(-std::numeric_limits<double>::infinity());
  const __m128i positive = _mm_castpd_si128(_mm_cmpgt_pd(r, zero));  // all ones = -1
  const __m128i negative =
      _mm_castpd_si128(_mm_and_pd(_mm_cmplt_pd(r, zero), _mm_cmpgt_pd(r, neg_inf)));
  return _mm_castsi128_pd(_mm_sub_epi64(_mm_add_epi64(_mm_castpd_si128(r), positive), negative));
}

/// Lanewise, for products r (rounded in any mode): the next double below r, except that +0 and
/// -inf are kept. A product that rounds to +0 is exactly 0 or a positive number that underflowed
/// (IEEE sign rule), so +0 is a lower bound for it; -0 may be a negative number that underflowed
/// and becomes -2^-1074 (its sign bit is set: it gains 1 like every negative r).
SAFEMOTION_IV_INLINE __m128d product_down(__m128d r) {
  const __m128d zero = _mm_setzero_pd();
  const __m128d neg_inf = _mm_set1_pd(-std::numeric_limits<double>::infinity());
  const __m128i bits = _mm_castpd_si128(r);
  const __m128i positive = _mm_castpd_si128(_mm_cmpgt_pd(r, zero));
  // The sign bit spread over its lane: arithmetic shift of the high halves, copied to both.
  const __m128i sign = _mm_shuffle_epi32(_mm_srai_epi32(bits, 31), _MM_SHUFFLE(3, 3, 1, 1));
  const __m128i negative = _mm_and_si128(sign, _mm_castpd_si128(_mm_cmpgt_pd(r, neg_inf)));
  return _mm_castsi128_pd(_mm_sub_epi64(_mm_add_epi64(bits, positive), negative));
}

/// [down(s.lo), up(s.hi)] for a lanewise sum s, zeros kept (see sum_down).
SAFEMOTION_IV_INLINE Interval round_sum(__m128d s) {
  return unpack(negate_hi(sum_down(negate_hi(s))));
}

/// The lanes (lo, -hi) of a product, stepped: alo and ahi hold a's lower and upper bound in both
/// lanes, for_pos and for_neg b's factors (lo candidate, negated hi candidate) for a positive and
/// a non-positive bound of a, empty the operands' unordered mask. For a fixed x the product
/// x * y over y in b is smallest at y = b.lo when x > 0 and at b.hi when x < 0 (largest the other
/// way round; any y when x = 0), so the bounds are min/max over x in {a.lo, a.hi} of one product
/// each: lane 0 of u and v holds the two candidates for lo, lane 1 the negated candidates for hi.
/// Rounding is monotone, so the candidates' minimum is the minimum of all four rounded corner
/// products.
SAFEMOTION_IV_INLINE __m128d mul_lanes(__m128d alo, __m128d ahi, __m128d for_pos, __m128d for_neg,
                                       __m128d empty) {
  const __m128d zero = _mm_setzero_pd();
  const __m128d diff = _mm_xor_pd(for_pos, for_neg);
  const __m128d w0 = _mm_xor_pd(for_neg, _mm_and_pd(_mm_cmpgt_pd(alo, zero), diff));
  const __m128d w1 = _mm_xor_pd(for_neg, _mm_and_pd(_mm_cmpgt_pd(ahi, zero), diff));
  __m128d u = _mm_mul_pd(alo, w0), v = _mm_mul_pd(ahi, w1);
  // A candidate with a zero factor is exactly 0, also 0 * inf (which gave NaN): it becomes +0,
  // which the step keeps, so [0, 0] * x = [0, 0] and zero bounds stay exact.
  u = _mm_andnot_pd(_mm_or_pd(_mm_cmpeq_pd(alo, zero), _mm_cmpeq_pd(w0, zero)), u);
  v = _mm_andnot_pd(_mm_or_pd(_mm_cmpeq_pd(ahi, zero), _mm_cmpeq_pd(w1, zero)), v);
  // Minimum in totalOrder (-0 below +0): minpd returns its second operand on a tie, so the
  // two orders differ only for a ±0 pair, and OR-ing them keeps the sign bit of either zero.
  const __m128d m = _mm_or_pd(_mm_min_pd(u, v), _mm_min_pd(v, u));
  // Either operand empty: both of its bounds are NaN, every lane is unordered, and OR-ing all
  // ones makes both result bounds NaN (the zero-factor rule above could have hidden them).
  return _mm_or_pd(product_down(m), empty);
}

/// a * b for any operands, branch-free (mul_lanes).
SAFEMOTION_IV_INLINE Interval mul(__m128d av, __m128d bv) {
  const __m128d for_pos = negate_hi(bv);        // (b.lo, -b.hi): the factors when x > 0
  const __m128d for_neg = negate_hi(swap(bv));  // (b.hi, -b.lo): the factors when x < 0
  return unpack(negate_hi(mul_lanes(_mm_unpacklo_pd(av, av), _mm_unpackhi_pd(av, av), for_pos,
                                    for_neg, _mm_cmpunord_pd(av, bv))));
}

/// The lanes v * c, stepped down, for v in step form (a lower candidate, a negated upper one) and
/// finite c != 0. A zero lane of v gives an exact 0 (made +0, which the step keeps); NaN stays NaN.
SAFEMOTION_IV_INLINE __m128d scaled_lanes(__m128d v, double c) {
  const __m128d r = _mm_mul_pd(v, _mm_set1_pd(c));
  return product_down(_mm_andnot_pd(_mm_cmpeq_pd(v, _mm_setzero_pd()), r));
}

/// x * c for finite c != 0, given xv = (x.lo, x.hi) for c > 0 or (x.hi, x.lo) for c < 0:
/// negate_hi(xv) * c is (lower, -upper) of the product either way.
SAFEMOTION_IV_INLINE Interval mul_const(__m128d xv, double c) {
  return unpack(negate_hi(scaled_lanes(negate_hi(xv), c)));
}

}  // namespace sse
#endif

}  // namespace detail

#if SAFEMOTION_INTERVAL_SSE2

SAFEMOTION_IV_INLINE Interval operator+(Interval a, Interval b) {
  return detail::sse::round_sum(_mm_add_pd(detail::sse::pack(a), detail::sse::pack(b)));
}
SAFEMOTION_IV_INLINE Interval operator+(Interval a, double c) {
  return detail::sse::round_sum(_mm_add_pd(detail::sse::pack(a), _mm_set1_pd(c)));
}
SAFEMOTION_IV_INLINE Interval operator-(Interval a, Interval b) {
  using namespace detail::sse;
  return round_sum(_mm_sub_pd(pack(a), swap(pack(b))));
}
SAFEMOTION_IV_INLINE Interval operator-(Interval a, double c) {
  return detail::sse::round_sum(_mm_sub_pd(detail::sse::pack(a), _mm_set1_pd(c)));
}
SAFEMOTION_IV_INLINE Interval operator-(double c, Interval a) {
  using namespace detail::sse;
  return round_sum(_mm_sub_pd(_mm_set1_pd(c), swap(pack(a))));
}

/// No branch.
SAFEMOTION_IV_INLINE Interval operator*(Interval a, Interval b) {
  return detail::sse::mul(detail::sse::pack(a), detail::sse::pack(b));
}

/// x * c for a constant known to be positive: c must be finite and > 0. No branch.
SAFEMOTION_IV_INLINE Interval mul_pos(Interval x, double c) {
  return detail::sse::mul_const(detail::sse::pack(x), c);
}
/// x * c for a constant known to be negative: c must be finite and < 0. No branch.
SAFEMOTION_IV_INLINE Interval mul_neg(Interval x, double c) {
  return detail::sse::mul_const(detail::sse::swap(detail::sse::pack(x)), c);
}

#else  // scalar

inline Interval operator+(Interval a, Interval b) { return detail::add_scalar(a, b); }
inline Interval operator+(Interval a, double c) { return detail::add_scalar(a, c); }
inline Interval operator-(Interval a, Interval b) { return detail::sub_scalar(a, b); }
inline Interval operator-(Interval a, double c) { return detail::sub_scalar(a, c); }
inline Interval operator-(double c, Interval a) { return detail::sub_scalar(c, a); }
inline Interval operator*(Interval a, Interval b) { return detail::mul_scalar(a, b); }
/// x * c for a constant known to be positive: c must be finite and > 0. No branch.
inline Interval mul_pos(Interval x, double c) { return detail::mul_pos_scalar(x, c); }
/// x * c for a constant known to be negative: c must be finite and < 0. No branch.
inline Interval mul_neg(Interval x, double c) { return detail::mul_neg_scalar(x, c); }

#endif

inline Interval operator+(double c, Interval a) { return a + c; }

/// x * c for finite c; c == 0 gives [0, 0] (even for unbounded x), NaN c gives empty.
inline Interval operator*(Interval x, double c) {
  if (c > 0.0) return mul_pos(x, c);
  if (c < 0.0) return mul_neg(x, c);
  return c == 0.0 && !is_empty(x) ? Interval(0.0) : Interval::empty();
}
inline Interval operator*(double c, Interval x) { return x * c; }

/// a / b; [-inf, inf] when b contains 0 (empty when either is empty). Two divisions: the
/// numerator bound that is infinite always meets the divisor bound nearest 0, which is finite and
/// nonzero, so no inf/inf arises.
inline Interval operator/(Interval a, Interval b) {
  double lo, hi;
  if (b.lo > 0.0) {
    lo = a.lo / (a.lo >= 0.0 ? b.hi : b.lo);
    hi = a.hi / (a.hi >= 0.0 ? b.lo : b.hi);
  } else if (b.hi < 0.0) {
    lo = a.hi / (a.hi >= 0.0 ? b.hi : b.lo);
    hi = a.lo / (a.lo >= 0.0 ? b.lo : b.hi);
  } else {
    return is_empty(a) || is_empty(b) ? Interval::empty() : Interval::entire();
  }
  return {fp::next_down(lo), fp::next_up(hi)};
}
/// x / c for finite c; [-inf, inf] when c == 0, empty when c is NaN or x is empty.
inline Interval operator/(Interval x, double c) {
  if (c > 0.0) return {fp::next_down(x.lo / c), fp::next_up(x.hi / c)};
  if (c < 0.0) return {fp::next_down(x.hi / c), fp::next_up(x.lo / c)};
  return c == 0.0 && !is_empty(x) ? Interval::entire() : Interval::empty();
}
inline Interval operator/(double c, Interval x) { return Interval(c) / x; }

inline Interval& operator+=(Interval& a, Interval b) { return a = a + b; }
inline Interval& operator-=(Interval& a, Interval b) { return a = a - b; }
inline Interval& operator*=(Interval& a, Interval b) { return a = a * b; }
inline Interval& operator/=(Interval& a, Interval b) { return a = a / b; }
inline Interval& operator+=(Interval& a, double c) { return a = a + c; }
inline Interval& operator-=(Interval& a, double c) { return a = a - c; }
inline Interval& operator*=(Interval& a, double c) { return a = a * c; }
inline Interval& operator/=(Interval& a, double c) { return a = a / c; }

/// {v * v : v in x}: the lower bound is 0 when x straddles 0 (tighter than x * x). No branch.
inline Interval square(Interval x) {
  const double a = std::fabs(x.lo), b = std::fabs(x.hi);
  const double small = x.lo < 0.0 && x.hi > 0.0 ? 0.0 : (a < b ? a : b);
  const double large = a < b ? b : a;
  // next_down of a nonnegative product is >= 0 (-0 at worst), so no clamp is needed.
  return {fp::next_down(small * small), fp::next_up(large * large)};
}

/// {sqrt(v) : v in x, v >= 0}: the part of x below 0 is outside the domain and ignored; empty when
/// x has no nonnegative member.
inline Interval sqrt(Interval x) {
  if (!(x.hi >= 0.0)) return Interval::empty();
  const double lo = x.lo > 0.0 ? x.lo : 0.0;
  return {fp::next_down(std::sqrt(lo)), fp::next_up(std::sqrt(x.hi))};
}

// ---- trigonometric functions ---------------------------------------------------------------

namespace detail {

/// Steps of widening applied to libm's sin/cos. An error of 1 ulp of the exact value is at most 2
/// steps, even where the result crosses a power of two; 4 steps leave a factor of 2 in hand.
constexpr unsigned kLibmSteps = 4;

/// Which extrema of sin and cos may lie in [lo, hi]: bit r is set when some j * pi/2 with
/// j = r (mod 4) may lie in it (bit 0: cos = 1, bit 1: sin = 1, bit 2: cos = -1, bit 3: sin = -1).
/// Conservative: a bit may be set spuriously within a relative 2^-50 of a critical point, never
/// missed. Returns 0xF for arguments too large to locate (|x| * 2/pi >= 2^51) or unbounded.
/// Requires lo <= hi (not NaN).
inline unsigned trig_extrema(double lo, double hi) {
  // RN(2/pi). qa = x * c is within (1 + 2^-53)^2 - 1 < 2^-51.9 of x * 2/pi relatively, in any
  // rounding mode 2^-51; subtracting |q| * 2^-50 (exact) and rounding once more stays below.
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kLimit = 0x1p51;
  const double qa = lo * kTwoOverPi, qb = hi * kTwoOverPi;
  if (!(std::fabs(qa) < kLimit && std::fabs(qb) < kLimit)) return 0xF;
  const double la = qa - std::fabs(qa) * 0x1p-50;  // <= lo * 2/pi
  const double ub = qb + std::fabs(qb) * 0x1p-50;  // >= hi * 2/pi
  // ceil(la) and floor(ub) by truncation, exact for |value| < 2^52.
  std::int64_t ja = static_cast<std::int64_t>(la);
  ja += static_cast<double>(ja) < la ? 1 : 0;
  std::int64_t jb = static_cast<std::int64_t>(ub);
  jb -= static_cast<double>(jb) > ub ? 1 : 0;
  const std::int64_t n = jb - ja + 1;  // candidates ja..jb, n >= 0
  if (n >= 4) return 0xF;
  const unsigned run = ((1u << n) - 1u) << (static_cast<std::uint64_t>(ja) & 3u);
  return (run | (run >> 4)) & 0xFu;
}

inline Interval finish_trig(double ya, double yb, unsigned extrema, unsigned max_bit,
                            unsigned min_bit) {
  double lo = fp::step_down(ya < yb ? ya : yb, kLibmSteps);
  double hi = fp::step_up(ya < yb ? yb : ya, kLibmSteps);
  lo = (extrema & min_bit) != 0 || lo < -1.0 ? -1.0 : lo;
  hi = (extrema & max_bit) != 0 || hi > 1.0 ? 1.0 : hi;
  return {lo, hi};
}

}  // namespace detail

/// {sin(v) : v in x}, within [-1, 1]; empty when x is empty.
inline Interval sin(Interval x) {
  if (is_empty(x)) return x;
  const unsigned e = detail::trig_extrema(x.lo, x.hi);
  if (e == 0xF) return {-1.0, 1.0};
  const double ya = std::sin(x.lo);
  const double yb = x.hi == x.lo ? ya : std::sin(x.hi);
  return detail::finish_trig(ya, yb, e, 2u, 8u);
}

/// {cos(v) : v in x}, within [-1, 1]; empty when x is empty.
inline Interval cos(Interval x) {
  if (is_empty(x)) return x;
  const unsigned e = detail::trig_extrema(x.lo, x.hi);
  if (e == 0xF) return {-1.0, 1.0};
  const double ya = std::cos(x.lo);
  const double yb = x.hi == x.lo ? ya : std::cos(x.hi);
  return detail::finish_trig(ya, yb, e, 1u, 4u);
}

/// sin(x) and cos(x) together, sharing the location of the extrema (and, with glibc, one sincos
/// call per bound). Each equals what sin(x) and cos(x) return.
inline SinCos sincos(Interval x) {
  if (is_empty(x)) return {x, x};
  const unsigned e = detail::trig_extrema(x.lo, x.hi);
  if (e == 0xF) return {{-1.0, 1.0}, {-1.0, 1.0}};
  const double sa = std::sin(x.lo), ca = std::cos(x.lo);
  double sb = sa, cb = ca;
  if (x.hi != x.lo) {
    sb = std::sin(x.hi);
    cb = std::cos(x.hi);
  }
  return {detail::finish_trig(sa, sb, e, 2u, 8u), detail::finish_trig(ca, cb, e, 1u, 4u)};
}

}  // namespace safemotion

#if defined(__clang__)
#pragma float_control(pop)
#endif
