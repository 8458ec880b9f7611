// run_multistart in this process, with a stand-in for planner::plan (its dependency-injection
// point) so that a run can throw or crash on purpose: a run that throws is recorded as an
// `error: ...` row and the batch goes on; a resume runs a crashed seed again (its new row
// supersedes the crashed one, the summary counts each seed once) but not a seed that threw.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "runtime/multistart/multistart.hpp"
#include "runtime/multistart/results_file.hpp"
#include "temp_dir.hpp"

namespace safemotion::multistart {
namespace {

using Json = nlohmann::ordered_json;

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The seeds the stand-in planner ran, one per line, in the order they finished.
std::string ran(const std::string& log) { return file_text(log); }

// Seed 2's worker dies the first time it runs (exit status 7), seed 3 always throws, every
// other seed "solves" to cost 1; each run appends its seed to LOG.
PlanRunner stand_in(const std::string& log, const std::string& marker) {
  return
      [log, marker](const Problem& problem, const ModelWithKernels&, const planner::PlanOptions&) {
        std::ofstream(log, std::ios::app) << problem.seed << "\n";
        if (problem.seed == 2 && !std::ifstream(marker).good()) {
          std::ofstream(marker) << "1";
          ::_exit(7);
        }
        if (problem.seed == 3)
          throw std::runtime_error("the kernels returned NaN, \"again\",\nat s = 0.5; " +
                                   std::string(200, 'x'));
        planner::PlanResult r;
        r.status = "solved";
        r.exit_code = 0;
        r.certified = true;
        r.solve.status = "solved";
        r.solve.converged = true;
        r.solve.cost = 1.0;
        r.solve.x = {1.0};
        return r;
      };
}

struct Batch {
  int code;
  std::string out, err;
};

Batch run_batch(const std::string& csv, long runs, const PlanRunner& plan) {
  Problem problem;  // method safe, cost time, seed 1
  KernelSet kernels;
  kernels.model_hash = "stand-in";
  const ModelWithKernels mk{Model{}, &kernels, {}};
  MultistartOptions options;
  options.problem_file = "stand-in.yaml";
  options.runs = runs;
  options.jobs = 2;
  options.results = csv;
  options.dense_samples = 10;
  std::ostringstream out, err;
  const int code = run_multistart(problem, mk, options, out, err, false, plan);
  return {code, out.str(), err.str()};
}

TEST(MultistartRuns, AThrowingRunIsAnErrorRowAndACrashedOneRunsAgainOnResume) {
  const TempDir dir;
  const std::string csv = dir.path + "/runs.csv", log = dir.path + "/ran",
                    marker = dir.path + "/seed2-crashed";
  const PlanRunner plan = stand_in(log, marker);

  const Batch first = run_batch(csv, 5, plan);
  ASSERT_EQ(first.code, 0) << first.err;
  ResultsContent c = read_results(csv);
  ASSERT_EQ(c.records.size(), 5u) << file_text(csv);
  std::map<std::uint64_t, RunRecord> rows;
  for (const RunRecord& r : c.records) rows[r.seed] = r;
  EXPECT_EQ(rows[2].status, "crashed: exit status 7");
  const std::string error = rows[3].status;
  EXPECT_EQ(error.rfind("error: the kernels returned NaN, \"again\", at s = 0.5; xxx", 0), 0u)
      << error;
  EXPECT_LE(error.size(), std::string("error: ").size() + 120 + 3) << error;
  EXPECT_EQ(error.substr(error.size() - 3), "...") << error;
  EXPECT_FALSE(rows[3].converged());
  for (std::uint64_t seed : {1, 4, 5}) EXPECT_EQ(rows[seed].status, "solved") << seed;
  Json summary = Json::parse(file_text(dir.path + "/runs.summary.json"));
  EXPECT_EQ(summary["runs"], 5);
  EXPECT_EQ(summary["failures"]["runs"], 2);
  EXPECT_EQ(summary["failures"]["by_status"][error], 1);
  EXPECT_EQ(summary["failures"]["by_status"]["crashed: exit status 7"], 1);

  // The resume runs seed 2 again (it crashed), not seed 3 (it threw, and would again).
  std::ofstream(log, std::ios::trunc).close();
  const Batch resumed = run_batch(csv, 5, plan);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(ran(log), "2\n");
  EXPECT_NE(resumed.err.find("4 of the 5 runs are in " + csv +
                             " already; running the other 1 (1 of them again: crashed)"),
            std::string::npos)
      << resumed.err;
  c = read_results(csv);
  EXPECT_EQ(c.superseded, 1);
  ASSERT_EQ(c.records.size(), 5u) << file_text(csv);
  for (const RunRecord& r : c.records) {
    if (r.seed == 2) {
      EXPECT_EQ(r.status, "solved");
    }
  }
  summary = Json::parse(file_text(dir.path + "/runs.summary.json"));
  EXPECT_EQ(summary["runs"], 5);  // seed 2 once, its latest row
  EXPECT_EQ(summary["failures"]["runs"], 1);
  EXPECT_EQ(summary["failures"]["by_status"].size(), 1u) << summary["failures"].dump();
  EXPECT_EQ(summary["clusters"][0]["runs"], 4);

  // Nothing left: nothing runs; --summary-only counts the same.
  std::ofstream(log, std::ios::trunc).close();
  EXPECT_EQ(run_batch(csv, 5, plan).code, 0);
  EXPECT_EQ(ran(log), "");
  std::ostringstream out;
  EXPECT_EQ(summarise_results_file(csv, 1e-3, std::nullopt, out), 0);
  summary = Json::parse(file_text(dir.path + "/runs.summary.json"));
  EXPECT_EQ(summary["runs"], 5);
  EXPECT_EQ(summary["failures"]["runs"], 1);
}

}  // namespace
}  // namespace safemotion::multistart
