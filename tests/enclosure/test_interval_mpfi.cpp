// Containment of safemotion::Interval against MPFI at 256 bits: over a million random operations
// (+, -, *, /, square, sqrt, sin, cos, sincos) on huge, tiny, subnormal, zero-straddling, thin,
// unbounded and multi-period operands, every result must contain the exact range; for the
// correctly rounded operations it must also be within 1 step of the tightest double bounds.
// SAFEMOTION_SEED=N reruns with another seed; the seed and the first counterexample (operands in
// %a hex) are printed on failure.
#include <gtest/gtest.h>
#include <mpfi.h>

#include <cfenv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "interval_cases.hpp"
#include "runtime/numeric/interval.hpp"

namespace {

using namespace interval_cases;
using safemotion::Interval;

constexpr int kOpsPerOperation = 112000;     // x 9 operations: just over 10^6
constexpr std::int64_t kTightSteps = 1;      // +, -, *, /, square, sqrt: one step at most
constexpr std::int64_t kTrigTightSteps = 6;  // 4 steps of margin plus libm's error
constexpr double kTrigTightArgument = 1e6;   // tightness of sin/cos asserted up to this |x|

/// An mpfi_t at kPrecision, set from an Interval exactly.
class Mpfi {
 public:
  Mpfi() { mpfi_init2(v_, kPrecision); }
  explicit Mpfi(Interval x) : Mpfi() { set(x); }
  ~Mpfi() { mpfi_clear(v_); }
  Mpfi(const Mpfi&) = delete;
  Mpfi& operator=(const Mpfi&) = delete;
  void set(Interval x) { mpfi_interv_d(v_, x.lo, x.hi); }
  mpfi_ptr get() { return v_; }
  double left_down() const { return mpfr_get_d(&v_->left, MPFR_RNDD); }
  double right_up() const { return mpfr_get_d(&v_->right, MPFR_RNDU); }

 private:
  mpfi_t v_;
};

/// Position of v among the doubles as real numbers (-0 and +0 count once), for counting steps.
std::int64_t key(double v) {
  const auto k = static_cast<std::int64_t>(safemotion::fp::order_key(safemotion::fp::to_bits(v)));
  return k < 0 ? k + 1 : k;
}

/// Tallies one operation's checks and keeps its first counterexample.
class Tally {
 public:
  explicit Tally(std::string op) : op_(std::move(op)) {}
  ~Tally() {
    std::printf("[   info   ] %-8s %8ld checks, worst %ld/%ld steps outside the tightest bounds\n",
                op_.c_str(), static_cast<long>(checks_), static_cast<long>(worst_lo_),
                static_cast<long>(worst_hi_));
    EXPECT_EQ(escapes_, 0) << op_ << ": " << escapes_ << " results do not contain the exact range;"
                           << " seed=0x" << std::hex << test_seed() << std::dec << "\n"
                           << first_escape_;
    EXPECT_EQ(loose_, 0) << op_ << ": " << loose_ << " results looser than allowed; seed=0x"
                         << std::hex << test_seed() << std::dec << "\n"
                         << first_loose_;
  }

  /// ours must contain exact; when tight_steps >= 0 each bound must also be within tight_steps
  /// of the tightest double bound of exact.
  void check(Interval ours, Mpfi& exact, std::int64_t tight_steps,
             const std::function<std::string()>& operands) {
    ++checks_;
    mpfi_srcptr e = exact.get();
    const bool exact_empty = mpfi_is_empty(e) || mpfi_nan_p(e);
    bool ok;
    if (exact_empty) {
      ok = true;
    } else if (safemotion::is_empty(ours)) {
      ok = false;
    } else {
      ok = mpfr_cmp_d(&e->left, ours.lo) >= 0 && mpfr_cmp_d(&e->right, ours.hi) <= 0;
    }
    if (!ok) {
      if (escapes_++ == 0) first_escape_ = describe(ours, exact, operands);
      return;
    }
    if (exact_empty || tight_steps < 0) return;
    const std::int64_t lo_steps = key(exact.left_down()) - key(ours.lo);
    const std::int64_t hi_steps = key(ours.hi) - key(exact.right_up());
    worst_lo_ = std::max(worst_lo_, lo_steps);
    worst_hi_ = std::max(worst_hi_, hi_steps);
    if (lo_steps > tight_steps || hi_steps > tight_steps) {
      if (loose_++ == 0) first_loose_ = describe(ours, exact, operands);
    }
  }

