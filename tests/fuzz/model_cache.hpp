// The chain models (and their kernels) the problem and trajectory harnesses build, kept between
// inputs. Loading a URDF and building its chain costs far more than reading a problem or a
// trajectory file, and fuzz_urdf_chain covers it; a model reference that loaded once loads the
// same way again (the files do not change while fuzzing), so only successes are kept. Failures
// are rebuilt every time, so that their UserError comes from the real code.
#pragma once

#include <cstdio>
#include <map>
#include <string>

#include "runtime/kernels/model_kernels.hpp"

namespace safemotion::fuzz {

/// X exactly (hexadecimal floating point).
inline std::string exact(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}

/// Every field of REF that decides the model, each prefixed by its length (no two references
/// share a key).
inline std::string reference_key(const ModelReference& ref, const std::string& base_dir) {
  std::string key;
  const auto add = [&key](const std::string& s) { key += std::to_string(s.size()) + ":" + s; };
  add(base_dir);
  add(ref.urdf);
  add(ref.root);
  add(ref.tip);
  add(ref.plane);
  add(ref.allow_out_of_range_locks ? "1" : "0");
  for (const auto& [name, value] : ref.locks) add("L" + name + "=" + exact(value));
  for (const std::string& j : ref.joints) add("J" + j);
  for (const std::string& l : ref.accept_inertia) add("A" + l);
  for (const FrameSpec& f : ref.frames) {
    add("F" + f.name);
    add(f.parent);
    for (double x : f.xyz) add(exact(x));
    for (double x : f.rpy) add(exact(x));
  }
  return key;
}

/// load_chain_model, remembered.
inline const Model& cached_chain_model(const ModelReference& ref, const std::string& base_dir,
                                       const std::string& source) {
  static std::map<std::string, Model> models;
  const std::string key = reference_key(ref, base_dir);
  if (const auto it = models.find(key); it != models.end()) return it->second;
  Model model = load_chain_model(ref, base_dir, source);
  if (models.size() > 256) models.clear();  // bounded, however many references the fuzzer finds
  return models.emplace(key, std::move(model)).first->second;
}

}  // namespace safemotion::fuzz
