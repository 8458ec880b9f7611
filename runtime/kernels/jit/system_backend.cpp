// The fallback backend: the system C++ compiler builds one shared object per part, which is
// loaded with dlopen. Used when safemotion was configured without the Clang/LLVM libraries
// (or SAFEMOTION_JIT=OFF), when they fail, or when SAFEMOTION_JIT_COMPILER=system.
#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/kernels/jit/compiler_backend.hpp"

namespace safemotion::jit {
namespace {

namespace fs = std::filesystem;

std::string compiler() {
  const char* cxx = std::getenv("SAFEMOTION_CXX");
  return cxx && *cxx ? cxx : "c++";
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class SharedObject : public LoadedCode {
 public:
  explicit SharedObject(void* handle) : handle_(handle) {}
  ~SharedObject() override { dlclose(handle_); }
  void* symbol(const std::string& name) override { return dlsym(handle_, name.c_str()); }

 private:
  void* handle_;
};

class SystemBackend : public CompilerBackend {
 public:
  std::string name() const override { return "system"; }

  std::string version() const override {
    if (version_.empty()) version_ = query_version();
    return version_;
  }

  std::vector<std::string> compile(const std::vector<std::string>& files,
                                   const std::vector<std::string>& flags,
                                   const std::string& work_dir) override {
    const fs::path out = fs::path(work_dir) / "kernels.so";
    const fs::path log = fs::path(work_dir) / "compiler.log";
    // -Bsymbolic: the object's own symbols bind inside it, never to a same-named one in the
    // program (the ahead-of-time kernels of the same model may be linked in too).
    std::string cmd = quoted(compiler());
    for (const std::string& f : flags) cmd += " " + quoted(f);
    cmd += " -shared -Wl,-Bsymbolic";
    for (const std::string& f : files) cmd += " " + quoted((fs::path(work_dir) / f).string());
    cmd += " -o " + quoted(out.string()) + " >" + quoted(log.string()) + " 2>&1";
    if (std::system(cmd.c_str()) != 0 || !fs::exists(out))
      throw BackendError(compiler() + " failed:\n" + read_file(log));
    return {read_file(out)};
  }

  std::unique_ptr<LoadedCode> load(const std::vector<std::string>& blobs,
                                   const std::string& work_dir) override {
    if (blobs.size() != 1) throw BackendError("expected one shared object");
    static std::atomic<int> counter = 0;
    const fs::path path = fs::path(work_dir) / ("load" + std::to_string(++counter) + ".so");
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(blobs[0].data(), static_cast<std::streamsize>(blobs[0].size()));
      if (!out) throw BackendError("cannot write " + path.string());
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw BackendError(std::string("dlopen: ") + dlerror());
    return std::make_unique<SharedObject>(handle);
  }

 private:
  mutable std::string version_;

  static std::string query_version() {
    std::string text;
    if (FILE* p = popen((quoted(compiler()) + " --version 2>/dev/null").c_str(), "r")) {
      char buf[256];
      if (std::fgets(buf, sizeof buf, p)) text = buf;
      pclose(p);
    }
    if (text.empty()) throw BackendError("the system compiler '" + compiler() + "' does not run");
    return compiler() + ": " + text;
  }
};

}  // namespace

std::unique_ptr<CompilerBackend> make_system_backend() { return std::make_unique<SystemBackend>(); }

}  // namespace safemotion::jit
