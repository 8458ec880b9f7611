// From a model reference (a trajectory or problem file's "model" block) to the chain model and
// the compiled kernels that belong to it, matched by the model hash.
#pragma once

#include <string>

#include "frontend/model.hpp"
#include "runtime/kernels/kernel_set.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion {

/// What a command is going to call: a provider builds it before the command's clock starts
/// (what is not asked for is still built on first use).
struct KernelNeeds {
  bool taylor = false;  // the centred or Taylor form
};

/// How a command obtained its kernels, so that compile time is reported apart from solve time.
struct KernelOrigin {
  bool linked = true;  // false: just in time
  double seconds = 0;  // wall time this command spent obtaining them (0 when linked)
  struct Part {
    std::string name;  // "kernels" (values, Jacobian, interval) or "taylor"
    bool from_cache = false;
    double compile_seconds = 0, load_seconds = 0;
  };
  std::vector<Part> parts;  // the parts obtained by this command, just in time
};

struct ModelWithKernels {
  Model model;
  const KernelSet* kernels = nullptr;
  KernelOrigin origin;
};

struct ProvidedKernels {
  const KernelSet* kernels = nullptr;
  KernelOrigin origin;
};

/// Compiles kernels for a model that no linked set matches (runtime/kernels/jit/ registers one, so
/// the runtime does not depend on a compiler). Returns a set that lives as long as the process;
/// throws UserError naming SOURCE when it cannot.
using KernelProvider = ProvidedKernels (*)(const Model& model, const std::string& source,
                                           const KernelNeeds& needs);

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
                                         const std::vector<KernelSet>& available,
                                         const KernelNeeds& needs = {});

/// The first half of load_model_with_kernels: the URDF loaded, the chain built and its joint
/// names checked against the reference (cheap; no kernels looked up or compiled). A joint name
/// that is not valid UTF-8 is a UserError: it could not be written to a JSON file exactly.
Model load_chain_model(const ModelReference& ref, const std::string& base_dir,
                       const std::string& source);

/// The second half: the kernels for MODEL, linked (from AVAILABLE) or from the provider.
ModelWithKernels with_kernels(Model model, const std::string& source,
                              const std::vector<KernelSet>& available,
                              const KernelNeeds& needs = {});

}  // namespace safemotion
