// Enclosure of every compiled interval kernel by dense sampling (soundness: docs/INTERVALS.md).
//
// For each kernel set in tests/kernel_registry.hpp, over random boxes of states [q, qd, qdd]:
//  - RandomBoxesContainSampledValues: the interval kernel once per box, the double kernel at many
//    points inside it (the exact bounds, all corners of a few inputs, uniform points); every
//    output value must lie in its interval.
//  - EveryInstructionContainsSampledValues: the same for every instruction of the list, not only
//    the outputs (an operation that misses part of its range can hide in a wide output), twice:
//    with each operation's rule from the op table, and as the compiled interval kernel computes
//    it (kernel_walk.hpp: IntervalReg, set-double operations, mul_pos/mul_neg), after checking
//    that this walk's outputs are the compiled kernel's, bound for bound.
//  - ThinBoxContainsDoubleValue: the result on [x, x] contains the double kernel's value at x.
//  - NestedBoxesGiveNestedEnclosures: inclusion isotonicity, B ⊇ B' gives F(B) ⊇ F(B').
//
// Why a double value may be compared with an interval at all: both kernels walk the same
// instruction list (with -ffp-contract=off), every constant's double lies in its interval, and
// every interval operation contains the round-to-nearest result of its double operation on any
// members of its operands (rounding to nearest is monotone; libm's sin and cos err by at most an
// ulp, the interval versions widen by four), so the double kernel's value at x lies in the result
// over any box containing x, although it is not the exact real value. So every value outside is a
// failure. The report says which kind: a near-miss when the thin-box result at x (which encloses
// the exact value at x) contains it and overlaps the wide result (consistent with containment of
// the exact value, but not with the argument above: none has ever been measured), and a plain
// miss otherwise. A NaN double value (a division by 0 at x) is undefined, not a miss, when the
// thin-box and the wide results are both unbounded; these are counted.
//
// What sampling in doubles cannot see: an operation that rounds its bounds to nearest instead of
// outward (the double value sits on the bound); tests/enclosure/test_interval_mpfi.cpp checks the
// operations against MPFI for that. Nor a rewrite that is wrong for reals: it changes both
// kernels alike (the KDL oracle tests catch that).
//
// SAFEMOTION_SEED overrides the seed (printed with every failure); SAFEMOTION_ENCLOSURE_SAMPLES
// sets the points per kernel of the main test (default 262144; 4 kernels, over 10^6 points) and
// is meant for sanitizer builds only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "codegen/ir/ops.hpp"
#include "codegen/pipeline.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/urdf_loader.hpp"
#include "kernel_registry.hpp"
#include "kernel_walk.hpp"
#include "runtime/numeric/interval.hpp"

