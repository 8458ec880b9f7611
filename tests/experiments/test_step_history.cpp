// `safeplan experiment step-history` end to end on the physical step (models/hoap3/
// step5cm_physical.yaml), planned once per process, safe and classical on 10 grid points: the
// command writes its files; every guaranteed box contains the quantity it encloses at every one
// of 20,001 dense samples, evaluated here from the kernel's tip pose and ground wrench (for the
// file's form and for the coarse natural form, whose f_z boxes reach 0 and leave the ratios
// unbounded); the curves and nodes lie on the same values; and the classical plan's normal
// force holds at its ten nodes and is reported broken between them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "experiment_test_support.hpp"

namespace safemotion::experiments::testing {
namespace {

using Json = nlohmann::ordered_json;

const std::string kSource = SAFEMOTION_SOURCE_DIR;

// Columns of the data file (step_history.cpp): samples t s corner_z f_z f_x ratio zmp_x corner;
// boxes t0 t1 s0 s1, then lo hi of corner_z f_z ratio zmp_x.
enum Column { kCorner, kFz, kRatio, kZmp, kColumns };
constexpr int kSampleColumn[kColumns] = {2, 3, 5, 6};
constexpr const char* kName[kColumns] = {"lowest corner", "f_z", "|f_x| / f_z", "ZMP x"};

double quantity(const StepValues& v, int q) {
  switch (q) {
    case kCorner:
      return v.lowest_corner;
    case kFz:
      return v.fz;
    case kRatio:
      return std::fabs(v.fx) / v.fz;
    default:
      return v.zmp;
  }
}

// Rounding of the point evaluation, relative.
bool near(double a, double b) { return std::fabs(a - b) <= 1e-9 * (1.0 + std::fabs(b)); }

class StepHistory : public ::testing::Test {
 protected:
  static TempDir* dir;
  static std::string safe, classical, printed;  // printed: stdout of the default run

  static void SetUpTestSuite() {
    dir = new TempDir;
    safe = dir->path + "/safe.json";
    classical = dir->path + "/classical10.json";
    const std::string problem = kSource + "/models/hoap3/step5cm_physical.yaml";
    const Outcome s = safeplan(dir->path, {"plan", problem, "-o", safe});
    ASSERT_EQ(s.code, 0) << s.err;
    const Outcome c = safeplan(
        dir->path, {"plan", problem, "--method", "classical", "--grid", "10", "-o", classical});
    ASSERT_EQ(c.code, 0) << c.err;  // written though not certified
    printed = run("step_history", {});
  }
  static void TearDownTestSuite() { delete dir; }

