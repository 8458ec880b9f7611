// manifest.json: what a runtime needs to use the kernels without reading them (joint names and
// order, limits, input and output layout, sizes, entry points). Valid JSON for any name: bytes
// that are not valid UTF-8 become U+FFFD.
#pragma once

#include <string>

#include "codegen/emit/kernel_source.hpp"
#include "frontend/model.hpp"

namespace safemotion::codegen {

std::string emit_manifest(const KernelSource& k, const Model& m);

}  // namespace safemotion::codegen