namespace safemotion::testing {
namespace {

using codegen::Instruction;
using codegen::Op;
using codegen::Program;
using Box = std::vector<Interval>;
using Point = std::vector<double>;

constexpr std::uint64_t kDefaultSeed = 0x5afe2024c0ffeeULL;
constexpr long kDefaultSamplesPerKernel = 262144;
constexpr int kPointsPerBox = 128;
constexpr int kCornerInputs = 4;  // all 2^4 corners of this many inputs in every box
constexpr int kMaxReports = 6;    // detailed failure reports per test
constexpr double kPi = 3.141592653589793;
constexpr double kHalfPi = 1.5707963267948966;

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buf[512];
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

std::string interval_text(Interval x) { return format("[%a, %a]", x.lo, x.hi); }
std::string interval_decimal(Interval x) { return format("[%.17g, %.17g]", x.lo, x.hi); }

// ---- the model behind a kernel set ------------------------------------------------------------

/// The Model and Program a kernel set was generated from: joint ranges for the centres, names
/// for the reports, and the instruction list to locate a failing instruction.
struct KernelModel {
  const KernelEntry* entry = nullptr;
  Model model;
  Program program;
  std::vector<std::pair<double, double>> q_range;  // per joint, where box centres are drawn
};

const KernelModel& kernel_model(const KernelEntry& e) {
  static std::map<std::string, std::unique_ptr<KernelModel>> cache;
  std::unique_ptr<KernelModel>& slot = cache[e.name];
  if (!slot) {
    slot = std::make_unique<KernelModel>();
    slot->entry = &e;
    ChainOptions options;
    options.root = e.root;
    options.tip = e.tip;
    options.sagittal = e.sagittal;
    slot->model = build_chain(load_urdf(e.urdf_path()), options);
    slot->program = codegen::compile(slot->model).program;
    for (const ChainJoint& j : slot->model.joints) {
      if (j.limits.has_position && j.limits.lower < j.limits.upper)
        slot->q_range.emplace_back(j.limits.lower, j.limits.upper);
      else
        slot->q_range.emplace_back(-kPi, kPi);  // continuous joint
    }
  }
  return *slot;
}

/// The kernel set's entry by name (the test parameter).
const KernelEntry& entry_named(const std::string& name) {
  for (const KernelEntry& e : all_kernels())
    if (e.name == name) return e;
  throw std::runtime_error("no kernel set named " + name);
}

std::string input_label(const KernelModel& km, int i) {
  const int n = km.model.nq();
  return km.program.inputs[i] + " " + km.model.joints[i % n].name;
}

std::string box_text(const KernelModel& km, const Box& box) {
  std::string s;
  for (size_t i = 0; i < box.size(); ++i)
    s += format("    {%a, %a},  // %s\n", box[i].lo, box[i].hi,
                input_label(km, static_cast<int>(i)).c_str());
  return s;
}

std::string point_text(const KernelModel& km, const Point& x) {
  std::string s;
  for (size_t i = 0; i < x.size(); ++i)
    s += format("    %a,  // %s = %.17g\n", x[i], input_label(km, static_cast<int>(i)).c_str(),
                x[i]);
  return s;
}

// ---- the instruction list, walked directly ----------------------------------------------------

/// The instruction list evaluated in intervals over a box (each operation's rule from the op
/// table, sin and cos of one argument by sincos() as the kernel does) and in doubles at a point
/// (as the double kernel does): per-instruction containment, and the instruction to blame when an
/// output misses.
class ProgramWalk {
 public:
  explicit ProgramWalk(const Program& p) : p_(p), owner_(p.size(), -1) {
    for (int k = 0; k < p.size(); ++k)
      if (p.code[k].pair_slot >= 0) owner_[p.code[k].pair_slot] = k;
  }

  void enclose(const Box& box, std::vector<Interval>& iv) const {
    iv.resize(p_.size());
    for (int k = 0; k < p_.size(); ++k) {
      const Instruction& in = p_.code[k];
      if (in.op == Op::Const) {
        iv[k] = Interval(in.lo, in.hi);
      } else if (in.op == Op::Input) {
        iv[k] = box[in.input];
      } else if (in.pair_slot >= 0) {
        const SinCos sc = sincos(iv[in.a]);
        iv[k] = in.op == Op::Sin ? sc.sin : sc.cos;
        iv[in.pair_slot] = in.op == Op::Sin ? sc.cos : sc.sin;
      } else if (!in.paired) {
        const codegen::OpInfo& op = codegen::info(in.op);
        iv[k] = op.enclose(iv[in.a], op.arity > 1 ? iv[in.b] : Interval());
      }
    }
  }

  void evaluate(const Point& x, std::vector<double>& dv) const {
    dv.resize(p_.size());
    for (int k = 0; k < p_.size(); ++k) {
      const Instruction& in = p_.code[k];
      if (in.op == Op::Const) {
        dv[k] = in.value;
      } else if (in.op == Op::Input) {
        dv[k] = x[in.input];
      } else if (!in.paired) {
        const codegen::OpInfo& op = codegen::info(in.op);
        dv[k] = op.value(dv[in.a], op.arity > 1 ? dv[in.b] : 0.0);
        if (in.pair_slot >= 0)
          dv[in.pair_slot] = in.op == Op::Sin ? std::cos(dv[in.a]) : std::sin(dv[in.a]);
      }
    }
  }

  /// The instruction whose operation computes slot K (itself, or its sincos partner).
  int source(int k) const { return p_.code[k].paired ? owner_[k] : k; }

