// Fail closed (issue 12, item 6): a kernel that writes an empty or NaN enclosure can never
// certify, whether every piece is NaN or only one sub-interval piece among many (the hull of the
// pieces must not drop it), through the natural form, the Taylor form (its intersection with the
// natural one must not keep the valid half) and adaptive bisection (its queue must not misorder
// a NaN key). And certification refuses a floating-point environment that cannot support sound
// bounds (runtime/numeric/fp_environment.hpp).
//
// The kernel set is synthetic: one joint, output 0 equal to q, the other outputs 0, poisoned on
// request. Kernels are plain function pointers, so the poison is a global the tests set.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "runtime/bound/interval_bound.hpp"
#include "runtime/numeric/fp_environment.hpp"
#include "runtime/planner/certify.hpp"
#include "runtime/trajectory/trajectory_file.hpp"
#include "tests/runtime/numeric/fp_state_guard.hpp"

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace safemotion::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kOutputs = 1 + 6 + 1 + 3 + 9 + 1;  // one joint, planar (output_layout)
constexpr double kTrigger = 0.37;                // q passes it once, near s = 0.37

enum class Poison {
  None,
  Everywhere,      // output 0 is empty on every box, in both kernels
  WhereQContains,  // ... only on boxes whose q contains kTrigger (one piece in each split)
  LowerBoundOnly,  // ... as [NaN, 1] (a garbage bound, not the canonical empty set)
  NaturalOnly,     // WhereQContains in the interval kernel, the Taylor kernels sound
  TaylorOnly,      // WhereQContains in the Taylor kernels, the interval kernel sound
};
Poison g_poison = Poison::None;

bool poisoned(Interval q, bool taylor) {
  switch (g_poison) {
    case Poison::None:
      return false;
    case Poison::Everywhere:
      return true;
    case Poison::NaturalOnly:
      return !taylor && contains(q, kTrigger);
    case Poison::TaylorOnly:
      return taylor && contains(q, kTrigger);
    default:
      return contains(q, kTrigger);
  }
}

Interval bad() {
  return g_poison == Poison::LowerBoundOnly ? Interval(kNaN, 1.0) : Interval::empty();
}

void values(const double* in, double* out) {
  for (int k = 0; k < kOutputs; ++k) out[k] = 0.0;
  out[0] = in[0];
}

void interval(const Interval* in, Interval* out) {
  for (int k = 0; k < kOutputs; ++k) out[k] = Interval(0.0);
  out[0] = poisoned(in[0], false) ? bad() : in[0];
}

/// Input i's coefficient j at in[i * (K + 1) + j], likewise out: output 0's series is q's.
template <int K>
void taylor(const Interval* in, Interval* out) {
  for (int k = 0; k < kOutputs * (K + 1); ++k) out[k] = Interval(0.0);
  for (int j = 0; j <= K; ++j) out[j] = in[j];
  if (poisoned(in[0], true)) out[K] = bad();  // the remainder's coefficient (over [a, b])
}

KernelSet synthetic_kernels(bool with_taylor) {
  KernelSet k;
  k.name = "synthetic";
  k.joints = 1;
  k.values = values;
  k.interval = interval;
  if (with_taylor) {
    k.taylor[1] = taylor<1>;
    k.taylor[2] = taylor<2>;
    k.taylor[3] = taylor<3>;
    k.taylor[4] = taylor<4>;
  }
  k.layout = output_layout(1, kOutputs);
  return k;
}

/// q(s) = s: the control points are the Greville abscissae of the clamped cubic with knots
/// 0, 1/3, 2/3, 1 (linear precision), so q passes kTrigger at s = 0.37, in interval [1/4, 1/2].
Trajectory ramp() {
  return Trajectory(BSpline(3, 6), 1.0, {{0.0, 1.0 / 9.0, 1.0 / 3.0, 2.0 / 3.0, 8.0 / 9.0, 1.0}});
}

/// g0 = output 0 (signal 3 = 3 * joints), g1 = q itself (never poisoned); both far within limit.
std::vector<Constraint> constraints() {
  return {{"output0_max", "torque", {{{3, 1.0}}, 0.0}, 2.0, std::nullopt},
          {"q_max", "position", {{{0, 1.0}}, 0.0}, 2.0, std::nullopt}};
}

