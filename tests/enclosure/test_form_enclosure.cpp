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

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "frontend/errors.hpp"
#include "runtime/bound/constraints.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/bound/piece_enclosure.hpp"
#include "runtime/kernels/kernel_set.hpp"
#include "runtime/kernels/model_kernels.hpp"
#include "runtime/trajectory/input_ranges.hpp"
#include "runtime/trajectory/trajectory.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::testing {
namespace {

constexpr std::uint64_t kDefaultSeed = 0x5afe2024f0a3ULL;
constexpr long kDefaultSamplesPerKernel = 524288;
constexpr int kIntervalsPerTrajectory = 16;
constexpr int kPointsPerInterval = 640;
constexpr int kMaxReports = 6;
constexpr double kNearMissSlack = 0x1p-36;  // relative to the magnitudes involved
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

std::uint64_t base_seed() {
  const char* s = std::getenv("SAFEMOTION_SEED");
  return s != nullptr && *s != '\0' ? std::strtoull(s, nullptr, 0) : kDefaultSeed;
}

long samples_per_kernel() {
  const char* s = std::getenv("SAFEMOTION_ENCLOSURE_SAMPLES");
  const long n = s != nullptr && *s != '\0' ? std::strtol(s, nullptr, 0) : 0;
  return n > 0 ? n : kDefaultSamplesPerKernel;
}

std::string hex(Interval x) { return format("[%a, %a]", x.lo, x.hi); }
std::string dec(Interval x) { return format("[%.17g, %.17g]", x.lo, x.hi); }

// ---- the chains -------------------------------------------------------------------------------

/// A form and its Taylor order as PieceEnclosure::evaluate takes them.
struct FormSpec {
  Form form;
  int order;
  std::string label() const {
    return form == Form::Taylor ? format("taylor order %d", order) : form_name(form);
  }
};
const std::vector<FormSpec>& all_forms() {
  static const std::vector<FormSpec> forms = {{Form::Natural, 0}, {Form::Centered, 1},
                                              {Form::Taylor, 1},  {Form::Taylor, 2},
                                              {Form::Taylor, 3},  {Form::Taylor, 4}};
  return forms;
}

/// One shipped kernel set, the model it came from, and the functions to check: every signal, then
/// the constraints with the ZMP as a ratio, then ratio-free.
struct Chain {
  ModelReference ref;
  ModelWithKernels mk;
  std::vector<Affine> gs;
  std::vector<std::string> names;
  std::vector<std::vector<double>> nominal;  // per joint: a posture curve to perturb (see below)
  const KernelSet& kernels() const { return *mk.kernels; }
  int joints() const { return mk.model.nq(); }
};

std::string reference_path() {
  return std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/reference_step.json";
}

const Chain& chain_named(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Chain>> cache;
  std::unique_ptr<Chain>& slot = cache[name];
  if (slot) return *slot;
  auto c = std::make_unique<Chain>();
  const TrajectoryDocument reference = read_trajectory_file(reference_path());
  c->ref = reference.model;
  c->ref.urdf = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/hoap3.urdf";
  if (name == "hoap3_legs") {
    c->ref.plane = "none";
    c->ref.joints.clear();  // taken from the chain below
  } else if (name != "hoap3_sagittal") {
    throw std::runtime_error("no chain " + name);
  }
  c->mk = load_model_with_kernels(c->ref, ".", "test", shipped_kernels());
  if (c->mk.kernels->name != name)
    throw std::runtime_error("model matched kernels " + c->mk.kernels->name + ", not " + name);
  const int n = c->joints();
  c->ref.joints.clear();
  for (const ChainJoint& j : c->mk.model.joints) c->ref.joints.push_back(j.name);

  // Signals, named as safeplan reports them.
  const OutputLayout& l = c->kernels().layout;
  const char* kinds[3] = {"q", "qd", "qdd"};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < n; ++j)
      c->names.push_back(std::string(kinds[k]) + "[" + c->ref.joints[j] + "]");
  for (int o = 0; o < c->kernels().outputs(); ++o) {
    std::string s;
    if (o < l.base_wrench)
      s = "torque[" + c->ref.joints[o - l.torque] + "]";
    else if (o < l.zmp)
      s = format("base_wrench[%d]", o - l.base_wrench);
    else if (o < l.tip_position)
      s = o == l.zmp ? "zmp.x" : "zmp.y";
    else if (o < l.tip_rotation)
      s = format("tip.position[%d]", o - l.tip_position);
    else if (o < l.energy)
      s = format("tip.rotation[%d]", o - l.tip_rotation);
    else
      s = "energy";
    c->names.push_back(s);
  }
  for (int k = 0; k < static_cast<int>(c->names.size()); ++k) c->gs.push_back({{{k, 1.0}}, 0.0});
  for (const bool ratio_free : {false, true}) {
    ConstraintOptions o;
    o.zmp_x = std::make_pair(-0.04, 0.068);
    o.zmp_y = std::make_pair(-0.03, 0.03);
    o.zmp_ratio_free = ratio_free;
    o.min_normal_force = 1.0;
    o.clearance = 0.0;
    for (const Constraint& k : build_constraints(c->mk.model, c->kernels(), o)) {
      c->gs.push_back(k.g);
      c->names.push_back(std::string(ratio_free ? "ratio-free " : "ratio ") + "constraint " +
                         k.name);
    }
  }

