// The in-process backend: each translation unit goes through a real clang driver command line
// (so the driver finds the system, libstdc++ and resource include paths), the cc1 invocation
// it builds is run by a CompilerInstance that emits an object file, and the objects are linked
// into the process by LLJIT, which resolves libm and libc through a process symbol generator.
//
// LLVM is built without exceptions: nothing here throws while LLVM code is on the stack. Every
// llvm::Error is turned into text first, and BackendError is thrown only from this file's own
// frames.
#include <clang/Basic/Diagnostic.h>
#include <clang/Basic/DiagnosticOptions.h>
#include <clang/Basic/Version.h>
#include <clang/CodeGen/CodeGenAction.h>
#include <clang/Driver/Compilation.h>
#include <clang/Driver/Driver.h>
#include <clang/Driver/Job.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/CompilerInvocation.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>
#include <llvm/ExecutionEngine/Orc/ExecutionUtils.h>
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/Support/Host.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/Support/raw_ostream.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "runtime/kernels/jit/compiler_backend.hpp"

namespace safemotion::jit {
namespace {

namespace fs = std::filesystem;

void initialise_llvm() {
  static std::once_flag once;
  std::call_once(once, [] {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
    llvm::InitializeNativeTargetAsmParser();
  });
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CompileResult {
  bool ok = false;
  std::string diagnostics;
};

/// One translation unit to an object file, the way `clang++ FLAGS -c FILE -o OBJECT` would.
CompileResult compile_unit(const std::string& file, const std::vector<std::string>& flags,
                           const std::string& object) {
  CompileResult r;
  llvm::raw_string_ostream diag_out(r.diagnostics);
  llvm::IntrusiveRefCntPtr<clang::DiagnosticOptions> diag_options = new clang::DiagnosticOptions;
  clang::DiagnosticsEngine diags(new clang::DiagnosticIDs, diag_options,
                                 new clang::TextDiagnosticPrinter(diag_out, diag_options.get()));

  std::vector<const char*> args = {SAFEMOTION_CLANG_EXECUTABLE, "-x", "c++"};
  for (const std::string& f : flags) args.push_back(f.c_str());
  for (const char* a : {"-c", file.c_str(), "-o", object.c_str()}) args.push_back(a);
  clang::driver::Driver driver(SAFEMOTION_CLANG_EXECUTABLE, llvm::sys::getProcessTriple(), diags);
  std::unique_ptr<clang::driver::Compilation> compilation(driver.BuildCompilation(args));
  if (!compilation || diags.hasErrorOccurred()) {
    diag_out << "the clang driver rejected the command line\n";
    return r;
  }
  const clang::driver::JobList& jobs = compilation->getJobs();
  if (jobs.size() != 1 || !llvm::isa<clang::driver::Command>(*jobs.begin())) {
    diag_out << "the clang driver planned " << jobs.size() << " jobs, expected one compile\n";
    return r;
  }
  const llvm::opt::ArgStringList& cc1 =
      llvm::cast<clang::driver::Command>(*jobs.begin()).getArguments();

  auto invocation = std::make_shared<clang::CompilerInvocation>();
  if (!clang::CompilerInvocation::CreateFromArgs(*invocation, cc1, diags)) {
    diag_out << "clang rejected the cc1 invocation\n";
    return r;
  }
  // The driver's -disable-free stays: clang keeps each unit's AST and module reachable instead
  // of freeing them (so leak checkers stay quiet). A process compiles each model once, and
  // freeing them looked slower when measured (docs/JIT.md).
  clang::CompilerInstance instance;
  instance.setInvocation(std::move(invocation));
  instance.createDiagnostics(new clang::TextDiagnosticPrinter(diag_out, diag_options.get()),
                             /*ShouldOwnClient=*/true);
  clang::EmitObjAction action;
  r.ok = instance.ExecuteAction(action) && !instance.getDiagnostics().hasErrorOccurred();
  diag_out.flush();
  return r;
}

class JitCode : public LoadedCode {
 public:
  explicit JitCode(std::unique_ptr<llvm::orc::LLJIT> jit) : jit_(std::move(jit)) {}
  void* symbol(const std::string& name) override {
    auto s = jit_->lookup(name);
    if (!s) {
      llvm::consumeError(s.takeError());
      return nullptr;
    }
    return reinterpret_cast<void*>(static_cast<std::uintptr_t>(s->getAddress()));
  }

 private:
  std::unique_ptr<llvm::orc::LLJIT> jit_;
};

class ClangBackend : public CompilerBackend {
 public:
  std::string name() const override { return "clang"; }
  std::string version() const override { return clang::getClangFullVersion(); }

  std::vector<std::string> compile(const std::vector<std::string>& files,
                                   const std::vector<std::string>& flags,
                                   const std::string& work_dir) override {
    initialise_llvm();
    // Separate compiler instances share no state, so the units compile side by side.
    std::vector<CompileResult> results(files.size());
    std::vector<std::string> objects;
    for (const std::string& f : files)
      objects.push_back((fs::path(work_dir) / (f + ".o")).string());
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < files.size(); ++i) {
      const std::string source = (fs::path(work_dir) / files[i]).string();
      auto run = [&, i, source] { results[i] = compile_unit(source, flags, objects[i]); };
      if (i + 1 < files.size())
        threads.emplace_back(run);
      else
        run();
    }
    for (std::thread& t : threads) t.join();
    std::vector<std::string> blobs;
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (!results[i].ok)
        throw BackendError("clang " + std::string(CLANG_VERSION_STRING) + " could not compile " +
                           files[i] + ":\n" + results[i].diagnostics);
      blobs.push_back(read_file(objects[i]));
    }
    return blobs;
  }

  std::unique_ptr<LoadedCode> load(const std::vector<std::string>& blobs,
                                   const std::string&) override {
    initialise_llvm();
    auto jit = llvm::orc::LLJITBuilder().create();
    if (!jit) throw BackendError("LLJIT: " + llvm::toString(jit.takeError()));
    auto process = llvm::orc::DynamicLibrarySearchGenerator::GetForCurrentProcess(
        (*jit)->getDataLayout().getGlobalPrefix());
    if (!process) throw BackendError("LLJIT: " + llvm::toString(process.takeError()));
    (*jit)->getMainJITDylib().addGenerator(std::move(*process));
    for (std::size_t i = 0; i < blobs.size(); ++i) {
      auto buffer =
          llvm::MemoryBuffer::getMemBufferCopy(blobs[i], "kernel" + std::to_string(i) + ".o");
      if (llvm::Error e = (*jit)->addObjectFile(std::move(buffer)))
        throw BackendError("LLJIT: " + llvm::toString(std::move(e)));
    }
    return std::make_unique<JitCode>(std::move(*jit));
  }
};

}  // namespace

std::unique_ptr<CompilerBackend> make_clang_backend() { return std::make_unique<ClangBackend>(); }

}  // namespace safemotion::jit
