#include <map>
#include <vector>

#include "codegen/emit/emitters.hpp"
#include "codegen/emit/value_statements.hpp"

namespace safemotion::codegen {
namespace {

bool is_atom(const std::string& t) { return t.find_first_of(" +*/(){}") == std::string::npos; }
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

/// d slot / d input: the variable a statement defines for slot `slot` (negated if `neg`),
/// or, when slot < 0, literal text ("1", a local partial such as "v34" or "-v51").
struct Ref {
  int slot = -1;
  bool neg = false;
  std::string text;
};

/// factor * partial of an argument: one term of the chain rule.
struct Term {
  std::string factor;
  Ref d;
};

/// FACTOR * D without a statement: for a factor of 1 or -1, or a literal D whose product with
/// FACTOR is an atom (the cases where the scalar spelling would be a bare name).
Ref times_ref(const std::string& factor, Ref d) {
  if (d.slot < 0) return Ref{-1, false, times(factor, d.text)};
  if (factor == "-1") d.neg = !d.neg;
  return d;
}

/// The chain rule in forward mode over the instruction list, partials of two input directions
/// packed in one SSE2 register wherever their structure is the same.
class Emitter {
 public:
  explicit Emitter(const KernelSource& k) : k_(k), p_(*k.program), deriv_(p_.code.size()) {
    n_in_ = static_cast<int>(p_.inputs.size());
    terms_.resize(p_.code.size());
    packed_.assign(p_.code.size(), std::vector<bool>((n_in_ + 1) / 2, false));
  }

  std::string run() {
    build();
    std::string s = banner(k_, "every output and its Jacobian at one state (forward mode, sparse)");
    s += "#include <cmath>\n\n#include \"" + k_.name + ".h\"\n\n";
    s += "namespace {\ninline double square(double x) { return x * x; }\n";
    s += "// The partials of two input directions, one per lane (a GCC/Clang vector extension).\n";
    s += "typedef double Pair __attribute__((vector_size(16)));\n}  // namespace\n\n";
    s += "extern \"C\" void " + k_.name +
         "_jacobian(const double* in, double* out, double* jacobian) {\n";
    s += "  using std::cos;\n  using std::sin;\n";
    s += value_statements(k_, "double");
    s += partials_;
    s += output_statements(k_);
    // Two directions at a time: their partials die at their Jacobian columns, so few are live
    // at once (node-major order spilled most of them to the stack).
    for (int k0 = 0; k0 < n_in_; k0 += 2) s += direction_pair(k0);
    // Structural zeros one store each (zeroing the whole matrix first, or std::fill_n, costs
    // `rep stos` start-ups: a tenth of the kernel).
    for (int o = 0; o < static_cast<int>(p_.outputs.size()); ++o)
      for (int input = 0; input < n_in_; ++input)
        if (!deriv_[p_.outputs[o].slot].count(input))
          s += "  jacobian[" + std::to_string(o * n_in_ + input) + "] = 0.0;  // d " +
               p_.outputs[o].name + " / d " + p_.inputs[input] + "\n";
    s += "}\n";
    return s;
  }

 private:
  /// Local partials into partials_, chain-rule terms into terms_, and deriv_ for every slot.
  void build() {
    std::vector<int> partner(p_.code.size(), -1);  // the other half of a sin/cos pair
    for (int i = 0; i < p_.size(); ++i)
      if (p_.code[i].pair_slot >= 0) {
        partner[i] = p_.code[i].pair_slot;
        partner[p_.code[i].pair_slot] = i;
      }
    for (int i = 0; i < p_.size(); ++i) {
      const Instruction& in = p_.code[i];
      if (in.op == Op::Const) continue;
      if (in.op == Op::Input) {
        deriv_[i][in.input] = Ref{-1, false, "1"};
        continue;
      }
      const OpInfo& op = info(in.op);
      const std::string a = slot_name(in.a), b = op.arity > 1 ? slot_name(in.b) : "",
                        r = slot_name(i);
      std::map<int, std::vector<Term>> terms;
      for (int j = 0; j < op.arity; ++j) {
        std::string text = substitute(op.partial_cpp[j], a, b, r);
        // d sin = cos, d cos = -sin: the pair already holds the other function.
        if (partner[i] >= 0)
          text = in.op == Op::Sin ? slot_name(partner[i]) : "-" + slot_name(partner[i]);
        if (!is_atom(text) && !(text[0] == '-' && is_atom(text.substr(1)))) {
          const std::string name = "p" + std::to_string(i) + (j == 0 ? "a" : "b");
          partials_ += "  const double " + name + " = " + text + ";\n";
          text = name;
        }
        for (const auto& [input, d] : deriv_[j == 0 ? in.a : in.b])
          terms[input].push_back(Term{text, d});
      }
      for (auto& [input, list] : terms) {
        if (list.size() == 1 &&
            (list[0].factor == "1" || list[0].factor == "-1" ||
             (list[0].d.slot < 0 && is_atom(times(list[0].factor, list[0].d.text))))) {
          deriv_[i][input] = times_ref(list[0].factor, list[0].d);
          continue;
        }
        deriv_[i][input] = Ref{i, false, ""};
        terms_[i][input] = std::move(list);
      }
    }
  }

