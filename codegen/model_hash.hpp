// A fingerprint of the normalised chain model: everything the kernels depend on, written
// canonically (names quoted and escaped, exact hex constants), hashed with SHA-256. Two URDFs
// that yield the same chain (elements reordered, comments, meshes) hash the same. Kernels are
// matched to a model by the hash and the canonical text itself (runtime/kernels/kernel_set.hpp).
#pragma once

#include <string>

#include "frontend/model.hpp"

namespace safemotion::codegen {

/// The canonical text the hash is computed from. Different models never share it: every name is
/// quoted and escaped, every number is exact.
std::string canonical_model_text(const Model& model);

/// SHA-256 of canonical_model_text(MODEL): 64 hex digits.
std::string model_hash(const Model& model);

/// SHA-256 of TEXT as 64 hex digits (the hash model_hash applies to the canonical text).
std::string hash_text(const std::string& text);

}  // namespace safemotion::codegen
