#include "codegen/emit/emitters.hpp"

namespace safemotion::codegen {

std::string emit_header(const KernelSource& k) {
  const Program& p = *k.program;
  std::string s = banner(k, "kernel entry points");
  s += "#pragma once\n\n#include \"runtime/numeric/interval.hpp\"\n\n";
  s += "// Inputs, in order:";
  for (size_t i = 0; i < p.inputs.size(); ++i)
    s += (i % 6 == 0 ? "\n//  " : "") + std::string(" ") + p.inputs[i];
  s += "\n// Outputs, in order:";
  for (size_t i = 0; i < p.outputs.size(); ++i)
    s += (i % 6 == 0 ? "\n//  " : "") + std::string(" ") + p.outputs[i].name;
  s += "\n\n";
  s += "enum {\n";
  s += "  " + k.name + "_input_count = " + std::to_string(p.inputs.size()) + ",\n";
  s += "  " + k.name + "_output_count = " + std::to_string(p.outputs.size()) + ",\n";
  s += "};\n\n";
  s += "extern \"C\" {\n";
  s += "const char* " + k.name + "_model_hash(void);\n";
  s += "const char* " + k.name + "_model_text(void);\n";
  s += "void " + k.name + "_values(const double* in, double* out);\n";
  s += "void " + k.name + "_jacobian(const double* in, double* out, double* jacobian);\n";
  s += "void " + k.name + "_interval(const safemotion::Interval* in, safemotion::Interval* out);\n";
  for (int order = 1; order <= kTaylorMaxOrder; ++order)
    s += "void " + k.name + "_taylor" + std::to_string(order) +
         "(const safemotion::Interval* in, safemotion::Interval* out);\n";
  s += "}\n";
  return s;
}

}  // namespace safemotion::codegen