  // The posture to perturb: the reference step, sampled at 65 points, for the joints it has;
  // 0 (roll and yaw joints of the 3-D chain) for the others.
  c->nominal.assign(n, std::vector<double>(65, 0.0));
  const Trajectory& rt = reference.trajectory;
  for (int j = 0; j < n; ++j)
    for (int r = 0; r < static_cast<int>(reference.model.joints.size()); ++r)
      if (reference.model.joints[r] == c->ref.joints[j])
        for (int i = 0; i <= 64; ++i) c->nominal[j][i] = rt.q(r, i / 64.0);
  slot = std::move(c);
  return *slot;
}

// ---- random trajectories and intervals --------------------------------------------------------

class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(seed) {}
  double unit() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  double uniform(double a, double b) {
    const double x = a + unit() * (b - a);
    return std::clamp(x, a, b);
  }
  int below(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }
  bool chance(double p) { return unit() < p; }

 private:
  std::mt19937_64 rng_;
};

/// What a random trajectory was drawn as, for the reports.
struct TrajectoryCase {
  int index = 0;
  double perturbation = 0.0;
  std::unique_ptr<Trajectory> trajectory;
  std::unique_ptr<InputEnclosures> inputs;
};

/// Degree 3 half the time, else 2 to 5; 4 to 8 control points (at least degree + 1); duration 0.4
/// to 1.5 s. Control point j of joint i is the nominal posture at the Greville abscissa of B_j
/// (where B_j peaks, so the curve follows the reference step) plus a perturbation (sagittal: up to
/// 0.02, 0.1 or 0.3 rad; legs: up to 0.3 rad), clamped to the joint limits.
TrajectoryCase random_trajectory(const Chain& c, Random& rnd, int index) {
  const int p = rnd.chance(0.5) ? 3 : rnd.between(2, 5);
  const int n = rnd.between(std::max(4, p + 1), 8);
  const double duration = rnd.uniform(0.4, 1.5);
  const BSpline basis(p, n);
  const std::vector<double> knots = basis.knots();
  const double spread[3] = {0.02, 0.1, 0.3};
  const double delta = c.joints() > 6 ? 0.3 : spread[rnd.below(3)];
  std::vector<std::vector<double>> ctrl(c.joints(), std::vector<double>(n));
  for (int i = 0; i < c.joints(); ++i) {
    const JointLimits& lim = c.mk.model.joints[i].limits;
    for (int j = 0; j < n; ++j) {
      double g = 0.0;
      for (int k = 1; k <= p; ++k) g += knots[j + k];
      g /= p;
      const double base = c.nominal[i][static_cast<int>(std::lround(g * 64.0))];
      double v = base + rnd.uniform(-delta, delta);
      if (lim.has_position) v = std::clamp(v, lim.lower, lim.upper);
      ctrl[i][j] = v;
    }
  }
  TrajectoryCase t;
  t.index = index;
  t.perturbation = delta;
  t.trajectory = std::make_unique<Trajectory>(basis, duration, std::move(ctrl));
  t.inputs = std::make_unique<InputEnclosures>(*t.trajectory);
  return t;
}

/// The nearest double to knot j / N (exact when it is a double).
double knot_double(const BSpline& b, int j) {
  const Interval k = b.breakpoint(j);
  return is_thin(k) ? k.lo : static_cast<double>(j) / b.num_spans();
}

