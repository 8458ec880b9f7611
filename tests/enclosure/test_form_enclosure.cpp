// Enclosure of the runtime's inclusion forms over normalised time by dense sampling (the forms:
// docs/TABLE1.md; soundness: docs/INTERVALS.md): PieceEnclosure (natural, centred, Taylor
// orders 1 to 4), and the two bounders built on it (IntervalBounder::uniform and ::adaptive), on
// random trajectories of the shipped HOAP-3 kernels.
//
//  - EveryFormContainsSampledValues: random trajectories (degrees 2 to 5, 4 to 8 control points,
//    durations 0.4 to 1.5 s; sagittal control points perturbed from
//    models/hoap3/reference_step.json, legs ones within +-0.3 rad of that posture and within the
//    joint limits) and random sub-intervals [a, b] of [0, 1] (widths 1e-6 to 0.5, some crossing or
//    ending at knots), cut at the knots into pieces. On each piece every form encloses every signal
//    (q, qd, qdd and every kernel output) and every constraint function (ZMP as a ratio and
//    ratio-free); the double trajectory and values kernel at dense points of the piece must lie
//    inside every one. Each Taylor or centred enclosure must lie inside the natural one of the same
//    piece (they are intersected with it), and the forms must have a common point.
// The bounders' tests are in test_bound_enclosure.cpp, the fixture in form_enclosure_fixture.hpp.
//  - UniformBoundContainsSampledValues: IntervalBounder::uniform over random [s0, s1] with random
//    N_b and form contains every sampled value of every signal and constraint; bounded in parts
//    of its sub-intervals and merged (merge_bounds), it gives the same bounds to the bit.
//  - AdaptiveBoundBracketsSampledMaximum: IntervalBounder::adaptive's `upper` is >= every sampled
//    value of the constraint, and its `lower` is <= the largest sampled value.
//
// The double value at a point is not the exact real value (the B-spline and the kernel round).
// A value outside an enclosure is a near-miss when the thin natural enclosure at that point
// (PieceEnclosure::evaluate(s, s) natural, which encloses the exact value there) overlaps the
// enclosure and the value is within rounding of it (2^-36 of the magnitudes involved), and a
// plain miss otherwise (disjoint from the thin enclosure, or much larger than rounding). Both are
// failures: a near-miss is consistent with containment of the exact value, but none has ever been
// measured, so one is a change to investigate (and perhaps explain), not noise. A NaN double
// value is undefined, not a miss, where the thin and the tested enclosures are both unbounded
// (f_z = 0 in a ZMP ratio); such values are counted.
//
// At a knot the span on the right gives the double value (BSpline::basis) while a piece ending
// at the knot carries the polynomial of the span on the left; for degree 2, where q-ddot jumps
// there, the piece check leaves that one point to the next piece. The bounders promise both
// one-sided values at a knot (runtime/trajectory/input_ranges.hpp, point 4), so their tests sample
// it.
//
// SAFEMOTION_SEED overrides the seed (printed with every failure). SAFEMOTION_ENCLOSURE_SAMPLES
// sets the points per kernel of the main test (default 524288: two kernels, over 10^6 points) and
// is meant for sanitizer builds only.
#include <gtest/gtest.h>

#include "form_enclosure_fixture.hpp"

