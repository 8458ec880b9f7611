// The interval type of the generated interval kernels: an Interval kept in one SSE2 register as
// (lo, -hi) from one operation to the next. In that form both lanes of a sum or product round
// *down*, so one integer step rounds both bounds, and a chain of operations needs none of the
// sign flips and packing that each Interval operation does on entry and exit (4 % of the
// sagittal kernel's instructions, but about 20 % of its time: they sit on the dependency chain).
// Every operation gives the bounds of the Interval operation it mirrors, up to the sign of a zero
// bound (tests/enclosure/test_interval_register.cpp); operations without a packed form (division,
// square, sqrt, sin, cos) convert and call it. Without SSE2 (or with SAFEMOTION_INTERVAL_SCALAR)
// IntervalReg is Interval itself.
#pragma once

#include "runtime/numeric/interval.hpp"

// Precise IEEE semantics under clang's unrevealed fast-math parts, as in interval.hpp.
#if defined(__clang__)
#pragma float_control(precise, on, push)
#pragma clang fp contract(off)
#endif

namespace safemotion {

#if SAFEMOTION_INTERVAL_SSE2

class IntervalReg {
 public:
  IntervalReg() : v_(_mm_setzero_pd()) {}
  // Implicit both ways, like Interval(double): the kernels read and write Interval arrays.
  IntervalReg(Interval x) : v_(_mm_set_pd(-x.hi, x.lo)) {}  // NOLINT(google-explicit-constructor)
  operator Interval() const {                               // NOLINT(google-explicit-constructor)
    return {_mm_cvtsd_f64(v_), -_mm_cvtsd_f64(_mm_unpackhi_pd(v_, v_))};
  }

  /// (lo, -hi).
  static IntervalReg from_lanes(__m128d v) { return IntervalReg(v, 0); }
  __m128d lanes() const { return v_; }

 private:
  IntervalReg(__m128d v, int) : v_(v) {}
  __m128d v_;
};

namespace detail::reg {

using sse::swap;
SAFEMOTION_IV_INLINE __m128d negate(__m128d v) { return _mm_xor_pd(v, _mm_set1_pd(-0.0)); }
/// (c, -c): a thin interval at a double, exact.
SAFEMOTION_IV_INLINE __m128d thin(double c) { return _mm_set_pd(-c, c); }
SAFEMOTION_IV_INLINE IntervalReg sum(__m128d s) {
  return IntervalReg::from_lanes(sse::sum_down(s));
}

}  // namespace detail::reg

SAFEMOTION_IV_INLINE IntervalReg operator+(IntervalReg a, IntervalReg b) {
  return detail::reg::sum(_mm_add_pd(a.lanes(), b.lanes()));
}
SAFEMOTION_IV_INLINE IntervalReg operator+(IntervalReg a, double c) {
  return detail::reg::sum(_mm_add_pd(a.lanes(), detail::reg::thin(c)));
}
SAFEMOTION_IV_INLINE IntervalReg operator+(double c, IntervalReg a) { return a + c; }
/// [a.lo - b.hi, a.hi - b.lo] is (a.lo + (-b.hi), (-a.hi) + b.lo): a plus b's lanes swapped.
SAFEMOTION_IV_INLINE IntervalReg operator-(IntervalReg a, IntervalReg b) {
  return detail::reg::sum(_mm_add_pd(a.lanes(), detail::reg::swap(b.lanes())));
}
SAFEMOTION_IV_INLINE IntervalReg operator-(IntervalReg a, double c) {
  return detail::reg::sum(_mm_add_pd(a.lanes(), detail::reg::thin(-c)));
}
SAFEMOTION_IV_INLINE IntervalReg operator-(double c, IntervalReg a) {
  return detail::reg::sum(_mm_add_pd(detail::reg::thin(c), detail::reg::swap(a.lanes())));
}
/// [-hi, -lo] is (-hi, lo): the lanes swapped (exact).
SAFEMOTION_IV_INLINE IntervalReg operator-(IntervalReg a) {
  return IntervalReg::from_lanes(detail::reg::swap(a.lanes()));
}

/// x * c for a constant known to be positive: c must be finite and > 0. No branch.
SAFEMOTION_IV_INLINE IntervalReg mul_pos(IntervalReg x, double c) {
  return IntervalReg::from_lanes(detail::sse::scaled_lanes(x.lanes(), c));
}
/// x * c for a constant known to be negative: [hi c, lo c] is (-hi, lo) times -c > 0.
SAFEMOTION_IV_INLINE IntervalReg mul_neg(IntervalReg x, double c) {
  return IntervalReg::from_lanes(detail::sse::scaled_lanes(detail::reg::swap(x.lanes()), -c));
}

/// a * b, branch-free: sse::mul_lanes with the operands already in register form.
SAFEMOTION_IV_INLINE IntervalReg operator*(IntervalReg a, IntervalReg b) {
  using namespace detail::reg;
  const __m128d av = a.lanes(), bv = b.lanes();
  const __m128d for_neg = negate(swap(bv));  // (b.hi, -b.lo); bv itself is (b.lo, -b.hi)
  return IntervalReg::from_lanes(detail::sse::mul_lanes(_mm_unpacklo_pd(av, av),
                                                        negate(_mm_unpackhi_pd(av, av)), bv,
                                                        for_neg, _mm_cmpunord_pd(av, bv)));
}

inline IntervalReg operator*(IntervalReg x, double c) {
  if (c > 0.0) return mul_pos(x, c);
  if (c < 0.0) return mul_neg(x, c);
  return Interval(x) * c;
}
inline IntervalReg operator*(double c, IntervalReg x) { return x * c; }

inline IntervalReg operator/(IntervalReg a, IntervalReg b) { return Interval(a) / Interval(b); }
inline IntervalReg operator/(IntervalReg a, double c) { return Interval(a) / c; }
inline IntervalReg operator/(double c, IntervalReg a) { return c / Interval(a); }
inline IntervalReg square(IntervalReg x) { return square(Interval(x)); }
inline IntervalReg sqrt(IntervalReg x) { return sqrt(Interval(x)); }
inline IntervalReg sin(IntervalReg x) { return sin(Interval(x)); }
inline IntervalReg cos(IntervalReg x) { return cos(Interval(x)); }

struct SinCosReg {
  IntervalReg sin;
  IntervalReg cos;
};
inline SinCosReg sincos(IntervalReg x) {
  const SinCos sc = sincos(Interval(x));
  return {sc.sin, sc.cos};
}

#else

using IntervalReg = Interval;
using SinCosReg = SinCos;

#endif

}  // namespace safemotion

#if defined(__clang__)
#pragma float_control(pop)
#endif
