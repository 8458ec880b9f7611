#include "codegen/emit/emitters.hpp"
#include "codegen/emit/value_statements.hpp"

namespace safemotion::codegen {

std::string value_statements(const KernelSource& k, const std::string& type) {
  const Program& p = *k.program;
  std::string s;
  for (int i = 0; i < p.size(); ++i) {
    const Instruction& in = p.code[i];
    const std::string v = slot_name(i);
    switch (in.op) {
      case Op::Const:
        s += "  const " + type + " " + v + " = " + hex_literal(in.value) + ";  // " +
             decimal(in.value) + "\n";
        break;
      case Op::Input:
        s += "  const " + type + " " + v + " = in[" + std::to_string(in.input) + "];  // " +
             input_comment(k, in.input) + "\n";
        break;
      default: {
        if (in.paired) break;
        const OpInfo& op = info(in.op);
        const std::string a = slot_name(in.a), b = op.arity > 1 ? slot_name(in.b) : "";
        s += "  const " + type + " " + v + " = " + substitute(op.value_cpp, a, b) + ";\n";
        if (in.pair_slot >= 0)
          s += "  const " + type + " " + slot_name(in.pair_slot) + " = " +
               substitute(info(in.op == Op::Sin ? Op::Cos : Op::Sin).value_cpp, a, b) + ";\n";
      }
    }
  }
  return s;
}

std::string output_statements(const KernelSource& k) {
  const Program& p = *k.program;
  std::string s;
  for (size_t o = 0; o < p.outputs.size(); ++o)
    s += "  out[" + std::to_string(o) + "] = " + slot_name(p.outputs[o].slot) + ";  // " +
         output_comment(k, static_cast<int>(o)) + "\n";
  return s;
}

std::string emit_double_kernel(const KernelSource& k) {
  std::string s = banner(k, "every output at one state, in double");
  s += "#include <cmath>\n\n#include \"" + k.name + ".h\"\n\n";
  s += "namespace {\ninline double square(double x) { return x * x; }\n}  // namespace\n\n";
  s += "extern \"C\" const char* " + k.name + "_model_hash(void) { return \"" + k.input_hash +
       "\"; }\n\n";
  s += "// The canonical model text the hash is computed from (codegen/model_hash.cpp): the\n"
       "// kernels are used for a model only when both are the model's own.\n";
  s += "extern \"C\" const char* " + k.name + "_model_text(void) {\n";
  s += "  static const char* const pieces[] = {\n";
  s += string_literal_lines(k.model_text, "      ");
  s += "  };\n";
  // Joined into static storage, not a std::string: code compiled just in time never runs its
  // static destructors, and a heap block only JIT memory points to is a leak to LeakSanitizer.
  s += "  static char text[" + std::to_string(k.model_text.size() + 1) + "];\n";
  s += "  static const bool joined = [] {\n";
  s += "    char* at = text;\n";
  s += "    for (const char* piece : pieces)\n";
  s += "      while (*piece != 0) *at++ = *piece++;\n";
  s += "    *at = 0;\n";
  s += "    return true;\n";
  s += "  }();\n";
  s += "  (void)joined;\n";
  s += "  return text;\n";
  s += "}\n\n";
  s += "extern \"C\" void " + k.name + "_values(const double* in, double* out) {\n";
  s += "  using std::cos;\n  using std::sin;\n";
  s += value_statements(k, "double");
  s += output_statements(k);
  s += "}\n";
  return s;
}

}  // namespace safemotion::codegen
