// A way to turn emitted kernel sources into callable code: Clang in-process with LLJIT
// (clang_backend.cpp) or the system compiler with dlopen (system_backend.cpp). Both compile
// with the same flags (kernel_sources.hpp), so they produce the same bits.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace safemotion::jit {

/// Code loaded into the process; it stays mapped as long as this object lives.
class LoadedCode {
 public:
  virtual ~LoadedCode() = default;
  /// The address of the C symbol NAME, or null when the code does not define it.
  virtual void* symbol(const std::string& name) = 0;
};

/// Raised by a backend for a failed compile or load; the caller tries the next backend.
class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CompilerBackend {
 public:
  virtual ~CompilerBackend() = default;
  /// "clang" or "system".
  virtual std::string name() const = 0;
  /// What the code depends on besides the sources and flags (compiler and its version), for
  /// the cache key.
  virtual std::string version() const = 0;
  /// Compiles the translation units FILES with FLAGS; WORK_DIR is scratch space. Returns the
  /// blobs to cache and later hand to load(). Throws BackendError with the diagnostics.
  virtual std::vector<std::string> compile(const std::vector<std::string>& files,
                                           const std::vector<std::string>& flags,
                                           const std::string& work_dir) = 0;
  /// Loads blobs from compile() (fresh or from the cache). Throws BackendError when they do not
  /// load (for example a corrupted cache entry).
  virtual std::unique_ptr<LoadedCode> load(const std::vector<std::string>& blobs,
                                           const std::string& work_dir) = 0;
};

/// Clang/LLVM 14 in-process; null when safemotion was configured without those libraries.
std::unique_ptr<CompilerBackend> make_clang_backend();

/// The system C++ compiler ($SAFEMOTION_CXX, else c++) building a shared object for dlopen.
std::unique_ptr<CompilerBackend> make_system_backend();

}  // namespace safemotion::jit
