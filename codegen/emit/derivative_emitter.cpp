#include <map>
#include <vector>

#include "codegen/emit/emitters.hpp"
#include "codegen/emit/value_statements.hpp"

namespace safemotion::codegen {
namespace {

bool is_atom(const std::string& t) { return t.find_first_of(" +*/()") == std::string::npos; }
std::string wrap(const std::string& t) { return is_atom(t) ? t : "(" + t + ")"; }

/// -T, never spelling "--" (a decrement) or a double negation.
std::string negate(const std::string& t) {
  if (t[0] == '-' && is_atom(t.substr(1))) return t.substr(1);
  return "-" + wrap(t);
}

/// P * D where "1" and "-1" are exact units.
std::string times(const std::string& p, const std::string& d) {
  if (d == "1") return p;
  if (p == "1") return d;
  if (d == "-1") return negate(p);
  if (p == "-1") return negate(d);
  return wrap(p) + " * " + wrap(d);
}

std::string plus(const std::string& x, const std::string& y) {
  if (x.empty()) return y;
  if (y.empty()) return x;
  if (y[0] == '-' && is_atom(y.substr(1))) return x + " - " + y.substr(1);
  return x + " + " + y;
}

}  // namespace

std::string emit_derivative_kernel(const KernelSource& k) {
  const Program& p = *k.program;
  const int n_in = static_cast<int>(p.inputs.size());
  // deriv[k]: input index -> the expression (a variable, or "1") for d slot k / d input.
  std::vector<std::map<int, std::string>> deriv(p.code.size());
  std::vector<int> partner(p.code.size(), -1);  // the other half of a sin/cos pair
  for (int i = 0; i < p.size(); ++i)
    if (p.code[i].pair_slot >= 0) {
      partner[i] = p.code[i].pair_slot;
      partner[p.code[i].pair_slot] = i;
    }

  // Local partials first, then the chain rule one input direction at a time: a direction's
  // partials die at its Jacobian column, so few are live at once (node-major order spilled
  // most of them to the stack).
  std::string partials;
  std::vector<std::string> direction(n_in);
  for (int i = 0; i < p.size(); ++i) {
    const Instruction& in = p.code[i];
    if (in.op == Op::Const) continue;
    if (in.op == Op::Input) {
      deriv[i][in.input] = "1";
      continue;
    }
    const OpInfo& op = info(in.op);
    const std::string a = slot_name(in.a), b = op.arity > 1 ? slot_name(in.b) : "",
                      r = slot_name(i);
    std::string partial[2];
    for (int j = 0; j < op.arity; ++j) {
      std::string text = substitute(op.partial_cpp[j], a, b, r);
      // d sin = cos, d cos = -sin: the pair already holds the other function.
      if (partner[i] >= 0)
        text = in.op == Op::Sin ? slot_name(partner[i]) : "-" + slot_name(partner[i]);
      if (!is_atom(text) && !(text[0] == '-' && is_atom(text.substr(1)))) {
        const std::string name = "p" + std::to_string(i) + (j == 0 ? "a" : "b");
        partials += "  const double " + name + " = " + text + ";\n";
        text = name;
      }
      partial[j] = text;
    }
    std::map<int, std::string> terms;
    for (int j = 0; j < op.arity; ++j)
      for (const auto& [input, d] : deriv[j == 0 ? in.a : in.b])
        terms[input] = plus(terms[input], times(partial[j], d));
    for (const auto& [input, expr] : terms) {
      if (is_atom(expr)) {
        deriv[i][input] = expr;
        continue;
      }
      const std::string name = "d" + std::to_string(i) + "_" + std::to_string(input);
      direction[input] += "  const double " + name + " = " + expr + ";\n";
      deriv[i][input] = name;
    }
  }

  std::string s = banner(k, "every output and its Jacobian at one state (forward mode, sparse)");
  s += "#include <cmath>\n\n#include \"" + k.name + ".h\"\n\n";
  s += "namespace {\ninline double square(double x) { return x * x; }\n}  // namespace\n\n";
  s += "extern \"C\" void " + k.name +
       "_jacobian(const double* in, double* out, double* jacobian) {\n";
  s += "  using std::cos;\n  using std::sin;\n";
  s += value_statements(k, "double");
  s += partials;
  s += output_statements(k);
  const int n_out = static_cast<int>(p.outputs.size());
  for (int input = 0; input < n_in; ++input) {
    s += direction[input];
    for (int o = 0; o < n_out; ++o) {
      const auto d = deriv[p.outputs[o].slot].find(input);
      if (d == deriv[p.outputs[o].slot].end()) continue;
      s += "  jacobian[" + std::to_string(o * n_in + input) +
           "] = " + (d->second == "1" ? "1.0" : d->second) + ";  // d " + p.outputs[o].name +
           " / d " + p.inputs[input] + "\n";
    }
  }
  // Structural zeros, one store each (zeroing the whole matrix first, or std::fill_n, costs
  // `rep stos` start-ups: a tenth of the kernel).
  for (int o = 0; o < n_out; ++o)
    for (int input = 0; input < n_in; ++input)
      if (!deriv[p.outputs[o].slot].count(input))
        s += "  jacobian[" + std::to_string(o * n_in + input) + "] = 0.0;  // d " +
             p.outputs[o].name + " / d " + p.inputs[input] + "\n";
  s += "}\n";
  return s;
}

}  // namespace safemotion::codegen
