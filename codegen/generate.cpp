#include "codegen/generate.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "codegen/emit/emitters.hpp"
#include "codegen/emit/manifest.hpp"
#include "codegen/model_hash.hpp"
#include "frontend/errors.hpp"

namespace safemotion::codegen {

std::vector<GeneratedFile> generate_kernels(const Model& model, const Compiled& compiled,
                                            const std::string& name, const std::string& command) {
  // NAME is written unescaped into identifiers and #include lines; callers check it.
  if (!is_identifier(name))
    throw InternalError("generate_kernels: kernel name '" + name + "' is not a C identifier");
  KernelSource k;
  k.name = name;
  k.generator = kGeneratorVersion;
  k.model_text = canonical_model_text(model);
  k.input_hash = hash_text(k.model_text);
  k.command = command;
  for (const ChainJoint& j : model.joints) k.joint_names.push_back(j.name);
  k.program = &compiled.program;
  return {{name + ".h", emit_header(k)},
          {name + "_values.cpp", emit_double_kernel(k)},
          {name + "_jacobian.cpp", emit_derivative_kernel(k)},
          {name + "_interval.cpp", emit_interval_kernel(k)},
          {name + "_taylor.cpp", emit_taylor_kernel(k)},
          {"manifest.json", emit_manifest(k, model)}};
}

namespace {

/// Writes TEXT to a new file named PREFIX and six random characters and returns its name, or ""
/// when it cannot. mkstemp creates it exclusively: a name that exists, a symbolic link planted in
/// the output directory among them, is never opened.
std::string write_new_file(const std::string& prefix, const std::string& text) {
  std::string tmp = prefix + "XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) return "";
  bool ok = ::fchmod(fd, 0644) == 0;  // mkstemp creates 0600
  for (std::size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  ok = ::close(fd) == 0 && ok;
  if (!ok) ::unlink(tmp.c_str());
  return ok ? tmp : "";
}

}  // namespace

void write_files(const std::string& dir, const std::vector<GeneratedFile>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError(describe(dir, "-o", "a directory that can be created", ec.message()));
  std::vector<std::pair<fs::path, fs::path>> staged;  // temporary, final
  auto discard = [&] {
    std::error_code ignored;
    for (const auto& [tmp, final_path] : staged) fs::remove(tmp, ignored);
  };
  for (const GeneratedFile& f : files) {
    const fs::path final_path = fs::path(dir) / f.name;
    const std::string tmp =
        write_new_file((fs::path(dir) / ("." + f.name + ".tmp-")).string(), f.text);
    if (tmp.empty()) {
      discard();
      throw UserError(
          describe(final_path.string(), "output file", "a writable location", "a write failure"));
    }
    staged.emplace_back(tmp, final_path);
  }
  // rename() replaces a symbolic link at the final name; it never writes through one.
  for (const auto& [tmp, final_path] : staged) {
    fs::rename(tmp, final_path, ec);
    if (ec) {
      discard();
      throw UserError(
          describe(final_path.string(), "output file", "a writable location", ec.message()));
    }
  }
}

bool is_identifier(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

}  // namespace safemotion::codegen
