// Kernel cache entry (a file in $SAFEMOTION_CACHE) -> its blobs, or the reason it is unusable.
// The input is read as an entry for the key "fuzzkey" (the seeds are entries for it), and, so
// that the checks behind the header are reached too, its bytes are also cut into blobs that go
// through format_cache_entry: every entry written must read back valid with the same blobs.
// An entry whose header says "valid" is only handed to a backend (a loader of object code,
// which trusts its input) when its checksums match what was written, so the backend is not
// fuzzed here.
#include <string>
#include <vector>

#include "runtime/kernels/jit/kernel_cache.hpp"
#include "tests/fuzz/harness.hpp"

namespace safemotion::fuzz {
namespace {

constexpr const char* kName = "fuzz_kernel_cache";
constexpr const char* kKey = "fuzzkey";

void exercise(const std::string& data) {
  const jit::CacheEntry read = jit::parse_cache_entry(data, kKey);
  require(read.status != jit::CacheEntry::missing, kName, "bytes read as a missing entry");
  require(read.status == jit::CacheEntry::valid || read.blobs.empty(), kName,
          "an unusable entry that still hands out blobs");
  // The header's numbers may be spelt in more ways than the writer spells them ("size 007"):
  // the blobs, which the checksums cover, are what must survive.
  if (read.status == jit::CacheEntry::valid) {
    const jit::CacheEntry again =
        jit::parse_cache_entry(jit::format_cache_entry(kKey, read.blobs), kKey);
    require(again.status == jit::CacheEntry::valid && again.blobs == read.blobs, kName,
            "a valid entry whose blobs do not survive being written again");
  }

  // Up to three blobs from the input, split where the first bytes say.
  std::vector<std::string> blobs;
  const std::size_t cut1 =
      data.empty() ? 0 : static_cast<unsigned char>(data[0]) % (data.size() + 1);
  const std::size_t cut2 = cut1 + (data.size() - cut1) / 2;
  blobs.push_back(data.substr(0, cut1));
  blobs.push_back(data.substr(cut1, cut2 - cut1));
  if (data.size() % 2) blobs.push_back(data.substr(cut2));
  const jit::CacheEntry back = jit::parse_cache_entry(jit::format_cache_entry(kKey, blobs), kKey);
  require(back.status == jit::CacheEntry::valid && back.blobs == blobs, kName,
          "an entry written does not read back: " + back.problem);
  const jit::CacheEntry other = jit::parse_cache_entry(jit::format_cache_entry(kKey, blobs), "k2");
  require(other.status == jit::CacheEntry::corrupt, kName, "an entry read for another key");
}

}  // namespace
}  // namespace safemotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safemotion::fuzz;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  expect_only_user_errors(kName, [&] { exercise(bytes); });
  return 0;
}
