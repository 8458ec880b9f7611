#include "codegen/passes/fold_constants.hpp"

#include <cfloat>
#include <cmath>

#include "codegen/passes/rebuild.hpp"

namespace safemotion::codegen {
namespace {

/// The FMA residual tests below are exact only away from underflow. The residual of a product
/// a * b, or of a quotient r = a / b checked as r * b - a, is a multiple of 2^(e_x + e_y - 104)
/// for its two factors x, y (e = ilogb, 52 fraction bits each); when that step is below 2^-1074
/// a nonzero residual, and so an inexact result, can round to 0 in the FMA (1e-160 * 1e-160, or a
/// product or quotient that underflows to 0). With e_x + e_y >= -1022 + 52 = -970 every nonzero
/// residual is a nonzero double (and it is the exact error: Boldo and Daumas' condition), so the
/// test can be trusted. Below that, the result counts as inexact and keeps an outward enclosure.
constexpr int kMinExponentSum = (DBL_MIN_EXP - 1) + (DBL_MANT_DIG - 1);  // -1022 + 52

/// Both nonzero (ilogb(0) is not a number to add) and far enough from underflow.
bool residual_trusted(double x, double y) {
  return x != 0.0 && y != 0.0 && std::ilogb(x) + std::ilogb(y) >= kMinExponentSum;
}

/// True when OP on the doubles A and B is exactly representable as the rounded result R, so
/// the folded constant is thin. Error-free transformations decide it: TwoSum for + and - (exact
/// under underflow too: every sum of doubles is a multiple of 2^-1074), an FMA residual for *, /
/// and squares where it cannot underflow (above); sin and cos only at the exact points sin 0 and
/// cos 0.
bool exact_result(Op op, double a, double b, double r) {
  switch (op) {
    case Op::Neg:
      return true;
    case Op::Add:
    case Op::Sub: {
      const double y = op == Op::Add ? b : -b;
      const double bb = r - a;  // TwoSum(a, y): r + err == a + y exactly
      const double err = (a - (r - bb)) + (y - bb);
      return err == 0.0;
    }
    case Op::Mul:
      if (a == 0.0 || b == 0.0) return true;  // exactly 0
      return residual_trusted(a, b) && std::fma(a, b, -r) == 0.0;
    case Op::Square:
      if (a == 0.0) return true;
      return residual_trusted(a, a) && std::fma(a, a, -r) == 0.0;
    case Op::Div:
      if (b == 0.0) return false;
      if (a == 0.0) return true;  // exactly 0
      return residual_trusted(r, b) && std::fma(r, b, -a) == 0.0;
    case Op::Sin:
      return a == 0.0;
    case Op::Cos:
      return a == 0.0;
    default:
      return false;
  }
}

}  // namespace

Function fold_constants(const Function& f) {
  return rebuild(f, [](Graph& out, const Node& n, NodeId a, NodeId b) -> NodeId {
    const OpInfo& op = info(n.op);
    if (op.arity == 0) return copy_node(out, n, a, b);
    const Node& x = out[a];
    const Node& y = out[op.arity > 1 ? b : a];
    if (!x.is_const() || !y.is_const()) return out.make(n.op, a, b);
    const double nearest = op.value(x.value, y.value);
    // A constant that is not a finite real (a division by zero among the model's constants)
    // stays an operation, so the kernels meet it where it is.
    if (!std::isfinite(nearest)) return out.make(n.op, a, b);
    const bool thin = x.lo == x.hi && y.lo == y.hi;
    if (thin && exact_result(n.op, x.value, y.value, nearest)) return out.constant(nearest);
    const Interval hull = op.enclose(Interval(x.lo, x.hi), Interval(y.lo, y.hi));
    if (!std::isfinite(hull.lo) || !std::isfinite(hull.hi)) return out.make(n.op, a, b);
    return out.constant(nearest, hull.lo, hull.hi);
  });
}

}  // namespace safemotion::codegen
