// A fingerprint of the normalised chain model: everything the kernels depend on, written
// canonically (names, exact hex constants), hashed with 64-bit FNV-1a. Two URDFs that yield
// the same chain (elements reordered, comments, meshes) hash the same.
#pragma once

#include <string>

#include "frontend/model.hpp"

namespace safemotion::codegen {

/// The canonical text the hash is computed from (useful when two hashes differ).
std::string canonical_model_text(const Model& model);

/// 16 hex digits.
std::string model_hash(const Model& model);

/// 64-bit FNV-1a of TEXT as 16 hex digits (the hash model_hash applies to the canonical text).
std::string hash_text(const std::string& text);

}  // namespace safemotion::codegen
