// What a model was built on trust (Model::warnings: impossible inertias lumped or accepted as
// given), printed by every safeplan command that builds one: an acceptance never applies
// silently, and `verify` says what the model it checks against took on trust.
#pragma once

#include <iostream>
#include <string>

#include "frontend/model.hpp"

namespace safemotion {

inline void print_model_warnings(const Model& model, const std::string& who) {
  for (const std::string& w : model.warnings) std::cerr << who << ": warning: " << w << "\n";
}

}  // namespace safemotion
