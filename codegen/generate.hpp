// From a chain model to the files of one kernel set, and writing them without ever leaving a
// partial file behind.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "codegen/pipeline.hpp"
#include "frontend/model.hpp"

namespace safemotion::codegen {

inline constexpr const char* kGeneratorVersion = "safegen 0.1.0";

struct GeneratedFile {
  std::string name;
  std::string text;
};

/// NAME.h, NAME_values.cpp, NAME_jacobian.cpp, NAME_interval.cpp and manifest.json. NAME must be
/// a C identifier (InternalError otherwise); every other name, in MODEL or COMMAND, may
/// hold any bytes: comments write them escaped (codegen/text_escape.hpp), the model text as
/// escaped literals, the manifest as JSON strings.
std::vector<GeneratedFile> generate_kernels(const Model& model, const Compiled& compiled,
                                            const std::string& name, const std::string& command);

/// Writes every file into DIR (created if needed): each goes to a temporary name first and is
/// renamed into place, so a failure leaves no partial file. Throws UserError naming the path.
void write_files(const std::string& dir, const std::vector<GeneratedFile>& files);

/// True for a C identifier (the kernel name prefixes every emitted symbol).
bool is_identifier(const std::string& name);

}  // namespace safemotion::codegen
