// The fixture of the inclusion-form tests (test_form_enclosure.cpp, test_bound_enclosure.cpp):
// the shipped chains, random trajectories and intervals, the double values at a point, the
// thin enclosure there, and the verdict on a value outside an enclosure (test_form_enclosure.cpp
// says why a near-miss is a failure).
#pragma once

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

namespace safemotion::testing::form_enclosure {

constexpr std::uint64_t kDefaultSeed = 0x5afe2024f0a3ULL;
constexpr long kDefaultSamplesPerKernel = 524288;
constexpr int kIntervalsPerTrajectory = 16;
constexpr int kPointsPerInterval = 640;
constexpr int kMaxReports = 6;
constexpr double kNearMissSlack = 0x1p-36;  // relative to the magnitudes involved
constexpr double kInf = std::numeric_limits<double>::infinity();

inline std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
inline std::string format(const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

inline std::uint64_t base_seed() {
  const char* s = std::getenv("SAFEMOTION_SEED");
  return s != nullptr && *s != '\0' ? std::strtoull(s, nullptr, 0) : kDefaultSeed;
}

inline long samples_per_kernel() {
  const char* s = std::getenv("SAFEMOTION_ENCLOSURE_SAMPLES");
  const long n = s != nullptr && *s != '\0' ? std::strtol(s, nullptr, 0) : 0;
  return n > 0 ? n : kDefaultSamplesPerKernel;
}

inline std::string hex(Interval x) { return format("[%a, %a]", x.lo, x.hi); }
inline std::string dec(Interval x) { return format("[%.17g, %.17g]", x.lo, x.hi); }

// ---- the chains -------------------------------------------------------------------------------

/// A form and its Taylor order as PieceEnclosure::evaluate takes them.
struct FormSpec {
  Form form;
  int order;
  std::string label() const {
    return form == Form::Taylor ? format("taylor order %d", order) : form_name(form);
  }
};
inline const std::vector<FormSpec>& all_forms() {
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

inline std::string reference_path() {
  return std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/reference_step.json";
}

inline const Chain& chain_named(const std::string& name) {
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
inline TrajectoryCase random_trajectory(const Chain& c, Random& rnd, int index) {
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
inline double knot_double(const BSpline& b, int j) {
  const Interval k = b.breakpoint(j);
  return is_thin(k) ? k.lo : static_cast<double>(j) / b.num_spans();
}

/// A random [a, b] in [0, 1] of width 1e-6 to MAX_WIDTH (log-uniform): anywhere, across a knot,
/// starting or ending at a knot, at 0 or 1; a few are thin.
inline std::pair<double, double> random_interval(const BSpline& basis, Random& rnd,
                                                 double max_width) {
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
inline void points_in(double lo, double hi, int count, Random& rnd, std::vector<double>& out) {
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
inline Verdict judge(Interval enclosure, double v, Interval thin, Tally& tally, std::string& why) {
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

}  // namespace safemotion::testing::form_enclosure