  std::string describe(int k, const std::vector<Interval>& iv,
                       const std::vector<double>& dv) const {
    const Instruction& in = p_.code[k];
    std::string s = format("v%d = %s", k, codegen::info(in.op).name);
    if (in.op == Op::Input) s += " " + p_.inputs[in.input];
    if (in.op != Op::Const && in.op != Op::Input) {
      s += format(" v%d", in.a);
      if (codegen::info(in.op).arity > 1) s += format(" v%d", in.b);
    }
    return s +
           format(": double %a (%.17g), interval %s", dv[k], dv[k], interval_text(iv[k]).c_str());
  }

  /// Slot K's double value leaves its interval (a NaN is allowed only in an unbounded interval).
  static bool misses(Interval i, double v) {
    return !(contains(i, v) || (std::isnan(v) && !is_bounded(i)));
  }

  /// Names the instruction at fault for slot K: the operation and its operands.
  std::string blame(int k, const std::vector<Interval>& iv, const std::vector<double>& dv) const {
    const int src = source(k);
    std::string s = "  instruction: " + describe(k, iv, dv) + "\n";
    if (src != k) s += format("  (computed with v%d by sincos)\n", src);
    const Instruction& in = p_.code[src];
    s += "    operand " + describe(in.a, iv, dv) + "\n";
    if (codegen::info(in.op).arity > 1) s += "    operand " + describe(in.b, iv, dv) + "\n";
    s += "  reproduce: " + std::string(in.pair_slot >= 0 ? "sincos" : codegen::info(in.op).name) +
         " (runtime/numeric/interval.hpp) on the operand interval(s) above; list the instructions "
         "with "
         "safegen generate ... --dump-after sincos\n";
    return s;
  }

  /// Why output OUT missed at X over BOX: the first instruction feeding it whose double value at
  /// X leaves its interval over BOX, or, when there is none, a note that the compiled kernel and
  /// the instruction list disagree.
  std::string locate(const Box& box, const Point& x, int out, Interval kernel_result) const {
    const int n = p_.size();
    std::vector<Interval> iv;
    std::vector<double> dv;
    enclose(box, iv);
    evaluate(x, dv);
    std::vector<char> needed(n, 0);
    needed[p_.outputs[out].slot] = 1;
    for (int k = n - 1; k >= 0; --k) {
      const Instruction& in = p_.code[k];
      if (!needed[k] || in.op == Op::Const || in.op == Op::Input) continue;
      const Instruction& src = p_.code[source(k)];
      needed[source(k)] = 1;
      needed[src.a] = 1;
      if (codegen::info(src.op).arity > 1) needed[src.b] = 1;
    }
    for (int k = 0; k < n; ++k) {
      const Instruction& in = p_.code[k];
      if (needed[k] && in.op != Op::Const && in.op != Op::Input && misses(iv[k], dv[k]))
        return "  first instruction feeding the output that misses its double value:\n" +
               blame(k, iv, dv);
    }
    const Interval walk = iv[p_.outputs[out].slot];
    return "  every instruction's interval over the box contains its double value at the point; "
           "the instruction list gives " +
           interval_text(walk) + " where the compiled kernel gave " + interval_text(kernel_result) +
           (walk == kernel_result ? "\n"
                                  : ": the emitted kernel and the instruction list disagree "
                                    "(emitter bug, or a stale generated/ directory)\n");
  }

