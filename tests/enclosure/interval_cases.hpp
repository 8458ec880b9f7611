// Operands for the interval tests, weighted towards the edge cases of double arithmetic: the
// generator, the arguments nearest j pi/2 (from MPFR) and the special intervals every pair of
// which is tried. SAFEMOTION_SEED=N changes the seed. Shared by test_interval_mpfi.cpp and
// test_interval_register.cpp (one executable).
#pragma once

#include <mpfr.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "runtime/numeric/interval.hpp"

namespace interval_cases {

using safemotion::Interval;

constexpr mpfr_prec_t kPrecision = 256;  // bits of the MPFR/MPFI oracles
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kMinSub = std::numeric_limits<double>::denorm_min();

inline std::uint64_t test_seed() {
  static const std::uint64_t seed = [] {
    const char* env = std::getenv("SAFEMOTION_SEED");
    return env != nullptr ? std::strtoull(env, nullptr, 0) : std::uint64_t{0x5afe5eed};
  }();
  return seed;
}

inline std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}
inline std::string hex(Interval x) { return "[" + hex(x.lo) + ", " + hex(x.hi) + "]"; }

/// Random operands, weighted towards the edge cases.
class Gen {
 public:
  explicit Gen(std::uint64_t salt) : rng_(test_seed() ^ (salt * 0x9e3779b97f4a7c15ULL)) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  double sign() { return pick(2) == 0 ? 1.0 : -1.0; }
  double pow10(double a, double b) { return std::pow(10.0, uniform(a, b)); }

  double any_finite() {
    for (;;) {
      const double v = safemotion::fp::from_bits(rng_());
      if (std::isfinite(v)) return v;
    }
  }

  /// An index drawn with the given relative weights.
  int weighted(std::initializer_list<int> weights) {
    int total = 0;
    for (int w : weights) total += w;
    int r = pick(total), k = 0;
    for (int w : weights) {
      if (r < w) return k;
      r -= w;
      ++k;
    }
    return k - 1;
  }

  double scalar() {
    switch (weighted({2, 1, 1, 1, 1, 1, 1, 1})) {
      case 0:
        return sign() * pow10(-3, 3);
      case 1:
        return sign() * pow10(290, 308.25);  // products and sums overflow
      case 2:
        return sign() * pow10(-307, -290);  // products underflow
      case 3:
        return sign() * safemotion::fp::from_bits(rng_() & 0x000fffffffffffffULL);  // subnormal
      case 4:
        return sign() * 0.0;
      case 5:  // small integers and powers of two: exact results
        return pick(2) == 0 ? static_cast<double>(pick(17) - 8)
                            : sign() * std::ldexp(1.0, pick(41) - 20);
      case 6:
        return any_finite();
      default:
        return uniform(-4, 4);
    }
  }

  Interval interval() {
    switch (weighted({3, 2, 2, 2, 1, 1, 1})) {
      case 0: {
        const double a = scalar(), b = scalar();
        return a < b ? Interval(a, b) : Interval(b, a);
      }
      case 1:
        return Interval(scalar());
      case 2: {  // centre and a relative width from 1e-16 to 10
        const double c = scalar();
        const double w = (c == 0.0 ? 1.0 : std::fabs(c)) * pow10(-16, 1);
        return {c - w, c + w};
      }
      case 3:  // straddles zero
        return {-std::fabs(scalar()), std::fabs(scalar())};
      case 4:  // a zero bound, either sign of zero
        return pick(2) == 0 ? Interval(sign() * 0.0, std::fabs(scalar()))
                            : Interval(-std::fabs(scalar()), sign() * 0.0);
      case 5: {  // a few doubles wide
        const double a = scalar();
        return {a, safemotion::fp::step_up(a, 1 + static_cast<unsigned>(pick(4)))};
      }
      default: {  // unbounded
        const double a = scalar();
        const Interval unbounded[] = {
            {-kInf, a}, {a, kInf}, {-kInf, 0.0}, {0.0, kInf}, Interval::entire()};
        return unbounded[pick(5)];
      }
    }
  }

  /// A divisor: mostly without 0, sometimes with it.
  Interval divisor() {
    for (int tries = 0; tries < 8; ++tries) {
      const Interval d = interval();
      if (pick(5) == 0 || !safemotion::contains(d, 0.0)) return d;
    }
    return {1.0, 2.0};
  }