  /// The scalar variable of d slot / d input (a lane of a Pair if the slot was packed).
  std::string lane(int slot, int input) const {
    const int k0 = input - input % 2;
    if (packed_[slot][input / 2])
      return "e" + std::to_string(slot) + "_" + std::to_string(k0) + "[" +
             std::to_string(input - k0) + "]";
    return "d" + std::to_string(slot) + "_" + std::to_string(input);
  }

  std::string scalar(const Ref& d, int input) const {
    if (d.slot < 0) return d.text;
    return (d.neg ? "-" : "") + lane(d.slot, input);
  }

  std::string pair_of(int slot, int k0) const {
    if (packed_[slot][k0 / 2]) return "e" + std::to_string(slot) + "_" + std::to_string(k0);
    return "Pair{" + lane(slot, k0) + ", " + lane(slot, k0 + 1) + "}";
  }

  /// Both directions' statements of SLOT have the same terms, each on the same argument slot:
  /// one packed statement computes both lanes with the scalar code's operations.
  bool packable(int slot, int k0) const {
    const auto a = terms_[slot].find(k0), b = terms_[slot].find(k0 + 1);
    if (a == terms_[slot].end() || b == terms_[slot].end() || a->second.size() != b->second.size())
      return false;
    for (size_t t = 0; t < a->second.size(); ++t) {
      const Term &x = a->second[t], &y = b->second[t];
      if (x.factor != y.factor || x.d.slot < 0 || x.d.slot != y.d.slot || x.d.neg != y.d.neg)
        return false;
    }
    return true;
  }

  std::string direction_pair(int k0) {
    const bool two = k0 + 1 < n_in_;
    std::string s;
    for (int i = 0; i < p_.size(); ++i) {
      if (two && packable(i, k0)) {
        packed_[i][k0 / 2] = true;
        std::string expr;
        for (const Term& t : terms_[i].at(k0))
          expr = plus(expr, times(t.factor, (t.d.neg ? "-" : "") + pair_of(t.d.slot, k0)));
        s += "  const Pair e" + std::to_string(i) + "_" + std::to_string(k0) + " = " + expr + ";\n";
        continue;
      }
      for (int input = k0; input < k0 + (two ? 2 : 1); ++input) {
        const auto list = terms_[i].find(input);
        if (list == terms_[i].end()) continue;
        std::string expr;
        for (const Term& t : list->second) expr = plus(expr, times(t.factor, scalar(t.d, input)));
        s += "  const double " + lane(i, input) + " = " + expr + ";\n";
      }
    }
    for (int input = k0; input < k0 + (two ? 2 : 1); ++input)
      for (size_t o = 0; o < p_.outputs.size(); ++o) {
        const auto d = deriv_[p_.outputs[o].slot].find(input);
        if (d == deriv_[p_.outputs[o].slot].end()) continue;
        const std::string v = scalar(d->second, input);
        s += "  jacobian[" + std::to_string(o * n_in_ + input) + "] = " + (v == "1" ? "1.0" : v) +
             ";  // d " + p_.outputs[o].name + " / d " + p_.inputs[input] + "\n";
      }
    return s;
  }

  const KernelSource& k_;
  const Program& p_;
  int n_in_ = 0;
  std::string partials_;
  std::vector<std::map<int, Ref>> deriv_;
  std::vector<std::map<int, std::vector<Term>>> terms_;  // slot -> input -> its statement
  std::vector<std::vector<bool>> packed_;                // slot, direction pair
};

}  // namespace

std::string emit_derivative_kernel(const KernelSource& k) { return Emitter(k).run(); }

}  // namespace safemotion::codegen
