// JitKernels directly (runtime/kernels/jit/, docs/JIT.md), for the two-link pendulum, which no
// shipped kernel set covers: a compile into an empty cache, a cache hit with the same bits, and an
// entry whose checksum is right but whose object the backend rejects (a compile or load error),
// reported and rebuilt, as is one whose code carries another model's canonical text.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "codegen/model_hash.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/urdf_loader.hpp"
#include "runtime/kernels/jit/jit_kernels.hpp"
#include "runtime/kernels/jit/kernel_cache.hpp"

namespace safemotion::jit {
namespace {

namespace fs = std::filesystem;

Model pendulum() {
  ChainOptions options;
  options.root = "base";
  options.tip = "tip";
  return build_chain(load_urdf(std::string(SAFEMOTION_SOURCE_DIR) + "/models/test/pendulum2.urdf"),
                     options);
}

/// The double kernel's outputs at a fixed state.
std::vector<double> values(const KernelSet& k) {
  std::vector<double> in = {0.3, -0.7, 1.1, 0.4, -2.0, 0.9};
  in.resize(static_cast<std::size_t>(k.inputs()), 0.25);
  std::vector<double> out(static_cast<std::size_t>(k.outputs()));
  k.values(in.data(), out.data());
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

/// The key an entry's header names (its second line, "key KEY").
std::string entry_key(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string format, word, key;
  in >> format >> word >> key;
  EXPECT_EQ(word, "key") << path;
  return key;
}

class JitKernelsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = (fs::path(::testing::TempDir()) /
              ("safemotion-jit-test-" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())))
                 .string();
    fs::remove_all(cache_);
    options_.cache_dir = cache_;
  }
  void TearDown() override { fs::remove_all(cache_); }

  std::string cache_;
  JitOptions options_;
};

TEST_F(JitKernelsTest, CompilesThenLoadsTheSameBitsFromTheCache) {
  const Model model = pendulum();
  const JitCounters before = jit_counters();
  JitKernels first(model, "pendulum2", options_);
  EXPECT_FALSE(first.report().from_cache);
  ASSERT_FALSE(first.report().cache_file.empty());
  EXPECT_TRUE(fs::exists(first.report().cache_file));
  EXPECT_EQ(first.kernels().joints, 2);
  const std::vector<double> fresh = values(first.kernels());

  JitKernels second(model, "pendulum2", options_);
  EXPECT_TRUE(second.report().from_cache);
  EXPECT_EQ(second.report().cache_file, first.report().cache_file);
  EXPECT_TRUE(same_bits(values(second.kernels()), fresh));
  const JitCounters after = jit_counters();
  EXPECT_EQ(after.compiles - before.compiles, 1);
  EXPECT_EQ(after.cache_hits - before.cache_hits, 1);
  EXPECT_EQ(after.recoveries - before.recoveries, 0);
}

TEST_F(JitKernelsTest, AnEntryTheBackendRejectsIsRebuilt) {
  const Model model = pendulum();
  std::string path;
  std::vector<double> fresh;
  {
    JitKernels first(model, "pendulum2", options_);
    path = first.report().cache_file;
    fresh = values(first.kernels());
  }
  // Intact as a cache entry (right key, sizes and checksums), but not an object file: only
  // loading it (LLJIT or dlopen) fails.
  ASSERT_EQ(write_cache_entry(path, entry_key(path), {"this is not an object file"}), "");
  ASSERT_EQ(read_cache_entry(path, entry_key(path)).status, CacheEntry::valid);

  const JitCounters before = jit_counters();
  JitKernels rebuilt(model, "pendulum2", options_);
  EXPECT_TRUE(rebuilt.report().recovered);
  EXPECT_FALSE(rebuilt.report().from_cache);
  EXPECT_TRUE(same_bits(values(rebuilt.kernels()), fresh));
  EXPECT_EQ(jit_counters().recoveries - before.recoveries, 1);

  JitKernels again(model, "pendulum2", options_);
  EXPECT_TRUE(again.report().from_cache);
  EXPECT_FALSE(again.report().recovered);
}

