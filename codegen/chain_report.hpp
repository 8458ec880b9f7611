// What `safegen info` and `safegen eval` print: a chain summary for people, and the same as JSON.
// Names are printed as the URDF spells them, except that the summary writes control bytes,
// bytes outside ASCII and '\' as \xHH (no name can move the cursor or fake a line), and the JSON
// text writes bytes that are not valid UTF-8 as U+FFFD.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codegen/ir/program.hpp"
#include "frontend/model.hpp"

namespace safemotion {

std::string chain_summary(const Model& model);
nlohmann::json chain_json(const Model& model);

/// J as JSON text indented by 2, valid UTF-8 whatever bytes the names hold (nlohmann's strict
/// dump throws on invalid UTF-8, and urdfdom accepts it in names).
std::string json_text(const nlohmann::json& j);

/// Every output of the dynamics at one state, in the layout of docs/DESIGN.md section 8,
/// evaluated by interpreting PROGRAM (the instruction list the kernels are emitted from).
nlohmann::json evaluation_json(const Model& model, const codegen::Program& program,
                               const std::vector<double>& q, const std::vector<double>& qd,
                               const std::vector<double>& qdd);

}  // namespace safemotion