  /// A trig argument: centres up to 1e6 (some up to 1e15, some at the doubles nearest k pi/2),
  /// widths from 1e-15 to 100, or thin.
  Interval trig_interval(const std::vector<double>& hard_points) {
    const auto hard = [&] { return hard_points[pick(static_cast<int>(hard_points.size()))]; };
    double c;
    switch (weighted({8, 5, 2, 2, 1, 2})) {
      case 0:
        c = uniform(-10, 10);
        break;
      case 1:
        c = uniform(-1e6, 1e6);
        break;
      case 2:
        c = sign() * pow10(6, 15);
        break;
      case 3: {  // at or a few doubles from the double nearest a multiple of pi/2
        const auto k = static_cast<unsigned>(pick(4));
        c = pick(2) == 0 ? safemotion::fp::step_up(hard(), k)
                         : safemotion::fp::step_down(hard(), k);
        break;
      }
      case 4: {  // a bound at the double nearest a multiple of pi/2, the other one away from it
        const double h = hard(), w = pow10(-15, 0);
        return pick(2) == 0 ? Interval(h, h + w) : Interval(h - w, h);
      }
      default:
        c = scalar();
        break;
    }
    switch (weighted({3, 1, 6})) {
      case 0:
        return Interval(c);
      case 1: {
        const Interval unbounded[] = {{-kInf, c}, {c, kInf}, Interval::entire()};
        return unbounded[pick(3)];
      }
      default: {
        const double w = pow10(-15, 2);
        const double lo = c - 0.5 * w, hi = c + 0.5 * w;
        return lo <= hi ? Interval(lo, hi) : Interval(c);
      }
    }
  }

 private:
  std::mt19937_64 rng_;
};

/// The doubles nearest j pi/2 for small j, for random j up to 2e6 and for random j up to 6e14:
/// the arguments where sin or cos is nearest an extremum or a zero.
inline const std::vector<double>& hard_trig_points() {
  static const std::vector<double> points = [] {
    std::vector<double> out;
    mpfr_t pi, t;
    mpfr_init2(pi, kPrecision);
    mpfr_init2(t, kPrecision);
    mpfr_const_pi(pi, MPFR_RNDN);
    std::mt19937_64 rng(test_seed() ^ 0x7419);
    for (long j = -40; j <= 40; ++j) {
      mpfr_mul_si(t, pi, j, MPFR_RNDN);
      mpfr_div_2ui(t, t, 1, MPFR_RNDN);
      out.push_back(mpfr_get_d(t, MPFR_RNDN));
    }
    std::uniform_int_distribution<long> big(-2000000, 2000000);
    for (int i = 0; i < 4000; ++i) {
      mpfr_mul_si(t, pi, big(rng), MPFR_RNDN);
      mpfr_div_2ui(t, t, 1, MPFR_RNDN);
      out.push_back(mpfr_get_d(t, MPFR_RNDN));
    }
    std::uniform_int_distribution<long> huge(-600000000000000L, 600000000000000L);  // |x| < 1e15
    for (int i = 0; i < 2000; ++i) {
      mpfr_mul_si(t, pi, huge(rng), MPFR_RNDN);
      mpfr_div_2ui(t, t, 1, MPFR_RNDN);
      out.push_back(mpfr_get_d(t, MPFR_RNDN));
    }
    mpfr_clear(pi);
    mpfr_clear(t);
    return out;
  }();
  return points;
}

/// Intervals at the edges of the representation, every pair of which is tried.
inline std::vector<Interval> special_intervals() {
  const double dmin = std::numeric_limits<double>::min();
  // clang-format off
  return {Interval::entire(), {-kInf, 0.0}, {0.0, kInf}, {-kInf, -kMax}, {kMax, kInf},
          {-kInf, -1.0}, {1.0, kInf}, {0.0}, {-0.0}, {-0.0, 0.0}, {1.0}, {-1.0, 1.0},
          {-0.0, 1.0}, {-1.0, 0.0}, {2.0, 3.0}, {-3.0, -2.0}, {kMax}, {-kMax}, {-kMax, kMax},
          {kMinSub}, {-kMinSub}, {-kMinSub, kMinSub}, {0.0, kMinSub}, {dmin, 1.0},
          {1e300, 1e301}, {-1e301, -1e300}, {1e-300, 1e-299}, {-1e-200, 1e-200}, {1e-200},
          {0.1, 0.3}, {-0.7, 0.2}};
  // clang-format on
}

}  // namespace interval_cases
