// The instruction list evaluated the way the emitted interval kernel evaluates it, slot by slot,
// for tests/enclosure/test_kernel_enclosure.cpp. The compiled kernel returns only its outputs;
// this walk returns every slot, computed by the same operations the kernel calls
// (codegen/emit/interval_emitter.cpp, set_statements): IntervalReg values, thin constants kept as
// doubles (so set-double operations), a product with one thin constant as mul_pos or mul_neg by
// its sign, operations on thin constants only lifted to Interval, and sin and cos of one argument
// from one sincos. The test checks that the walk's outputs equal the compiled kernel's; since both
// perform the same operations on the same values in the same order, every intermediate slot is
// then the compiled kernel's too, and per-instruction containment can be checked on it.
#pragma once

#include <stdexcept>
#include <vector>

#include "codegen/ir/ops.hpp"
#include "codegen/ir/program.hpp"
#include "runtime/numeric/interval_register.hpp"

namespace safemotion::testing {

class KernelWalk {
 public:
  explicit KernelWalk(const codegen::Program& p) : p_(p) {}

  /// Every slot's interval over BOX (Program::inputs order), as the compiled kernel computes it.
  void enclose(const std::vector<Interval>& box, std::vector<Interval>& iv) const {
    using codegen::Op;
    const int n = p_.size();
    std::vector<IntervalReg> reg(n);
    std::vector<double> dbl(n, 0.0);
    iv.resize(n);
    for (int k = 0; k < n; ++k) {
      const codegen::Instruction& in = p_.code[k];
      if (in.op == Op::Const) {
        if (thin_const(k))
          dbl[k] = in.value;
        else
          reg[k] = Interval(in.lo, in.hi);
      } else if (in.op == Op::Input) {
        reg[k] = box[in.input];
      } else if (!in.paired) {
        const codegen::OpInfo& op = codegen::info(in.op);
        const bool lifted = thin_const(in.a) && (op.arity == 1 || thin_const(in.b));
        if (in.pair_slot >= 0) {
          SinCosReg sc;
          if (lifted) {
            const SinCos s = sincos(Interval(dbl[in.a]));
            sc = {s.sin, s.cos};
          } else {
            sc = sincos(reg[in.a]);
          }
          reg[k] = in.op == Op::Sin ? sc.sin : sc.cos;
          reg[in.pair_slot] = in.op == Op::Sin ? sc.cos : sc.sin;
        } else if (lifted) {
          const Interval a(dbl[in.a]);
          reg[k] = op.arity == 1 ? unary(in.op, a) : binary(in.op, a, dbl[in.b]);
        } else if (op.arity == 1) {
          reg[k] = unary(in.op, reg[in.a]);
        } else if (in.op == Op::Mul && thin_const(in.a) != thin_const(in.b)) {
          const int c = thin_const(in.a) ? in.a : in.b, x = thin_const(in.a) ? in.b : in.a;
          reg[k] = p_.code[c].value > 0 ? mul_pos(reg[x], dbl[c]) : mul_neg(reg[x], dbl[c]);
        } else if (thin_const(in.a)) {
          reg[k] = binary(in.op, dbl[in.a], reg[in.b]);
        } else if (thin_const(in.b)) {
          reg[k] = binary(in.op, reg[in.a], dbl[in.b]);
        } else {
          reg[k] = binary(in.op, reg[in.a], reg[in.b]);
        }
      }
    }
    for (int k = 0; k < n; ++k) iv[k] = thin_const(k) ? Interval(dbl[k]) : Interval(reg[k]);
  }

 private:
  bool thin_const(int k) const {
    const codegen::Instruction& in = p_.code[k];
    return in.op == codegen::Op::Const && in.lo == in.hi;
  }

  template <class A>
  static IntervalReg unary(codegen::Op op, A a) {
    switch (op) {
      case codegen::Op::Neg:
        return -a;
      case codegen::Op::Square:
        return square(a);
      case codegen::Op::Sin:
        return sin(a);
      case codegen::Op::Cos:
        return cos(a);
      default:
        throw std::logic_error("KernelWalk: not a unary operation");
    }
  }

  template <class A, class B>
  static IntervalReg binary(codegen::Op op, A a, B b) {
    switch (op) {
      case codegen::Op::Add:
        return a + b;
      case codegen::Op::Sub:
        return a - b;
      case codegen::Op::Mul:
        return a * b;
      case codegen::Op::Div:
        return a / b;
      default:
        throw std::logic_error("KernelWalk: not a binary operation");
    }
  }

  const codegen::Program& p_;
};

}  // namespace safemotion::testing
