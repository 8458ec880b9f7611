// The results CSV: rows round-trip, a cut last line is discarded, anything else malformed is a
// user error naming the line, and settings that differ are named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "frontend/errors.hpp"
#include "runtime/multistart/results_file.hpp"
#include "temp_dir.hpp"
#include "tests/user_error.hpp"

namespace safemotion::multistart {
namespace {

using Json = nlohmann::ordered_json;

RunRecord sample_record(std::uint64_t seed) {
  RunRecord r;
  r.seed = seed;
  r.method = "classical";
  r.cost_function = "energy";
  r.status = "solved";
  r.solver_converged = true;
  r.cost = 5.9512345678901234 + 1e-3 * static_cast<double>(seed);
  r.iterations = 42;
  r.solve_seconds = 0.125;
  r.run_seconds = 0.25;
  r.certified = false;
  r.worst_violation = 1.0 / 3.0;
  r.worst_constraint = "torque_max[l_knee]";
  return r;
}

void expect_same(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.cost_function, b.cost_function);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.converged(), b.converged());
  EXPECT_EQ(a.cost, b.cost);  // bit for bit
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.solve_seconds, b.solve_seconds);
  EXPECT_EQ(a.run_seconds, b.run_seconds);
  EXPECT_EQ(a.certified, b.certified);
  EXPECT_EQ(a.worst_violation, b.worst_violation);
  EXPECT_EQ(a.worst_constraint, b.worst_constraint);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string header(const Json& settings) {
  return std::string("# ") + kResultsFormat + " " + settings.dump() + "\n" + csv_header() + "\n";
}

using safemotion::test_support::user_error;

TEST(ResultsFile, RowsRoundTripExactly) {
  RunRecord r = sample_record(7);
  expect_same(parse_csv_row(csv_row(r), "x", 1), r);
  r.status = "failed: \"odd\", with a comma";  // quoted, quotes doubled
  r.solver_converged = false;
  r.cost.reset();
  r.worst_violation.reset();
  r.worst_constraint.clear();
  const std::string line = csv_row(r);
  EXPECT_NE(line.find("\"failed: \"\"odd\"\", with a comma\""), std::string::npos) << line;
  expect_same(parse_csv_row(line, "x", 1), r);
  // A line break in a message would split the run over two lines: it becomes a space.
  r.status = "failed: restoration\nfailed";
  const std::string one_line = csv_row(r);
  EXPECT_EQ(one_line.find('\n'), std::string::npos) << one_line;
  EXPECT_EQ(parse_csv_row(one_line, "x", 1).status, "failed: restoration failed");
}

TEST(ResultsFile, MalformedRowsNameTheLineAndColumn) {
  const std::string good = csv_row(sample_record(1));
  EXPECT_NE(user_error([&] { parse_csv_row("1,safe,time", "r.csv", 9); }).find("r.csv: line 9"),
            std::string::npos);
  std::string bad = good;
  bad.replace(0, 1, "x");
  EXPECT_NE(user_error([&] { parse_csv_row(bad, "r.csv", 4); }).find("column seed"),
            std::string::npos);
  bad = good;
  bad.replace(bad.find("classical"), 9, "clever");
  EXPECT_NE(user_error([&] { parse_csv_row(bad, "r.csv", 4); }).find("column method"),
            std::string::npos);
}

TEST(ResultsFile, WriterCreatesAppendsAndResumes) {
  const TempDir dir;
  const std::string path = dir.path + "/r.csv";
  const Json settings = {{"method", "classical"}, {"cost", "energy"}, {"problem_file", "a.yaml"}};
  {
    ResultsWriter w(path, settings);
    EXPECT_TRUE(w.existing().records.empty());
    w.append(sample_record(1));
    w.append(sample_record(2));
  }
  EXPECT_EQ(file_text(path),
            header(settings) + csv_row(sample_record(1)) + "\n" + csv_row(sample_record(2)) + "\n");
  // Another name for the same problem file is not a difference.
  Json renamed = settings;
  renamed["problem_file"] = "./a.yaml";
  ResultsWriter w(path, renamed);
  ASSERT_EQ(w.existing().records.size(), 2u);
  expect_same(w.existing().records[1], sample_record(2));
}