 private:
  const Program& p_;
  std::vector<int> owner_;
};

// ---- judging one value ------------------------------------------------------------------------

enum class Verdict { Undefined, NearMiss, Failure };

/// V, the double kernel's value of one output at x, is outside WIDE, the interval kernel's result
/// over a box containing x; THIN is the result on [x, x], which encloses the exact value at x.
/// Undefined when V is NaN where both results are unbounded (the real value may be undefined at
/// x, a division by 0); otherwise a failure, of the near-miss kind when it is consistent with
/// containment of the exact value. Sets WHY for both kinds of failure.
Verdict judge(Interval wide, double v, Interval thin, std::string& why) {
  if (is_empty(wide)) {
    why = "empty (NaN) enclosure";
  } else if (std::isnan(v)) {
    if (!is_bounded(thin) && !is_bounded(wide)) return Verdict::Undefined;
    why = "double value NaN where the " +
          std::string(is_bounded(thin) ? "thin-box enclosure is bounded " + interval_text(thin)
                                       : "enclosure is bounded");
  } else if (is_empty(thin) || !contains(thin, v)) {
    why = "outside the enclosure, and outside the thin-box enclosure " + interval_text(thin) +
          " at the point too";
  } else if (is_empty(intersect(thin, wide))) {
    why = "outside the enclosure, and the thin-box enclosure " + interval_text(thin) +
          " (which contains the exact value) is disjoint from it";
  } else {
    why = "near-miss: outside the enclosure, but inside the thin-box enclosure " +
          interval_text(thin) +
          ", which overlaps it; the double kernel's value must lie in the enclosure (see the top "
          "of the file)";
    return Verdict::NearMiss;
  }
  return Verdict::Failure;
}

// ---- random boxes -----------------------------------------------------------------------------

class Sampler {
 public:
  Sampler(const KernelModel& km, std::mt19937_64& rng) : km_(km), rng_(rng) {}

  double uniform(double a, double b) {
    const double x = a + unit() * (b - a);
    return x < a ? a : (x > b ? b : x);
  }
  /// Uniform in [0, 1), the same sequence with every standard library (unlike
  /// std::uniform_real_distribution).
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1p-53; }
  bool chance(double p) { return unit() < p; }
  int below(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }

  /// A centre state: q within the joint limits (or in [-Q, Q] when Q > 0), qd and qdd in
  /// [-5, 5]; some q snapped to a critical point k*pi/2 of sin and cos, some rates to 0.
  Point centre(double q_span = 0.0) {
    const int n = km_.model.nq();
    Point c(3 * n);
    for (int i = 0; i < n; ++i) {
      double lo = km_.q_range[i].first, hi = km_.q_range[i].second;
      if (q_span > 0.0) lo = -q_span, hi = q_span;
      c[i] = uniform(lo, hi);
      if (chance(0.1)) {
        const int k0 = static_cast<int>(std::ceil(lo / kHalfPi)),
                  k1 = static_cast<int>(std::floor(hi / kHalfPi));
        if (k0 <= k1) c[i] = (k0 + below(k1 - k0 + 1)) * kHalfPi;
      }
    }
    for (int i = n; i < 3 * n; ++i) c[i] = chance(0.05) ? 0.0 : uniform(-5.0, 5.0);
    return c;
  }

  /// A box around a random centre: one width per box drawn log-uniformly from [1e-9, 1], per-input
  /// widths that vary below it in most boxes, some thin or few-ulp-wide inputs, and some inputs
  /// with the centre as a bound.
  Box box(double q_span = 0.0) {
    const Point c = centre(q_span);
    const double w = std::pow(10.0, uniform(-9.0, 0.0));
    const bool vary = chance(0.6);
    Box b(c.size());
    for (size_t i = 0; i < c.size(); ++i) {
      const double r = unit();
      if (r < 0.1) {
        b[i] = Interval(c[i]);
      } else if (r < 0.15) {
        b[i] = Interval(c[i], fp::step_up(c[i], 1 + below(4)));
      } else {
        const double wi = vary ? w * std::pow(10.0, uniform(-4.0, 0.0)) : w;
        if (r < 0.2)  // the centre (perhaps a critical point) as a bound
          b[i] = Interval(c[i], c[i] + wi);
        else if (r < 0.25)
          b[i] = Interval(c[i] - wi, c[i]);
        else
          b[i] = Interval(c[i] - 0.5 * wi, c[i] + 0.5 * wi);
      }
    }
    return b;
  }

  /// A random sub-box of B (each side a random sub-interval, sometimes sharing a bound).
  Box sub_box(const Box& b) {
    Box s(b.size());
    for (size_t i = 0; i < b.size(); ++i) {
      double u = uniform(b[i].lo, b[i].hi), v = uniform(b[i].lo, b[i].hi);
      if (u > v) std::swap(u, v);
      if (chance(0.15)) u = b[i].lo;
      if (chance(0.15)) v = b[i].hi;
      s[i] = Interval(u, v);
    }
    return s;
  }

