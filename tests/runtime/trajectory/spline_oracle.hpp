// Test helpers for the trajectory layer: seeds, random splines, and an independent oracle that
// evaluates a clamped uniform B-spline and its derivatives with the de Boor algorithm in MPFR at
// 256 bits (knots j/N computed in MPFR, derivative splines by differencing the control points).
// It shares no code with runtime/trajectory/bspline.cpp, and its error (about 1e-75) is far below
// the outward rounding of any double bound, so a sample can be compared with a bound exactly.
#pragma once

#include <gtest/gtest.h>
#include <mpfr.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "runtime/numeric/interval.hpp"

namespace safemotion::test {

/// SAFEMOTION_SEED overrides every test's fallback seed.
inline unsigned seed_for(unsigned fallback) {
  const char* env = std::getenv("SAFEMOTION_SEED");
  return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : fallback;
}

/// A 256-bit MPFR number with the few operations the oracle needs.
class Mp {
 public:
  Mp() { mpfr_init2(v_, 256); }
  Mp(double x) : Mp() { mpfr_set_d(v_, x, MPFR_RNDN); }  // NOLINT: exact
  Mp(const Mp& o) : Mp() { mpfr_set(v_, o.v_, MPFR_RNDN); }
  Mp& operator=(const Mp& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~Mp() { mpfr_clear(v_); }

  static Mp ratio(long a, long b) {
    Mp r(static_cast<double>(a));
    mpfr_div_si(r.v_, r.v_, b, MPFR_RNDN);
    return r;
  }
  friend Mp operator+(const Mp& a, const Mp& b) { return op(mpfr_add, a, b); }
  friend Mp operator-(const Mp& a, const Mp& b) { return op(mpfr_sub, a, b); }
  friend Mp operator*(const Mp& a, const Mp& b) { return op(mpfr_mul, a, b); }
  friend Mp operator/(const Mp& a, const Mp& b) { return op(mpfr_div, a, b); }
  friend bool operator<(const Mp& a, const Mp& b) { return mpfr_less_p(a.v_, b.v_) != 0; }
  friend bool operator<=(const Mp& a, const Mp& b) { return mpfr_lessequal_p(a.v_, b.v_) != 0; }

  static void add(Mp& r, const Mp& a, const Mp& b) { mpfr_add(r.v_, a.v_, b.v_, MPFR_RNDN); }
  static void sub(Mp& r, const Mp& a, const Mp& b) { mpfr_sub(r.v_, a.v_, b.v_, MPFR_RNDN); }
  static void mul(Mp& r, const Mp& a, const Mp& b) { mpfr_mul(r.v_, a.v_, b.v_, MPFR_RNDN); }
  static void div(Mp& r, const Mp& a, const Mp& b) { mpfr_div(r.v_, a.v_, b.v_, MPFR_RNDN); }

  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }
  /// Exact membership: lo <= value <= hi.
  bool inside(Interval x) const { return mpfr_cmp_d(v_, x.lo) >= 0 && mpfr_cmp_d(v_, x.hi) <= 0; }

 private:
  template <class F>
  static Mp op(F f, const Mp& a, const Mp& b) {
    Mp r;
    f(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  mpfr_t v_;
};

/// d^deriv/ds^deriv of the clamped uniform B-spline of degree p with control points ctrl, ready
/// to evaluate at many s (the derivative spline is formed once; evaluation allocates nothing).
class SplineOracle {
 public:
  SplineOracle(int p, const std::vector<double>& ctrl, int deriv) : q_(p) {
    const int n = static_cast<int>(ctrl.size());
    const int spans = n - p;
    for (int i = 0; i < p; ++i) t_.push_back(Mp(0.0));
    for (int j = 0; j <= spans; ++j) t_.push_back(Mp::ratio(j, spans));
    for (int i = 0; i < p; ++i) t_.push_back(Mp(1.0));
    c_.assign(ctrl.begin(), ctrl.end());
    for (int d = 0; d < deriv; ++d) {
      if (q_ == 0) {
        zero_ = true;
        break;
      }
      // C' has degree q-1, control points q (c[j+1] - c[j]) / (t[j+q+1] - t[j+1]), knots
      // t[1..size-2].
      std::vector<Mp> next;
      for (std::size_t j = 0; j + 1 < c_.size(); ++j) {
        next.push_back(Mp(q_) * (c_[j + 1] - c_[j]) / (t_[j + q_ + 1] - t_[j + 1]));
      }
      c_ = next;
      t_ = std::vector<Mp>(t_.begin() + 1, t_.end() - 1);
      --q_;
    }
    d_.resize(static_cast<std::size_t>(q_ + 1));
  }

  /// The value at s, exact to about 1e-75 (de Boor's algorithm). At a knot a derivative of
  /// order p is discontinuous: this is its limit from the right, or from the left with
  /// from_left.
  const Mp& operator()(double s, bool from_left = false) const {
    if (zero_) {
      result_ = Mp(0.0);
      return result_;
    }
    x_ = Mp(s);
    const int m = static_cast<int>(c_.size());
    // t_mu <= s < t_mu+1 (the last nonempty interval for s = 1); from the left t_mu < s <= t_mu+1
    int mu = q_;
    while (mu + 1 < m && (from_left ? t_[static_cast<std::size_t>(mu + 1)] < x_
                                    : t_[static_cast<std::size_t>(mu + 1)] <= x_)) {
      ++mu;
    }
    for (int j = 0; j <= q_; ++j)
      d_[static_cast<std::size_t>(j)] = c_[static_cast<std::size_t>(j + mu - q_)];
    for (int r = 1; r <= q_; ++r) {
      for (int j = q_; j >= r; --j) {
        const std::size_t i = static_cast<std::size_t>(j + mu - q_);
        // alpha = (x - t_i) / (t_{i+q-r+1} - t_i); d_j = d_{j-1} + alpha (d_j - d_{j-1})
        Mp::sub(a_, x_, t_[i]);
        Mp::sub(b_, t_[i + static_cast<std::size_t>(q_ - r + 1)], t_[i]);
        Mp::div(a_, a_, b_);
        Mp::sub(b_, d_[static_cast<std::size_t>(j)], d_[static_cast<std::size_t>(j - 1)]);
        Mp::mul(b_, a_, b_);
        Mp::add(d_[static_cast<std::size_t>(j)], d_[static_cast<std::size_t>(j - 1)], b_);
      }
    }
    return d_[static_cast<std::size_t>(q_)];
  }

 private:
  int q_;
  bool zero_ = false;
  std::vector<Mp> t_, c_;
  mutable std::vector<Mp> d_;
  mutable Mp x_, a_, b_, result_;
};

/// One evaluation of the oracle.
inline Mp oracle(int p, const std::vector<double>& ctrl, double s, int deriv) {
  return SplineOracle(p, ctrl, deriv)(s);
}

/// Uniform control points in [-1, 1].
inline std::vector<double> random_control_points(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> c(static_cast<std::size_t>(n));
  for (double& v : c) v = u(rng);
  return c;
}

inline std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

inline std::string show(Interval x) { return "[" + hex(x.lo) + ", " + hex(x.hi) + "]"; }

}  // namespace safemotion::test