// Found by fuzzing (tests/fuzz/corpus/results_csv/finding-*): fields that are not UTF-8, and
// settings of the wrong type, were read and then threw from the JSON summary (an internal
// error); both are refused when the file is read, naming the line. A status quoting a user's
// bytes is written as UTF-8 in the first place.
TEST(ResultsFile, FieldsAndSettingsTheSummaryCannotUseAreRefused) {
  const Json settings = {{"method", "safe"}, {"cost", "time"}};
  std::string bad = csv_row(sample_record(1));
  bad.replace(bad.find("solved"), 6, "solved\x99");
  EXPECT_NE(user_error([&] { parse_csv_row(bad, "r.csv", 3); }).find("column status"),
            std::string::npos);
  RunRecord r = sample_record(2);
  r.status = "error: unknown key 'k\xff'";
  EXPECT_EQ(parse_csv_row(csv_row(r), "r.csv", 3).status, "error: unknown key 'k\xef\xbf\xbd'");

  Json wrong = settings;
  wrong["cost"] = 4;
  const std::string message =
      user_error([&] { parse_results(header(wrong) + csv_row(sample_record(1)) + "\n", "r.csv"); });
  EXPECT_NE(message.find("r.csv: line 1, settings cost: expected a string, got 4"),
            std::string::npos)
      << message;
  wrong = settings;
  wrong["discretisation"] = {{"splits", "many"}};
  EXPECT_NE(user_error([&] {
              parse_results(header(wrong), "r.csv");
            }).find("settings discretisation.splits"),
            std::string::npos);
}

// Runs are appended to the results file in place, so a symbolic link planted at its name is
// refused rather than appended through (the file it points to is left alone).
TEST(ResultsFile, ASymlinkIsNotAppendedThrough) {
  const TempDir dir;
  const std::string path = dir.path + "/r.csv", victim = dir.path + "/victim.csv";
  const Json settings = {{"method", "classical"}, {"cost", "energy"}};
  write_text(victim, header(settings));
  ASSERT_EQ(::symlink(victim.c_str(), path.c_str()), 0);
  EXPECT_NE(user_error([&] { ResultsWriter w(path, settings); }).find("a symbolic link"),
            std::string::npos);
  EXPECT_EQ(file_text(victim), header(settings));
}

TEST(ResultsFile, APartialLastLineIsDiscardedAndCutOff) {
  const TempDir dir;
  const std::string path = dir.path + "/r.csv";
  const Json settings = {{"method", "safe"}};
  const std::string kept = header(settings) + csv_row(sample_record(1)) + "\n";
  write_text(path, kept + csv_row(sample_record(2)).substr(0, 17));
  const ResultsContent c = read_results(path);
  EXPECT_TRUE(c.discarded_partial_line);
  ASSERT_EQ(c.records.size(), 1u);
  {
    ResultsWriter w(path, settings);
    EXPECT_EQ(file_text(path), kept);  // cut before anything is appended
    w.append(sample_record(3));
  }
  EXPECT_EQ(file_text(path), kept + csv_row(sample_record(3)) + "\n");
}

TEST(ResultsFile, RejectsFilesThatAreNotResults) {
  const TempDir dir;
  const std::string path = dir.path + "/r.csv";
  write_text(path, "{\"format\": \"safemotion-trajectory/1\"}\n");
  EXPECT_NE(user_error([&] { read_results(path); }).find("line 1"), std::string::npos);
  write_text(path, "");
  EXPECT_NE(user_error([&] { ResultsWriter w(path, Json::object()); }).find("line 1"),
            std::string::npos);
  EXPECT_EQ(file_text(path), "");  // never overwritten
  const Json settings = {{"method", "safe"}};
  write_text(
      path, header(settings) + csv_row(sample_record(1)) + "\n" + csv_row(sample_record(1)) + "\n");
  EXPECT_NE(user_error([&] { read_results(path); }).find("line 4: expected each seed once"),
            std::string::npos);
  write_text(path, header(settings) + "1,2,3\n" + csv_row(sample_record(2)) + "\n");
  EXPECT_NE(user_error([&] { read_results(path); }).find("line 3"), std::string::npos);
}