  /// A hard failure that needs no oracle (a documented special value).
  void expect(bool ok, Interval ours, const std::function<std::string()>& operands,
              const char* expected) {
    ++checks_;
    if (!ok && escapes_++ == 0)
      first_escape_ = op_ + " " + operands() + " = " + hex(ours) + ", expected " + expected;
  }

 private:
  std::string describe(Interval ours, const Mpfi& exact, const std::function<std::string()>& ops) {
    return op_ + " " + ops() + " = " + hex(ours) + ", exact within [" + hex(exact.left_down()) +
           ", " + hex(exact.right_up()) + "]";
  }

  std::string op_;
  std::int64_t checks_ = 0, escapes_ = 0, loose_ = 0, worst_lo_ = 0, worst_hi_ = 0;
  std::string first_escape_, first_loose_;
};

using BinaryOp = Interval (*)(Interval, Interval);
using MpfiBinary = int (*)(mpfi_ptr, mpfi_srcptr, mpfi_srcptr);

void run_binary(const char* name, BinaryOp op, MpfiBinary oracle, bool divide, std::uint64_t salt) {
  Tally tally(name);
  Gen gen(salt);
  Mpfi mx, my, mr;
  auto one = [&](Interval x, Interval y) {
    const Interval r = op(x, y);
    auto operands = [&] { return hex(x) + ", " + hex(y); };
    mx.set(x);
    my.set(y);
    oracle(mr.get(), mx.get(), my.get());
    const bool zero_divisor = divide && safemotion::contains(y, 0.0);
    if (zero_divisor) tally.expect(safemotion::is_entire(r), r, operands, "[-inf, inf]");
    tally.check(r, mr, zero_divisor ? -1 : kTightSteps, operands);
  };
  const std::vector<Interval> specials = special_intervals();
  for (Interval x : specials)
    for (Interval y : specials) one(x, y);
  for (int i = 0; i < kOpsPerOperation; ++i) {
    const Interval x = gen.interval();
    one(x, divide ? gen.divisor() : gen.interval());
  }
}

Interval add(Interval a, Interval b) { return a + b; }
Interval sub(Interval a, Interval b) { return a - b; }
Interval mul(Interval a, Interval b) { return a * b; }
Interval div(Interval a, Interval b) { return a / b; }

TEST(IntervalMpfi, Add) { run_binary("add", add, mpfi_add, false, 1); }
TEST(IntervalMpfi, Sub) { run_binary("sub", sub, mpfi_sub, false, 2); }
TEST(IntervalMpfi, Mul) { run_binary("mul", mul, mpfi_mul, false, 3); }
TEST(IntervalMpfi, Div) { run_binary("div", div, mpfi_div, true, 4); }

// Interval (op) double, including the constant-sign specialisations, against the same oracle.
TEST(IntervalMpfi, MixedWithDouble) {
  Tally tally("mixed");
  Gen gen(5);
  Mpfi mx, mc, mr;
  for (int i = 0; i < kOpsPerOperation / 4; ++i) {
    const Interval x = gen.interval();
    double c = gen.scalar();
    if (c == 0.0) c = 0.5;
    auto operands = [&] { return hex(x) + ", " + hex(c); };
    mx.set(x);
    mc.set(Interval(c));
    mpfi_add(mr.get(), mx.get(), mc.get());
    tally.check(x + c, mr, kTightSteps, operands);
    mpfi_sub(mr.get(), mc.get(), mx.get());
    tally.check(c - x, mr, kTightSteps, operands);
    mpfi_mul(mr.get(), mx.get(), mc.get());
    tally.check(x * c, mr, kTightSteps, operands);
    tally.check(c > 0 ? safemotion::mul_pos(x, c) : safemotion::mul_neg(x, c), mr, kTightSteps,
                operands);
    mpfi_div(mr.get(), mx.get(), mc.get());
    tally.check(x / c, mr, kTightSteps, operands);
  }
}

TEST(IntervalMpfi, SquareAndAbs) {
  Tally tally("square"), abs_tally("abs");
  Gen gen(6);
  Mpfi mx, mr;
  auto one = [&](Interval x) {
    auto operands = [&] { return hex(x); };
    mx.set(x);
    mpfi_sqr(mr.get(), mx.get());
    tally.check(safemotion::square(x), mr, kTightSteps, operands);
    mpfi_abs(mr.get(), mx.get());
    abs_tally.check(safemotion::abs(x), mr, 0, operands);  // exact
  };
  for (Interval x : special_intervals()) one(x);
  for (int i = 0; i < kOpsPerOperation; ++i) one(gen.interval());
}

TEST(IntervalMpfi, Sqrt) {
  Tally tally("sqrt");
  Gen gen(7);
  Mpfi mx, mr;
  auto one = [&](Interval x) {
    const Interval r = safemotion::sqrt(x);
    auto operands = [&] { return hex(x); };
    if (x.hi < 0.0) {  // no member in the domain
      tally.expect(safemotion::is_empty(r), r, operands, "empty");
      return;
    }
    mx.set({x.lo > 0.0 ? x.lo : 0.0, x.hi});  // the documented domain restriction
    mpfi_sqrt(mr.get(), mx.get());
    tally.check(r, mr, kTightSteps, operands);
  };
  for (Interval x : special_intervals()) one(x);
  for (int i = 0; i < kOpsPerOperation; ++i) {
    const Interval x = gen.interval();
    one(gen.pick(10) < 7 ? safemotion::abs(x) : x);
  }
}

enum class Trig { kSin, kCos, kSinCos };

void run_trig(Trig which, std::uint64_t salt) {
  const char* name = which == Trig::kSin ? "sin" : which == Trig::kCos ? "cos" : "sincos";
  Tally tally(name);
  Gen gen(salt);
  const std::vector<double>& hard = hard_trig_points();
  Mpfi mx, mr;
  auto one = [&](Interval x) {
    auto operands = [&] { return hex(x); };
    const std::int64_t tight = safemotion::mag(x) <= kTrigTightArgument ? kTrigTightSteps : -1;
    mx.set(x);
    if (which == Trig::kSinCos) {
      const safemotion::SinCos sc = safemotion::sincos(x);
      mpfi_sin(mr.get(), mx.get());
      tally.check(sc.sin, mr, tight, operands);
      mpfi_cos(mr.get(), mx.get());
      tally.check(sc.cos, mr, tight, operands);
      tally.expect(sc.sin == safemotion::sin(x) && sc.cos == safemotion::cos(x), sc.sin, operands,
                   "sincos to equal sin and cos");
      return;
    }
    if (which == Trig::kSin) {
      mpfi_sin(mr.get(), mx.get());
      tally.check(safemotion::sin(x), mr, tight, operands);
    } else {
      mpfi_cos(mr.get(), mx.get());
      tally.check(safemotion::cos(x), mr, tight, operands);
    }
  };
  for (Interval x : special_intervals()) one(x);
  for (int i = 0; i < kOpsPerOperation; ++i) one(gen.trig_interval(hard));
}

TEST(IntervalMpfi, Sin) { run_trig(Trig::kSin, 8); }
TEST(IntervalMpfi, Cos) { run_trig(Trig::kCos, 9); }
TEST(IntervalMpfi, SinCos) { run_trig(Trig::kSinCos, 10); }

// ---- documented edge cases -------------------------------------------------------------------

TEST(IntervalEdge, NextUpDownMatchNextafterAwayFromZero) {
  using safemotion::fp::next_down;
  using safemotion::fp::next_up;
  Gen gen(11);
  auto same = [](double a, double b) {
    return safemotion::fp::to_bits(a) == safemotion::fp::to_bits(b);
  };
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 4 == 0 ? gen.scalar() : gen.any_finite();
    if (x == 0.0) continue;
    ASSERT_TRUE(same(next_up(x), std::nextafter(x, kInf))) << hex(x);
    ASSERT_TRUE(same(next_down(x), std::nextafter(x, -kInf))) << hex(x);
    const unsigned n = 1 + static_cast<unsigned>(i % 5);
    double up = x, down = x;
    for (unsigned k = 0; k < n; ++k) {
      up = next_up(up);
      down = next_down(down);
    }
    ASSERT_TRUE(same(safemotion::fp::step_up(x, n), up)) << hex(x);
    ASSERT_TRUE(same(safemotion::fp::step_down(x, n), down)) << hex(x);
  }
  // Zeros step through -0 < +0 (see interval.hpp); infinities and NaN.
  EXPECT_TRUE(same(next_up(0.0), kMinSub));
  EXPECT_TRUE(same(next_up(-0.0), 0.0));
  EXPECT_TRUE(same(next_down(0.0), -0.0));
  EXPECT_TRUE(same(next_down(-0.0), -kMinSub));
  EXPECT_TRUE(same(next_up(-kMinSub), -0.0));
  EXPECT_TRUE(same(next_up(kMax), kInf));
  EXPECT_TRUE(same(next_up(kInf), kInf));
  EXPECT_TRUE(same(next_up(-kInf), -kMax));
  EXPECT_TRUE(same(next_down(-kInf), -kInf));
  EXPECT_TRUE(same(next_down(kInf), kMax));
  EXPECT_TRUE(same(safemotion::fp::step_up(kMax, 4), kInf));
  EXPECT_TRUE(same(safemotion::fp::step_down(-kMax, 4), -kInf));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(next_up(nan)) && std::isnan(next_down(nan)));
  EXPECT_TRUE(std::isnan(safemotion::fp::step_up(nan, 3)));
  EXPECT_TRUE(std::isnan(safemotion::fp::step_down(-nan, 3)));
}

