// `safeplan multistart` end to end on the paper's 5 cm step (time-minimum, a few runs on two
// workers): the CSV and the summary of a safe batch (16 sub-intervals instead of 128, to keep it
// to seconds), resuming a cut file and an interrupted classical batch (Ctrl-C, kill -9) so that
// only the missing seeds run, and other settings on the same file rejected.
#include <dirent.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "runtime/multistart/results_file.hpp"
#include "temp_dir.hpp"

namespace safemotion::multistart {
namespace {

using Json = nlohmann::ordered_json;

const std::string kProblem = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/step5cm.yaml";

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Starts safeplan ARGS with stdout and stderr to OUT and ERR, in a process group of its own (as
// a shell's job: Ctrl-C signals the whole group).
pid_t start_safeplan(const std::vector<std::string>& args, const std::string& out,
                     const std::string& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv = {const_cast<char*>(SAFEPLAN_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(SAFEPLAN_BINARY, argv.data());
    ::_exit(127);
  }
  if (pid > 0) ::setpgid(pid, pid);  // either side may run first
  return pid;
}

// The exit code, or 128 + the signal.
int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct Outcome {
  int code;
  std::string out, err;
};

Outcome safeplan(const TempDir& dir, const std::vector<std::string>& args) {
  const std::string out = dir.path + "/stdout", err = dir.path + "/stderr";
  const int code = wait_for(start_safeplan(args, out, err));
  return {code, file_text(out), file_text(err)};
}

// A quick safe batch: 16 sub-intervals per interval instead of 128, the dense check on 2,000
// samples instead of 100,000.
std::vector<std::string> batch(const std::string& csv, int runs,
                               std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"multistart", kProblem, "--runs",    std::to_string(runs),
                                   "--jobs",     "2",      "--samples", "2000",
                                   "--splits",   "16",     "-o",        csv};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  for (std::size_t end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
    lines.push_back(text.substr(at, end - at));
  return lines;
}

std::map<std::uint64_t, RunRecord> by_seed(const std::string& csv) {
  std::map<std::uint64_t, RunRecord> m;
  for (const RunRecord& r : read_results(csv).records) m[r.seed] = r;
  return m;
}

// Processes whose command line names DIR (the batch's workers are copies of safeplan).
int processes_naming(const std::string& dir) {
  int n = 0;
  DIR* proc = ::opendir("/proc");
  while (dirent* e = proc ? ::readdir(proc) : nullptr) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::string cmdline = file_text(std::string("/proc/") + e->d_name + "/cmdline");
    for (char& c : cmdline) c = c ? c : ' ';
    if (cmdline.find(dir) != std::string::npos) ++n;
  }
  if (proc) ::closedir(proc);
  return n;
}

// Waits (up to a minute) until CSV holds at least ROWS runs.
void wait_for_rows(const std::string& csv, std::size_t rows) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines_of(file_text(csv)).size() < rows + 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

TEST(MultistartCommand, WritesTheCsvAndTheSummaryThenResumesACutFile) {
  const TempDir dir;
  const std::string csv = dir.path + "/safe_time.csv";
  const Outcome first = safeplan(dir, batch(csv, 4));
  ASSERT_EQ(first.code, 0) << first.err;
  const std::vector<std::string> lines = lines_of(file_text(csv));
  ASSERT_EQ(lines.size(), 6u) << file_text(csv);
  EXPECT_EQ(lines[0].rfind("# safemotion-multistart/1 {", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1], csv_header());
  const std::map<std::uint64_t, RunRecord> runs = by_seed(csv);
  const Json settings = read_results(csv).settings;
  const double t_min = settings["problem"]["duration"][0],
               t_max = settings["problem"]["duration"][1];
  EXPECT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs.begin()->first, 1u);  // the problem file's seed 1, then 2, 3, 4
  EXPECT_EQ(runs.rbegin()->first, 4u);
  int solved = 0;
  for (const auto& [seed, r] : runs) {
    EXPECT_EQ(r.method, "safe");
    EXPECT_EQ(r.cost_function, "time");
    if (!r.succeeded()) continue;
    ++solved;
    ASSERT_TRUE(r.cost && r.worst_violation) << "seed " << seed;
    EXPECT_TRUE(r.certified) << "seed " << seed;
    EXPECT_TRUE(r.converged()) << "seed " << seed;
    EXPECT_GE(*r.cost, t_min) << "seed " << seed;  // the cost is the duration
    EXPECT_LE(*r.cost, t_max) << "seed " << seed;
    EXPECT_LE(*r.worst_violation, 0.0) << "seed " << seed << ": a certified plan violates "
                                       << r.worst_constraint << " between samples";
  }
  EXPECT_GE(solved, 2) << file_text(csv);

  const std::string md = file_text(dir.path + "/safe_time.summary.md");
  EXPECT_EQ(first.out, md);
  EXPECT_NE(md.find("| cost value |"), std::string::npos) << md;
  EXPECT_NE(md.find("| failure |"), std::string::npos) << md;
  const Json j = Json::parse(file_text(dir.path + "/safe_time.summary.json"));
  EXPECT_EQ(j["runs"], 4);
  long total = j["failures"]["runs"].get<long>();
  for (const Json& c : j["clusters"]) total += c["runs"].get<long>();
  EXPECT_EQ(total, 4);
  EXPECT_EQ(j["converged"]["dense_violations"], 0);

  // Cut after the second run, in the middle of the third: the rerun keeps the two, discards the
  // partial line and runs the other two seeds again, to the same results.
  const std::string kept = lines[0] + "\n" + lines[1] + "\n" + lines[2] + "\n" + lines[3] + "\n";
  std::ofstream(csv, std::ios::binary) << kept << lines[4].substr(0, lines[4].size() / 2);
  const Outcome resumed = safeplan(dir, batch(csv, 4));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("discarded its last line"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("2 of the 4 runs are in"), std::string::npos) << resumed.err;
  const std::string after = file_text(csv);
  EXPECT_EQ(after.substr(0, kept.size()), kept);
  EXPECT_EQ(lines_of(after).size(), 6u) << after;
  for (const auto& [seed, r] : by_seed(csv)) {
    ASSERT_TRUE(runs.count(seed)) << "seed " << seed;
    EXPECT_EQ(r.status, runs.at(seed).status) << "seed " << seed;
    EXPECT_EQ(r.cost, runs.at(seed).cost) << "seed " << seed << ": the solve is not repeatable";
  }

  // Nothing left to do: no run, the same summary.
  const Outcome again = safeplan(dir, batch(csv, 4));
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(file_text(csv), after);

  // Other settings on the same file: exit 2 naming them, the file untouched.
  const Outcome classical = safeplan(dir, batch(csv, 4, {"--method", "classical"}));
  EXPECT_EQ(classical.code, 2) << classical.err;
  EXPECT_NE(classical.err.find("method \"safe\" in the file, \"classical\" now"), std::string::npos)
      << classical.err;
  const Outcome intervals = safeplan(dir, batch(csv, 4, {"--intervals", "3"}));
  EXPECT_EQ(intervals.code, 2) << intervals.err;
  EXPECT_NE(intervals.err.find("discretisation.intervals 5 in the file, 3 now"), std::string::npos)
      << intervals.err;
  EXPECT_EQ(file_text(csv), after);

  // The summary again, from the CSV alone, at another resolution.
  const Outcome summary =
      safeplan(dir, {"multistart", "--summary-only", "--resolution", "0.5", "-o", csv});
  EXPECT_EQ(summary.code, 0) << summary.err;
  EXPECT_NE(summary.out.find("relative resolution 0.5"), std::string::npos) << summary.out;
  EXPECT_EQ(summary.out, file_text(dir.path + "/safe_time.summary.md"));
}

TEST(MultistartCommand, AnInterruptedBatchKeepsItsRunsAndResumes) {
  const TempDir dir;
  const std::string csv = dir.path + "/runs.csv";
  const std::string out = dir.path + "/out", err = dir.path + "/err";
  const int runs = 10;
  const std::vector<std::string> classical = {"--method", "classical"};  // ~0.5 s a run

  // Ctrl-C after the first run, to the parent and its workers: exit 130, what finished is kept,
  // no worker left.
  pid_t pid = start_safeplan(batch(csv, runs, classical), out, err);
  wait_for_rows(csv, 1);
  ::kill(-pid, SIGINT);
  EXPECT_EQ(wait_for(pid), 128 + SIGINT) << file_text(err);
  EXPECT_NE(file_text(err).find("run the same command to resume"), std::string::npos)
      << file_text(err);
  EXPECT_EQ(processes_naming(dir.path), 0);
  const std::string after_interrupt = file_text(csv);
  const std::size_t kept = lines_of(after_interrupt).size() - 2;
  ASSERT_GE(kept, 1u);
  ASSERT_LT(kept, static_cast<std::size_t>(runs)) << "the batch ended before the interrupt";

  // kill -9 of the parent: the workers die with it.
  pid = start_safeplan(batch(csv, runs, classical), out, err);
  wait_for_rows(csv, kept + 1);
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (processes_naming(dir.path) > 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(processes_naming(dir.path), 0);
  const std::string after_kill = file_text(csv);
  EXPECT_EQ(after_kill.substr(0, after_interrupt.size()), after_interrupt);
  const std::size_t kept_after_kill = lines_of(after_kill).size() - 2;

  // The rerun does only the missing seeds.
  const Outcome resumed = safeplan(dir, batch(csv, runs, classical));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(kept_after_kill) + " of the 10 runs are in"),
            std::string::npos)
      << resumed.err;
  const std::string final_text = file_text(csv);
  EXPECT_EQ(final_text.substr(0, after_kill.size()), after_kill);
  const std::map<std::uint64_t, RunRecord> all = by_seed(csv);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(runs)) << final_text;
  EXPECT_EQ(all.begin()->first, 1u);
  EXPECT_EQ(all.rbegin()->first, static_cast<std::uint64_t>(runs));
  for (const auto& [seed, r] : all)
    EXPECT_EQ(r.status.rfind("crashed", 0), std::string::npos) << "seed " << seed;
}

TEST(MultistartCommand, BadUsageIsExit2AndWritesNothing) {
  const TempDir dir;
  const std::string csv = dir.path + "/r.csv";
  EXPECT_EQ(safeplan(dir, {"multistart", kProblem, "-o", csv}).code, 2);       // no --runs
  EXPECT_EQ(safeplan(dir, {"multistart", "--runs", "3", "-o", csv}).code, 2);  // no PROBLEM
  EXPECT_EQ(safeplan(dir, batch(csv, 3, {"--jobs", "0"})).code, 2);
  const Outcome missing = safeplan(dir, {"multistart", "--summary-only", "-o", csv});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find(csv), std::string::npos) << missing.err;
  std::ofstream(dir.path + "/other.csv") << "a,b\n1,2\n";
  const Outcome other = safeplan(dir, batch(dir.path + "/other.csv", 3));
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("line 1"), std::string::npos) << other.err;
  EXPECT_EQ(file_text(dir.path + "/other.csv"), "a,b\n1,2\n");
  EXPECT_FALSE(std::ifstream(csv).good());
}

}  // namespace
}  // namespace safemotion::multistart
