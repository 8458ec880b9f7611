// Kernels for a model that has none linked in, made while the program runs (docs/JIT.md):
// safegen's emitter writes the C++ in-process, Clang/LLVM 14 compiles it in-process and LLJIT
// links it (or, without those libraries, the system compiler and dlopen), and the result is
// cached on disk so the next run only loads it.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "frontend/model.hpp"
#include "runtime/kernels/jit/compiler_backend.hpp"
#include "runtime/kernels/jit/kernel_sources.hpp"
#include "runtime/kernels/kernel_set.hpp"

namespace safemotion::jit {

struct JitOptions {
  std::string cache_dir;  // "" : cache_directory(); "-" : no cache
  std::string compiler;   // "clang", "system" or "" (clang when built with it, else system)
};

/// The options from the environment: SAFEMOTION_CACHE (a directory, or "-" for none) and
/// SAFEMOTION_JIT_COMPILER.
JitOptions options_from_environment();

/// How one part of a kernel set was obtained.
struct PartReport {
  std::string backend;     // "clang" or "system"
  std::string cache_file;  // the entry read or written ("" without a cache)
  bool from_cache = false;
  bool recovered = false;  // a corrupt entry was found and rebuilt
  double compile_seconds = 0, load_seconds = 0;
};

/// Process-wide counts, so tests can tell a cache hit from a compile without timing.
struct JitCounters {
  int compiles = 0, cache_hits = 0, recoveries = 0;
};
JitCounters jit_counters();

class JitKernels {
 public:
  /// Generates and loads the values, Jacobian and interval kernels of MODEL; the Taylor kernels
  /// too when TAYLOR_AT_ONCE (compiled beside the others), else on first use. Throws UserError
  /// naming SOURCE when no backend can build them.
  JitKernels(const Model& model, const std::string& source, const JitOptions& options,
             bool taylor_at_once = false);
  ~JitKernels();
  JitKernels(const JitKernels&) = delete;
  JitKernels& operator=(const JitKernels&) = delete;

  /// The entry points; taylor[k] compiles (or loads) the Taylor kernels on its first call.
  const KernelSet& kernels() const { return kernels_; }
  double generate_seconds() const { return generate_seconds_; }
  const PartReport& report() const { return report_; }
  /// Null until the Taylor kernels have been loaded.
  const PartReport* taylor_report() const;
  /// The Taylor kernel of ORDER (1..kMaxTaylorOrder), loading it first if needed.
  SetFn taylor(int order);

 private:
  KernelSources sources_;
  std::string source_;
  JitOptions options_;
  double generate_seconds_ = 0;
  std::unique_ptr<LoadedCode> code_, taylor_code_;
  PartReport report_, taylor_report_;
  std::once_flag taylor_once_;
  SetFn taylor_[kMaxTaylorOrder + 1] = {};
  int slot_ = -1;  // the trampolines kernels_.taylor points to (-1: loaded at once)
  KernelSet kernels_;

  void load_taylor();
  void install_taylor(std::unique_ptr<LoadedCode> code, const PartReport& report);
};

/// Registers the just-in-time provider with load_model_with_kernels: kernel sets are built once
/// per model and kept for the life of the process. SAFEMOTION_JIT_TIMING=1 prints each phase.
void install_jit_kernel_provider();

}  // namespace safemotion::jit