  /// Points inside B: all lower bounds, all upper bounds, the midpoint, all 2^k corners of k
  /// random non-thin inputs (the others uniform), then points with each input at a bound with
  /// probability 0.2 and uniform otherwise.
  void points(const Box& b, int count, std::vector<Point>& out) {
    out.assign(count, Point(b.size()));
    const int m = static_cast<int>(b.size());
    std::vector<int> wide;
    for (int i = 0; i < m; ++i)
      if (!is_thin(b[i])) wide.push_back(i);
    for (int i = 0; i < m; ++i) {
      const double special[3] = {b[i].lo, b[i].hi, mid(b[i])};
      for (int j = 0; j < std::min(count, 3); ++j) out[j][i] = special[j];
    }
    for (int i = static_cast<int>(wide.size()) - 1; i > 0; --i)
      std::swap(wide[i], wide[below(i + 1)]);
    const int k = std::min<int>(kCornerInputs, static_cast<int>(wide.size()));
    int j = std::min(count, 3);
    for (int corner = 0; corner < (1 << k) && j < count; ++corner, ++j) {
      for (int i = 0; i < m; ++i) out[j][i] = uniform(b[i].lo, b[i].hi);
      for (int c = 0; c < k; ++c)
        out[j][wide[c]] = (corner >> c & 1) ? b[wide[c]].hi : b[wide[c]].lo;
    }
    for (; j < count; ++j)
      for (int i = 0; i < m; ++i) {
        const double r = unit();
        out[j][i] = r < 0.1 ? b[i].lo : (r < 0.2 ? b[i].hi : uniform(b[i].lo, b[i].hi));
      }
  }

 private:
  const KernelModel& km_;
  std::mt19937_64& rng_;
};

// ---- the tests --------------------------------------------------------------------------------

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

class KernelEnclosure : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    entry_ = &entry_named(GetParam());
    km_ = &kernel_model(*entry_);
    seed_ = base_seed();
    // One stream per test and kernel, all from the one printed seed.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a: the same streams everywhere
    for (const char ch : test) h = (h ^ static_cast<unsigned char>(ch)) * 0x100000001b3ULL;
    rng_.seed(seed_ ^ h);
    ASSERT_EQ(static_cast<int>(km_->program.inputs.size()), entry_->inputs);
    ASSERT_EQ(static_cast<int>(km_->program.outputs.size()), entry_->outputs);
    ASSERT_EQ(entry_->inputs, 3 * km_->model.nq());
    // Manifest order: torque[n], base_wrench[6], zmp[1 or 2], tip_position[3], tip_rotation[9],
    // energy[1].
    ASSERT_EQ(entry_->outputs, km_->model.nq() + 6 + (km_->model.planar ? 1 : 2) + 3 + 9 + 1);
    // The argument at the top of the file needs every constant's double inside its enclosure.
    for (int k = 0; k < km_->program.size(); ++k) {
      const Instruction& in = km_->program.code[k];
      if (in.op != Op::Const) continue;
      ASSERT_TRUE(in.lo <= in.value && in.value <= in.hi)
          << format("v%d: %a outside [%a, %a]", k, in.value, in.lo, in.hi);
    }
  }

  std::string context() const {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    return format("kernel %s, seed SAFEMOTION_SEED=0x%" PRIx64 " (--gtest_filter='%s.%s')",
                  entry_->name.c_str(), seed_, t->test_suite_name(), t->name());
  }

  const std::string& output_name(int o) const { return km_->program.outputs[o].name; }

  /// Reports a failure of output O at X against RESULT over BOX (detailed for the first few).
  void report(const std::string& what, const Box& box, const Point& x, int o, double v,
              Interval result, const std::string& why) {
    ++failures_;
    if (failures_ > kMaxReports) return;
    ADD_FAILURE() << what << ": " << context() << "\n  output " << output_name(o) << " (index " << o
                  << "): double value " << format("%a (%.17g)", v, v) << ", interval "
                  << interval_text(result) << " = " << interval_decimal(result) << "\n  " << why
                  << "\n  box (Interval{lo, hi} per input):\n"
                  << box_text(*km_, box) << "  point:\n"
                  << point_text(*km_, x) << ProgramWalk(km_->program).locate(box, x, o, result);
  }

  void values(const Point& x, std::vector<double>& out) const {
    entry_->values(x.data(), out.data());
  }
  void interval(const Box& b, Box& out) const { entry_->interval(b.data(), out.data()); }

  const KernelEntry* entry_ = nullptr;
  const KernelModel* km_ = nullptr;
  std::uint64_t seed_ = 0;
  std::mt19937_64 rng_;
  long failures_ = 0;
};

