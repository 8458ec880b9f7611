#include "runtime/kernels/kernel_set.hpp"

#include <stdexcept>

namespace safemotion {

OutputLayout output_layout(int joints, int outputs) {
  OutputLayout l;
  l.torque = 0;
  l.base_wrench = joints;
  l.zmp = joints + 6;
  l.zmp_count = outputs - joints - 6 - 3 - 9 - 1;
  if (l.zmp_count != 1 && l.zmp_count != 2)
    throw std::logic_error("output_layout: " + std::to_string(outputs) + " outputs do not fit " +
                           std::to_string(joints) + " joints");
  l.tip_position = l.zmp + l.zmp_count;
  l.tip_rotation = l.tip_position + 3;
  l.energy = l.tip_rotation + 9;
  l.count = outputs;
  return l;
}

const KernelSet* find_kernels(const std::vector<KernelSet>& available,
                              const std::string& model_hash, const std::string& model_text) {
  for (const KernelSet& k : available)
    if (k.model_hash == model_hash && k.model_text == model_text) return &k;
  return nullptr;
}

}  // namespace safemotion