namespace safemotion::testing::form_enclosure {
namespace {

TEST_P(FormEnclosure, EveryFormContainsSampledValues) {
  const Chain& c = *chain_;
  const std::vector<FormSpec>& forms = all_forms();
  const int nf = static_cast<int>(forms.size());
  const int ng = static_cast<int>(c.gs.size());
  const long samples = samples_per_kernel();
  PointValues values(c);
  std::vector<Interval> enc(static_cast<size_t>(nf) * ng), common(ng);
  std::vector<double> pts;
  long points = 0, pieces = 0, intervals = 0, knot_crossing = 0, unbounded = 0;
  long tighter[8] = {}, compared = 0;
  int trajectories = 0;
  while (points < samples) {
    const TrajectoryCase t = random_trajectory(c, *rnd_, trajectories++);
    reproducer_printed_ = false;
    const Trajectory& tr = *t.trajectory;
    const BSpline& basis = tr.basis();
    PieceEnclosure piece(c.kernels(), *t.inputs);
    ThinAt thin(c, *t.inputs);
    for (int k = 0; k < kIntervalsPerTrajectory && points < samples; ++k) {
      const auto [a, b] = random_interval(basis, *rnd_, 0.5);
      const std::vector<SplinePiece> split = t.inputs->split_at_knots(a, b);
      ++intervals;
      knot_crossing += split.size() > 1 ? 1 : 0;
      for (const SplinePiece& sp : split) {
        ++pieces;
        for (int f = 0; f < nf; ++f) {
          piece.evaluate(sp.lo, sp.hi, sp.span, forms[f].form, forms[f].order);
          for (int g = 0; g < ng; ++g)
            enc[static_cast<size_t>(f) * ng + g] = piece.enclose(c.gs[g]);
        }
        for (int g = 0; g < ng; ++g) {
          const Interval natural = enc[g];
          Interval both = natural;
          unbounded += is_bounded(natural) ? 0 : 1;
          for (int f = 1; f < nf; ++f) {
            const Interval e = enc[static_cast<size_t>(f) * ng + g];
            both = intersect(both, e);
            if (!contains(natural, e) || is_empty(e)) {
              report(
                  t, "a Taylor-type enclosure is not inside the natural one",
                  format("  interval [a, b] = [%a, %a], piece [%a, %a] (span %d), %s\n  %s: "
                         "%s %s, natural %s",
                         a, b, sp.lo, sp.hi, sp.span, forms[f].label().c_str(), c.names[g].c_str(),
                         hex(e).c_str(), dec(e).c_str(), hex(natural).c_str()));
            }
            if (sp.span >= 0 && is_bounded(natural) && width(natural) > 0.0) {
              tighter[f] += width(e) < width(natural) ? 1 : 0;
              compared += f == 1 ? 1 : 0;
            }
          }
          if (is_empty(both)) {
            std::string detail =
                format("  interval [a, b] = [%a, %a], piece [%a, %a] (span %d), %s:", a, b, sp.lo,
                       sp.hi, sp.span, c.names[g].c_str());
            for (int f = 0; f < nf; ++f)
              detail +=
                  "\n    " + forms[f].label() + " " + hex(enc[static_cast<size_t>(f) * ng + g]);
            report(t, "the forms' enclosures have no common point", detail);
          }
          common[g] = both;
        }
        // Points of the piece. The right end of a piece at an exact knot is sampled from the next
        // span (BSpline::basis); for degree 2 q-ddot jumps there, so that point is left to it.
        const double width_fraction = b > a ? (sp.hi - sp.lo) / (b - a) : 1.0;
        const int count = std::max(8, static_cast<int>(kPointsPerInterval * width_fraction));
        points_in(sp.lo, sp.hi, count, *rnd_, pts);
        const bool skip_hi = basis.degree() == 2 && sp.span >= 0 && sp.hi > sp.lo &&
                             sp.span + 1 < basis.num_spans() && basis.in_span(sp.span + 1, sp.hi);
        for (const double s : pts) {
          if (skip_hi && s == sp.hi) continue;
          ++points;
          const std::vector<double>& v = values.at(tr, s);
          thin.reset(s);
          for (int g = 0; g < ng; ++g) {
            if (contains(common[g], v[g])) continue;
            for (int f = 0; f < nf; ++f) {
              const Interval e = enc[static_cast<size_t>(f) * ng + g];
              if (contains(e, v[g])) continue;
              std::string why;
              if (judge(e, v[g], thin(g), tally_, why) != Verdict::Failure) continue;
              report(
                  t, "containment failure",
                  format("  %s, interval [a, b] = [%a, %a], piece [%a, %a] (span %d)\n  %s at s "
                         "= %a (%.17g): double value %a (%.17g), enclosure %s = %s\n  %s\n  "
                         "natural on the piece %s; reproduce: safeplan bound FILE --from %a "
                         "--to %a --form %s%s",
                         forms[f].label().c_str(), a, b, sp.lo, sp.hi, sp.span, c.names[g].c_str(),
                         s, s, v[g], v[g], hex(e).c_str(), dec(e).c_str(), why.c_str(),
                         hex(enc[g]).c_str(), sp.lo, sp.hi, form_name(forms[f].form),
                         forms[f].form == Form::Taylor
                             ? format(" --order %d", forms[f].order).c_str()
                             : ""));
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(tally_.failures, 0) << tally_.failures << " failures in total; seed 0x" << std::hex
                                << seed_;
  std::printf(
      "[forms] %-14s %ld points, %d trajectories, %ld intervals (%ld cut at knots) in %ld pieces, "
      "%ld functions x %d forms; %ld failures (%ld near-misses, worst %.3g relative), %ld "
      "undefined values; %ld unbounded natural enclosures\n",
      c.kernels().name.c_str(), points, trajectories, intervals, knot_crossing, pieces,
      static_cast<long>(ng), nf, tally_.failures, tally_.near_misses, tally_.worst_near_miss,
      tally_.undefined, unbounded);
  std::string share;
  for (int f = 1; f < nf; ++f)
    share += format(" %s %.1f%%", forms[f].label().c_str(),
                    compared > 0 ? 100.0 * tighter[f] / compared : 0.0);
  std::printf("[forms] %-14s strictly tighter than natural on:%s\n", c.kernels().name.c_str(),
              share.c_str());
  if (samples < kDefaultSamplesPerKernel)
    std::printf("[forms] note: SAFEMOTION_ENCLOSURE_SAMPLES=%ld is below the default %ld\n",
                samples, kDefaultSamplesPerKernel);
}

/// Points for a whole-interval check of [s0, s1] split into N_B: the ends, every split point, every
/// knot inside (its nearest double and neighbours), then dense points.
INSTANTIATE_TEST_SUITE_P(Shipped, FormEnclosure,
                         ::testing::Values(std::string("hoap3_sagittal"),
                                           std::string("hoap3_legs")),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace safemotion::testing::form_enclosure
