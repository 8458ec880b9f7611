// `safeplan multistart` end to end on the paper's 5 cm step (time-minimum, a few runs on two
// workers): the CSV and the summary of a safe batch (16 sub-intervals instead of 128, to keep it
// to seconds), resuming a cut file and an interrupted classical batch (Ctrl-C, kill -9) so that
// only the missing seeds run, and other settings on the same file rejected.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "batch_process.hpp"
#include "runtime/multistart/results_file.hpp"
#include "temp_dir.hpp"

namespace safemotion::multistart {
namespace {

using Json = nlohmann::ordered_json;

const std::string kProblem = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/step5cm.yaml";

Outcome safeplan(const TempDir& dir, const std::vector<std::string>& args) {
  return multistart::safeplan(dir.path, args);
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

std::map<std::uint64_t, RunRecord> by_seed(const std::string& csv) {
  std::map<std::uint64_t, RunRecord> m;
  for (const RunRecord& r : read_results(csv).records) m[r.seed] = r;
  return m;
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
  // Enough runs that the batch is still going when the interrupt comes: a classical run of the
  // sagittal step takes about 0.07 s.
  const int runs = 30;
  const std::vector<std::string> classical = {"--method", "classical"};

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
  EXPECT_EQ(wait_until_none_names(dir.path), 0);
  const std::string after_kill = file_text(csv);
  EXPECT_EQ(after_kill.substr(0, after_interrupt.size()), after_interrupt);
  const std::size_t kept_after_kill = lines_of(after_kill).size() - 2;

  // The rerun does only the missing seeds.
  const Outcome resumed = safeplan(dir, batch(csv, runs, classical));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(kept_after_kill) + " of the " + std::to_string(runs) +
                             " runs are in"),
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
  const Outcome summary_mpi =
      safeplan(dir, {"multistart", "--summary-only", "--mpi", "-o", dir.path + "/other.csv"});
  EXPECT_EQ(summary_mpi.code, 2);
  EXPECT_NE(summary_mpi.err.find("takes no --mpi"), std::string::npos) << summary_mpi.err;
}

// Built without MPI, --mpi says how to get it (with MPI, tests/multistart/test_mpi_batches.cpp
// runs it under mpirun).
TEST(MultistartCommand, MpiWithoutMpiSaysHowToGetIt) {
  if (SAFEMOTION_HAVE_MPI) GTEST_SKIP() << "built with MPI";
  const TempDir dir;
  const Outcome o = safeplan(dir, batch(dir.path + "/r.csv", 2, {"--mpi"}));
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("rebuild with libopenmpi-dev installed (scripts/install-deps)"),
            std::string::npos)
      << o.err;
  EXPECT_FALSE(std::ifstream(dir.path + "/r.csv").good());
}

}  // namespace
}  // namespace safemotion::multistart
