// `safeplan experiment walk-map` end to end, on a walk of two copies of the 12-joint 3-D step
// (planned once by the ctest fixture experiments.view_plan into VIEW_STEP3D): both figures are
// drawn; the stance soles are where the placements put the step's sole; every margin is no larger
// than the one the step file's own dense samples leave (a guaranteed bound is above every sample
// of its row), and equal for the two copies; a step made three times faster breaks its velocity
// rows and is shown broken; bad options exit 2 and write nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "experiment_test_support.hpp"

namespace safemotion::experiments::testing {
namespace {

using Json = nlohmann::ordered_json;

const std::string kSource = SAFEMOTION_SOURCE_DIR;
const std::string kStep3d = VIEW_STEP3D;

/// The margins file's families: index -> label, from its header ("# index 2: joint torque ...").
std::map<int, std::string> family_labels(const std::string& path) {
  std::map<int, std::string> out;
  std::istringstream in(file_text(path));
  const std::regex header(R"(^# index (\d+): (.+) \([^()]*\): step margin$)");
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_match(line, m, header)) out[std::stoi(m[1])] = m[2];
  return out;
}

/// The md table's rows: family label -> the row named in each step's cell.
std::map<std::string, std::vector<std::string>> tightest_rows(const std::string& md) {
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream in(md);
  const std::regex cell(R"(\| [-0-9.e+]+ \(([^)]+)\))");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0 || line.find(" (") == std::string::npos) continue;
    const std::string label = line.substr(2, line.find(" (") - 2);
    for (auto it = std::sregex_iterator(line.begin(), line.end(), cell);
         it != std::sregex_iterator(); ++it)
      out[label].push_back((*it)[1]);
  }
  return out;
}

class WalkMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(std::filesystem::exists(kStep3d))
        << kStep3d << " is missing: ctest plans it (its fixture experiments.view_plan)";
  }
  Json step() {
    Json s = Json::parse(file_text(kStep3d));
    s["model"]["urdf"] = kSource + "/models/hoap3/hoap3.urdf";
    return s;
  }
  std::string walk(const std::string& name, const Json& steps, const Json& placements) {
    const std::string path = dir.path + "/" + name;
    write_text(
        path,
        Json{{"format", "safemotion-walk/1"}, {"steps", steps}, {"placements", placements}}.dump());
    return path;
  }
  TempDir dir;
};

TEST_F(WalkMap, DrawsTheWalkAndBoundsEveryStepAgain) {
  const Json placements = Json::array({{{"xyz", {0.0, 0.0, 0.0}}}, {{"xyz", {0.2, 0.1, 0.0}}}});
  const std::string file = walk("walk.json", Json::array({step(), step()}), placements);
  const Outcome r = safeplan(dir.path, {"experiment", "walk-map", file, "-o", dir.path + "/out",
                                        "--samples", "21", "--splits", "128"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string out = dir.path + "/out/";
  for (const char* f : {"walk_map", "walk_map_margins"}) {
    EXPECT_EQ(png_problem(out + f + ".png"), "") << f;
    EXPECT_EQ(svg_problem(out + f + ".svg"), "") << f;
  }
  EXPECT_NE(r.out.find("Every row is kept over every step."), std::string::npos) << r.out;

  // The second stance sole is the first moved by the second placement.
  const std::vector<Rows> map = data_blocks(out + "walk_map.dat");
  ASSERT_EQ(map.size(), 5u);
  const Rows& soles = map[0];
  ASSERT_EQ(soles.size() % 2, 0u);
  const size_t corners = soles.size() / 2;
  for (size_t i = 0; i < corners; ++i) {
    EXPECT_NEAR(soles[corners + i][0], soles[i][0] + 0.2, 1e-12) << "corner " << i;
    EXPECT_NEAR(soles[corners + i][1], soles[i][1] + 0.1, 1e-12) << "corner " << i;
  }
  EXPECT_EQ(map[1].size(), 2u);       // two step numbers
  EXPECT_EQ(map[3].size(), 2 * 21u);  // the ZMP path, 21 samples a step

  // Every margin is at most what the file's dense samples of its tightest row leave.
  const Json dense = step()["dense_check"]["worst"];
  const std::map<int, std::string> labels = family_labels(out + "walk_map_margins.dat");
  const auto rows = tightest_rows(file_text(out + "walk_map.md"));
  const std::vector<Rows> margins = data_blocks(out + "walk_map_margins.dat");
  int checked = 0;
  for (const auto& [index, label] : labels) {
    const Rows& block = margins.at(static_cast<size_t>(index));
    if (block.size() == 1 && std::isnan(block[0][1])) continue;  // a family the step lacks
    ASSERT_EQ(block.size(), 2u) << label;
    EXPECT_EQ(block[0][1], block[1][1]) << label << ": the two copies differ";
    ASSERT_EQ(rows.count(label), 1u) << label;
    const std::string row = rows.at(label).at(0);
    ASSERT_TRUE(dense.contains(row)) << row;
    const double sampled = dense[row]["limit"].get<double>() - dense[row]["value"].get<double>();
    EXPECT_LE(block[0][1], sampled + 1e-12 * std::fabs(sampled)) << label << ", " << row;
    EXPECT_GE(block[0][1], 0.0) << label << ", " << row;
    ++checked;
  }
  EXPECT_GE(checked, 7) << "position, velocity, torque, ZMP, normal force, friction, clearance";
}

TEST_F(WalkMap, AStepThreeTimesFasterIsShownBroken) {
  Json fast = step();
  fast["duration"] = fast["duration"].get<double>() / 3.0;
  const std::string file =
      walk("fast.json", Json::array({fast}), Json::array({{{"xyz", {0.0, 0.0, 0.0}}}}));
  const Outcome r = safeplan(
      dir.path, {"experiment", "walk-map", file, "-o", dir.path + "/out", "--splits", "64"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("**A row is broken**"), std::string::npos) << r.out;
  const std::map<int, std::string> labels = family_labels(dir.path + "/out/walk_map_margins.dat");
  const std::vector<Rows> margins = data_blocks(dir.path + "/out/walk_map_margins.dat");
  bool velocity = false;
  for (const auto& [index, label] : labels)
    if (label == "joint velocity") velocity = margins.at(static_cast<size_t>(index))[0][1] < 0.0;
  EXPECT_TRUE(velocity) << r.out;
}

TEST_F(WalkMap, BadOptionsExitTwoAndWriteNothing) {
  const std::string file =
      walk("walk.json", Json::array({step()}), Json::array({{{"xyz", {0.0, 0.0, 0.0}}}}));
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"experiment", "walk-map", file, "-o", dir.path + "/out", "--name", "../x"},
           {"experiment", "walk-map", file},
           {"experiment", "walk-map", dir.path + "/missing.json", "-o", dir.path + "/out"}}) {
    const Outcome r = safeplan(dir.path, args);
    EXPECT_EQ(r.code, 2) << args.back() << ": " << r.err;
    EXPECT_EQ(r.err.find("steps: expected"), std::string::npos) << r.err;  // the walk is fine
    EXPECT_FALSE(std::filesystem::exists(dir.path + "/out")) << args.back();
  }
}

}  // namespace
}  // namespace safemotion::experiments::testing
