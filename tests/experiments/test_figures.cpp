// `safeplan experiment zmp-history | zmp-enclosure | stick` end to end, on the shipped reference
// step (models/hoap3/reference_step.json, no planning) with small settings: every figure is a
// valid PNG and a valid SVG; the data files hold what the figures claim, checked against the
// ZMP evaluated here from the ground wrench (the guaranteed boxes contain it at every dense
// sample, the grid nodes lie on it, the stick figure's swing sole ends where the kernel's forward
// kinematics puts it); a too-small sole shows as a violation; bad input exits 2 leaving nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "experiment_test_support.hpp"

namespace safemotion::experiments::testing {
namespace {

using Json = nlohmann::ordered_json;

const std::string kReference =
    std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/reference_step.json";
constexpr double kTolerance = 1e-12;  // m: rounding of the point evaluation

// Checks NAME.{png,svg,dat,gp,md} in DIR and that no temporary file is left.
void expect_figure(const std::string& dir, const std::string& name) {
  EXPECT_EQ(png_problem(dir + "/" + name + ".png"), "");
  EXPECT_EQ(svg_problem(dir + "/" + name + ".svg"), "");
  for (const char* ext : {".dat", ".gp", ".md"})
    EXPECT_FALSE(file_text(dir + "/" + name + ext).empty()) << name << ext;
  for (const std::string& n : directory_names(dir))
    EXPECT_NE(n[0], '.') << "a temporary file is left behind: " << dir << "/" << n;
}

// A copy of the reference step in DIR with the sole [HEEL, TOE] (the ZMP bound of the file).
std::string reference_with_sole(const std::string& dir, double heel, double toe) {
  Json j = Json::parse(file_text(kReference));
  j["model"]["urdf"] = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/hoap3.urdf";
  j["problem"]["zmp"]["x"] = {heel, toe};
  const std::string path = dir + "/narrow_sole.json";
  write_text(path, j.dump(2));
  return path;
}

// Every dense sample of the ZMP (evaluated here) lies in the box of its interval, each box row
// being (t0 t1 lo hi s0 s1); returns the number of samples checked (the first few misses are
// reported).
int expect_boxes_contain_zmp(const std::string& trajectory, const Rows& boxes, int samples) {
  std::vector<double> s;
  for (int i = 0; i <= samples; ++i) s.push_back(static_cast<double>(i) / samples);
  const std::vector<double> zmp = zmp_from_wrench(trajectory, s);
  int checked = 0, missed = 0;
  std::string misses;
  for (size_t i = 0; i < s.size(); ++i)
    for (const std::vector<double>& b : boxes) {
      if (s[i] < b[4] || s[i] > b[5]) continue;
      ++checked;
      if (zmp[i] >= b[2] - kTolerance && zmp[i] <= b[3] + kTolerance) continue;
      if (++missed <= 5)
        misses += "\n  s = " + std::to_string(s[i]) + ": ZMP " + std::to_string(zmp[i]) +
                  " outside the box [" + std::to_string(b[2]) + ", " + std::to_string(b[3]) +
                  "] of [" + std::to_string(b[4]) + ", " + std::to_string(b[5]) + "]";
    }
  EXPECT_EQ(missed, 0) << trajectory << ": " << missed << " samples outside their box" << misses;
  return checked;
}

// The checks themselves reject broken outputs (so a pass means something).
TEST(Validators, RejectTruncatedAndForeignFiles) {
  const TempDir dir;
  const std::string out = dir.path + "/figures";
  const Outcome r = safeplan(dir.path, {"experiment", "zmp-history", "--classical", kReference,
                                        "--grid", "4", "--samples", "20", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string png = file_text(out + "/zmp_history.png");
  const std::string svg = file_text(out + "/zmp_history.svg");
  ASSERT_EQ(png_problem(out + "/zmp_history.png"), "");
  ASSERT_EQ(svg_problem(out + "/zmp_history.svg"), "");
  write_text(dir.path + "/cut.png", png.substr(0, png.size() / 2));
  EXPECT_NE(png_problem(dir.path + "/cut.png"), "");
  write_text(dir.path + "/renamed.png", svg);
  EXPECT_NE(png_problem(dir.path + "/renamed.png"), "");
  write_text(dir.path + "/cut.svg", svg.substr(0, svg.size() / 2));
  EXPECT_NE(svg_problem(dir.path + "/cut.svg"), "");
  write_text(dir.path + "/html.svg", "<html xmlns=\"http://www.w3.org/1999/xhtml\"></html>");
  EXPECT_NE(svg_problem(dir.path + "/html.svg"), "");
  write_text(dir.path + "/bare.svg", "<svg><g/></svg>");
  EXPECT_NE(svg_problem(dir.path + "/bare.svg"), "") << "no SVG namespace";
  EXPECT_NE(svg_problem(dir.path + "/missing.svg"), "");
}

TEST(ZmpHistory, DrawsGridNodesAndBoxesThatContainTheSampledZmp) {
  const TempDir dir;
  const std::string out = dir.path + "/figures";
  const Outcome r = safeplan(
      dir.path, {"experiment", "zmp-history", "--classical", kReference, "--grid", "10", "--safe",
                 kReference, "--intervals", "10", "--splits", "16", "--samples", "401", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_figure(out, "zmp_history");
  EXPECT_EQ(r.out.rfind(file_text(out + "/zmp_history.md"), 0), 0u) << r.out;

  // Blocks: classical dense, grid nodes, safe dense, boxes.
  const std::vector<Rows> blocks = data_blocks(out + "/zmp_history.dat");
  ASSERT_EQ(blocks.size(), 4u);
  ASSERT_EQ(blocks[0].size(), 401u);
  ASSERT_EQ(blocks[1].size(), 10u);
  ASSERT_EQ(blocks[3].size(), 10u);

  // The curve and the grid nodes (s_k = k / 9) lie on the ZMP evaluated here.
  std::vector<double> s;
  for (const auto& row : blocks[0]) s.push_back(row[1]);
  std::vector<double> zmp = zmp_from_wrench(kReference, s);
  for (size_t i = 0; i < s.size(); ++i) EXPECT_NEAR(blocks[0][i][2], zmp[i], 1e-9) << s[i];
  s.clear();
  for (const auto& row : blocks[1]) s.push_back(row[1]);
  zmp = zmp_from_wrench(kReference, s);
  for (size_t k = 0; k < s.size(); ++k) {
    EXPECT_NEAR(s[k], static_cast<double>(k) / 9, 1e-12);
    EXPECT_NEAR(blocks[1][k][2], zmp[k], 1e-9) << s[k];
  }

  // Ten boxes tile [0, 1] and [0, T], and contain every dense sample.
  const double T = Json::parse(file_text(kReference))["duration"].get<double>();
  for (size_t k = 0; k < blocks[3].size(); ++k) {
    const std::vector<double>& b = blocks[3][k];
    EXPECT_NEAR(b[4], k / 10.0, 1e-12);
    EXPECT_NEAR(b[5], (k + 1) / 10.0, 1e-12);
    EXPECT_NEAR(b[0], b[4] * T, 1e-12);
    EXPECT_NEAR(b[1], b[5] * T, 1e-12);
    EXPECT_LT(b[2], b[3]);
    EXPECT_LT(b[3] - b[2], 0.02) << "box " << k << " is implausibly wide for N_b = 16";
  }
  EXPECT_GE(expect_boxes_contain_zmp(kReference, blocks[3], 20000), 20001);

  const std::string md = file_text(out + "/zmp_history.md");
  EXPECT_NE(md.find("certified inside"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.0 ms |"), std::string::npos) << md;
  const std::string gp = file_text(out + "/zmp_history.gp");
  EXPECT_NE(gp.find("grid nodes (10)"), std::string::npos);
  EXPECT_NE(gp.find("boxxyerror"), std::string::npos);
  EXPECT_NE(gp.find("set xlabel \"time t (s)\""), std::string::npos);
  EXPECT_NE(gp.find("reference_step.json, T = 0.600 s\" noenhanced"), std::string::npos)
      << "a file name drawn in enhanced mode shows _s as a subscript";
  EXPECT_EQ(gp.find("outside the sole\""), std::string::npos) << "nothing is outside";
}

TEST(ZmpHistory, AZmpOutsideTheSoleShowsAsAViolation) {
  // The reference ZMP runs from about 0 to 0.025 m: a sole ending at 0.015 m is left at the end.
  const TempDir dir;
  const std::string traj = reference_with_sole(dir.path, -0.04, 0.015);
  const std::string out = dir.path + "/figures";
  const Outcome r = safeplan(dir.path, {"experiment", "zmp-history", "--classical", traj, "--grid",
                                        "4", "--safe", traj, "--intervals", "5", "--splits", "8",
                                        "--samples", "300", "-o", out, "--name", "narrow"});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_figure(out, "narrow");
  const std::string md = file_text(out + "/narrow.md");
  EXPECT_NE(md.find("NOT certified"), std::string::npos) << md;
  EXPECT_EQ(md.find("| 0.0 ms |"), std::string::npos) << md;
  EXPECT_NE(file_text(out + "/narrow.gp").find("title \"outside the sole\""), std::string::npos);
  const std::vector<Rows> blocks = data_blocks(out + "/narrow.dat");
  ASSERT_EQ(blocks.size(), 4u);
  EXPECT_GT(blocks[3].back()[3], 0.015);  // the last box reaches past the toe
}

TEST(ZmpHistory, APlannedStepTakesItsGridFromTheFile) {
  // A real classical plan (the paper's 7 cm step on a 10-point grid): N comes from its "method"
  // block, and the stick figure's default label from the method and cost.
  const TempDir dir;
  const std::string plan = dir.path + "/classical.json";
  const Outcome planned =
      safeplan(dir.path, {"plan", std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/step7cm.yaml",
                          "--method", "classical", "--grid", "10", "-o", plan});
  ASSERT_EQ(planned.code, 0) << planned.err;
  const std::string out = dir.path + "/figures";
  const Outcome r = safeplan(
      dir.path, {"experiment", "zmp-history", "--classical", plan, "--samples", "200", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_figure(out, "zmp_history");
  const std::vector<Rows> blocks = data_blocks(out + "/zmp_history.dat");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[1].size(), 10u);
  const Outcome stick = safeplan(dir.path, {"experiment", "stick", "--trajectory", plan, "--frames",
                                            "3", "--keyframes", "5", "-o", out});
  ASSERT_EQ(stick.code, 0) << stick.err;
  EXPECT_NE(stick.out.find("| classical, time-minimum, 10-point grid |"), std::string::npos)
      << stick.out;
}

TEST(ZmpEnclosure, BoxesForEachFormAndSplitContainTheSampledZmp) {
  const TempDir dir;
  const std::string out = dir.path + "/figures";
  const Outcome r =
      safeplan(dir.path, {"experiment", "zmp-enclosure", "--trajectory", kReference, "--intervals",
                          "6", "--splits", "1,16", "--forms", "natural,taylor2",
                          "--reference-splits", "64", "--samples", "200", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_figure(out, "zmp_enclosure");
  const std::vector<Rows> blocks = data_blocks(out + "/zmp_enclosure.dat");
  ASSERT_EQ(blocks.size(), 5u);  // the samples, then natural N_b = 1, 16, taylor2 N_b = 1, 16
  EXPECT_EQ(blocks[0].size(), 200u);
  for (size_t b = 1; b < blocks.size(); ++b) {
    ASSERT_EQ(blocks[b].size(), 6u) << "block " << b;
    EXPECT_GE(expect_boxes_contain_zmp(kReference, blocks[b], 6000), 6001) << "block " << b;
  }
  // Splitting tightens the natural inclusion (it is inclusion-monotone); Taylor beats natural.
  for (size_t k = 0; k < 6; ++k) {
    const double natural1 = blocks[1][k][3] - blocks[1][k][2];
    const double natural16 = blocks[2][k][3] - blocks[2][k][2];
    const double taylor16 = blocks[4][k][3] - blocks[4][k][2];
    EXPECT_LT(natural16, natural1) << "interval " << k;
    EXPECT_LE(taylor16, natural16) << "interval " << k;
  }
  const std::string md = file_text(out + "/zmp_enclosure.md");
  EXPECT_NE(md.find("| natural |"), std::string::npos) << md;
  EXPECT_NE(md.find("| taylor2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("N_b = 16"), std::string::npos) << md;
}

TEST(Stick, FilmstripAndAnimationOfTwoMotions) {
  const TempDir dir;
  const std::string out = dir.path + "/figures";
  const Outcome r =
      safeplan(dir.path, {"experiment", "stick", "--trajectory", kReference, "--label", "first",
                          "--trajectory", kReference, "--label", "second <&> \"quoted\"",
                          "--frames", "4", "--keyframes", "9", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_figure(out, "stick");
  int animations = 0;
  EXPECT_EQ(svg_problem(out + "/stick_animated.svg", "animate", &animations), "");
  EXPECT_GT(animations, 2 * 5) << "every moving element of both figures is animated";

  // Three blocks per motion; the chain block has per frame the stance leg (leg 0: root up to the
  // middle joint) then the swing leg (leg 1: the middle joint to the tip).
  const std::vector<Rows> blocks = data_blocks(out + "/stick.dat");
  ASSERT_EQ(blocks.size(), 6u);
  const Rows& chain = blocks[0];
  ASSERT_EQ(chain.size(), 4u * 9);  // 4 frames x (root, 6 joints, tip, the middle one twice)
  const Json eval_0 = Json::parse(safeplan(dir.path, {"eval", kReference, "--s", "0"}).out);
  const Json eval_1 = Json::parse(safeplan(dir.path, {"eval", kReference, "--s", "1"}).out);
  // Frame 0's first point is the root (the stance sole's origin); its last, the swing sole.
  EXPECT_EQ(chain[0][5], 0);
  EXPECT_NEAR(chain[0][2], 0.0, 1e-12);
  EXPECT_NEAR(chain[0][3], 0.0, 1e-12);
  EXPECT_EQ(chain[8][5], 1);
  EXPECT_NEAR(chain[8][2], eval_0["tip"]["position"][0].get<double>(), 1e-9);
  EXPECT_NEAR(chain[8][3], eval_0["tip"]["position"][2].get<double>(), 1e-9);
  EXPECT_NEAR(chain[35][2], eval_1["tip"]["position"][0].get<double>(), 1e-9);
  EXPECT_NEAR(chain[35][3], eval_1["tip"]["position"][2].get<double>(), 1e-9);
  // The trunk rows: the ZMP column (shifted by the frame's strip offset) is the ZMP.
  const Rows& trunk = blocks[2];
  ASSERT_EQ(trunk.size(), 4u);
  const std::vector<double> zmp = zmp_from_wrench(kReference, {0.0, 1.0 / 3, 2.0 / 3, 1.0});
  ASSERT_GT(chain[9][4] - chain[9][2], 0.0);
  for (size_t f = 0; f < 4; ++f) {
    const double shift = chain[9 * f][4] - chain[9 * f][2];
    EXPECT_NEAR(trunk[f][6] - shift, zmp[f], 1e-9) << "frame " << f;
  }

  const std::string svg = file_text(out + "/stick_animated.svg");
  EXPECT_NE(svg.find("second &lt;&amp;&gt; &quot;quoted&quot;"), std::string::npos);
  EXPECT_NE(file_text(out + "/stick.md").find("| first |"), std::string::npos);
}

// Bad input: exit 2, a message naming what is wrong, and no output at all.
struct BadCase {
  std::vector<std::string> args;
  std::string message;
};

TEST(Experiments, BadInputExitsTwoAndWritesNothing) {
  const TempDir dir;
  const std::string out = dir.path + "/figures";
  write_text(dir.path + "/not_json.json", "{ not json");
  write_text(dir.path + "/a_file", "x");
  const std::vector<BadCase> cases = {
      {{"zmp-history", "-o", out}, "expected --classical TRAJ and/or --safe TRAJ"},
      {{"zmp-history", "--classical", dir.path + "/missing.json", "-o", out}, "missing.json"},
      {{"zmp-history", "--classical", dir.path + "/not_json.json", "-o", out}, "valid JSON"},
      // The reference step has no "method" block: the grid or the intervals must be given.
      {{"zmp-history", "--classical", kReference, "-o", out}, "method.grid"},
      {{"zmp-history", "--safe", kReference, "-o", out}, "method.intervals"},
      {{"zmp-history", "--classical", kReference, "--grid", "5", "-o", dir.path + "/a_file"},
       "a_file"},
      {{"zmp-history", "--classical", kReference, "--grid", "5", "--name", "../up", "-o", out},
       "--name"},
      {{"zmp-enclosure", "--trajectory", kReference, "--forms", "quadratic", "-o", out},
       "quadratic"},
      {{"zmp-enclosure", "--trajectory", kReference, "--splits", "0", "-o", out}, "--splits"},
      {{"stick", "--trajectory", kReference, "--label", "a", "--label", "b", "-o", out}, "--label"},
      {{"stick", "--trajectory", dir.path + "/missing.json", "-o", out}, "missing.json"},
      {{"step-history", "-o", out}, "expected --classical TRAJ and/or --safe TRAJ"},
      // The reference step has no swing sole, contact or friction: not a physical step.
      {{"step-history", "--classical", kReference, "--grid", "5", "-o", out}, "problem.swing.sole"},
  };
  for (const BadCase& c : cases) {
    std::vector<std::string> args = {"experiment"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Outcome r = safeplan(dir.path, args);
    std::string line;
    for (const std::string& a : args) line += " " + a;
    EXPECT_EQ(r.code, 2) << line << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << line << "\n" << r.err;
    EXPECT_TRUE(directory_names(out).empty()) << line << ": left files in " << out;
  }
}

TEST(Experiments, WithoutGnuplotNothingIsWritten) {
  const TempDir dir;
  const std::string out = dir.path + "/figures";
  const Outcome r = safeplan(dir.path,
                             {"experiment", "zmp-history", "--classical", kReference, "--grid", "5",
                              "--samples", "50", "-o", out},
                             dir.path /* a PATH without gnuplot */);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_TRUE(directory_names(out).empty());
}

}  // namespace
}  // namespace safemotion::experiments::testing
