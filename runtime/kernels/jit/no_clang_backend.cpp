// Configured without the Clang/LLVM 14 libraries (or with SAFEMOTION_JIT=OFF): only the system
// compiler backend exists.
#include "runtime/kernels/jit/compiler_backend.hpp"

namespace safemotion::jit {

std::unique_ptr<CompilerBackend> make_clang_backend() { return nullptr; }

}  // namespace safemotion::jit