Discretisation safe(const std::string& form, double tol = 0.0) {
  Discretisation d;
  d.intervals = 4;
  d.splits = 16;
  d.form = form;
  d.order = 2;
  d.tol = tol;
  return d;
}

struct PoisonGuard {
  explicit PoisonGuard(Poison p) { g_poison = p; }
  ~PoisonGuard() { g_poison = Poison::None; }
};

std::string describe(const Certificate& c) {
  std::string s = "certified " + std::to_string(c.certified) + ", failure '" + c.failure + "':";
  for (const CertificateEntry& e : c.entries)
    s += "\n  g" + std::to_string(e.constraint) + " on interval " + std::to_string(e.interval) +
         ": bound " + std::to_string(e.bound);
  return s;
}

/// The kernels certify the ramp when nothing is poisoned, by every method used below: the tests
/// that follow then show that the poison alone makes them fail.
void expect_control_certifies(const KernelSet& k) {
  ASSERT_EQ(g_poison, Poison::None);
  const Trajectory t = ramp();
  for (const Discretisation& d : {safe("natural"), safe("natural", 1e-3)}) {
    const Certificate c = certify(k, t, constraints(), d);
    ASSERT_TRUE(c.certified) << describe(c);
  }
  if (k.taylor[2]) {
    ASSERT_TRUE(certify(k, t, constraints(), safe("taylor")).certified);
  }
  ASSERT_TRUE(fine_bounds(k, t, constraints(), {256, 2000}).certified);
}

/// Certification under the current poison: not certified, and every bound of g0 on an interval
/// that reaches a poisoned piece is +inf (only interval 1 of 4, [0.25, 0.5], when POISONED_ONE).
/// g1 is never poisoned and keeps its finite bounds.
void expect_not_certified(const KernelSet& k, const Discretisation& d, bool poisoned_one) {
  const Trajectory t = ramp();
  const Certificate c = certify(k, t, constraints(), d);
  EXPECT_FALSE(c.certified) << describe(c);
  ASSERT_EQ(c.entries.size(), 8u) << describe(c);
  for (const CertificateEntry& e : c.entries) {
    if (e.constraint == 1 || (poisoned_one && e.interval != 1))
      EXPECT_TRUE(e.bound <= e.limit) << describe(c);
    else
      EXPECT_EQ(e.bound, kInf) << describe(c);
  }
}

void expect_fine_bounds_fail(const KernelSet& k) {
  const FineBounds f = fine_bounds(k, ramp(), constraints(), {256, 2000});
  EXPECT_FALSE(f.certified);
  ASSERT_EQ(f.items.size(), 2u);
  EXPECT_EQ(f.items[0].bound, kInf);
  EXPECT_TRUE(f.items[1].bound <= 2.0);
}

/// The bounders directly: uniform gives the entire line for g0, adaptive an upper bound of +inf.
void expect_bounders_entire(const KernelSet& k, Form form) {
  const Trajectory t = ramp();
  const InputEnclosures inputs(t);
  IntervalBounder bounder(k, inputs);
  BoundSettings s;
  s.form = form;
  s.splits = 64;
  const std::vector<Bound> b = bounder.uniform({constraints()[0].g}, 0.0, 1.0, s);
  EXPECT_TRUE(is_entire(b[0].enclosure)) << b[0].enclosure.lo << " " << b[0].enclosure.hi;
  const IntervalBounder::Adaptive a = bounder.adaptive(constraints()[0].g, 0.0, 1.0, s, 0.0, 2.0);
  EXPECT_EQ(a.upper, kInf);
  const IntervalBounder::Adaptive a2 =
      bounder.adaptive(constraints()[0].g, 0.0, 1.0, s, 1e-3, -kInf, 5000);
  EXPECT_EQ(a2.upper, kInf);
}

TEST(FailClosed, EmptyEverywhereNeverCertifies) {
  const KernelSet k = synthetic_kernels(true);
  expect_control_certifies(k);
  const PoisonGuard poison(Poison::Everywhere);
  for (const Discretisation& d : {safe("natural"), safe("natural", 1e-3), safe("taylor")})
    expect_not_certified(k, d, false);
  expect_fine_bounds_fail(k);
  expect_bounders_entire(k, Form::Natural);
  expect_bounders_entire(k, Form::Taylor);
}