TEST(IntervalEdge, EmptyPropagatesAndNeverCertifies) {
  const Interval e = Interval::empty();
  const Interval x(1.0, 2.0);
  EXPECT_TRUE(safemotion::is_empty(e));
  EXPECT_TRUE(safemotion::is_empty(Interval(std::numeric_limits<double>::quiet_NaN())));
  using safemotion::sincos;
  // clang-format off
  const Interval results[] = {
      e + x, x + e, e - x, x - e, e * x, x * e, e / x, x / e, e + 1.0, e * 2.0, e * 0.0, e / 2.0,
      e / 0.0, -e, safemotion::square(e), safemotion::sqrt(e), safemotion::sin(e),
      safemotion::cos(e), sincos(e).sin, sincos(e).cos, safemotion::abs(e), safemotion::min(e, x),
      safemotion::max(x, e), safemotion::intersect(e, x),
      safemotion::intersect(x, Interval(3.0, 4.0)), safemotion::sqrt(Interval(-2.0, -1.0))};
  // clang-format on
  for (const Interval r : results) {
    EXPECT_TRUE(safemotion::is_empty(r)) << hex(r);
    EXPECT_TRUE(std::isnan(r.lo) && std::isnan(r.hi)) << hex(r);
  }
  EXPECT_EQ(safemotion::hull(e, x), x);
  EXPECT_EQ(safemotion::hull(x, e), x);
  EXPECT_FALSE(safemotion::contains(e, 0.0));
  EXPECT_TRUE(safemotion::contains(x, e));
  EXPECT_FALSE(safemotion::certainly_le(e, 0.0));
  EXPECT_FALSE(safemotion::certainly_ge(e, 0.0));
  EXPECT_FALSE(safemotion::certainly_lt(e, 0.0));
  EXPECT_FALSE(safemotion::certainly_gt(e, 0.0));
  EXPECT_FALSE(safemotion::possibly_le(e, 0.0));
  EXPECT_TRUE(std::isnan(safemotion::width(e)));
  EXPECT_TRUE(std::isnan(safemotion::mid(e)));
}

