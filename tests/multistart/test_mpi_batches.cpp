// `safeplan multistart --mpi` and `safeplan sweep --mpi` under `mpirun --oversubscribe -n 3` on
// this machine (docs/MPI.md), on classical 5 cm steps (about 0.5 s a run): the rows are those of
// the local pool, row for row; one rank solves alone; a job interrupted (Ctrl-C to mpirun) or
// whose rank is killed mid-solve keeps every finished row, leaves no process behind and
// resumes; a rank's own set-up error is reported by rank 0; a sweep gives the library the local
// pool gives.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "batch_process.hpp"
#include "runtime/multistart/results_file.hpp"
#include "temp_dir.hpp"

namespace safemotion::multistart {
namespace {

namespace fs = std::filesystem;

const std::string kProblem = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/step5cm.yaml";

std::vector<std::string> classical_batch(const std::string& csv, int runs,
                                         std::vector<std::string> more) {
  std::vector<std::string> args = {
      "multistart",         kProblem,    "--method", "classical", "--runs",
      std::to_string(runs), "--samples", "2000",     "-o",        csv};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// mpirun -n RANKS safeplan ARGS. Open MPI refuses to run as root (CI does) unless told twice.
// In a sanitizer build, the ranks skip the leak check: Open MPI's own allocations outlive
// MPI_Finalize, in plugins it has unloaded by then, so that not even a suppression can name
// them (safeplan's code is leak-checked by the tests without MPI).
std::vector<std::string> under_mpirun(int ranks, const std::vector<std::string>& args) {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string no_leak_check = "detect_leaks=0";
  if (!asan || std::string(asan).find(no_leak_check) == std::string::npos)
    ::setenv("ASAN_OPTIONS",
             ((asan && *asan ? std::string(asan) + ":" : std::string()) + no_leak_check).c_str(),
             1);
  std::vector<std::string> all = {"--oversubscribe", "-n", std::to_string(ranks), SAFEPLAN_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  return all;
}

Outcome mpirun(const TempDir& dir, int ranks, const std::vector<std::string>& args) {
  return run_program(dir.path, MPIEXEC_BINARY, under_mpirun(ranks, args));
}

std::map<std::uint64_t, RunRecord> by_seed(const std::string& csv) {
  std::map<std::uint64_t, RunRecord> m;
  for (const RunRecord& r : read_results(csv).records) m[r.seed] = r;
  return m;
}

// Everything a run's outcome is, to the last bit; not its times.
void expect_same_run(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.status, b.status) << "seed " << a.seed;
  EXPECT_EQ(a.solver_converged, b.solver_converged) << "seed " << a.seed;
  EXPECT_EQ(a.cost, b.cost) << "seed " << a.seed;
  EXPECT_EQ(a.iterations, b.iterations) << "seed " << a.seed;
  EXPECT_EQ(a.certified, b.certified) << "seed " << a.seed;
  EXPECT_EQ(a.worst_violation, b.worst_violation) << "seed " << a.seed;
  EXPECT_EQ(a.worst_constraint, b.worst_constraint) << "seed " << a.seed;
}

// The lines of a summary that do not depend on times.
std::string table_of(const std::string& md) {
  std::string table;
  for (const std::string& line : lines_of(md))
    if (line.rfind("|", 0) == 0) table += line + "\n";
  return table;
}

// The process mpirun PID started as rank RANK.
pid_t rank_of_job(pid_t mpirun_pid, int rank) {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = proc_text(entry.path() / "stat");
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    int parent = 0;
    if (std::sscanf(stat.c_str() + close + 2, "%*c %d", &parent) != 1 || parent != mpirun_pid)
      continue;
    std::string environ = proc_text(entry.path() / "environ");
    for (char& c : environ) c = c ? c : '\n';
    if (("\n" + environ).find("\n" + wanted + "\n") != std::string::npos) return std::stoi(name);
  }
  return -1;
}

TEST(MpiBatches, RowsAreTheLocalPoolsRowForRow) {
  const TempDir dir;
  const std::string local = dir.path + "/local.csv", mpi = dir.path + "/mpi.csv";
  const Outcome pool = safeplan(dir.path, classical_batch(local, 5, {"--jobs", "2"}));
  ASSERT_EQ(pool.code, 0) << pool.err;
  const Outcome job = mpirun(dir, 3, classical_batch(mpi, 5, {"--mpi"}));
  ASSERT_EQ(job.code, 0) << job.err;
  EXPECT_NE(job.err.find("rank 0 spent"), std::string::npos) << job.err;
  EXPECT_EQ(lines_of(file_text(mpi))[0], lines_of(file_text(local))[0]);  // the settings
  const std::map<std::uint64_t, RunRecord> a = by_seed(local), b = by_seed(mpi);
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(b.size(), 5u);
  for (const auto& [seed, r] : a) expect_same_run(r, b.at(seed));
  EXPECT_EQ(table_of(job.out), table_of(pool.out));
  EXPECT_EQ(table_of(file_text(dir.path + "/mpi.summary.md")), table_of(pool.out));

  // One rank solves alone (a worker process of rank 0); with none, it is refused.
  const std::string alone = dir.path + "/alone.csv";
  const Outcome one = mpirun(dir, 1, classical_batch(alone, 2, {"--mpi"}));
  ASSERT_EQ(one.code, 0) << one.err;
  for (const auto& [seed, r] : by_seed(alone)) expect_same_run(r, a.at(seed));
  const Outcome none =
      mpirun(dir, 1, classical_batch(dir.path + "/none.csv", 2, {"--mpi", "--jobs", "0"}));
  EXPECT_EQ(none.code, 2) << none.err;
  EXPECT_NE(none.err.find("no rank would solve"), std::string::npos) << none.err;
}

// A rank whose own set-up fails (here: its problem file is missing, as on a node without the
// shared file system) is reported by rank 0, once, with its rank; the batch leaves no CSV.
TEST(MpiBatches, ARanksOwnSetUpErrorIsReportedByRankZero) {
  const TempDir dir;
  const std::string csv = dir.path + "/runs.csv";
  std::vector<std::string> args = under_mpirun(1, classical_batch(csv, 4, {"--mpi"}));
  args.insert(args.end(), {":", "-n", "1", SAFEPLAN_BINARY});
  const std::vector<std::string> broken =
      classical_batch(csv, 4, {"--mpi"});  // the same, but for its problem file
  args.insert(args.end(), broken.begin(), broken.end());
  args[args.size() - broken.size() + 1] = dir.path + "/missing.yaml";
  const Outcome o = run_program(dir.path, MPIEXEC_BINARY, args);
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("missing.yaml: (file): expected a readable problem file"), std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("(MPI rank 1)"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_EQ(wait_until_none_names(dir.path), 0);
}

TEST(MpiBatches, AnInterruptedOrBrokenJobKeepsItsRowsAndResumes) {
  const TempDir dir;
  const std::string csv = dir.path + "/runs.csv";
  const std::string out = dir.path + "/out", err = dir.path + "/err";
  // Enough runs that the batch is still going when the interrupt comes: a classical run of the
  // sagittal step takes about 0.07 s.
  const int runs = 40;
  const std::vector<std::string> args = under_mpirun(3, classical_batch(csv, runs, {"--mpi"}));

  // Ctrl-C to mpirun, which stops every rank. Rank 0 then says how far it got, but that line
  // is not checked here: Open MPI stops forwarding the ranks' output while it tears the job
  // down, and lost it in 2 of 3 runs on an idle machine. What must hold is below: complete rows,
  // no process left, and the resume.
  pid_t pid = start_program(MPIEXEC_BINARY, args, out, err);
  wait_for_rows(csv, 1);
  ::kill(pid, SIGINT);
  EXPECT_NE(wait_for(pid), 0);
  EXPECT_EQ(wait_until_none_names(dir.path), 0);
  const std::string after_interrupt = file_text(csv);
  const std::size_t kept = lines_of(after_interrupt).size() - 2;
  ASSERT_GE(kept, 1u);
  ASSERT_LT(kept, static_cast<std::size_t>(runs)) << "the batch ended before the interrupt";

  // Rank 1 killed in the middle of a solve: mpirun ends the job; the rows are kept.
  pid = start_program(MPIEXEC_BINARY, args, out, err);
  wait_for_rows(csv, kept + 1);
  const pid_t rank1 = rank_of_job(pid, 1);
  ASSERT_GT(rank1, 0) << "no rank 1 among mpirun's children";
  ::kill(rank1, SIGKILL);
  EXPECT_NE(wait_for(pid), 0);
  EXPECT_EQ(wait_until_none_names(dir.path), 0);
  const std::string after_kill = file_text(csv);
  EXPECT_EQ(after_kill.substr(0, after_interrupt.size()), after_interrupt);
  EXPECT_EQ(after_kill.back(), '\n');
  const std::size_t kept_after_kill = lines_of(after_kill).size() - 2;

  // The same command again runs only the seeds not in the file (rank 1's among them).
  pid = start_program(MPIEXEC_BINARY, args, out, err);
  ASSERT_EQ(wait_for(pid), 0) << file_text(err);
  EXPECT_NE(file_text(err).find(std::to_string(kept_after_kill) + " of the " +
                                std::to_string(runs) + " runs are in"),
            std::string::npos)
      << file_text(err);
  const std::map<std::uint64_t, RunRecord> all = by_seed(csv);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(runs)) << file_text(csv);
  EXPECT_EQ(lines_of(file_text(csv)).size(), static_cast<std::size_t>(runs) + 2);
  for (const auto& [seed, r] : all) EXPECT_FALSE(r.crashed()) << "seed " << seed;
}

TEST(MpiBatches, ASweepGivesTheLibraryOfTheLocalPool) {
  const TempDir dir;
  auto sweep = [&](const std::string& library, const std::vector<std::string>& more) {
    return three_step_sweep(kProblem, library, 2, more);
  };
  const Outcome pool = safeplan(dir.path, sweep(dir.path + "/local", {"--jobs", "2"}));
  ASSERT_EQ(pool.code, 0) << pool.err;
  const Outcome job = mpirun(dir, 3, sweep(dir.path + "/mpi", {"--mpi"}));
  ASSERT_EQ(job.code, 0) << job.err;
  EXPECT_EQ(file_text(dir.path + "/mpi/index.csv"), file_text(dir.path + "/local/index.csv"));
  for (const std::string name : {"point-0000.json", "point-0001.json", "point-0002.json"}) {
    nlohmann::json a = nlohmann::json::parse(file_text(dir.path + "/local/" + name));
    nlohmann::json b = nlohmann::json::parse(file_text(dir.path + "/mpi/" + name));
    for (nlohmann::json* plan : {&a, &b})
      for (const char* time : {"seconds", "cpu_seconds"}) (*plan)["solver"].erase(time);
    EXPECT_EQ(a, b) << name;
  }
}

}  // namespace
}  // namespace safemotion::multistart