/// Tests 1-3: random boxes, the double kernel at points inside, near-misses judged by the thin
/// box; one box in eight has its q centres anywhere in [-4 pi, 4 pi] (the trigonometric functions
/// beyond the joint limits: the kernels are defined on all reals).
TEST_P(KernelEnclosure, RandomBoxesContainSampledValues) {
  Sampler sampler(*km_, rng_);
  const long samples = samples_per_kernel();
  const int outs = entry_->outputs;
  long boxes = 0, points = 0, near_misses = 0, undefined = 0, unbounded = 0;
  std::vector<double> rel_width, overestimate;
  Box wide(outs), thin_result(outs);
  std::vector<double> v(outs), sample_lo(outs), sample_hi(outs);
  std::vector<Point> pts;
  while (points < samples) {
    const Box box = sampler.box(boxes % 8 == 7 ? 4 * kPi : 0.0);
    ++boxes;
    interval(box, wide);
    sampler.points(box, static_cast<int>(std::min<long>(kPointsPerBox, samples - points)), pts);
    std::fill(sample_lo.begin(), sample_lo.end(), INFINITY);
    std::fill(sample_hi.begin(), sample_hi.end(), -INFINITY);
    for (const Point& x : pts) {
      ++points;
      values(x, v);
      bool have_thin = false;
      for (int o = 0; o < outs; ++o) {
        sample_lo[o] = std::min(sample_lo[o], v[o]);
        sample_hi[o] = std::max(sample_hi[o], v[o]);
        if (contains(wide[o], v[o])) continue;
        if (!have_thin) {
          interval(Box(x.begin(), x.end()), thin_result);
          have_thin = true;
        }
        std::string why;
        const Verdict verdict = judge(wide[o], v[o], thin_result[o], why);
        if (verdict == Verdict::Undefined) {
          ++undefined;
          continue;
        }
        if (verdict == Verdict::NearMiss) ++near_misses;
        report("containment failure", box, x, o, v[o], wide[o], why);
      }
    }
    for (int o = 0; o < outs; ++o) {
      if (!is_bounded(wide[o])) {
        ++unbounded;
        continue;
      }
      const double w = width(wide[o]), m = mag(wide[o]);
      if (m > 0.0) rel_width.push_back(w / m);
      if (sample_hi[o] > sample_lo[o]) overestimate.push_back(w / (sample_hi[o] - sample_lo[o]));
    }
  }
  EXPECT_EQ(near_misses, 0) << near_misses << " near-misses (reported above); " << context();
  EXPECT_EQ(failures_, 0) << failures_ << " failing values in total; " << context();
  std::printf(
      "[enclosure] %-15s %ld points in %ld boxes, %ld failures (%ld of them near-misses), %ld "
      "undefined values; median relative width %.3g, median width / sampled range %.3g, %ld "
      "unbounded enclosures (seed 0x%" PRIx64 ")\n",
      entry_->name.c_str(), points, boxes, failures_, near_misses, undefined, median(rel_width),
      median(overestimate), unbounded, seed_);
  if (samples < kDefaultSamplesPerKernel)
    std::printf("[enclosure] note: SAFEMOTION_ENCLOSURE_SAMPLES=%ld is below the default %ld\n",
                samples, kDefaultSamplesPerKernel);
}

