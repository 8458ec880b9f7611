#include "runtime/kernels/model_kernels.hpp"

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "codegen/model_hash.hpp"
#include "codegen/text_escape.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/errors.hpp"

namespace safemotion {
namespace {

KernelProvider installed_provider = nullptr;

enum class KernelChoice { automatic, linked_only, provider_only };

KernelChoice kernel_choice() {
  const char* v = std::getenv("SAFEMOTION_KERNELS");
  const std::string choice = v ? v : "";
  if (choice.empty() || choice == "auto") return KernelChoice::automatic;
  if (choice == "aot") return KernelChoice::linked_only;
  if (choice == "jit") return KernelChoice::provider_only;
  throw UserError(describe("environment", "SAFEMOTION_KERNELS", "auto, aot or jit", choice));
}

/// True when TEXT can be written to a JSON file and read back as the same bytes: nlohmann's
/// strict dump, the one trajectory and report files are written with, refuses invalid UTF-8.
bool json_exact(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

}  // namespace

void set_kernel_provider(KernelProvider provider) { installed_provider = provider; }

Model load_chain_model(const ModelReference& ref, const std::string& base_dir,
                       const std::string& source) {
  namespace fs = std::filesystem;
  const fs::path urdf =
      fs::path(ref.urdf).is_absolute() ? fs::path(ref.urdf) : fs::path(base_dir) / ref.urdf;
  // Frame names and accepted links go into the trajectory file as well (a problem file's YAML
  // takes any bytes): refused here, before any solve, rather than when the file is written.
  for (const FrameSpec& f : ref.frames)
    for (const std::string* name : {&f.name, &f.parent})
      if (!json_exact(*name))
        throw UserError(describe(source, "frames", "frame and parent names in valid UTF-8",
                                 "\"" + codegen::hex_escaped(*name, "\"\\") + "\"",
                                 "safeplan writes them into JSON files"));
  for (const std::string& link : ref.accept_inertia)
    if (!json_exact(link))
      throw UserError(describe(source, "model.accept_inertia", "link names in valid UTF-8",
                               "\"" + codegen::hex_escaped(link, "\"\\") + "\"",
                               "safeplan writes them into JSON files"));
  Model model = build_chain(load_urdf(urdf.lexically_normal().string()), chain_options(ref));
  // Joint names go into every trajectory and report file, which must read back as the same
  // names; urdfdom accepts any bytes in a name.
  for (const ChainJoint& j : model.joints)
    if (!json_exact(j.name))
      throw UserError(describe(model.urdf_path,
                               "joint \"" + codegen::hex_escaped(j.name, "\"\\") + "\"",
                               "a name in valid UTF-8", "bytes that are not UTF-8",
                               "rename the joint: safeplan writes joint names into JSON files"));
  std::vector<std::string> names;
  for (const ChainJoint& j : model.joints) names.push_back(j.name);
  if (!ref.joints.empty() && names != ref.joints) {
    std::string got;
    for (const std::string& n : names) got += (got.empty() ? "" : ", ") + n;
    throw UserError(describe(source, "model.joints", "the chain's joints in order", got,
                             "the URDF changed since the file was written"));
  }
  return model;
}

ModelWithKernels load_model_with_kernels(const ModelReference& ref, const std::string& base_dir,
                                         const std::string& source,
                                         const std::vector<KernelSet>& available,
                                         const KernelNeeds& needs) {
  return with_kernels(load_chain_model(ref, base_dir, source), source, available, needs);
}

ModelWithKernels with_kernels(Model model, const std::string& source,
                              const std::vector<KernelSet>& available, const KernelNeeds& needs) {
  ModelWithKernels out;
  out.model = std::move(model);
  const KernelChoice choice = kernel_choice();
  const std::string text = codegen::canonical_model_text(out.model);
  const std::string hash = codegen::hash_text(text);
  if (choice != KernelChoice::provider_only) out.kernels = find_kernels(available, hash, text);
  if (!out.kernels && choice != KernelChoice::linked_only && installed_provider) {
    ProvidedKernels provided = installed_provider(out.model, source, needs);
    out.kernels = provided.kernels;
    out.origin = std::move(provided.origin);
  }
  if (!out.kernels) {
    const std::string aot_hint = "build a planner for it with safemotion_add_planner (docs/AOT.md)";
    std::string got = "model hash " + hash + " (no shipped kernel set matches)";
    for (const KernelSet& k : available)
      if (k.model_hash == hash)
        got = "model hash " + hash + " (the shipped kernel set " + k.name +
              " has this hash but was generated from a model with another canonical text)";
    throw UserError(describe(
        source, "model", "a model with compiled kernels", got,
        choice == KernelChoice::linked_only
            ? "SAFEMOTION_KERNELS=aot turns off just-in-time kernels (docs/JIT.md): unset it, or " +
                  aot_hint
            : aot_hint));
  }
  return out;
}

}  // namespace safemotion