TEST(ResultsFile, ACrashedRowIsSupersededByALaterRowOfItsSeed) {
  const TempDir dir;
  const std::string path = dir.path + "/r.csv";
  const Json settings = {{"method", "classical"}};
  RunRecord crashed = sample_record(2);
  crashed.status = "crashed: signal 11 (Segmentation fault)";
  crashed.solver_converged = false;
  crashed.cost.reset();
  write_text(path, header(settings) + csv_row(sample_record(1)) + "\n" + csv_row(crashed) + "\n" +
                       csv_row(crashed) + "\n" + csv_row(sample_record(3)) + "\n" +
                       csv_row(sample_record(2)) + "\n");
  const ResultsContent c = read_results(path);
  EXPECT_EQ(c.superseded, 2);
  ASSERT_EQ(c.records.size(), 3u);  // each seed once: its latest row, where its first row was
  expect_same(c.records[0], sample_record(1));
  expect_same(c.records[1], sample_record(2));
  expect_same(c.records[2], sample_record(3));
  // A row that did not crash is final: another row of its seed is an error.
  write_text(path, header(settings) + csv_row(sample_record(2)) + "\n" + csv_row(crashed) + "\n");
  EXPECT_NE(user_error([&] { read_results(path); }).find("line 4: expected each seed once"),
            std::string::npos);
}

TEST(ResultsFile, ASweepsRowsStartWithTheirPointAndARunIsAPointAndASeed) {
  const TempDir dir;
  const std::string path = dir.path + "/runs.csv";
  const Json settings = {{"method", "classical"}};
  RunRecord r = sample_record(1);
  r.point = 12;
  EXPECT_EQ(results_row(r, kSweepResults), "12," + csv_row(r));
  expect_same(parse_results_row(results_row(r, kSweepResults), kSweepResults, "x", 1), r);
  EXPECT_EQ(parse_results_row(results_row(r, kSweepResults), kSweepResults, "x", 1).point, 12u);
  {
    ResultsWriter w(path, settings, kSweepResults);
    RunRecord other_point = sample_record(1);  // the same seed at another point: another run
    other_point.point = 3;
    w.append(r);
    w.append(other_point);
  }
  const ResultsContent c = read_results(path, kSweepResults);
  EXPECT_EQ(file_text(path).rfind("# safemotion-sweep/1 ", 0), 0u);
  EXPECT_NE(file_text(path).find("\npoint,seed,method,"), std::string::npos);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.records[0].point, 12u);
  EXPECT_EQ(c.records[1].point, 3u);
  // Not a multistart's file, nor the other way round; a point that is not a number is named.
  EXPECT_NE(user_error([&] { read_results(path); }).find("line 1"), std::string::npos);
  write_text(path, std::string("# safemotion-sweep/1 {}\n") + results_header(kSweepResults) +
                       "\nx," + csv_row(sample_record(1)) + "\n");
  EXPECT_NE(user_error([&] { read_results(path, kSweepResults); }).find("line 3, column point"),
            std::string::npos);
  write_text(path, std::string("# safemotion-sweep/1 {}\n") + results_header(kSweepResults) + "\n" +
                       results_row(r, kSweepResults) + "\n" + results_row(r, kSweepResults) + "\n");
  EXPECT_NE(user_error([&] {
              read_results(path, kSweepResults);
            }).find("expected each point and seed once"),
            std::string::npos);
}

TEST(ResultsFile, DifferentSettingsAreNamed) {
  const Json found = {{"method", "safe"}, {"discretisation", {{"splits", 128}, {"grid", 15}}}};
  const Json wanted = {{"method", "classical"}, {"discretisation", {{"splits", 64}, {"grid", 15}}}};
  const std::string e = user_error([&] { check_settings(found, wanted, "r.csv"); });
  EXPECT_NE(e.find("r.csv: settings"), std::string::npos) << e;
  EXPECT_NE(e.find("method \"safe\" in the file, \"classical\" now"), std::string::npos) << e;
  EXPECT_NE(e.find("discretisation.splits 128 in the file, 64 now"), std::string::npos) << e;
  EXPECT_EQ(e.find("grid"), std::string::npos) << e;
  EXPECT_EQ(user_error([&] { check_settings(found, found, "r.csv"); }), "");  // no error
}

}  // namespace
}  // namespace safemotion::multistart