/// Every instruction, not only the outputs: over a box each instruction's interval contains its
/// double value at every sampled point. An output interval is often so much wider than the range
/// (dependency) that an operation missing part of its range (a sin or cos extremum, say) hides
/// inside it; at the instruction it cannot. Two interval walks are checked: the op table's rules
/// (what folding and the interpreter rely on), and the compiled interval kernel's own operations
/// (kernel_walk.hpp), which is first checked to give the compiled kernel's results; the double
/// walk is first checked to give the double kernel's values.
TEST_P(KernelEnclosure, EveryInstructionContainsSampledValues) {
  Sampler sampler(*km_, rng_);
  const ProgramWalk walk(km_->program);
  const KernelWalk kernel_walk(km_->program);
  const Program& p = km_->program;
  const int outs = entry_->outputs;
  std::vector<Interval> iv, kv;
  std::vector<double> dv, v(outs);
  Box result(outs);
  std::vector<Point> pts;
  // The list must be the one the kernels were compiled from: the same double values, bit for
  // bit, and the kernel walk's interval results, bound for bound (the same operations on the same
  // values in the same order, so its intermediate slots are the compiled kernel's as well). The
  // op-table walk may differ from the compiled kernel, which specialises operations (mul_pos, thin
  // constants); that is counted for information only.
  long differ = 0;
  for (int k = 0; k < 64; ++k) {
    const Box box = sampler.box();
    sampler.points(box, 4, pts);
    walk.enclose(box, iv);
    kernel_walk.enclose(box, kv);
    walk.evaluate(pts[3], dv);
    interval(box, result);
    values(pts[3], v);
    for (int o = 0; o < outs; ++o) {
      const int slot = p.outputs[o].slot;
      differ += iv[slot] == result[o] ? 0 : 1;
      ASSERT_TRUE(dv[slot] == v[o] || (std::isnan(dv[slot]) && std::isnan(v[o])))
          << "the instruction list does not compute what the compiled kernel computes (stale "
             "generated/?): "
          << context() << "\n  output " << output_name(o)
          << format(": list %a, kernel %a", dv[slot], v[o]) << "\n  point:\n"
          << point_text(*km_, pts[3]);
      ASSERT_TRUE(kv[slot] == result[o])
          << "the kernel walk (tests/enclosure/kernel_walk.hpp) does not compute what the compiled "
             "interval kernel computes (interval_emitter.cpp changed, or a stale generated/?): "
          << context() << "\n  output " << output_name(o) << ": walk " << interval_text(kv[slot])
          << ", kernel " << interval_text(result[o]) << "\n  box (Interval{lo, hi} per input):\n"
          << box_text(*km_, box);
    }
  }
  const long samples = std::max<long>(4096, samples_per_kernel() / 4);
  long points = 0, boxes = 0, checked = 0;
  long walk_failures[2] = {0, 0};  // op-table walk, kernel walk
  while (points < samples) {
    const Box box = sampler.box(boxes % 8 == 7 ? 4 * kPi : 0.0);
    ++boxes;
    walk.enclose(box, iv);
    kernel_walk.enclose(box, kv);
    sampler.points(box, static_cast<int>(std::min<long>(64, samples - points)), pts);
    for (const Point& x : pts) {
      ++points;
      walk.evaluate(x, dv);
      for (int k = 0; k < p.size(); ++k) {
        if (p.code[k].op == Op::Const || p.code[k].op == Op::Input) continue;
        ++checked;
        for (int w = 0; w < 2; ++w) {
          const std::vector<Interval>& intervals = w == 0 ? iv : kv;
          if (!ProgramWalk::misses(intervals[k], dv[k])) continue;
          ++walk_failures[w];
          ++failures_;
          if (failures_ > kMaxReports) continue;
          ADD_FAILURE() << "instruction misses its value ("
                        << (w == 0 ? "op-table rules, runtime/numeric/interval.hpp"
                                   : "as the compiled kernel computes it, "
                                     "runtime/numeric/interval_register.hpp")
                        << "): " << context() << "\n"
                        << walk.blame(k, intervals, dv) << "  box (Interval{lo, hi} per input):\n"
                        << box_text(*km_, box) << "  point:\n"
                        << point_text(*km_, x);
        }
      }
    }
  }
  EXPECT_EQ(failures_, 0) << failures_ << " failing values in total; " << context();
  std::printf(
      "[enclosure] %-15s %ld points in %ld boxes, %ld instruction values checked in each of two "
      "walks, %ld failures (op table %ld, compiled kernel %ld); the compiled interval kernel "
      "differs from the op-table walk on %ld of %d results\n",
      entry_->name.c_str(), points, boxes, checked, failures_, walk_failures[0], walk_failures[1],
      differ, 64 * outs);
}

