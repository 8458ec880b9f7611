// From a model reference (a trajectory or problem file's "model" block) to the chain model and
// the compiled kernels that belong to it, matched by the model hash.
#pragma once

#include <string>

#include "frontend/model.hpp"
#include "runtime/kernels/kernel_set.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion {

struct ModelWithKernels {
  Model model;
  const KernelSet* kernels = nullptr;
};

/// Compiles kernels for a model that no linked set matches (runtime/kernels/jit/ registers one, so
/// the runtime does not depend on a compiler). Returns a set that lives as long as the process;
/// throws UserError naming SOURCE when it cannot.
using KernelProvider = const KernelSet* (*)(const Model& model, const std::string& source);

/// Installs the fallback load_model_with_kernels uses (null removes it).
void set_kernel_provider(KernelProvider provider);

/// Loads the URDF (a relative path is taken relative to BASE_DIR), builds the chain, checks the
/// joint names against the reference, and finds in AVAILABLE the kernels generated from that
/// model, or else asks the installed provider. The environment variable SAFEMOTION_KERNELS
/// chooses: "auto" (default: linked first, then the provider), "aot" (linked only) or "jit"
/// (the provider only, to exercise it on a model whose kernels are linked). Throws UserError
/// naming SOURCE when any step fails.
ModelWithKernels load_model_with_kernels(const ModelReference& ref, const std::string& base_dir,
                                         const std::string& source,
                                         const std::vector<KernelSet>& available);

/// The first half of load_model_with_kernels: the URDF loaded, the chain built and its joint
/// names checked against the reference (cheap; no kernels looked up or compiled). A joint name
/// that is not valid UTF-8 is a UserError: it could not be written to a JSON file exactly.
Model load_chain_model(const ModelReference& ref, const std::string& base_dir,
                       const std::string& source);

/// The second half: the kernels for MODEL, linked (from AVAILABLE) or from the provider.
ModelWithKernels with_kernels(Model model, const std::string& source,
                              const std::vector<KernelSet>& available);

}  // namespace safemotion