// An entry under the right key whose code is this model's in all but the canonical text it
// carries (what another model's kernels under a colliding hash would look like): the hash check
// passes, the text check must not.
TEST_F(JitKernelsTest, AnEntryCarryingAnotherModelTextIsRebuilt) {
  const Model model = pendulum();
  std::string path, backend_name;
  std::vector<double> fresh;
  {
    JitKernels first(model, "pendulum2", options_);
    path = first.report().cache_file;
    backend_name = first.report().backend;
    fresh = values(first.kernels());
  }
  KernelSources forged = kernel_sources(model, "pendulum2");
  bool edited = false;
  for (codegen::GeneratedFile& f : forged.files) {
    if (f.name != forged.name + "_values.cpp") continue;
    const std::string first_piece = "\"safemotion-model/2\\n\",\n";
    const size_t at = f.text.find(first_piece);
    ASSERT_NE(at, std::string::npos) << f.text.substr(0, 2000);
    f.text.insert(at + first_piece.size(), "      \"robot \\\"another\\\"\\n\",\n");
    edited = true;
  }
  ASSERT_TRUE(edited);
  std::unique_ptr<CompilerBackend> backend =
      backend_name == "clang" ? make_clang_backend() : make_system_backend();
  ASSERT_TRUE(backend);
  std::vector<std::string> blobs;
  {
    WorkDir work;
    codegen::write_files(work.path(), forged.files);
    blobs = backend->compile(part_files(forged, Part::values_jacobian_interval),
                             compile_flags(forged.include_dir), work.path());
  }
  ASSERT_EQ(write_cache_entry(path, entry_key(path), blobs), "");

  const JitCounters before = jit_counters();
  JitKernels rebuilt(model, "pendulum2", options_);
  EXPECT_TRUE(rebuilt.report().recovered);
  EXPECT_FALSE(rebuilt.report().from_cache);
  EXPECT_EQ(rebuilt.kernels().model_text, codegen::canonical_model_text(model));
  EXPECT_TRUE(same_bits(values(rebuilt.kernels()), fresh));
  EXPECT_EQ(jit_counters().recoveries - before.recoveries, 1);
}

TEST(KernelCache, RejectsDamagedEntries) {
  const std::string path = ::testing::TempDir() + "/safemotion-cache-entry-test.kernels";
  ASSERT_EQ(write_cache_entry(path, "k1", {"abc", std::string("\0\1\2", 3)}), "");
  CacheEntry good = read_cache_entry(path, "k1");
  ASSERT_EQ(good.status, CacheEntry::valid) << good.problem;
  ASSERT_EQ(good.blobs.size(), 2u);
  EXPECT_EQ(good.blobs[1], std::string("\0\1\2", 3));

  EXPECT_EQ(read_cache_entry(path, "k2").status, CacheEntry::corrupt);  // another key
  EXPECT_EQ(read_cache_entry(path + ".missing", "k1").status, CacheEntry::missing);

  std::ostringstream all;
  all << std::ifstream(path, std::ios::binary).rdbuf();
  const std::string text = all.str();
  auto rewrite = [&](const std::string& t) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << t;
    return read_cache_entry(path, "k1");
  };
  CacheEntry truncated = rewrite(text.substr(0, text.size() - 1));
  EXPECT_EQ(truncated.status, CacheEntry::corrupt);
  EXPECT_EQ(truncated.problem, "truncated");
  std::string flipped = text;
  flipped[flipped.size() - 4] ^= 1;  // a byte of the first blob
  EXPECT_EQ(rewrite(flipped).problem, "a blob whose checksum does not match");
  EXPECT_EQ(rewrite(text + "x").problem, "trailing bytes");
  EXPECT_EQ(rewrite("").status, CacheEntry::corrupt);
  fs::remove(path);
}