/// Test 4a: the thin box [x, x] contains the double kernel's value at x (the argument at the top
/// of the file: no tolerance is needed).
TEST_P(KernelEnclosure, ThinBoxContainsDoubleValue) {
  Sampler sampler(*km_, rng_);
  const int outs = entry_->outputs;
  const long count = std::max<long>(2048, samples_per_kernel() / 16);
  Box result(outs);
  std::vector<double> v(outs);
  long unbounded = 0;
  double worst_rel = 0.0;
  for (long k = 0; k < count; ++k) {
    const Point x = sampler.centre(k % 8 == 7 ? 4 * kPi : 0.0);
    const Box box(x.begin(), x.end());
    values(x, v);
    interval(box, result);
    for (int o = 0; o < outs; ++o) {
      const Interval r = result[o];
      if (!is_bounded(r)) ++unbounded;
      if (is_bounded(r) && mag(r) > 0.0) worst_rel = std::max(worst_rel, width(r) / mag(r));
      if (contains(r, v[o]) || (std::isnan(v[o]) && !is_bounded(r))) continue;
      report("thin box misses the double value", box, x, o, v[o], r,
             is_empty(r) ? "empty (NaN) enclosure" : "outside the thin-box enclosure");
    }
  }
  EXPECT_EQ(failures_, 0) << failures_ << " failing values in total; " << context();
  std::printf(
      "[enclosure] %-15s %ld thin boxes, %ld failures, worst relative width %.3g, %ld unbounded\n",
      entry_->name.c_str(), count, failures_, worst_rel, unbounded);
}

/// Test 4b: inclusion isotonicity on nested boxes B0 ⊇ B1 ⊇ B2 ⊇ [x, x]: each result contains
/// the next.
TEST_P(KernelEnclosure, NestedBoxesGiveNestedEnclosures) {
  Sampler sampler(*km_, rng_);
  const int outs = entry_->outputs;
  const long count = std::max<long>(1024, samples_per_kernel() / 64);
  Box outer_result(outs), inner_result(outs);
  std::vector<Point> pts;
  for (long k = 0; k < count; ++k) {
    Box outer = sampler.box(k % 8 == 7 ? 4 * kPi : 0.0);
    interval(outer, outer_result);
    for (int level = 0; level < 3; ++level) {
      Box inner;
      if (level < 2) {
        inner = sampler.sub_box(outer);
      } else {
        sampler.points(outer, 4, pts);
        inner.assign(pts[3].begin(), pts[3].end());
      }
      interval(inner, inner_result);
      for (int o = 0; o < outs; ++o) {
        if (contains(outer_result[o], inner_result[o]) && !is_empty(inner_result[o])) continue;
        ++failures_;
        if (failures_ > kMaxReports) continue;
        ADD_FAILURE() << "inner box's enclosure not inside the outer box's: " << context()
                      << "\n  output " << output_name(o) << ": inner "
                      << interval_text(inner_result[o]) << ", outer "
                      << interval_text(outer_result[o]) << "\n  outer box:\n"
                      << box_text(*km_, outer) << "  inner box:\n"
                      << box_text(*km_, inner);
      }
      outer = inner;
      outer_result = inner_result;
    }
  }
  EXPECT_EQ(failures_, 0) << failures_ << " failing values in total; " << context();
  std::printf("[enclosure] %-15s %ld nested chains of 4 boxes, %ld failures\n",
              entry_->name.c_str(), count, failures_);
}

std::vector<std::string> kernel_names() {
  std::vector<std::string> names;
  for (const KernelEntry& e : all_kernels()) names.push_back(e.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(All, KernelEnclosure, ::testing::ValuesIn(kernel_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace safemotion::testing
