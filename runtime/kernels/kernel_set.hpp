// A compiled kernel set (ahead of time from generated/, or later just in time): the entry
// points safegen emitted for one chain, and the layout of their outputs.
#pragma once

#include <string>
#include <vector>

#include "runtime/numeric/interval.hpp"

namespace safemotion {

using ValuesFn = void (*)(const double* in, double* out);
using JacobianFn = void (*)(const double* in, double* out, double* jacobian);
using SetFn = void (*)(const Interval* in, Interval* out);

inline constexpr int kMaxTaylorOrder = 4;

/// Where each output group sits (safegen's fixed order: torque[n], base_wrench[6], zmp[1 or 2],
/// tip_position[3], tip_rotation[9], energy[1]).
struct OutputLayout {
  int torque = 0, base_wrench = 0, zmp = 0, zmp_count = 0, tip_position = 0, tip_rotation = 0,
      energy = 0;
  int count = 0;
};

struct KernelSet {
  std::string name;
  std::string model_hash;  // of the normalised chain model the kernels were generated from
  std::string model_text;  // that model's canonical text (codegen::canonical_model_text)
  int joints = 0;
  ValuesFn values = nullptr;
  JacobianFn jacobian = nullptr;
  SetFn interval = nullptr;
  SetFn taylor[kMaxTaylorOrder + 1] = {};  // taylor[k]: order k (k >= 1)
  OutputLayout layout;

  int inputs() const { return 3 * joints; }
  int outputs() const { return layout.count; }
};

/// The layout for a chain of JOINTS joints whose kernels have OUTPUTS outputs.
OutputLayout output_layout(int joints, int outputs);

/// The kernel sets linked into this program (generated/; defined in safemotion_shipped).
const std::vector<KernelSet>& shipped_kernels();

/// The set in AVAILABLE generated from the model with this hash and this canonical text, or
/// null. The text is compared in full, so that kernels are never used for another model even if
/// a crafted model shared the hash of theirs.
const KernelSet* find_kernels(const std::vector<KernelSet>& available,
                              const std::string& model_hash, const std::string& model_text);

}  // namespace safemotion