TEST(IntervalEdge, ZeroTimesUnboundedAndDivisionByZero) {
  const Interval all = Interval::entire();
  EXPECT_EQ(Interval(0.0) * all, Interval(0.0));
  EXPECT_EQ(all * Interval(-0.0), Interval(0.0));
  EXPECT_EQ(Interval(0.0) * Interval(1.0, 2.0), Interval(0.0));
  EXPECT_EQ(all * 0.0, Interval(0.0));
  EXPECT_EQ(all * all, all);
  const Interval half = Interval(0.0, 1.0) * Interval(1.0, kInf);
  EXPECT_EQ(half.lo, 0.0);
  EXPECT_EQ(half.hi, kInf);
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-1.0, 1.0), all);
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(0.0, 1.0), all);
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(0.0), all);
  EXPECT_EQ(Interval(1.0, 2.0) / 0.0, all);
  EXPECT_EQ(1.0 / Interval(-0.0, 0.0), all);
  const Interval q = Interval(1.0, kInf) / Interval(1.0, kInf);
  EXPECT_EQ(q.lo, 0.0);
  EXPECT_EQ(q.hi, kInf);
}

TEST(IntervalEdge, UnderflowOverflowAndSignedZero) {
  const Interval p = Interval(1e-200) * Interval(1e-200);
  EXPECT_EQ(p.lo, 0.0);
  EXPECT_EQ(p.hi, kMinSub);
  const Interval n = Interval(-1e-200) * Interval(1e-200);
  EXPECT_EQ(n.lo, -kMinSub);
  EXPECT_EQ(n.hi, 0.0);
  // The -0 of a negative underflow must win the tie with +0 for the lower bound.
  const Interval t = Interval(-1e-200, 1e-200) * Interval(1e-200);
  EXPECT_LT(t.lo, 0.0);
  EXPECT_GT(t.hi, 0.0);
  const Interval big = Interval(kMax) + Interval(kMax);
  EXPECT_EQ(big.lo, kMax);
  EXPECT_EQ(big.hi, kInf);
  const Interval s = safemotion::square(Interval(-1.0, 2.0));
  EXPECT_EQ(s.lo, 0.0);
  EXPECT_GE(s.hi, 4.0);
  const Interval r = safemotion::sqrt(Interval(-1.0, 4.0));
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_GE(r.hi, 2.0);
  const Interval d = Interval(2.0, 3.0) - Interval(2.0, 3.0);  // exact: only one step outward
  EXPECT_EQ(d, Interval(safemotion::fp::next_down(-1.0), safemotion::fp::next_up(1.0)));
}