  // Runs the experiment on both plans into DIR/NAME with EXTRA options; returns its stdout.
  static std::string run(const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {
        "experiment", "step-history", "--classical", classical, "--safe", safe,
        "--samples",  "401",          "--name",      name,      "-o",     dir->path + "/out"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = safeplan(dir->path, args);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.out;
  }
  static std::string out(const std::string& file) { return dir->path + "/out/" + file; }
};

TempDir* StepHistory::dir = nullptr;
std::string StepHistory::safe, StepHistory::classical, StepHistory::printed;

// Every one of 20,001 samples lies in the box of each interval that holds it, for each quantity;
// returns how many (sample, box) pairs were checked.
int expect_boxes_contain(const std::string& trajectory, const Rows& boxes) {
  std::vector<double> s;
  for (int i = 0; i <= 20000; ++i) s.push_back(i / 20000.0);
  const std::vector<StepValues> v = step_values(trajectory, s);
  int checked = 0, missed = 0;
  std::string misses;
  for (size_t i = 0; i < s.size(); ++i)
    for (const std::vector<double>& b : boxes) {
      if (s[i] < b[2] || s[i] > b[3]) continue;
      ++checked;
      for (int q = 0; q < kColumns; ++q) {
        const double x = quantity(v[i], q), lo = b[4 + 2 * q], hi = b[5 + 2 * q];
        EXPECT_LE(lo, hi) << kName[q] << " box of [" << b[2] << ", " << b[3] << "]";
        if ((x >= lo || near(x, lo)) && (x <= hi || near(x, hi))) continue;
        if (++missed <= 5)
          misses += "\n  s = " + std::to_string(s[i]) + ": " + kName[q] + " " + std::to_string(x) +
                    " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
      }
    }
  EXPECT_EQ(missed, 0) << trajectory << ": " << missed << " values outside their box" << misses;
  return checked;
}

TEST_F(StepHistory, WritesItsFilesWithCurvesOnTheSampledValues) {
  for (const char* ext : {".dat", ".gp", ".md"})
    EXPECT_FALSE(file_text(out("step_history") + ext).empty()) << ext;
  EXPECT_EQ(png_problem(out("step_history.png")), "");
  EXPECT_EQ(svg_problem(out("step_history.svg")), "");
  for (const std::string& n : directory_names(dir->path + "/out"))
    EXPECT_NE(n[0], '.') << "a temporary file is left behind: " << n;
  EXPECT_EQ(printed.rfind(file_text(out("step_history.md")), 0), 0u) << printed;

  // Blocks: classical dense, its grid nodes, safe dense, the safe plan's K = 5 boxes (its
  // method block), tiling [0, 1].
  const std::vector<Rows> blocks = data_blocks(out("step_history.dat"));
  ASSERT_EQ(blocks.size(), 4u);
  ASSERT_EQ(blocks[0].size(), 401u);
  ASSERT_EQ(blocks[1].size(), 10u);
  ASSERT_EQ(blocks[2].size(), 401u);
  ASSERT_EQ(blocks[3].size(), 5u);
  for (size_t k = 0; k < 10; ++k) EXPECT_NEAR(blocks[1][k][1], k / 9.0, 1e-12);
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(blocks[3][k][2], k / 5.0, 1e-12);
    EXPECT_NEAR(blocks[3][k][3], (k + 1) / 5.0, 1e-12);
  }
  // The curves and the nodes are the values evaluated here.
  for (const auto& [block, file] : {std::pair{0, classical}, {1, classical}, {2, safe}}) {
    std::vector<double> s;
    for (const auto& row : blocks[block]) s.push_back(row[1]);
    const std::vector<StepValues> v = step_values(file, s);
    for (size_t i = 0; i < s.size(); ++i)
      for (int q = 0; q < kColumns; ++q)
        EXPECT_TRUE(near(blocks[block][i][kSampleColumn[q]], quantity(v[i], q)))
            << "block " << block << ", s = " << s[i] << ": " << kName[q];
  }
  const std::string gp = file_text(out("step_history.gp"));
  EXPECT_NE(gp.find("grid nodes (10)"), std::string::npos);
  EXPECT_NE(gp.find("boxxyerror"), std::string::npos);
  EXPECT_NE(gp.find("lift required: >= 0.015 m at s = 0.5"), std::string::npos);
}

TEST_F(StepHistory, TheBoxesContainEverySampleAndProveTheSafePlan) {
  const Rows boxes = data_blocks(out("step_history.dat"))[3];
  EXPECT_GE(expect_boxes_contain(safe, boxes), 20001);
  // With the file's form (Taylor 4, N_b = 8) the boxes prove every condition, as the certificate
  // does: the friction ratio and the ZMP through the rows' ratio-free form.
  const std::string md = file_text(out("step_history.md"));
  size_t certified = 0;
  for (size_t at = md.find("| certified by the boxes |"); at != std::string::npos;
       at = md.find("| certified by the boxes |", at + 1))
    ++certified;
  EXPECT_EQ(certified, 4u) << md;
  for (const std::vector<double>& b : boxes) {
    EXPECT_GT(b[6], 43.17) << "f_z";
    EXPECT_LE(b[9], 0.5) << "friction ratio";
    EXPECT_GE(b[10], -0.04) << "ZMP heel";
    EXPECT_LE(b[11], 0.068) << "ZMP toe";
  }
}

TEST_F(StepHistory, CoarseNaturalBoxesStillContainEverySample) {
  run("natural", {"--form", "natural", "--splits", "2"});
  const Rows boxes = data_blocks(out("natural.dat"))[3];
  EXPECT_GE(expect_boxes_contain(safe, boxes), 20001);
  bool unbounded = false;  // a ratio box left unbounded (f_z not proved > 0): written as +-1e6
  for (const std::vector<double>& b : boxes) unbounded = unbounded || b[9] >= 1e6;
  EXPECT_TRUE(unbounded) << "expected the natural form to leave f_z unproved somewhere";
}

TEST_F(StepHistory, TheClassicalNormalForceHoldsAtTheNodesAndBreaksBetweenThem) {
  const double f_min = Json::parse(file_text(classical))["problem"]["contact"]["normal_min"];
  std::vector<double> nodes, dense;
  for (int k = 0; k < 10; ++k) nodes.push_back(k / 9.0);
  for (int i = 0; i <= 2000; ++i) dense.push_back(i / 2000.0);
  for (const StepValues& v : step_values(classical, nodes)) EXPECT_GE(v.fz, f_min - 1e-6);
  double lowest = INFINITY;
  for (const StepValues& v : step_values(classical, dense)) lowest = std::min(lowest, v.fz);
  EXPECT_LT(lowest, 0.8 * f_min) << "the 10-point plan's f_z dips between its nodes";
  const std::string md = file_text(out("step_history.md"));
  EXPECT_NE(md.find("| classical | normal force f_z | >= 43.18 N | "), std::string::npos) << md;
  const size_t row = md.find("| classical | normal force f_z |");
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(line.find("normal_force_min"), std::string::npos) << line;
  EXPECT_NE(line.find("**broken between the nodes**, holds at all 10 |"), std::string::npos)
      << line;
}

}  // namespace
}  // namespace safemotion::experiments::testing
