#include "runtime/kernels/jit/kernel_sources.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "codegen/model_hash.hpp"
#include "codegen/pipeline.hpp"
#include "frontend/errors.hpp"

namespace safemotion::jit {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// $SAFEMOTION_INCLUDE_DIR, then the source tree this program was built from, then the
/// installed headers: the first that holds the runtime headers the kernels include.
std::string find_include_dir(const std::string& source) {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("SAFEMOTION_INCLUDE_DIR")) candidates.push_back(env);
  candidates.push_back(SAFEMOTION_JIT_SOURCE_DIR);
  candidates.push_back(SAFEMOTION_JIT_INSTALL_INCLUDE_DIR);
  candidates.push_back(std::string(SAFEMOTION_JIT_INSTALL_INCLUDE_DIR) + "/safemotion");
  std::string tried;
  for (const std::string& dir : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(fs::path(dir) / "runtime" / "numeric" / "interval.hpp", ec) &&
        fs::is_regular_file(fs::path(dir) / "runtime" / "numeric" / "taylor.hpp", ec))
      return dir;
    tried += (tried.empty() ? "" : ", ") + dir;
  }
  throw UserError(describe(
      source, "model",
      "the runtime headers (runtime/numeric/interval.hpp) to compile kernels just in time",
      "none in " + tried, "set SAFEMOTION_INCLUDE_DIR to the directory that holds runtime/"));
}

}  // namespace

KernelSources kernel_sources(const Model& model, const std::string& source) {
  KernelSources s;
  s.model_text = codegen::canonical_model_text(model);
  s.model_hash = codegen::hash_text(s.model_text);
  s.name = "jit_" + s.model_hash;
  const codegen::Compiled compiled = codegen::compile(model);
  s.joints = model.nq();
  s.outputs = static_cast<int>(compiled.program.outputs.size());
  s.files = codegen::generate_kernels(model, compiled, s.name,
                                      "safeplan (just in time, model " + s.model_hash + ")");
  s.include_dir = find_include_dir(source);
  for (const char* header : {"runtime/numeric/interval.hpp",
                             "runtime/numeric/interval_register.hpp", "runtime/numeric/taylor.hpp"})
    s.runtime_headers += read_text(fs::path(s.include_dir) / header);
  return s;
}

std::vector<std::string> part_files(const KernelSources& s, Part part) {
  if (part == Part::taylor) return {s.name + "_taylor.cpp"};
  return {s.name + "_values.cpp", s.name + "_jacobian.cpp", s.name + "_interval.cpp"};
}

std::vector<std::string> part_symbols(const KernelSources& s, Part part) {
  if (part == Part::taylor)
    return {s.name + "_taylor1", s.name + "_taylor2", s.name + "_taylor3", s.name + "_taylor4"};
  return {s.name + "_model_hash", s.name + "_model_text", s.name + "_values", s.name + "_jacobian",
          s.name + "_interval"};
}

// -O1: measured per part on the 12-joint HOAP-3 legs (docs/PERFORMANCE.md, "JIT"), it compiles
// each part as fast as -O2 or faster (the Jacobian unit, the longest, 2.35 s against 2.95 s) and
// the code runs as fast (the Jacobian kernel 8 % slower, a few milliseconds of a plan).
std::vector<std::string> compile_flags(const std::string& include_dir) {
  return {"-std=c++17", "-O1", "-ffp-contract=off", "-fno-fast-math",
          "-fPIC",      "-w",  "-I" + include_dir};
}

WorkDir::WorkDir() {
  std::string pattern = (fs::temp_directory_path() / "safemotion-jit-XXXXXX").string();
  if (!mkdtemp(pattern.data()))
    throw UserError(describe(fs::temp_directory_path().string(), "temporary directory",
                             "a writable directory", "mkdtemp failed", "set TMPDIR"));
  path_ = pattern;
}

WorkDir::~WorkDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace safemotion::jit
