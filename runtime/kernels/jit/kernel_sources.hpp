// The C++ a just-in-time kernel set is compiled from: safegen's emitter output for the model
// (generated in-process, not by running safegen), the flags every backend uses, and the
// include directory that holds runtime/numeric/interval.hpp.
#pragma once

#include <string>
#include <vector>

#include "codegen/generate.hpp"
#include "frontend/model.hpp"

namespace safemotion::jit {

/// The kernels are compiled in two parts: those every plan needs at once, and the Taylor
/// kernels (only the centred and Taylor forms use them, and they take several times longer to
/// compile than the rest together), compiled on first use.
enum class Part { values_jacobian_interval, taylor };

struct KernelSources {
  std::string name;        // symbol prefix: "jit_" + model hash
  std::string model_hash;  // codegen::model_hash of the model
  std::string model_text;  // codegen::canonical_model_text of the model
  int joints = 0, outputs = 0;
  std::vector<codegen::GeneratedFile> files;  // NAME.h and the NAME_*.cpp kernels
  std::string include_dir;                    // holds runtime/numeric/interval.hpp
  std::string runtime_headers;  // interval.hpp, interval_register.hpp, taylor.hpp: cache key
};

/// Generates the kernels of MODEL and finds the include directory. Throws UserError naming
/// SOURCE when the runtime headers cannot be found.
KernelSources kernel_sources(const Model& model, const std::string& source);

/// The translation units of PART (file names in sources.files).
std::vector<std::string> part_files(const KernelSources& sources, Part part);

/// The C symbols PART defines, in the order the kernel set is filled from them.
std::vector<std::string> part_symbols(const KernelSources& sources, Part part);

/// The flags of every kernel compile, just-in-time or not: the optimisation level, no
/// contraction and no fast-math (so the bits match the ahead-of-time kernels), position
/// independent code, and the include directory.
std::vector<std::string> compile_flags(const std::string& include_dir);

/// A private scratch directory, removed with everything in it when this goes out of scope.
class WorkDir {
 public:
  WorkDir();
  ~WorkDir();
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace safemotion::jit