TEST(FailClosed, OneEmptyPieceNeverCertifies) {
  for (const bool with_taylor : {false, true}) {
    SCOPED_TRACE(with_taylor ? "with Taylor kernels" : "natural kernels only");
    const KernelSet k = synthetic_kernels(with_taylor);
    expect_control_certifies(k);
    const PoisonGuard poison(Poison::WhereQContains);
    expect_not_certified(k, safe("natural"), true);
    expect_not_certified(k, safe("natural", 1e-3), true);
    if (with_taylor) expect_not_certified(k, safe("taylor"), true);
    expect_fine_bounds_fail(k);
    expect_bounders_entire(k, Form::Natural);
  }
}

TEST(FailClosed, OneNaNBoundNeverCertifies) {
  const KernelSet k = synthetic_kernels(false);
  expect_control_certifies(k);
  const PoisonGuard poison(Poison::LowerBoundOnly);  // [NaN, 1]: the upper bound looks fine
  expect_not_certified(k, safe("natural"), true);
  expect_not_certified(k, safe("natural", 1e-3), true);
  expect_fine_bounds_fail(k);
  expect_bounders_entire(k, Form::Natural);
}

TEST(FailClosed, EmptyNaturalFormIsNotRescuedByTaylor) {
  const KernelSet k = synthetic_kernels(true);
  expect_control_certifies(k);
  const PoisonGuard poison(Poison::NaturalOnly);
  expect_not_certified(k, safe("taylor"), true);
  expect_fine_bounds_fail(k);
  expect_bounders_entire(k, Form::Taylor);
}

TEST(FailClosed, EmptyTaylorFormIsNotRescuedByNatural) {
  const KernelSet k = synthetic_kernels(true);
  expect_control_certifies(k);
  const PoisonGuard poison(Poison::TaylorOnly);
  expect_not_certified(k, safe("taylor"), true);
  expect_fine_bounds_fail(k);
  expect_bounders_entire(k, Form::Taylor);
}

// ---- the floating-point environment ------------------------------------------------------------

using safemotion::testing::FpStateGuard;

TEST(FailClosed, CertifyRefusesDirectedRounding) {
  const KernelSet k = synthetic_kernels(true);
  expect_control_certifies(k);
  const Trajectory t = ramp();
  Certificate c;
  {
    const FpStateGuard guard;
    ASSERT_EQ(std::fesetround(FE_UPWARD), 0);
    c = certify(k, t, constraints(), safe("natural"));
  }
  EXPECT_FALSE(c.certified);
  EXPECT_NE(c.failure.find("certify: the floating-point environment"), std::string::npos)
      << c.failure;
  EXPECT_NE(c.failure.find("rounding mode is upward"), std::string::npos) << c.failure;
}

#if defined(__x86_64__)
TEST(FailClosed, CertifyRefusesFlushToZero) {
  const KernelSet k = synthetic_kernels(true);
  expect_control_certifies(k);
  const Trajectory t = ramp();
  Certificate c;
  {
    const FpStateGuard guard;
    _mm_setcsr(_mm_getcsr() | 0x8000u);  // FTZ
    c = certify(k, t, constraints(), safe("natural"));
  }
  EXPECT_FALSE(c.certified);
  EXPECT_NE(c.failure.find("flush-to-zero is on (MXCSR FTZ)"), std::string::npos) << c.failure;
}

TEST(FailClosed, VerifyRefusesDenormalsAreZero) {
  const std::string path = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/reference_step.json";
  const TrajectoryDocument doc = read_trajectory_file(path);
  const ModelWithKernels mk = load_model_with_kernels(
      doc.model, std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3", path, shipped_kernels());
  const FpStateGuard guard;
  _mm_setcsr(_mm_getcsr() | 0x0040u);  // DAZ
  try {
    verify_trajectory(doc, mk, path, 1000);
    ADD_FAILURE() << "verify_trajectory accepted DAZ";
  } catch (const FpEnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("verify: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("denormals-are-zero is on (MXCSR DAZ)"), std::string::npos)
        << e.what();
  }
}
#endif

}  // namespace
}  // namespace safemotion::planner
