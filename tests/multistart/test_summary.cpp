// The repeatability summary: clusters at the stated relative resolution, shares of all runs, the
// failure definition, and dense-check violations among the converged runs.
#include <gtest/gtest.h>

#include "runtime/multistart/summary.hpp"

namespace safemotion::multistart {
namespace {

RunRecord run(const std::string& method, const std::string& status, double cost,
              bool certified = true, double worst = -0.1) {
  RunRecord r;
  r.method = method;
  r.cost_function = "time";
  r.status = status;
  r.cost = cost;
  r.certified = certified;
  // As the planner records them: these statuses converged, the others did not.
  r.solver_converged =
      status == "solved" || status == "solved_stalled" || status == "not_certified";
  if (r.solver_converged) r.worst_violation = worst;
  r.solve_seconds = status.rfind("crashed", 0) == 0 ? 0.0 : cost;  // distinct, known times
  return r;
}

TEST(Summary, ClustersStartAtTheirLowestCostAndSpanTheResolution) {
  // 1.0 and 1.0009 within 1e-3 of 1.0; 1.0015 is not (it starts the next cluster, which 1.0024
  // joins: single linkage would have chained all four).
  const std::vector<RunRecord> runs = {run("classical", "solved", 1.0009),
                                       run("classical", "solved", 1.0),
                                       run("classical", "solved", 1.0015),
                                       run("classical", "solved", 1.0024, true, 0.02),
                                       run("classical", "solved", 2.0),
                                       run("classical", "max_iterations", 1.5),
                                       run("classical", "failed: restoration", 1.7),
                                       run("classical", "crashed: signal 11", 0.0)};
  const Summary s = summarise(runs, 1e-3);
  EXPECT_EQ(s.runs, 8);
  ASSERT_EQ(s.clusters.size(), 3u);
  EXPECT_EQ(s.clusters[0].runs, 2);
  EXPECT_DOUBLE_EQ(s.clusters[0].low, 1.0);
  EXPECT_DOUBLE_EQ(s.clusters[0].high, 1.0009);
  EXPECT_DOUBLE_EQ(s.clusters[0].value, 0.5 * (1.0 + 1.0009));
  EXPECT_EQ(s.clusters[1].runs, 2);
  EXPECT_EQ(s.clusters[1].dense_violations, 1);
  EXPECT_DOUBLE_EQ(s.clusters[2].value, 2.0);
  EXPECT_EQ(s.failures, 3);
  EXPECT_EQ(s.failures_by_status.at("max_iterations"), 1);
  EXPECT_EQ(s.failures_by_status.at("crashed: signal 11"), 1);
  EXPECT_EQ(s.converged, 5);
  EXPECT_EQ(s.dense_violations, 1);
  long total = s.failures;
  for (const CostCluster& c : s.clusters) total += c.runs;
  EXPECT_EQ(total, s.runs);
  // A coarser resolution merges the first two clusters.
  EXPECT_EQ(summarise(runs, 1e-2).clusters.size(), 2u);
}

TEST(Summary, SafeRunsWithoutACertificateAreFailuresButConverged) {
  const std::vector<RunRecord> runs = {run("safe", "solved", 1.07),
                                       run("safe", "not_certified", 1.05, false, 0.001),
                                       run("safe", "infeasible", 1.2)};
  const Summary s = summarise(runs, 1e-3);
  EXPECT_EQ(s.failures, 2);
  EXPECT_EQ(s.failures_by_status.at("not_certified"), 1);
  ASSERT_EQ(s.clusters.size(), 1u);
  EXPECT_DOUBLE_EQ(s.clusters[0].value, 1.07);
  EXPECT_EQ(s.converged, 2);
  EXPECT_EQ(s.certified, 1);
  EXPECT_EQ(s.dense_violations, 1);
  EXPECT_DOUBLE_EQ(s.solve_median, 1.07);
}

TEST(Summary, ConvergenceIsTheRecordedVerdictNotAStatusList) {
  // solved_stalled (the planner's stall rule) converged; a status this code has never heard of
  // counts as whatever the planner recorded.
  RunRecord novel = run("classical", "solved_somehow", 1.3);
  novel.solver_converged = true;
  const std::vector<RunRecord> runs = {run("safe", "solved_stalled", 1.07),
                                       run("safe", "solved_stalled", 1.0701, false, 0.001), novel,
                                       run("safe", "crashed: signal 9 (Killed)", 0.0)};
  const Summary s = summarise(runs, 1e-3);
  EXPECT_EQ(s.converged, 3);
  EXPECT_EQ(s.failures, 2);  // the uncertified safe run and the crash
  EXPECT_EQ(s.failures_by_status.at("solved_stalled"), 1);
  ASSERT_EQ(s.clusters.size(), 2u);
  EXPECT_EQ(s.clusters[0].runs, 1);
  EXPECT_DOUBLE_EQ(s.clusters[1].value, 1.3);
  // The crash has no solve time: the median is of 1.07, 1.0701 and 1.3.
  EXPECT_DOUBLE_EQ(s.solve_median, 1.0701);
}

TEST(Summary, MarkdownAndJsonCarryTheTable) {
  const std::vector<RunRecord> runs = {
      run("classical", "solved", 1.055), run("classical", "solved", 1.055),
      run("classical", "solved", 1.125, true, 0.01), run("classical", "max_iterations", 3.0)};
  const Summary s = summarise(runs, 1e-3);
  const nlohmann::ordered_json settings = {{"problem_file", "step.yaml"},
                                           {"method", "classical"},
                                           {"cost", "time"},
                                           {"discretisation", {{"grid", 15}}},
                                           {"dense_samples", 1000}};
  const std::string md = summary_markdown(s, settings);
  EXPECT_NE(md.find("classical, a grid of 15 points, time-minimum, 4 runs"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| 1.055 | 1.055 to 1.055 | 2 | 50 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1.125 | 1.125 to 1.125 | 1 | 25 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| failure | | 1 | 25 | |"), std::string::npos) << md;
  EXPECT_NE(md.find("1 (33.3 %)"), std::string::npos) << md;  // dense violations of 3 converged
  const nlohmann::ordered_json j = summary_json(s, settings, "r.csv");
  EXPECT_EQ(j["format"], "safemotion-multistart-summary/1");
  EXPECT_EQ(j["clusters"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["clusters"][0]["percent"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(j["failures"]["percent"].get<double>(), 25.0);
  EXPECT_EQ(j["converged"]["dense_violations"], 1);
}

}  // namespace
}  // namespace safemotion::multistart