// Writers racing on one entry (two safeplan processes compiling the same new robot): each
// writes its own temporary file and renames it into place, so a reader sees a whole entry, one
// writer's or the other's, or none yet; never a mixture or a torn one.
TEST(KernelCache, ConcurrentWritersNeverShowATornEntry) {
  const std::string path = ::testing::TempDir() + "/safemotion-cache-race-test.kernels";
  fs::remove(path);
  constexpr int kWriters = 4, kWrites = 50;
  std::vector<pid_t> children;
  for (int w = 0; w < kWriters; ++w) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      // Blobs of a size that takes more than one write() each, different for every writer.
      const std::vector<std::string> blobs = {std::string(300000, static_cast<char>('a' + w)),
                                              std::string(1000, static_cast<char>('A' + w))};
      for (int i = 0; i < kWrites; ++i)
        if (!write_cache_entry(path, "race", blobs).empty()) _exit(1);
      _exit(0);
    }
    children.push_back(pid);
  }
  // Read for as long as any writer runs.
  std::size_t running = children.size();
  while (running > 0) {
    const CacheEntry e = read_cache_entry(path, "race");
    ASSERT_NE(e.status, CacheEntry::corrupt) << e.problem;
    if (e.status == CacheEntry::valid) {
      ASSERT_EQ(e.blobs.size(), 2u);
      EXPECT_EQ(e.blobs[0], std::string(300000, e.blobs[0][0]));
      EXPECT_EQ(e.blobs[1][0], e.blobs[0][0] - 'a' + 'A');
    }
    int status = 0;
    for (pid_t& pid : children)
      if (pid > 0 && waitpid(pid, &status, WNOHANG) == pid) {
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
        pid = 0;
        --running;
      }
  }
  EXPECT_EQ(read_cache_entry(path, "race").status, CacheEntry::valid);
  for (const auto& e : fs::directory_iterator(::testing::TempDir()))
    EXPECT_EQ(e.path().filename().string().find("safemotion-cache-race-test.kernels.tmp"),
              std::string::npos)
        << "a temporary file left behind: " << e.path();
  fs::remove(path);
}

// What else a cache directory may hold at an entry's name: a symbolic link (to /dev/zero, which
// would never end, or to a file of the user's), a file cut short by a writer that died in the
// middle of writing in place. Each is unusable, never followed, and writing the entry replaces
// it without touching what a link points to.
TEST(KernelCache, LinksAndCutEntriesAreUnusableAndReplaced) {
  const std::string dir = ::testing::TempDir() + "/safemotion-cache-links-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = dir + "/entry.kernels", victim = dir + "/victim";
  std::ofstream(victim) << "precious";
  for (const std::string& to : {std::string("/dev/zero"), victim}) {
    fs::remove(path);
    fs::create_symlink(to, path);
    const CacheEntry e = read_cache_entry(path, "k");
    EXPECT_EQ(e.status, CacheEntry::corrupt) << to;
    EXPECT_EQ(e.problem, "not a regular file") << to;
    ASSERT_EQ(write_cache_entry(path, "k", {"blob"}), "");
    EXPECT_FALSE(fs::is_symlink(path));
    EXPECT_EQ(read_cache_entry(path, "k").status, CacheEntry::valid);
  }
  std::ostringstream all;
  all << std::ifstream(victim).rdbuf();
  EXPECT_EQ(all.str(), "precious");

  ASSERT_EQ(write_cache_entry(path, "k", {std::string(5000, 'x')}), "");
  const std::uintmax_t size = fs::file_size(path);
  fs::resize_file(path, size / 2);  // a writer that died half way through
  const CacheEntry cut = read_cache_entry(path, "k");
  EXPECT_EQ(cut.status, CacheEntry::corrupt);
  EXPECT_TRUE(cut.blobs.empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace safemotion::jit