// The SSE2 operations (runtime/numeric/interval.hpp, "Two code paths" in docs/INTERVALS.md) against
// the scalar reference: the same bounds, except that a zero bound may differ in sign and that a
// product bound may be an exact 0 where the reference stepped it to ±2^-1074 (zero factor).
// Under SAFEMOTION_INTERVAL_SCALAR both sides are the scalar code and this is trivially true.
TEST(IntervalEdge, FastPathsMatchScalarReference) {
  namespace d = safemotion::detail;
  auto same_bound = [](double x, double y) {
    return (x == 0.0 && y == 0.0) || safemotion::fp::to_bits(x) == safemotion::fp::to_bits(y);
  };
  long mismatches = 0;
  std::string first;
  auto expect = [&](const char* what, Interval r, Interval ref, const std::string& operands) {
    const bool product = what[0] == 'm';
    auto bound_ok = [&](double x, double y) {
      return same_bound(x, y) || (product && x == 0.0 && std::fabs(y) == kMinSub);
    };
    const bool ok = safemotion::is_empty(r)
                        ? safemotion::is_empty(ref)
                        : bound_ok(r.lo, ref.lo) && bound_ok(r.hi, ref.hi) &&
                              !safemotion::is_empty(ref) && safemotion::contains(ref, r);
    if (!ok && mismatches++ == 0)
      first = std::string(what) + "(" + operands + ") = " + hex(r) + ", reference " + hex(ref);
  };
  auto binary = [&](Interval x, Interval y) {
    const std::string ops = hex(x) + ", " + hex(y);
    expect("add", x + y, d::add_scalar(x, y), ops);
    expect("sub", x - y, d::sub_scalar(x, y), ops);
    expect("mul", x * y, d::mul_scalar(x, y), ops);
  };
  auto mixed = [&](Interval x, double c) {
    if (!std::isfinite(c)) return;
    const std::string ops = hex(x) + ", " + hex(c);
    expect("add_c", x + c, d::add_scalar(x, c), ops);
    expect("sub_c", x - c, d::sub_scalar(x, c), ops);
    expect("c_sub", c - x, d::sub_scalar(c, x), ops);
    if (c > 0.0) expect("mul_pos", safemotion::mul_pos(x, c), d::mul_pos_scalar(x, c), ops);
    if (c < 0.0) expect("mul_neg", safemotion::mul_neg(x, c), d::mul_neg_scalar(x, c), ops);
  };
  std::vector<Interval> specials = special_intervals();
  specials.push_back(Interval::empty());
  const double constants[] = {1.0,      -1.0,   0.0,     -0.0,  kMax,   -kMax, kMinSub,
                              -kMinSub, 1e-200, -1e-200, 1e300, -1e300, 0.105, -0.04};
  for (Interval x : specials) {
    for (Interval y : specials) binary(x, y);
    for (double c : constants) mixed(x, c);
  }
  Gen gen(11);
  for (int i = 0; i < 200000; ++i) {
    const Interval x = gen.interval(), y = gen.interval();
    binary(x, y);
    mixed(x, y.lo);
    mixed(x, y.hi);
  }
  EXPECT_EQ(mismatches, 0) << first;

  // Edge cases of the SSE2 multiplication: overflow in either bound, underflow of both signs in
  // one lane (the -0 must win the tie), and a negated upper candidate that underflows.
  const Interval huge = Interval(1e300, 2e300) * Interval(1e300, 3e300);
  EXPECT_EQ(huge.lo, kMax);
  EXPECT_EQ(huge.hi, kInf);
  const Interval neg_huge = Interval(-2e300, -1e300) * Interval(1e300, 3e300);
  EXPECT_EQ(neg_huge.lo, -kInf);
  EXPECT_EQ(neg_huge.hi, -kMax);
  const Interval tie = Interval(-1e-200, 1e-200) * Interval(-1e-200, 1e-200);
  EXPECT_EQ(tie.lo, -kMinSub);
  EXPECT_EQ(tie.hi, kMinSub);
  const Interval tie2 = Interval(1e-200, 2e-200) * Interval(-1e-200, 1e-200);
  EXPECT_EQ(tie2.lo, -kMinSub);
  EXPECT_EQ(tie2.hi, kMinSub);
  const Interval below = Interval(-2e-200, -1e-200) * Interval(1e-200, 2e-200);
  EXPECT_EQ(below.lo, -kMinSub);
  EXPECT_EQ(below.hi, 0.0);
  EXPECT_TRUE(safemotion::is_empty(Interval::empty() * Interval(1.0, 2.0)));
  EXPECT_TRUE(safemotion::is_empty(Interval(1.0, 2.0) * Interval::empty()));
  EXPECT_TRUE(safemotion::is_empty(safemotion::mul_pos(Interval::empty(), 2.0)));
  EXPECT_TRUE(safemotion::is_empty(Interval::empty() + Interval(1.0)));
  EXPECT_TRUE(safemotion::is_empty(Interval::empty() - 1.0));
  EXPECT_EQ(safemotion::mul_neg(Interval(1.0, kInf), -2.0),
            Interval(-kInf, safemotion::fp::next_up(-2.0)));
  EXPECT_EQ(Interval(-kInf, 1.0) - Interval(kMax, kMax),
            Interval(-kInf, safemotion::fp::next_up(-kMax)));
  const Interval zero = Interval(0.0) * Interval(2.0, 3.0);  // exact
  EXPECT_EQ(zero.lo, 0.0);
  EXPECT_EQ(zero.hi, 0.0);
  EXPECT_EQ(Interval(0.0) * Interval::entire(), Interval(0.0));
  EXPECT_EQ(Interval(0.0, 1.0) * Interval(1.0, kInf), Interval(0.0, kInf));
  EXPECT_EQ(Interval(-kInf, -1.0) * Interval(-kInf, -1.0),
            Interval(safemotion::fp::next_down(1.0), kInf));
  EXPECT_EQ(Interval::entire() * Interval(1.0, 2.0), Interval::entire());
  EXPECT_TRUE(safemotion::is_empty(Interval(0.0) * Interval::empty()));
  EXPECT_TRUE(safemotion::is_empty(Interval::empty() * Interval(0.0)));
#if SAFEMOTION_INTERVAL_SSE2
  // A zero factor makes an exact zero bound (the scalar code steps it to ±2^-1074).
  EXPECT_EQ((Interval(-1.0, 0.0) * Interval(1.0, 2.0)).hi, 0.0);
  EXPECT_EQ(safemotion::mul_pos(Interval(-1.0, 0.0), 3.0).hi, 0.0);
  EXPECT_EQ(safemotion::mul_neg(Interval(0.0, 1.0), -3.0).hi, 0.0);
#endif
}

