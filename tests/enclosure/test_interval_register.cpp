// IntervalReg (runtime/numeric/interval_register.hpp), the register form of the generated interval
// kernels, against the Interval operations it mirrors, which test_interval_mpfi.cpp checks
// against MPFI: over special and random operands every result must have the same bounds (a zero
// bound may differ in sign), so containment carries over. Under directed rounding the results
// may differ by rounding, so there each must contain the Interval result's exact range: checked
// against MPFI too.
#include <gtest/gtest.h>
#include <mpfi.h>

#include <cfenv>

#include "interval_cases.hpp"
#include "runtime/numeric/interval_register.hpp"

namespace {

using namespace interval_cases;
using safemotion::Interval;
using safemotion::IntervalReg;

struct Mismatches {
  long count = 0;
  std::string first;

  /// Same set: both empty, or bounds equal as reals (+0 == -0).
  void expect(const char* op, Interval reg, Interval ref, const std::string& operands) {
    const bool both_empty = safemotion::is_empty(reg) && safemotion::is_empty(ref);
    if (both_empty || (reg.lo == ref.lo && reg.hi == ref.hi)) return;
    if (count++ == 0)
      first = std::string(op) + "(" + operands + ") = " + hex(reg) + ", Interval gives " + hex(ref);
  }
};

void compare_all(Interval x, Interval y, double c, Mismatches& m) {
  const IntervalReg rx = x, ry = y;
  const std::string xy = hex(x) + ", " + hex(y), xc = hex(x) + ", " + hex(c);
  m.expect("round trip", IntervalReg(x), x, hex(x));
  m.expect("add", rx + ry, x + y, xy);
  m.expect("sub", rx - ry, x - y, xy);
  m.expect("mul", rx * ry, x * y, xy);
  m.expect("div", rx / ry, x / y, xy);
  m.expect("neg", -rx, -x, hex(x));
  m.expect("square", square(rx), square(x), hex(x));
  m.expect("sqrt", sqrt(rx), sqrt(x), hex(x));
  const safemotion::SinCosReg sc = sincos(rx);
  m.expect("sincos.sin", sc.sin, sin(x), hex(x));
  m.expect("sincos.cos", sc.cos, cos(x), hex(x));
  m.expect("sin", sin(rx), sin(x), hex(x));
  m.expect("cos", cos(rx), cos(x), hex(x));
  if (!std::isfinite(c)) return;
  m.expect("add_c", rx + c, x + c, xc);
  m.expect("c_add", c + rx, c + x, xc);
  m.expect("sub_c", rx - c, x - c, xc);
  m.expect("c_sub", c - rx, c - x, xc);
  m.expect("mul_c", rx * c, x * c, xc);
  m.expect("c_mul", c * rx, c * x, xc);
  m.expect("div_c", rx / c, x / c, xc);
  m.expect("c_div", c / rx, c / x, xc);
  if (c > 0.0) m.expect("mul_pos", mul_pos(rx, c), mul_pos(x, c), xc);
  if (c < 0.0) m.expect("mul_neg", mul_neg(rx, c), mul_neg(x, c), xc);
}

TEST(IntervalRegister, SameBoundsAsInterval) {
  Mismatches m;
  std::vector<Interval> specials = special_intervals();
  specials.push_back(Interval::empty());
  const double constants[] = {1.0,      -1.0,   0.0,     -0.0,  kMax,   -kMax, kMinSub,
                              -kMinSub, 1e-200, -1e-200, 1e300, -1e300, 0.105, -0.04};
  for (Interval x : specials)
    for (Interval y : specials)
      for (double c : constants) compare_all(x, y, c, m);
  Gen gen(21);
  const std::vector<double>& hard = hard_trig_points();
  constexpr int kRandom = 200000;
  for (int i = 0; i < kRandom; ++i) {
    const Interval x = gen.interval(), y = gen.interval();
    compare_all(x, y, y.lo, m);
    compare_all(gen.trig_interval(hard), y, y.hi, m);
  }
  EXPECT_EQ(m.count, 0) << m.count << " results differ; seed=0x" << std::hex << test_seed()
                        << std::dec << "\n"
                        << m.first;
}

/// Containment in [lo, hi] of the exact range as MPFI computes it at 256 bits.
bool contains_exact(Interval ours, mpfi_srcptr exact) {
  if (mpfi_is_empty(exact) || mpfi_nan_p(exact)) return true;
  return !safemotion::is_empty(ours) && mpfr_cmp_d(&exact->left, ours.lo) >= 0 &&
         mpfr_cmp_d(&exact->right, ours.hi) <= 0;
}

constexpr int kModeOutputs = 10;

}  // namespace

