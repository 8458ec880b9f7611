// `safeplan sweep` end to end: classical 4, 5 and 6 cm steps (start and end moved together,
// --with), two runs each on two workers: the library's index, its best plans (certified,
// readable from the library), and a resume of a cut runs.csv that runs only what is missing and
// gives the same index; a larger --runs-per-point extends it; other settings, a lost plan file,
// a pipe in its place and bad flags are user errors that name them and leave nothing behind.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "batch_process.hpp"
#include "runtime/multistart/results_file.hpp"
#include "temp_dir.hpp"

namespace safemotion::multistart {
namespace {

namespace fs = std::filesystem;

const std::string kProblem = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/step5cm.yaml";

// Three classical step lengths (about 0.5 s a run) on two workers.
std::vector<std::string> sweep(const std::string& library, int runs,
                               std::vector<std::string> more = {}) {
  more.insert(more.begin(), {"--jobs", "2"});
  return three_step_sweep(kProblem, library, runs, more);
}

TEST(SweepCommand, WritesTheLibraryAndResumesIt) {
  const TempDir dir;
  const std::string library = dir.path + "/steps";
  const Outcome first = safeplan(dir.path, sweep(library, 2));
  ASSERT_EQ(first.code, 0) << first.err;
  const std::vector<std::string> index = lines_of(file_text(library + "/index.csv"));
  ASSERT_EQ(index.size(), 4u) << file_text(library + "/index.csv");
  EXPECT_EQ(index[0],
            "point,boundary.end.x,boundary.start.x,runs,certified_runs,certified,seed,cost,"
            "duration,file");
  EXPECT_EQ(index[1].rfind("0,0.04,-0.04,2,", 0), 0u) << index[1];
  EXPECT_EQ(index[3].rfind("2,0.06,-0.06,2,", 0), 0u) << index[3];
  EXPECT_NE(first.out.find("| point | boundary.end.x | boundary.start.x |"), std::string::npos)
      << first.out;
  double previous = 0;
  for (std::size_t p = 0; p < 3; ++p) {
    const std::string name = "point-000" + std::to_string(p) + ".json";
    ASSERT_NE(index[p + 1].find(",1,"), std::string::npos) << "no certified plan: " << index[p + 1];
    EXPECT_EQ(index[p + 1].substr(index[p + 1].rfind(',') + 1), name);
    const nlohmann::json plan = nlohmann::json::parse(file_text(library + "/" + name));
    EXPECT_EQ(plan["format"], "safemotion-trajectory/1");
    EXPECT_EQ(plan["certified"], true);
    EXPECT_TRUE(fs::exists(fs::path(library) / plan["model"]["urdf"].get<std::string>()));
    EXPECT_DOUBLE_EQ(plan["problem"]["end"]["x"].get<double>(), 0.04 + 0.01 * p);
    EXPECT_GT(plan["duration"].get<double>(), previous);  // a longer step takes longer
    previous = plan["duration"];
  }

  // A sweep cut while it wrote the fourth run's row, the index gone: the rerun does the other
  // three and gives the same index. Made as a real interruption leaves it (one run per point
  // done, a partial line after them): cutting complete rows out of the library above could drop
  // the row of a run whose plan file is already its point's best, which no interruption does
  // (a run's row is written before its file).
  const std::string runs_csv = library + "/runs.csv";
  ASSERT_EQ(lines_of(file_text(runs_csv)).size(), 8u);  // settings, header, 6 runs
  const std::string cut = dir.path + "/cut";
  const Outcome one_run = safeplan(dir.path, sweep(cut, 1));
  ASSERT_EQ(one_run.code, 0) << one_run.err;
  const std::string cut_csv = cut + "/runs.csv", kept = file_text(cut_csv);
  std::ofstream(cut_csv, std::ios::binary | std::ios::app)
      << lines_of(file_text(runs_csv)).back().substr(0, 20);
  fs::remove(cut + "/index.csv");
  const Outcome resumed = safeplan(dir.path, sweep(cut, 2));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("discarded its last line"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("3 of the 6 runs are in"), std::string::npos) << resumed.err;
  EXPECT_EQ(file_text(cut_csv).substr(0, kept.size()), kept);
  EXPECT_EQ(lines_of(file_text(cut + "/index.csv")), index);

  // A third run per point extends it.
  const Outcome extended = safeplan(dir.path, sweep(library, 3));
  ASSERT_EQ(extended.code, 0) << extended.err;
  EXPECT_NE(extended.err.find("6 of the 9 runs are in"), std::string::npos) << extended.err;
  EXPECT_EQ(read_results(runs_csv, kSweepResults).records.size(), 9u);

  // Other settings, another grid, a lost plan: exit 2, naming them; runs.csv untouched.
  const std::string before = file_text(runs_csv);
  const Outcome safe = safeplan(dir.path, sweep(library, 3, {"--grid", "9"}));
  EXPECT_EQ(safe.code, 2) << safe.err;
  EXPECT_NE(safe.err.find("discretisation.grid 15 in the file, 9 now"), std::string::npos)
      << safe.err;
  std::vector<std::string> other_grid = sweep(library, 3);
  other_grid[5] = "boundary.end.x=0.04:0.05:0.01";
  other_grid[7] = "boundary.start.x=-0.04:-0.05:-0.01";
  const Outcome grid = safeplan(dir.path, other_grid);
  EXPECT_EQ(grid.code, 2) << grid.err;
  EXPECT_NE(grid.err.find("sweep"), std::string::npos) << grid.err;
  fs::remove(library + "/point-0001.json");
  const Outcome lost = safeplan(dir.path, sweep(library, 3));
  EXPECT_EQ(lost.code, 2) << lost.err;
  EXPECT_NE(lost.err.find("point-0001.json: (file): expected the plan of point 1's best run"),
            std::string::npos)
      << lost.err;
  EXPECT_EQ(file_text(runs_csv), before);
  // A pipe planted in its place is refused as an input file, not read (which never ends).
  ASSERT_EQ(::mkfifo((library + "/point-0001.json").c_str(), 0600), 0);
  const Outcome pipe = safeplan(dir.path, sweep(library, 3));
  EXPECT_EQ(pipe.code, 2) << pipe.err;
  EXPECT_NE(pipe.err.find("point-0001.json: (file): expected a readable trajectory file"),
            std::string::npos)
      << pipe.err;
  EXPECT_EQ(file_text(runs_csv), before);
}

TEST(SweepCommand, BadFlagsAreExit2AndLeaveNoLibrary) {
  const TempDir dir;
  const std::string library = dir.path + "/lib";
  auto refused = [&](std::vector<std::string> args, const std::string& message) {
    const Outcome o = safeplan(dir.path, args);
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(library)) << message;
  };
  auto with_set = [&](const std::string& set) {
    std::vector<std::string> args = sweep(library, 2);
    args[5] = set;
    return args;
  };
  refused(with_set("boundary.end.x=0.1:0.02:0.01"),
          "--set boundary.end.x=0.1:0.02:0.01: expected FROM <= TO for STEP > 0");
  refused(with_set("boundary.end.xx=0.04:0.06:0.01"),
          "--set boundary.end.xx=0.04:0.06:0.01 (boundary.end.xx = 0.04): " + kProblem +
              ": boundary.end.xx: unknown key; hint: did you mean x?");
  refused(with_set("boundary.end.x.y=0.04:0.06:0.01"),
          "--set boundary.end.x.y=0.04:0.06:0.01: expected a mapping or a list at boundary.end.x");
  refused(with_set("duration.0=-1:1:1"), "--set duration.0=-1:1:1 (duration.0 = -1)");
  refused(with_set("seed=1:3:1"), "give --seed");
  refused(with_set("boundary.end.x=0.04:0.05:0.01"),
          "--with boundary.start.x=-0.04:-0.06:-0.01: "
          "expected 2 values");
  std::vector<std::string> no_jobs = sweep(library, 2);
  *(std::find(no_jobs.begin(), no_jobs.end(), "--jobs") + 1) = "0";
  refused(no_jobs, "--jobs 0: expected at least 1 worker process");
  fs::create_directory(library);
  std::ofstream(library + "/mine.txt") << "a file of someone's\n";
  const Outcome foreign = safeplan(dir.path, sweep(library, 2));
  EXPECT_EQ(foreign.code, 2);
  EXPECT_NE(foreign.err.find("expected an empty directory or a library"), std::string::npos)
      << foreign.err;
  EXPECT_EQ(fs::directory_iterator(library)->path().filename(), "mine.txt");
}

}  // namespace
}  // namespace safemotion::multistart