TEST(IntervalEdge, TrigExtremaAndLargeArguments) {
  const Interval unit(-1.0, 1.0);
  EXPECT_EQ(safemotion::sin(Interval(0.0, 6.3)), unit);
  EXPECT_EQ(safemotion::cos(Interval(-kInf, 0.0)), unit);
  EXPECT_EQ(safemotion::sin(Interval(1e300)), unit);
  EXPECT_EQ(safemotion::sin(Interval::entire()), unit);
  EXPECT_EQ(safemotion::sin(Interval(0x1.921fb54442d18p+0)).hi, 1.0);   // RN(pi/2)
  EXPECT_EQ(safemotion::cos(Interval(0x1.921fb54442d18p+1)).lo, -1.0);  // RN(pi)
  EXPECT_EQ(safemotion::cos(Interval(-0.0)).hi, 1.0);
  const Interval s = safemotion::sin(Interval(0.1, 0.2));
  EXPECT_LT(s.lo, std::sin(0.1));
  EXPECT_GT(s.hi, std::sin(0.2));
  EXPECT_LT(s.hi, 0.2);
  const Interval c = safemotion::cos(Interval(3.0, 3.5));  // contains pi: minimum -1
  EXPECT_EQ(c.lo, -1.0);
  EXPECT_LT(c.hi, -0.93);
}

