// Constant folding keeps an enclosure of the exact real result (codegen/passes/fold_constants.hpp)
// where a product, square or quotient of constants underflows: the FMA residual that decides
// whether a result is exact underflows itself there (the exact result is subnormal, or rounds to
// 0), and a folded constant taken for exact would be a thin interval that misses the real value.
// MPFR gives the exact product (256 bits hold it) and directed bounds of the quotient.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cstdio>
#include <string>
#include <vector>

#include "codegen/ir/graph.hpp"
#include "codegen/passes/fold_constants.hpp"

namespace safemotion::codegen {
namespace {

constexpr mpfr_prec_t kPrecision = 256;

/// An MPFR number that frees itself.
struct Real {
  mpfr_t v;
  Real() { mpfr_init2(v, kPrecision); }
  explicit Real(double x) : Real() { mpfr_set_d(v, x, MPFR_RNDN); }  // exact
  ~Real() { mpfr_clear(v); }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
};

/// One folded constant: OP applied to constants A and B (B unused for Square), or, when CHAIN is
/// set, the product of that result with CHAIN (a folded constant used again).
struct Case {
  Op op;
  double a, b;
  double chain = 0.0;
};

std::string text(const Case& c) {
  char buf[160];
  if (c.op == Op::Square)
    std::snprintf(buf, sizeof buf, "square(%a)", c.a);
  else
    std::snprintf(buf, sizeof buf, "%s(%a, %a)", info(c.op).name, c.a, c.b);
  std::string s = buf;
  if (c.chain != 0.0) {
    std::snprintf(buf, sizeof buf, " * %a", c.chain);
    s += buf;
  }
  return s;
}

/// Folds the case and returns the constant node it became.
Node folded(const Case& c) {
  Function f;
  const NodeId a = f.graph.constant(c.a);
  const NodeId b = f.graph.constant(c.b);
  NodeId r = c.op == Op::Square ? f.graph.make(Op::Square, a) : f.graph.make(c.op, a, b);
  if (c.chain != 0.0) r = f.graph.make(Op::Mul, r, f.graph.constant(c.chain));
  f.outputs.push_back({"y", "y", r});
  const Function g = fold_constants(f);
  return g.graph[g.outputs[0].node];
}

/// [lo, hi] of the exact real value of the case, as MPFR numbers rounded outward.
void exact(const Case& c, Real& lo, Real& hi) {
  const Real a(c.a), b(c.b);
  for (int side = 0; side < 2; ++side) {
    Real& out = side == 0 ? lo : hi;
    const mpfr_rnd_t rnd = side == 0 ? MPFR_RNDD : MPFR_RNDU;
    switch (c.op) {
      case Op::Mul:
        mpfr_mul(out.v, a.v, b.v, rnd);  // exact at 256 bits
        break;
      case Op::Square:
        mpfr_sqr(out.v, a.v, rnd);
        break;
      case Op::Div:
        mpfr_div(out.v, a.v, b.v, rnd);
        break;
      default:
        FAIL() << "no oracle for " << info(c.op).name;
    }
    if (c.chain != 0.0) {
      const Real k(c.chain);
      mpfr_mul(out.v, out.v, k.v, rnd);  // exact for a product (two 53-bit factors more)
    }
  }
}

std::string decimal(const Real& x) {
  char* p = nullptr;
  if (mpfr_asprintf(&p, "%.30Rg", x.v) < 0) return "?";
  std::string s = p;
  mpfr_free_str(p);
  return s;
}

void expect_enclosed(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    const Node n = folded(c);
    ASSERT_TRUE(n.is_const()) << text(c) << " was not folded";
    Real lo, hi;
    exact(c, lo, hi);
    EXPECT_TRUE(mpfr_cmp_d(lo.v, n.lo) >= 0 && mpfr_cmp_d(hi.v, n.hi) <= 0)
        << text(c) << ": folded to [" << std::hexfloat << n.lo << ", " << n.hi << "] (nearest "
        << n.value << "), which misses the exact value in " << decimal(lo) << " .. " << decimal(hi);
    EXPECT_TRUE(n.lo <= n.value && n.value <= n.hi) << text(c) << ": nearest outside enclosure";
  }
}

TEST(FoldEnclosure, UnderflowingProductsAreEnclosed) {
  expect_enclosed({
      {Op::Mul, 1e-160, 1e-160},          // exact 1e-320 is subnormal: RN loses bits
      {Op::Mul, -1e-160, 1e-160},         // the same, negative
      {Op::Mul, 0x1p-1074, 0.5},          // exact 2^-1075 rounds to 0 (ties to even)
      {Op::Mul, 0x1p-1074, 0.75},         // exact 0.75 * 2^-1074 rounds to 2^-1074
      {Op::Mul, 1e-200, 1e-200},          // underflows to 0
      {Op::Mul, 3e-170, 7e-150},          // subnormal, inexact
      {Op::Mul, 1e-160, 1e-160, 1e300},   // the rounded subnormal scaled back up: 1e-20
      {Op::Mul, 0x1p-1074, 0.5, 0x1p60},  // a lost 2^-1075, scaled
  });
}

TEST(FoldEnclosure, UnderflowingSquaresAreEnclosed) {
  expect_enclosed({
      {Op::Square, 1e-160, 0.0},         // 1e-320, subnormal
      {Op::Square, 0x1p-538, 0.0},       // 2^-1076 rounds to 0
      {Op::Square, 0x1.8p-537, 0.0},     // 2.25 * 2^-1074, inexact subnormal
      {Op::Square, 1e-160, 0.0, 1e300},  // scaled back up
  });
}

TEST(FoldEnclosure, UnderflowingQuotientsAreEnclosed) {
  expect_enclosed({
      {Op::Div, 0x1p-1074, 1.0 + 0x1p-52},          // rounds up to 2^-1074; residual 2^-1126
      {Op::Div, 0x1.8p-1073, 1.5 + 0x1p-52},        // 2^-1073 - tiny
      {Op::Div, 1e-300, 1e10},                      // tiny / large: subnormal
      {Op::Div, 5e-324, 3.0},                       // rounds to 0
      {Op::Div, 1e-300, 1e300},                     // underflows to 0
      {Op::Div, 0x1p-1074, 1.0 + 0x1p-52, 0x1p80},  // scaled back up
  });
}

TEST(FoldEnclosure, ExactResultsStayThin) {
  // Away from underflow the residual test is exact, so exact results are thin constants.
  const std::vector<Case> exact_cases = {{Op::Mul, 1.5, 2.0},    {Op::Mul, 0x1p-500, 0x1p-400},
                                         {Op::Div, 6.0, 3.0},    {Op::Square, 0x1p-400, 0.0},
                                         {Op::Mul, 0.0, 1e-300}, {Op::Div, 0.0, 1e-300}};
  for (const Case& c : exact_cases) {
    const Node n = folded(c);
    ASSERT_TRUE(n.is_const()) << text(c);
    EXPECT_TRUE(n.lo == n.value && n.hi == n.value)
        << text(c) << std::hexfloat << ": [" << n.lo << ", " << n.hi << "]";
  }
}

}  // namespace
}  // namespace safemotion::codegen