/// A random [a, b] in [0, 1] of width 1e-6 to MAX_WIDTH (log-uniform): anywhere, across a knot,
/// starting or ending at a knot, at 0 or 1; a few are thin.
std::pair<double, double> random_interval(const BSpline& basis, Random& rnd, double max_width) {
  const int spans = basis.num_spans();
  const double w = std::pow(10.0, rnd.uniform(-6.0, std::log10(max_width)));
  const double r = rnd.unit();
  double a;
  if (r < 0.3 && spans > 1) {
    a = knot_double(basis, rnd.between(1, spans - 1)) - w * rnd.unit();
  } else if (r < 0.45 && spans > 1) {
    const double k = knot_double(basis, rnd.between(1, spans - 1));
    if (rnd.chance(0.5)) return {k, std::min(1.0, k + w)};
    return {std::max(0.0, k - w), k};
  } else if (r < 0.5) {
    a = 0.0;
  } else if (r < 0.55) {
    a = 1.0 - w;
  } else {
    a = rnd.uniform(0.0, 1.0 - w);
  }
  a = std::clamp(a, 0.0, 1.0);
  double b = std::min(1.0, a + w);
  if (rnd.chance(0.02)) b = a;
  return {a, b};
}

/// COUNT points of [lo, hi]: both ends, their neighbouring doubles, the midpoint, then uniform
/// points with one in five pushed towards an end.
void points_in(double lo, double hi, int count, Random& rnd, std::vector<double>& out) {
  out.clear();
  const double special[5] = {lo, hi, 0.5 * lo + 0.5 * hi, fp::next_up(lo), fp::next_down(hi)};
  for (double s : special)
    if (static_cast<int>(out.size()) < count && lo <= s && s <= hi) out.push_back(s);
  while (static_cast<int>(out.size()) < count) {
    double u = rnd.unit();
    if (rnd.chance(0.2)) u = rnd.chance(0.5) ? std::pow(u, 6) : 1.0 - std::pow(u, 6);
    out.push_back(std::clamp(lo + u * (hi - lo), lo, hi));
  }
}

// ---- sampling and judging ---------------------------------------------------------------------

/// Every signal and constraint value at s, from the double trajectory and kernel.
class PointValues {
 public:
  explicit PointValues(const Chain& c)
      : c_(c), signals_(c.kernels().inputs() + c.kernels().outputs()), values_(c.gs.size()) {}

  const std::vector<double>& at(const Trajectory& t, double s) {
    t.sample(s, sample_);
    const int n = c_.joints();
    for (int j = 0; j < n; ++j) {
      signals_[j] = sample_.q[j];
      signals_[n + j] = sample_.qd[j];
      signals_[2 * n + j] = sample_.qdd[j];
    }
    c_.kernels().values(signals_.data(), signals_.data() + c_.kernels().inputs());
    for (size_t g = 0; g < c_.gs.size(); ++g) values_[g] = evaluate_affine(c_.gs[g], signals_);
    return values_;
  }

 private:
  const Chain& c_;
  TrajectorySample sample_;
  std::vector<double> signals_, values_;
};

/// The thin natural enclosure of every function at one s (which encloses the exact value there),
/// computed when first needed.
class ThinAt {
 public:
  ThinAt(const Chain& c, const InputEnclosures& inputs) : c_(c), piece_(c.kernels(), inputs) {}
  void reset(double s) {
    s_ = s;
    done_ = false;
  }
  Interval operator()(int g) {
    if (!done_) {
      piece_.evaluate(s_, s_, -1, Form::Natural, 0);
      done_ = true;
    }
    return piece_.enclose(c_.gs[g]);
  }

 private:
  const Chain& c_;
  PieceEnclosure piece_;
  double s_ = 0.0;
  bool done_ = false;
};

enum class Verdict { Inside, Undefined, Failure };

struct Tally {
  long failures = 0, near_misses = 0, undefined = 0;
  double worst_near_miss = 0.0;  // distance / scale
};

