// Compiled kernels kept on disk between runs. One entry per (sources, flags, compiler) key: a
// small text header (format, key, each blob's size and hash) followed by the blobs, written to
// a temporary file and renamed into place so a reader never sees half an entry.
#pragma once

#include <string>
#include <vector>

namespace safemotion::jit {

/// $SAFEMOTION_CACHE, else $XDG_CACHE_HOME/safemotion, else $HOME/.cache/safemotion; "" when
/// none of them is set (no caching).
std::string cache_directory();

struct CacheEntry {
  enum Status { missing, valid, corrupt } status = missing;
  std::vector<std::string> blobs;  // valid: the blobs as written
  std::string problem;             // corrupt: what is wrong with it
};

/// Reads the entry at PATH and checks it was written for KEY and is intact.
CacheEntry read_cache_entry(const std::string& path, const std::string& key);

/// The same from the entry's bytes DATA.
CacheEntry parse_cache_entry(const std::string& data, const std::string& key);

/// The bytes of an entry holding BLOBS for KEY (what write_cache_entry writes).
std::string format_cache_entry(const std::string& key, const std::vector<std::string>& blobs);

/// Writes the entry (creating the directory). Returns "" on success, else why it failed: a
/// cache that cannot be written only costs the next run a compile.
std::string write_cache_entry(const std::string& path, const std::string& key,
                              const std::vector<std::string>& blobs);

}  // namespace safemotion::jit
