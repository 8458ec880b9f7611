// The paper's 5 cm step planned with the end conditions beyond its mirror (issue 13, item 3):
// cyclic periodic with 6 control points and boundary.rest with 7, through `safeplan plan` and
// `safeplan verify` (N_b = 16 to stay fast), with T in [1, 3] s, the range of the paper's
// steps: with T down to 0.01 s the safe time-minimum with more than 5 control points stalls at
// the iteration limit, as it does for cyclic mirror with 7. Both certify, their files verify
// with continuity residuals of about 0, and verify refuses a file whose problem block claims
// rest when its end velocities are not 0; too few control points for the conditions is a user
// error.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "safeplan_runner.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const std::string kSource = SAFEMOTION_SOURCE_DIR;
const std::string kSafeplan = SAFEPLAN_EXECUTABLE;

using safemotion::testing::CommandRun;
using safemotion::testing::slurp;

// models/hoap3/step5cm.yaml with N control points, cyclic CYCLIC, T in [1, 3] s and, when REST,
// boundary.rest.
std::string step_problem(int n, const std::string& cyclic, bool rest) {
  std::string text = slurp(kSource + "/models/hoap3/step5cm.yaml");
  text = std::regex_replace(text, std::regex("urdf: hoap3.urdf"),
                            "urdf: " + kSource + "/models/hoap3/hoap3.urdf");
  text = std::regex_replace(text, std::regex("control_points: 4"),
                            "control_points: " + std::to_string(n));
  text = std::regex_replace(text, std::regex("cyclic: mirror"), "cyclic: " + cyclic);
  text = std::regex_replace(text, std::regex("duration: \\[0.01, 3.0\\]"), "duration: [1.0, 3.0]");
  if (rest)
    text = std::regex_replace(text, std::regex("\nboundary:\n"), "\nboundary:\n  rest: true\n");
  return text;
}

class ContinuityCli : public ::testing::Test {
 protected:
  static fs::path dir;
  static Json periodic, rest;  // certified plans

  static CommandRun safeplan(const std::string& args) {
    return safemotion::testing::run_safeplan(kSafeplan, args, dir);
  }

  static std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }

  static CommandRun plan(const std::string& problem_text, const std::string& name) {
    const std::string problem = write(name + ".yaml", problem_text);
    return safeplan("plan " + problem + " --splits 16 -o " + (dir / (name + ".json")).string());
  }

  static CommandRun verify(const Json& doc, const std::string& name) {
    return safeplan("verify " + write(name, doc.dump(2)) + " --samples 2000");
  }

  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("safemotion_continuity_cli_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    ASSERT_NE(step_problem(6, "periodic", false).find("duration: [1.0, 3.0]"), std::string::npos);
    const CommandRun a = plan(step_problem(6, "periodic", false), "periodic");
    ASSERT_EQ(a.exit, 0) << a.err;
    periodic = Json::parse(slurp(dir / "periodic.json"));
    const CommandRun b = plan(step_problem(7, "mirror", true), "rest");
    ASSERT_EQ(b.exit, 0) << b.err;
    rest = Json::parse(slurp(dir / "rest.json"));
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }
};

fs::path ContinuityCli::dir;
Json ContinuityCli::periodic, ContinuityCli::rest;

// l_ankle_pitch, l_knee, l_hip_pitch, r_hip_pitch, r_knee, r_ankle_pitch: joint i mirrors 5 - i.
constexpr int kJoints = 6;

TEST_F(ContinuityCli, PeriodicStepCertifiesAndVerifies) {
  EXPECT_EQ(periodic["problem"]["cyclic"], "periodic");
  EXPECT_EQ(periodic["problem"]["rest"], false);
  EXPECT_EQ(periodic["certificate"]["certified"], true);
  const Json& p = periodic["spline"]["control_points"];
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_EQ(p[i][5].get<double>(), p[5 - i][0].get<double>()) << i;
    EXPECT_NEAR(p[i][5].get<double>() - p[i][4].get<double>(),
                p[5 - i][1].get<double>() - p[5 - i][0].get<double>(), 1e-15)
        << i;
  }
  const CommandRun r = verify(periodic, "periodic_verify.json");
  EXPECT_EQ(r.exit, 0) << r.err;
  const Json report = Json::parse(r.out);
  const Json& c = report["continuity"];
  EXPECT_EQ(c["stated"]["cyclic"], "periodic");
  EXPECT_EQ(c["required"], Json::array({"position", "velocity"}));
  EXPECT_EQ(c["residuals"]["position"].get<double>(), 0.0);
  EXPECT_LE(c["residuals"]["velocity"].get<double>(), 1e-12);
  EXPECT_GT(c["residuals"]["rest_velocity"].get<double>(),
            1e-3);  // moving at the ends: periodic, not at rest
  EXPECT_EQ(c["ok"], true);
}

TEST_F(ContinuityCli, RestStepCertifiesAndVerifies) {
  EXPECT_EQ(rest["problem"]["cyclic"], "mirror");
  EXPECT_EQ(rest["problem"]["rest"], true);
  EXPECT_EQ(rest["certificate"]["certified"], true);
  const CommandRun r = verify(rest, "rest_verify.json");
  EXPECT_EQ(r.exit, 0) << r.err;
  const Json c = Json::parse(r.out)["continuity"];
  EXPECT_EQ(c["required"], Json::array({"position", "rest_velocity"}));
  EXPECT_EQ(c["residuals"]["position"].get<double>(), 0.0);
  EXPECT_EQ(c["residuals"]["rest_velocity"].get<double>(), 0.0);
  EXPECT_EQ(c["residuals"]["velocity"].get<double>(), 0.0);  // still at both ends: periodic too
}

TEST_F(ContinuityCli, AClaimedRestThatIsNotIsRefused) {
  Json doc = periodic;
  doc["problem"]["rest"] = true;
  const CommandRun r = verify(doc, "claims_rest.json");
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("continuity: the problem block states rest but max |q'(0)|, |q'(T)|"),
            std::string::npos)
      << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["certified"], false);
  EXPECT_EQ(report["continuity"]["ok"], false);

  // A rest plan whose second control point moved by 1e-7 rad: its start velocity is not 0.
  Json moved = rest;
  moved["spline"]["control_points"][1][1] =
      moved["spline"]["control_points"][1][1].get<double>() + 1e-7;
  const CommandRun m = verify(moved, "moved.json");
  EXPECT_EQ(m.exit, 1) << m.err;
  EXPECT_NE(m.err.find("continuity: the problem block states rest"), std::string::npos) << m.err;
}

TEST_F(ContinuityCli, TooFewControlPointsIsAUserError) {
  const CommandRun r = plan(step_problem(4, "periodic", true), "too_few");
  EXPECT_EQ(r.exit, 2) << r.err;
  EXPECT_NE(r.err.find("too_few.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trajectory.control_points: expected at least 5 for cyclic periodic and "
                       "boundary.rest"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "too_few.json"));
}

}  // namespace