// The located extrema must include every j pi/2 (j mod 4) in the interval: checked exactly with
// MPFR on intervals with a bound at or next to the doubles nearest multiples of pi/2.
TEST(IntervalEdge, TrigExtremaNeverMissed) {
  mpfr_t pi2, t;
  mpfr_init2(pi2, kPrecision);
  mpfr_init2(t, kPrecision);
  mpfr_const_pi(pi2, MPFR_RNDN);
  mpfr_div_2ui(pi2, pi2, 1, MPFR_RNDN);
  auto exact_flags = [&](double lo, double hi) {
    mpfr_set_d(t, lo, MPFR_RNDN);
    mpfr_div(t, t, pi2, MPFR_RNDN);
    mpfr_ceil(t, t);
    const long ja = mpfr_get_si(t, MPFR_RNDN);
    mpfr_set_d(t, hi, MPFR_RNDN);
    mpfr_div(t, t, pi2, MPFR_RNDN);
    mpfr_floor(t, t);
    const long jb = mpfr_get_si(t, MPFR_RNDN);
    unsigned flags = 0;
    for (long j = ja; j <= jb && j < ja + 4; ++j)
      flags |= 1u << (static_cast<unsigned long>(j) & 3u);
    return flags;
  };
  std::int64_t checked = 0, missed = 0;
  std::string first;
  for (const double h : hard_trig_points()) {
    for (unsigned k = 0; k <= 4; ++k) {
      const double below = safemotion::fp::step_down(h, k), above = safemotion::fp::step_up(h, k);
      for (const Interval x :
           {Interval(below), Interval(above), Interval(below, h), Interval(h, above),
            Interval(above, above + 1e-3), Interval(below - 1e-3, below)}) {
        const unsigned ours = safemotion::detail::trig_extrema(x.lo, x.hi);
        const unsigned exact = exact_flags(x.lo, x.hi);
        ++checked;
        if ((ours & exact) != exact && missed++ == 0)
          first = hex(x) + ": located " + std::to_string(ours) + ", exact " + std::to_string(exact);
      }
    }
  }
  mpfr_clear(pi2);
  mpfr_clear(t);
  EXPECT_EQ(missed, 0) << checked << " checked; seed=0x" << std::hex << test_seed() << std::dec
                       << "; first: " << first;
}

TEST(IntervalEdge, MidWidthAndPredicates) {
  EXPECT_EQ(safemotion::mid(Interval::entire()), 0.0);
  EXPECT_EQ(safemotion::mid(Interval(-kInf, 3.0)), -kMax);
  EXPECT_EQ(safemotion::mid(Interval(3.0, kInf)), kMax);
  EXPECT_EQ(safemotion::mid(Interval(-kMax, kMax)), 0.0);
  EXPECT_EQ(safemotion::mid(Interval(kMax)), kMax);
  EXPECT_EQ(safemotion::mid(Interval(kMinSub, 2 * kMinSub)), kMinSub);
  EXPECT_EQ(safemotion::mid(Interval(1.0, 3.0)), 2.0);
  EXPECT_EQ(safemotion::width(Interval(5.0)), 0.0);
  EXPECT_GE(safemotion::width(Interval(0.1, 0.3)), 0.3 - 0.1);
  EXPECT_EQ(safemotion::width(Interval(-kMax, kMax)), kInf);
  EXPECT_TRUE(safemotion::certainly_le(Interval(1.0, 2.0), 2.0));
  EXPECT_FALSE(safemotion::certainly_lt(Interval(1.0, 2.0), 2.0));
  EXPECT_TRUE(safemotion::possibly_lt(Interval(1.0, 2.0), 1.5));
  EXPECT_EQ(safemotion::abs(Interval(-3.0, 2.0)), Interval(0.0, 3.0));
  EXPECT_EQ(safemotion::hull(Interval(1.0), Interval(-2.0)), Interval(-2.0, 1.0));
  EXPECT_EQ(safemotion::intersect(Interval(0.0, 2.0), Interval(1.0, 3.0)), Interval(1.0, 2.0));
  EXPECT_EQ(safemotion::min(Interval(0.0, 2.0), Interval(1.0, 3.0)), Interval(0.0, 2.0));
  EXPECT_EQ(safemotion::max(Interval(0.0, 2.0), Interval(1.0, 3.0)), Interval(1.0, 3.0));
  EXPECT_TRUE(safemotion::is_bounded(Interval(1.0, 2.0)));
  EXPECT_FALSE(safemotion::is_bounded(Interval(1.0, kInf)));
}

}  // namespace