/// Whether V, the double value of a function at a point, is consistent with ENCLOSURE, which must
/// contain the exact value there. THIN is the thin natural enclosure at the point. Sets WHY.
Verdict judge(Interval enclosure, double v, Interval thin, Tally& tally, std::string& why) {
  if (is_empty(enclosure)) {
    why = "the enclosure is empty";
    return Verdict::Failure;
  }
  if (contains(enclosure, v)) return Verdict::Inside;
  if (std::isnan(v)) {
    if (!is_bounded(thin) && !is_bounded(enclosure)) {  // undefined at s (f_z = 0), by both
      ++tally.undefined;
      return Verdict::Undefined;
    }
    why = "double value NaN where " + (is_bounded(thin)
                                           ? "the thin enclosure at s is bounded " + hex(thin)
                                           : std::string("the enclosure is bounded"));
    return Verdict::Failure;
  }
  if (is_empty(thin) || is_empty(intersect(thin, enclosure))) {
    why = "outside the enclosure, and the thin enclosure at s " + hex(thin) + " = " + dec(thin) +
          " (which contains the exact value) is disjoint from it";
    return Verdict::Failure;
  }
  const double distance = v < enclosure.lo ? enclosure.lo - v : v - enclosure.hi;
  const double scale = std::max({std::fabs(v), mag(enclosure), is_bounded(thin) ? mag(thin) : 0.0,
                                 std::numeric_limits<double>::min()});
  if (distance > kNearMissSlack * scale) {
    why = format(
        "outside the enclosure by %.3g (%.3g relative), far more than rounding; the thin "
        "enclosure at s is %s",
        distance, distance / scale, hex(thin).c_str());
    return Verdict::Failure;
  }
  ++tally.near_misses;
  tally.worst_near_miss = std::max(tally.worst_near_miss, distance / scale);
  why = format(
      "near-miss: outside the enclosure by %.3g (%.3g relative, within rounding), and the thin "
      "enclosure at s %s overlaps it; none has been measured before: investigate",
      distance, distance / scale, hex(thin).c_str());
  return Verdict::Failure;
}

// ---- the fixture ------------------------------------------------------------------------------

class FormEnclosure : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    chain_ = &chain_named(GetParam());
    seed_ = base_seed();
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a of the test name: one stream per test
    for (const char ch : test) h = (h ^ static_cast<unsigned char>(ch)) * 0x100000001b3ULL;
    rnd_ = std::make_unique<Random>(seed_ ^ h);
    std::printf("[forms] %s: seed SAFEMOTION_SEED=0x%" PRIx64 "\n", test.c_str(), seed_);
  }

  std::string context(const TrajectoryCase& t) const {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const Trajectory& tr = *t.trajectory;
    return format(
        "kernel %s, seed SAFEMOTION_SEED=0x%" PRIx64
        " (--gtest_filter='%s.%s'), trajectory #%d: degree %d, %d control points, duration %a "
        "(%.17g), perturbation %g rad",
        chain_->kernels().name.c_str(), seed_, info->test_suite_name(), info->name(), t.index,
        tr.basis().degree(), tr.basis().num_control_points(), tr.duration(), tr.duration(),
        t.perturbation);
  }

  /// The trajectory as a safemotion-trajectory/1 document: save it as FILE.json and rerun the
  /// enclosure with `safeplan bound FILE.json --from A --to B --form F --order K`.
  std::string reproducer(const TrajectoryCase& t) const {
    TrajectoryDocument doc{chain_->ref, *t.trajectory, nlohmann::ordered_json::object()};
    doc.extra["problem"] = {{"zmp", {{"x", {-0.04, 0.068}}, {"y", {-0.03, 0.03}}}},
                            {"clearance", 0.0}};
    return to_json(doc).dump();
  }

  void report(const TrajectoryCase& t, const std::string& what, const std::string& detail) {
    ++tally_.failures;
    if (tally_.failures > kMaxReports) return;
    const bool first = !reproducer_printed_;
    reproducer_printed_ = true;
    ADD_FAILURE() << what << ": " << context(t) << "\n"
                  << detail
                  << (first ? "\n  trajectory (save it as a file for safeplan; for the ratio-free "
                              "constraints add \"form\": \"ratio_free\" to problem.zmp):\n  " +
                                  reproducer(t)
                            : std::string("\n  (trajectory printed with the first failure of "
                                          "this trajectory's run)"));
  }

  const Chain* chain_ = nullptr;
  std::uint64_t seed_ = 0;
  std::unique_ptr<Random> rnd_;
  Tally tally_;
  bool reproducer_printed_ = false;
};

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

INSTANTIATE_TEST_SUITE_P(Shipped, FormEnclosure,
                         ::testing::Values(std::string("hoap3_sagittal"),
                                           std::string("hoap3_legs")),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace safemotion::testing
