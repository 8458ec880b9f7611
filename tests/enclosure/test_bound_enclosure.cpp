// The bounders on the inclusion forms (IntervalBounder::uniform and ::adaptive) against dense
// samples of random trajectories of the shipped HOAP-3 kernels; the fixture and what a miss
// is: form_enclosure_fixture.hpp and test_form_enclosure.cpp (which instantiates the suite).
#include <gtest/gtest.h>

#include "form_enclosure_fixture.hpp"

namespace safemotion::testing::form_enclosure {
namespace {

void bound_points(const InputEnclosures& inputs, double s0, double s1, int nb, int count,
                  Random& rnd, std::vector<double>& out) {
  points_in(s0, s1, count, rnd, out);
  for (int i = 1; i < nb && i < 256; ++i) out.push_back(split_point(s0, s1, i, nb));
  const BSpline& b = inputs.basis();
  for (int j = 1; j < b.num_spans(); ++j) {
    const double k = knot_double(b, j);
    for (const double s : {fp::next_down(k), k, fp::next_up(k)})
      if (s0 <= s && s <= s1) out.push_back(s);
  }
}

TEST_P(FormEnclosure, UniformBoundContainsSampledValues) {
  const Chain& c = *chain_;
  const int ng = static_cast<int>(c.gs.size());
  const int splits[] = {1, 2, 3, 4, 7, 16, 64};
  const int trajectories = 24, bounds_per_trajectory = 4;
  const int count = static_cast<int>(std::max<long>(256, samples_per_kernel() / 256));
  PointValues values(c);
  std::vector<double> pts;
  long points = 0, bounds = 0;
  for (int ti = 0; ti < trajectories; ++ti) {
    const TrajectoryCase t = random_trajectory(c, *rnd_, ti);
    reproducer_printed_ = false;
    IntervalBounder bounder(c.kernels(), *t.inputs);
    ThinAt thin(c, *t.inputs);
    for (int k = 0; k < bounds_per_trajectory; ++k) {
      double s0 = 0.0, s1 = 1.0;
      if (k > 0) std::tie(s0, s1) = random_interval(t.trajectory->basis(), *rnd_, 1.0);
      BoundSettings settings;
      const FormSpec spec = all_forms()[rnd_->below(static_cast<int>(all_forms().size()))];
      settings.form = spec.form;
      settings.order = spec.form == Form::Taylor ? spec.order : 2;
      settings.splits = splits[rnd_->below(7)];
      const std::vector<Bound> b = bounder.uniform(c.gs, s0, s1, settings);
      ++bounds;
      // The same bounds from the sub-intervals in parts of random lengths, merged in order (how
      // the planner's threads take them): to the bit, worst sub-interval included.
      std::vector<Bound> merged = bounder.uniform(c.gs, s0, s1, settings, 0, 0);
      for (int first = 0; first < settings.splits;) {
        const int count = 1 + rnd_->below(settings.splits - first);
        merge_bounds(merged, bounder.uniform(c.gs, s0, s1, settings, first, count));
        first += count;
      }
      for (int g = 0; g < ng; ++g) {
        ASSERT_EQ(merged[g].enclosure, b[g].enclosure) << c.names[g];
        ASSERT_EQ(merged[g].worst_lo, b[g].worst_lo) << c.names[g];
        ASSERT_EQ(merged[g].worst_hi, b[g].worst_hi) << c.names[g];
      }
      bound_points(*t.inputs, s0, s1, settings.splits, count, *rnd_, pts);
      for (const double s : pts) {
        ++points;
        const std::vector<double>& v = values.at(*t.trajectory, s);
        thin.reset(s);
        for (int g = 0; g < ng; ++g) {
          std::string why;
          if (judge(b[g].enclosure, v[g], contains(b[g].enclosure, v[g]) ? Interval() : thin(g),
                    tally_, why) != Verdict::Failure)
            continue;
          report(
              t, "uniform bound misses a sampled value",
              format("  [s0, s1] = [%a, %a], %s, N_b = %d\n  %s at s = %a (%.17g): double "
                     "value %a (%.17g), bound %s = %s\n  %s",
                     s0, s1, spec.label().c_str(), settings.splits, c.names[g].c_str(), s, s, v[g],
                     v[g], hex(b[g].enclosure).c_str(), dec(b[g].enclosure).c_str(), why.c_str()));
        }
      }
    }
  }
  EXPECT_EQ(tally_.failures, 0) << tally_.failures << " failures in total; seed 0x" << std::hex
                                << seed_;
  std::printf(
      "[forms] %-14s uniform: %ld bounds, %ld points, %ld failures (%ld near-misses, worst %.3g), "
      "%ld undefined values\n",
      c.kernels().name.c_str(), bounds, points, tally_.failures, tally_.near_misses,
      tally_.worst_near_miss, tally_.undefined);
}

TEST_P(FormEnclosure, AdaptiveBoundBracketsSampledMaximum) {
  const Chain& c = *chain_;
  const int ng = static_cast<int>(c.gs.size());
  const int first_constraint = c.kernels().inputs() + c.kernels().outputs();
  const double tols[] = {1e-2, 1e-6, 1e-10};
  const int trajectories = 16, functions_per_trajectory = 6;
  const int count = static_cast<int>(std::max<long>(256, samples_per_kernel() / 512));
  PointValues values(c);
  std::vector<double> pts;
  long runs = 0, points = 0, lower_above_samples = 0, unconfirmed = 0, evaluations = 0;
  for (int ti = 0; ti < trajectories; ++ti) {
    const TrajectoryCase t = random_trajectory(c, *rnd_, ti);
    reproducer_printed_ = false;
    IntervalBounder bounder(c.kernels(), *t.inputs);
    IntervalBounder fine(c.kernels(), *t.inputs);
    ThinAt thin(c, *t.inputs);
    for (int k = 0; k < functions_per_trajectory; ++k) {
      // Mostly constraints; sometimes a signal.
      const int g = rnd_->chance(0.8) ? rnd_->between(first_constraint, ng - 1)
                                      : rnd_->below(first_constraint);
      double s0 = 0.0, s1 = 1.0;
      if (k > 0) std::tie(s0, s1) = random_interval(t.trajectory->basis(), *rnd_, 1.0);
      BoundSettings settings;
      const FormSpec spec = all_forms()[rnd_->below(static_cast<int>(all_forms().size()))];
      settings.form = spec.form;
      settings.order = spec.form == Form::Taylor ? spec.order : 2;
      const double tol = tols[rnd_->below(3)];
      const IntervalBounder::Adaptive r =
          bounder.adaptive(c.gs[g], s0, s1, settings, tol, -kInf, 400);
      ++runs;
      evaluations += r.evaluations;
      bound_points(*t.inputs, s0, s1, 1, count, *rnd_, pts);
      const std::string where = format(
          "  [s0, s1] = [%a, %a], %s, tol %g; %s: upper %a (%.17g), "
          "lower %a (%.17g), worst piece [%a, %a]",
          s0, s1, spec.label().c_str(), tol, c.names[g].c_str(), r.upper, r.upper, r.lower, r.lower,
          r.worst_lo, r.worst_hi);
      if (!(r.lower <= r.upper) ||
          !(s0 <= r.worst_lo && r.worst_lo <= r.worst_hi && r.worst_hi <= s1))
        report(t, "adaptive bound is inconsistent", where);
      double max_sample = -kInf, argmax = s0;
      for (const double s : pts) {
        ++points;
        const double v = values.at(*t.trajectory, s)[g];
        if (v > max_sample) {
          max_sample = v;
          argmax = s;
        }
        if (v <= r.upper) continue;
        thin.reset(s);
        std::string why;
        if (judge(Interval(-kInf, r.upper), v, thin(g), tally_, why) == Verdict::Failure)
          report(t, "adaptive upper bound below a sampled value",
                 where + format("\n  at s = %a (%.17g): double value %a (%.17g)\n  %s", s, s, v, v,
                                why.c_str()));
      }
      if (r.lower <= max_sample) continue;
      // max g >= lower is claimed, from a point the samples may have missed: climb from the best
      // sample first. Only an upper bound of max g below lower refutes the claim soundly.
      ++lower_above_samples;
      const double scale = std::max(1.0, std::fabs(max_sample));
      double step = (s1 - s0) / count;
      for (int climb = 0; climb < 400 && r.lower > max_sample; ++climb) {
        bool moved = false;
        for (const double s : {argmax - step, argmax + step}) {
          if (!(s0 <= s && s <= s1)) continue;
          ++points;
          const double v = values.at(*t.trajectory, s)[g];
          if (v > max_sample) {
            max_sample = v;
            argmax = s;
            moved = true;
          }
        }
        if (!moved) step *= 0.5;
      }
      if (r.lower <= max_sample + kNearMissSlack * scale) continue;
      BoundSettings tight;
      tight.form = Form::Taylor;
      tight.order = 4;
      tight.splits = 256;
      const Interval upper_max = fine.uniform({c.gs[g]}, s0, s1, tight)[0].enclosure;
      const std::string detail =
          where + format(
                      "\n  the largest value found by sampling and climbing is %a (%.17g) at "
                      "s = %a; the uniform bound with 256 splits (Taylor order 4) caps the "
                      "maximum at %a",
                      max_sample, max_sample, argmax, upper_max.hi);
      if (r.lower > upper_max.hi) {
        report(t, "adaptive lower bound above the maximum", detail);
      } else {
        ++unconfirmed;
        std::printf(
            "[forms] note: adaptive lower bound not attained by any sample (not a "
            "refutation):\n%s\n",
            detail.c_str());
      }
    }
  }
  EXPECT_EQ(tally_.failures, 0) << tally_.failures << " failures in total; seed 0x" << std::hex
                                << seed_;
  std::printf(
      "[forms] %-14s adaptive: %ld runs (%ld evaluations), %ld points, %ld near-misses, "
      "%ld lower bounds above the dense samples' maximum (%ld of them not attained by climbing "
      "either), %ld failures\n",
      c.kernels().name.c_str(), runs, evaluations, points, tally_.near_misses, lower_above_samples,
      unconfirmed, tally_.failures);
}

/// A bound over an interval that ends (or starts) exactly at a knot contains the value there. For
/// degree 2 q-ddot jumps at the knots; the value at a knot is the right-hand one (BSpline::basis;
/// `safeplan eval` reports it), and input_ranges.hpp promises both one-sided values. Deterministic:
/// degree 2, 4 and 6 control points (exact knots 1/4, 1/2, 3/4), the reference posture unperturbed.
TEST_P(FormEnclosure, BoundAtKnotContainsValueAtKnot) {
  const Chain& c = *chain_;
  const int ng = static_cast<int>(c.gs.size());
  PointValues values(c);
  long checked = 0;
  for (const int n : {4, 6}) {
    const BSpline basis(2, n);
    const std::vector<double> knots = basis.knots();
    std::vector<std::vector<double>> ctrl(c.joints(), std::vector<double>(n));
    for (int i = 0; i < c.joints(); ++i)
      for (int j = 0; j < n; ++j)
        ctrl[i][j] =
            c.nominal[i][static_cast<int>(std::lround((knots[j + 1] + knots[j + 2]) * 32))];
    TrajectoryCase t;
    t.index = n;
    t.trajectory = std::make_unique<Trajectory>(basis, 0.6, std::move(ctrl));
    t.inputs = std::make_unique<InputEnclosures>(*t.trajectory);
    reproducer_printed_ = false;
    IntervalBounder bounder(c.kernels(), *t.inputs);
    ThinAt thin(c, *t.inputs);
    for (int j = 1; j < basis.num_spans(); ++j) {
      const double k = knot_double(basis, j);
      const std::vector<double> v = values.at(*t.trajectory, k);
      thin.reset(k);
      for (const FormSpec& spec : all_forms()) {
        for (const auto& [s0, s1] : std::vector<std::pair<double, double>>{
                 {k - 0.01, k}, {k - 1e-6, k}, {k, k}, {k, k + 1e-6}, {k, k + 0.01}}) {
          BoundSettings settings;
          settings.form = spec.form;
          settings.order = spec.form == Form::Taylor ? spec.order : 2;
          const std::vector<Bound> b = bounder.uniform(c.gs, s0, s1, settings);
          for (int g = 0; g < ng; ++g) {
            ++checked;
            std::string why;
            if (judge(b[g].enclosure, v[g], thin(g), tally_, why) != Verdict::Failure) continue;
            report(t, "bound at a knot misses the value at the knot",
                   format("  [s0, s1] = [%a, %a] (knot %d/%d = %a), %s, N_b = 1\n  %s at the "
                          "knot: double value %a (%.17g), bound %s = %s\n  %s",
                          s0, s1, j, basis.num_spans(), k, spec.label().c_str(), c.names[g].c_str(),
                          v[g], v[g], hex(b[g].enclosure).c_str(), dec(b[g].enclosure).c_str(),
                          why.c_str()));
          }
        }
      }
    }
  }
  EXPECT_EQ(tally_.failures, 0) << tally_.failures << " failures in total";
  std::printf("[forms] %-14s knots: %ld values checked, %ld failures\n", c.kernels().name.c_str(),
              checked, tally_.failures);
}

}  // namespace
}  // namespace safemotion::testing::form_enclosure
