#include "codegen/emit/emitters.hpp"

namespace safemotion::codegen {
namespace {

bool thin_const(const Instruction& in) { return in.op == Op::Const && in.lo == in.hi; }

/// How a set-valued kernel spells its value type: Interval, or a Taylor series of intervals.
struct SetStyle {
  std::string value;   // "Interval" or "Series<K>"
  std::string sincos;  // the struct sincos() returns
  std::string lift;    // turns an Interval expression into the value type, "{a}" if the same
};

// Specialisations the generator can make because it knows the graph: thin constants stay
// doubles (set-double arithmetic, no widening of the constant), a product with a constant of
// known sign needs no sign test (mul_pos/mul_neg), x*x is a square (never below 0), and a sin
// and cos of the same argument share one sincos.
std::string set_statements(const KernelSource& k, const SetStyle& style) {
  const Program& p = *k.program;
  std::string s;
  for (int i = 0; i < p.size(); ++i) {
    const Instruction& in = p.code[i];
    const std::string v = slot_name(i);
    if (in.op == Op::Const) {
      if (thin_const(in))
        s += "  const double " + v + " = " + hex_literal(in.value) + ";  // " + decimal(in.value) +
             "\n";
      else
        s += "  const " + style.value + " " + v + " = " +
             substitute(style.lift,
                        "Interval(" + hex_literal(in.lo) + ", " + hex_literal(in.hi) + ")", "") +
             ";  // [" + decimal(in.lo) + ", " + decimal(in.hi) + "]\n";
      continue;
    }
    if (in.op == Op::Input) {
      s += "  const " + style.value + " " + v + " = in[" + std::to_string(in.input) + "];  // " +
           input_comment(k, in.input) + "\n";
      continue;
    }
    if (in.paired) continue;
    const OpInfo& op = info(in.op);
    std::string a = slot_name(in.a), b = op.arity > 1 ? slot_name(in.b) : "";
    // Folding leaves an operation on constants only where its result is not finite: evaluate
    // it in sets all the same, so it is never a plain double operation.
    if (thin_const(p.code[in.a]) && (op.arity == 1 || thin_const(p.code[in.b])))
      a = substitute(style.lift, "Interval(" + a + ")", "");
    if (in.pair_slot >= 0) {
      const std::string sc = "sc" + std::to_string(i);
      const int sin_slot = in.op == Op::Sin ? i : in.pair_slot,
                cos_slot = in.op == Op::Sin ? in.pair_slot : i;
      s += "  const " + style.sincos + " " + sc + " = sincos(" + a + ");\n";
      s += "  const " + style.value + " " + slot_name(sin_slot) + " = " + sc + ".sin;\n";
      s += "  const " + style.value + " " + slot_name(cos_slot) + " = " + sc + ".cos;\n";
      continue;
    }
    std::string expr = substitute(op.value_cpp, a, b);
    if (in.op == Op::Mul && a == slot_name(in.a)) {
      const bool a_const = thin_const(p.code[in.a]), b_const = thin_const(p.code[in.b]);
      if (a_const != b_const) {
        const Instruction& c = p.code[a_const ? in.a : in.b];
        const std::string x = a_const ? b : a, cname = a_const ? a : b;
        expr = (c.value > 0 ? "mul_pos(" : "mul_neg(") + x + ", " + cname + ")";
      }
    }
    s += "  const " + style.value + " " + v + " = " + expr + ";\n";
  }
  for (size_t o = 0; o < p.outputs.size(); ++o) {
    const std::string src = slot_name(p.outputs[o].slot);
    const bool is_double = thin_const(p.code[p.outputs[o].slot]);
    s += "  out[" + std::to_string(o) +
         "] = " + (is_double ? substitute(style.lift, "Interval(" + src + ")", "") : src) +
         ";  // " + output_comment(k, static_cast<int>(o)) + "\n";
  }
  return s;
}

}  // namespace

std::string emit_interval_kernel(const KernelSource& k) {
  std::string s = banner(k, "natural interval inclusion of every output over a box of states");
  s += "#include \"" + k.name + ".h\"\n#include \"runtime/numeric/interval_register.hpp\"\n\n";
  s += "using safemotion::Interval;\nusing safemotion::IntervalReg;\n\n";
  s += "extern \"C\" void " + k.name + "_interval(const Interval* in, Interval* out) {\n";
  // Intervals stay in register form (lo, -hi) between operations (interval_register.hpp).
  s += set_statements(k, {"IntervalReg", "safemotion::SinCosReg", "{a}"});
  s += "}\n";
  return s;
}

std::string emit_taylor_kernel(const KernelSource& k) {
  std::string s =
      banner(k, "truncated Taylor series in time of every output, interval coefficients");
  s += "#include \"" + k.name + ".h\"\n#include \"runtime/numeric/taylor.hpp\"\n\n";
  s += "using safemotion::Interval;\n\n";
  s += "namespace {\n\n";
  s += "using namespace safemotion::taylor;\n\n";
  s += "template <int K>\nvoid taylor(const Series<K>* in, Series<K>* out) {\n";
  s += set_statements(k, {"Series<K>", "SeriesSinCos<K>", "constant<K>({a})"});
  s += "}\n\n";
  s += "/// The flat layout of the entry points: input i's coefficient j at in[i * (K + 1) + j].\n";
  s += "template <int K>\nvoid taylor_flat(const Interval* in, Interval* out) {\n";
  s += "  Series<K> x[" + std::to_string(k.program->inputs.size()) + "], y[" +
       std::to_string(k.program->outputs.size()) + "];\n";
  s += "  for (int i = 0; i < " + std::to_string(k.program->inputs.size()) +
       "; ++i)\n    for (int j = 0; j <= K; ++j) x[i][j] = in[i * (K + 1) + j];\n";
  s += "  taylor<K>(x, y);\n";
  s += "  for (int i = 0; i < " + std::to_string(k.program->outputs.size()) +
       "; ++i)\n    for (int j = 0; j <= K; ++j) out[i * (K + 1) + j] = y[i][j];\n";
  s += "}\n\n}  // namespace\n\n";
  for (int order = 1; order <= kTaylorMaxOrder; ++order)
    s += "extern \"C\" void " + k.name + "_taylor" + std::to_string(order) +
         "(const Interval* in, Interval* out) { taylor_flat<" + std::to_string(order) +
         ">(in, out); }\n";
  return s;
}

}  // namespace safemotion::codegen
