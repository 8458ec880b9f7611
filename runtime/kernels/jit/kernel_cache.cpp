#include "runtime/kernels/jit/kernel_cache.hpp"

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "codegen/model_hash.hpp"
#include "frontend/errors.hpp"
#include "frontend/input_file.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion::jit {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "safemotion-kernel-cache/1";
// Far above any kernel set's objects (the 12-joint legs': a few MiB), so that a file planted in
// the cache cannot take the memory of the machine.
constexpr std::size_t kMaxCacheEntryBytes = std::size_t{256} << 20;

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
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return {};
  CacheEntry e;
  e.status = CacheEntry::corrupt;
  // Only regular files are read: a link or a device in the cache (/dev/zero would never end) is
  // unusable like any damaged entry, and is removed and rebuilt.
  if (!S_ISREG(st.st_mode)) {
    e.problem = "not a regular file";
    return e;
  }
  try {
    return parse_cache_entry(read_input_file(path, "kernel cache entry", kMaxCacheEntryBytes), key);
  } catch (const UserError& error) {
    e.problem = error.what();
    return e;
  }
}

CacheEntry parse_cache_entry(const std::string& data, const std::string& key) {
  CacheEntry e;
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
  // The blobs are handed out only once all of them are intact: a corrupt entry has none.
  std::vector<std::string> blobs;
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
    blobs.push_back(std::move(blob));
  }
  if (at != data.size()) {
    e.problem = "trailing bytes";
    return e;
  }
  e.status = CacheEntry::valid;
  e.blobs = std::move(blobs);
  return e;
}

std::string format_cache_entry(const std::string& key, const std::vector<std::string>& blobs) {
  std::ostringstream out;
  out << kFormat << "\nkey " << key << "\nblobs " << blobs.size() << "\n";
  for (const std::string& b : blobs)
    out << "size " << b.size() << " hash " << codegen::hash_text(b) << "\n";
  out << "end\n";
  for (const std::string& b : blobs) out << b;
  return out.str();
}

std::string write_cache_entry(const std::string& path, const std::string& key,
                              const std::vector<std::string>& blobs) {
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) return ec.message();
  // A new file of its own for each writer (mkstemp), so concurrent runs never write the same
  // temporary file and none writes through a symbolic link planted in the cache directory.
  std::string tmp;
  try {
    tmp = write_temporary_file(path + ".tmp-", format_cache_entry(key, blobs), path);
  } catch (const UserError& e) {
    return e.what();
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