// As in test_interval_mpfi.cpp: a function of its own, not inlined, whose operands come in and
// results go out through memory, so the arithmetic cannot move across fesetround (clang needs
// FENV_ACCESS for that; gcc does not know the pragma).
#if defined(__clang__)
#pragma STDC FENV_ACCESS ON
#endif

namespace {

[[gnu::noinline]] void evaluate_in_mode(int mode, const Interval* x, const Interval* y,
                                        const double* c, std::size_t n, Interval* out,
                                        double* third) {
  const int saved = std::fegetround();
  std::fesetround(mode);
  volatile double one = 1.0, three = 3.0;
  *third = one / three;
  for (std::size_t i = 0; i < n; ++i) {
    const IntervalReg rx = x[i], ry = y[i];
    Interval* o = out + kModeOutputs * i;
    o[0] = rx + ry;
    o[1] = rx - ry;
    o[2] = rx * ry;
    o[3] = c[i] - rx;
    o[4] = c[i] > 0.0 ? mul_pos(rx, c[i]) : rx;
    o[5] = c[i] < 0.0 ? mul_neg(rx, c[i]) : rx;
    o[6] = rx + c[i];
    o[7] = rx - c[i];
    o[8] = rx * c[i];
    o[9] = -rx;
  }
  std::fesetround(saved);
}

}  // namespace

#if defined(__clang__)
#pragma STDC FENV_ACCESS OFF
#endif

namespace {

// The kernels' packed operations in each directed rounding mode.
TEST(IntervalRegister, ContainmentUnderDirectedRounding) {
  constexpr std::size_t kN = 20000;
  Gen gen(22);
  std::vector<Interval> x(kN), y(kN), out(kModeOutputs * kN);
  std::vector<double> c(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    x[i] = gen.interval();
    y[i] = gen.interval();
    c[i] = gen.scalar();
  }
  mpfi_t mx, my, mr;
  mpfi_init2(mx, kPrecision);
  mpfi_init2(my, kPrecision);
  mpfi_init2(mr, kPrecision);
  long escapes = 0;
  std::string first;
  double third_up = 0, third_down = 0;
  for (const int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
    double third = 0;
    evaluate_in_mode(mode, x.data(), y.data(), c.data(), kN, out.data(), &third);
    ASSERT_EQ(std::fegetround(), FE_TONEAREST);
    if (mode == FE_UPWARD) third_up = third;
    if (mode == FE_DOWNWARD) third_down = third;
    for (std::size_t i = 0; i < kN; ++i) {
      mpfi_interv_d(mx, x[i].lo, x[i].hi);
      mpfi_interv_d(my, y[i].lo, y[i].hi);
      for (int k = 0; k < kModeOutputs; ++k) {
        switch (k) {
          case 0:
            mpfi_add(mr, mx, my);
            break;
          case 1:
            mpfi_sub(mr, mx, my);
            break;
          case 2:
            mpfi_mul(mr, mx, my);
            break;
          case 3:
            mpfi_d_sub(mr, c[i], mx);
            break;
          case 4:
            c[i] > 0.0 ? mpfi_mul_d(mr, mx, c[i]) : mpfi_set(mr, mx);
            break;
          case 5:
            c[i] < 0.0 ? mpfi_mul_d(mr, mx, c[i]) : mpfi_set(mr, mx);
            break;
          case 6:
            mpfi_add_d(mr, mx, c[i]);
            break;
          case 7:
            mpfi_sub_d(mr, mx, c[i]);
            break;
          case 8:
            mpfi_mul_d(mr, mx, c[i]);
            break;
          default:
            mpfi_neg(mr, mx);
            break;
        }
        if (contains_exact(out[kModeOutputs * i + k], mr)) continue;
        if (escapes++ == 0)
          first = "mode " + std::to_string(mode) + ", operation " + std::to_string(k) + " on " +
                  hex(x[i]) + ", " + hex(y[i]) + ", " + hex(c[i]) + ": " +
                  hex(out[kModeOutputs * i + k]);
      }
    }
  }
  mpfi_clear(mx);
  mpfi_clear(my);
  mpfi_clear(mr);
  EXPECT_GT(third_up, third_down) << "the rounding mode did not take effect";
  EXPECT_EQ(escapes, 0) << "seed=0x" << std::hex << test_seed() << std::dec << "\n" << first;
}

}  // namespace