// ---- independence from the rounding mode -----------------------------------------------------
// The operations run under FE_UPWARD and FE_DOWNWARD in a function of their own; operands come in
// and results go out through memory, so the arithmetic cannot move across fesetround. Clang needs
// FENV_ACCESS to respect the mode; gcc does not know the pragma (hence the guard), and there the
// memory traffic alone keeps the arithmetic between the two calls.
#if defined(__clang__)
#pragma STDC FENV_ACCESS ON
#endif

namespace {

constexpr int kModeOutputs = 12;

[[gnu::noinline]] void evaluate_in_mode(int mode, const Interval* x, const Interval* y,
                                        const Interval* angle, std::size_t n, Interval* out,
                                        double* third) {
  const int saved = std::fegetround();
  std::fesetround(mode);
  volatile double one = 1.0, three = 3.0;
  *third = one / three;
  for (std::size_t i = 0; i < n; ++i) {
    Interval* o = out + kModeOutputs * i;
    o[0] = x[i] + y[i];
    o[1] = x[i] - y[i];
    o[2] = x[i] * y[i];
    o[3] = x[i] / y[i];
    o[4] = safemotion::square(x[i]);
    o[5] = safemotion::sqrt(safemotion::abs(x[i]));
    o[6] = safemotion::sin(angle[i]);
    o[7] = safemotion::cos(angle[i]);
    const safemotion::SinCos sc = safemotion::sincos(angle[i]);
    o[8] = sc.sin;
    o[9] = sc.cos;
    o[10] = x[i] * y[i].lo;
    o[11] = x[i] / y[i].hi;
  }
  std::fesetround(saved);
}

}  // namespace

#if defined(__clang__)
#pragma STDC FENV_ACCESS OFF
#endif

namespace {

TEST(IntervalRoundingMode, ContainmentUnderDirectedRounding) {
  constexpr std::size_t kN = 4000;
  Gen gen(12);
  const std::vector<double>& hard = hard_trig_points();
  std::vector<Interval> x(kN), y(kN), angle(kN), out(kModeOutputs * kN);
  for (std::size_t i = 0; i < kN; ++i) {
    x[i] = gen.interval();
    y[i] = gen.divisor();
    if (!std::isfinite(y[i].lo) || !std::isfinite(y[i].hi)) y[i] = {0.5, 3.0};
    angle[i] = gen.trig_interval(hard);
  }
  double third_up = 0, third_down = 0;
  for (const int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
    const char* name = mode == FE_UPWARD ? "upward" : mode == FE_DOWNWARD ? "downward" : "to-zero";
    double third = 0;
    evaluate_in_mode(mode, x.data(), y.data(), angle.data(), kN, out.data(), &third);
    ASSERT_EQ(std::fegetround(), FE_TONEAREST);
    if (mode == FE_UPWARD) third_up = third;
    if (mode == FE_DOWNWARD) third_down = third;
    Tally tally(std::string("mode-") + name);
    Mpfi mx, my, ma, mr;
    for (std::size_t i = 0; i < kN; ++i) {
      const Interval* o = out.data() + kModeOutputs * i;
      auto operands = [&] { return hex(x[i]) + ", " + hex(y[i]) + ", angle " + hex(angle[i]); };
      mx.set(x[i]);
      my.set(y[i]);
      ma.set(angle[i]);
      const MpfiBinary binary[] = {mpfi_add, mpfi_sub, mpfi_mul, mpfi_div};
      for (int k = 0; k < 4; ++k) {
        binary[k](mr.get(), mx.get(), my.get());
        tally.check(o[k], mr, -1, operands);
      }
      mpfi_sqr(mr.get(), mx.get());
      tally.check(o[4], mr, -1, operands);
      mpfi_abs(mr.get(), mx.get());
      mpfi_sqrt(mr.get(), mr.get());
      tally.check(o[5], mr, -1, operands);
      mpfi_sin(mr.get(), ma.get());
      tally.check(o[6], mr, -1, operands);
      tally.check(o[8], mr, -1, operands);
      mpfi_cos(mr.get(), ma.get());
      tally.check(o[7], mr, -1, operands);
      tally.check(o[9], mr, -1, operands);
      Mpfi mc(Interval(y[i].lo));
      mpfi_mul(mr.get(), mx.get(), mc.get());
      tally.check(o[10], mr, -1, operands);
      mc.set(Interval(y[i].hi));
      mpfi_div(mr.get(), mx.get(), mc.get());
      tally.check(o[11], mr, -1, operands);
    }
  }
  EXPECT_NE(third_up, third_down) << "fesetround had no effect: the test tested nothing";
}

}  // namespace
