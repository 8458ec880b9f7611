#include "runtime/kernels/jit/kernel_cache.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "codegen/model_hash.hpp"

namespace safemotion::jit {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "safemotion-kernel-cache/1";

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

}  // namespace

std::string cache_directory() {
  if (const std::string dir = env("SAFEMOTION_CACHE"); !dir.empty()) return dir;
  if (const std::string xdg = env("XDG_CACHE_HOME"); !xdg.empty()) return xdg + "/safemotion";
  if (const std::string home = env("HOME"); !home.empty()) return home + "/.cache/safemotion";
  return "";
}

CacheEntry read_cache_entry(const std::string& path, const std::string& key) {
  CacheEntry e;
  std::ifstream in(path, std::ios::binary);
  if (!in) return e;
  std::ostringstream all;
  all << in.rdbuf();
  const std::string data = all.str();
  e.status = CacheEntry::corrupt;
  std::istringstream header(data);
  std::string format, key_word, entry_key, count_word;
  std::size_t count = 0;
  header >> format >> key_word >> entry_key >> count_word >> count;
  if (format != kFormat || key_word != "key" || count_word != "blobs" || count == 0 || count > 16) {
    e.problem = "not a kernel cache entry of format " + std::string(kFormat);
    return e;
  }
  if (entry_key != key) {
    e.problem = "written for key " + entry_key;
    return e;
  }
  std::vector<std::pair<std::size_t, std::string>> sizes;  // size, hash
  for (std::size_t i = 0; i < count; ++i) {
    std::string size_word, hash_word, hash;
    std::size_t size = 0;
    header >> size_word >> size >> hash_word >> hash;
    if (!header || size_word != "size" || hash_word != "hash") {
      e.problem = "a damaged header";
      return e;
    }
    sizes.emplace_back(size, hash);
  }
  std::string end_word;
  header >> end_word;
  if (end_word != "end" || header.get() != '\n') {
    e.problem = "a damaged header";
    return e;
  }
  std::size_t at = static_cast<std::size_t>(header.tellg());
  for (const auto& [size, hash] : sizes) {
    if (data.size() - at < size) {
      e.problem = "truncated";
      return e;
    }
    std::string blob = data.substr(at, size);
    at += size;
    if (codegen::hash_text(blob) != hash) {
      e.problem = "a blob whose checksum does not match";
      return e;
    }
    e.blobs.push_back(std::move(blob));
  }
  if (at != data.size()) {
    e.problem = "trailing bytes";
    e.blobs.clear();
    return e;
  }
  e.status = CacheEntry::valid;
  return e;
}

std::string write_cache_entry(const std::string& path, const std::string& key,
                              const std::vector<std::string>& blobs) {
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) return ec.message();
  std::ostringstream header;
  header << kFormat << "\nkey " << key << "\nblobs " << blobs.size() << "\n";
  for (const std::string& b : blobs)
    header << "size " << b.size() << " hash " << codegen::hash_text(b) << "\n";
  header << "end\n";
  // A name private to this process, so concurrent runs never write the same temporary file.
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << header.str();
    for (const std::string& b : blobs) out.write(b.data(), static_cast<std::streamsize>(b.size()));
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      return "cannot write " + tmp;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    return why;
  }
  return "";
}

}  // namespace safemotion::jit
