// `safeplan verify`, `eval`, `bound` and `plan` through the command line on files that would
// certify a motion the robot cannot perform (issue: "certified" must mean safe on the robot):
// relaxed limits, a dropped constraint, a tampered certificate, a changed model under an
// unchanged file, a degree-1 spline, a zmp.y bound on a planar chain, a URDF limit of 0. Each
// edit starts from one certified plan of the paper's 5 cm step; the untouched plan verifies.
#include <gtest/gtest.h>
#include <sys/wait.h>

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

class VerifyIntegrity : public ::testing::Test {
 protected:
  static fs::path dir;
  static Json plan;  // a certified plan of models/hoap3/step5cm.yaml (N_b = 16)

  static CommandRun safeplan(const std::string& args) {
    return safemotion::testing::run_safeplan(kSafeplan, args, dir);
  }

  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("safemotion_verify_integrity_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const CommandRun r = safeplan("plan " + kSource + "/models/hoap3/step5cm.yaml --splits 16 -o " +
                                  (dir / "plan.json").string());
    ASSERT_EQ(r.exit, 0) << r.err;
    plan = Json::parse(slurp(dir / "plan.json"));
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }

  /// DOC written beside the plan as NAME (its URDF path made absolute, so it resolves there).
  static std::string write(const std::string& name, Json doc) {
    const fs::path urdf = kSource + "/models/hoap3/hoap3.urdf";
    if (doc["model"]["urdf"] == plan["model"]["urdf"]) doc["model"]["urdf"] = urdf.string();
    const fs::path p = dir / name;
    std::ofstream(p) << doc.dump(2);
    return p.string();
  }

  static CommandRun verify(const Json& doc, const std::string& name,
                           const std::string& extra = "") {
    return safeplan("verify " + write(name, doc) + " --samples 2000 " + extra);
  }
};

fs::path VerifyIntegrity::dir;
Json VerifyIntegrity::plan;

TEST_F(VerifyIntegrity, TheUntouchedPlanVerifiesAndSaysWhatItChecked) {
  const CommandRun r = verify(plan, "untouched.json");
  EXPECT_EQ(r.exit, 0) << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["integrity"]["model_hash"]["match"], true);
  EXPECT_EQ(report["integrity"]["constraints_hash"]["match"], true);
  const std::string checked = report["coverage"]["checked"].dump();
  for (const char* family : {"position", "velocity", "torque", "ZMP along x", "normal force"})
    EXPECT_NE(checked.find(family), std::string::npos) << family << " in " << checked;
  EXPECT_NE(r.err.find("swing sole corners above the ground not checked"), std::string::npos)
      << r.err;
}

TEST_F(VerifyIntegrity, RelaxedLimitsAreRefusedUnlessTheProblemFileIsGiven) {
  Json doc = plan;
  doc["problem"]["limits"] = {{"all", {{"effort", 1000}, {"velocity", 1000}}}};
  const CommandRun r = verify(doc, "relaxed.json");
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("velocity limit of l_knee is 1000, looser than the URDF's 5"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("effort limit of l_knee is 1000, looser than the URDF's 4.5"),
            std::string::npos)
      << r.err;
  // What is checked is the URDF's limit, not the file's.
  const Json report = Json::parse(r.out);
  for (const Json& c : report["constraints"])
    if (c["name"] == "qd_max[l_knee]") {
      EXPECT_EQ(c["limit"], 5.0);
    }

  const CommandRun trusted =
      verify(doc, "relaxed_trusted.json", "--problem " + kSource + "/models/hoap3/step5cm.yaml");
  EXPECT_EQ(trusted.exit, 0) << trusted.err;
  // The problem file's set is the one the certificate was made for.
  EXPECT_EQ(Json::parse(trusted.out)["integrity"]["constraints_hash"]["match"], true);
}

TEST_F(VerifyIntegrity, ADroppedConstraintIsRefused) {
  Json doc = plan;
  doc["problem"].erase("zmp");
  doc["problem"].erase("contact");
  const CommandRun r = verify(doc, "dropped.json");
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("constraint set differs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("balance not checked"), std::string::npos) << r.err;
}

TEST_F(VerifyIntegrity, ATamperedCertificateIsRefused) {
  Json doc = plan;
  Json& entry = doc["certificate"]["entries"][3];
  entry["bound"] = entry["limit"].get<double>() + 0.5;  // what an uncertified plan would show
  ASSERT_EQ(doc["certified"], true);
  const CommandRun r = verify(doc, "tampered.json");
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("claims \"certified\""), std::string::npos) << r.err;

  Json relaxed = plan;
  relaxed["certificate"]["entries"][0]["limit"] = 1e9;
  const CommandRun s = verify(relaxed, "tampered_limit.json");
  EXPECT_EQ(s.exit, 1) << s.err;
  EXPECT_NE(s.err.find("has limit 1000000000"), std::string::npos) << s.err;
}

TEST_F(VerifyIntegrity, AClaimWithoutItsHashesOrWithMalformedOnesIsRefused) {
  Json doc = plan;
  doc["certificate"].erase("model_hash");
  doc["certificate"].erase("constraints_hash");
  const CommandRun r = verify(doc, "no_hashes.json");
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("no model_hash and constraints_hash"), std::string::npos) << r.err;

  Json typed = plan;
  typed["certificate"]["model_hash"] = 5;
  const CommandRun t = verify(typed, "hash_number.json");
  EXPECT_EQ(t.exit, 1) << t.err;
  EXPECT_NE(t.err.find("certificate.model_hash is not a SHA-256 (5)"), std::string::npos) << t.err;
}

TEST_F(VerifyIntegrity, AChangedEndConditionIsAnEditedConstraintSet) {
  Json doc = plan;
  ASSERT_EQ(doc["problem"]["cyclic"], "mirror");
  doc["problem"]["cyclic"] = "none";
  const CommandRun r = verify(doc, "cyclic_none.json");
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("constraint set differs"), std::string::npos) << r.err;
}

TEST_F(VerifyIntegrity, ALimitTheUrdfLacksCannotComeFromTheTrajectoryFile) {
  std::string urdf = slurp(kSource + "/models/hoap3/hoap3.urdf");
  const size_t at = urdf.find("<joint name=\"r_knee\"");
  ASSERT_NE(at, std::string::npos);
  urdf.replace(urdf.find("effort=\"4.5\"", at), 12, "effort=\"0\"  ");
  std::ofstream(dir / "knee_no_effort.urdf") << urdf;
  Json doc = plan;
  doc["model"]["urdf"] = (dir / "knee_no_effort.urdf").string();
  doc["certificate"].erase("model_hash");
  doc["problem"]["limits"] = {{"r_knee", {{"effort", 1e9}}}};
  const CommandRun r = verify(doc, "knee_effort_from_file.json");
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("effort limit of r_knee (1000000000) comes from the trajectory file"),
            std::string::npos)
      << r.err;
}

TEST_F(VerifyIntegrity, AChangedModelUnderAnUnchangedFileIsRefused) {
  // The same joints and names, a heavier chest: the certificate is for the other robot.
  std::string urdf = slurp(kSource + "/models/hoap3/hoap3.urdf");
  const std::regex trunk_mass("<mass value=\"3\\.26\"");
  ASSERT_TRUE(std::regex_search(urdf, trunk_mass)) << "the chest's mass is not where expected";
  urdf = std::regex_replace(urdf, trunk_mass, "<mass value=\"6.9\"",
                            std::regex_constants::format_first_only);
  const fs::path changed = dir / "heavier.urdf";
  std::ofstream(changed) << urdf;
  Json doc = plan;
  doc["model"]["urdf"] = changed.string();
  const CommandRun r = verify(doc, "changed_model.json");
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("the model changed since the certificate was made"), std::string::npos)
      << r.err;

  // The untouched file, checked against the robot the user means rather than the one it names.
  const CommandRun u = verify(plan, "against_other_urdf.json", "--urdf " + changed.string());
  EXPECT_EQ(u.exit, 1) << u.err;
  EXPECT_NE(u.err.find("verify: against " + changed.string()), std::string::npos) << u.err;
  EXPECT_NE(u.err.find("the model changed"), std::string::npos) << u.err;
}

TEST_F(VerifyIntegrity, ADegreeOneSplineIsRefusedWhereAccelerationsMatter) {
  Json doc = plan;
  doc["spline"]["degree"] = 1;
  doc["spline"]["knots"] = Json::array({0.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 1.0});
  const std::string file = write("degree1.json", doc);
  for (const std::string& cmd :
       {"verify " + file, "eval " + file + " --s 0.5", "bound " + file + " --from 0 --to 1"}) {
    const CommandRun r = safeplan(cmd);
    EXPECT_EQ(r.exit, 2) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("spline.degree"), std::string::npos) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("impulsive"), std::string::npos) << cmd << ": " << r.err;
  }

  std::string problem = slurp(kSource + "/models/hoap3/step5cm.yaml");
  problem = std::regex_replace(problem, std::regex("degree: 3"), "degree: 1");
  problem = std::regex_replace(problem, std::regex("urdf: hoap3.urdf"),
                               "urdf: " + kSource + "/models/hoap3/hoap3.urdf");
  std::ofstream(dir / "degree1.yaml") << problem;
  const CommandRun p = safeplan("plan " + (dir / "degree1.yaml").string() + " -o " +
                                (dir / "degree1_plan.json").string());
  EXPECT_EQ(p.exit, 2) << p.err;
  EXPECT_NE(p.err.find("trajectory.degree"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(dir / "degree1_plan.json"));
}

TEST_F(VerifyIntegrity, TheRatioFormCarriesTheNormalForceRowToo) {
  // The step's stance foot carries about half of the 86 N weight: with the ZMP as the ratio
  // -n_y / f_z and a minimum of the whole weight, the contact row must be there and fail.
  std::string problem = slurp(kSource + "/models/hoap3/step5cm.yaml");
  problem = std::regex_replace(problem, std::regex("urdf: hoap3.urdf"),
                               "urdf: " + kSource + "/models/hoap3/hoap3.urdf");
  problem = std::regex_replace(problem, std::regex("\nzmp:\n  x: \\[-0.04, 0.068\\]\n"),
                               "\nzmp:\n  x: [-0.04, 0.068]\n  form: ratio\n"
                               "contact: {normal_min: 100%}\n");
  ASSERT_NE(problem.find("form: ratio"), std::string::npos);
  std::ofstream(dir / "ratio_full_weight.yaml") << problem;
  const CommandRun r =
      verify(plan, "ratio_form.json", "--problem " + (dir / "ratio_full_weight.yaml").string());
  EXPECT_EQ(r.exit, 1) << r.err;
  bool violated = false;
  const Json report = Json::parse(r.out);
  for (const Json& c : report["constraints"])
    if (c["name"] == "normal_force_min") violated = c["status"] == "violated";
  EXPECT_TRUE(violated) << r.out;
}

TEST_F(VerifyIntegrity, AZmpYBoundOnAPlanarChainIsAnErrorNotDropped) {
  Json doc = plan;
  doc["problem"]["zmp"]["y"] = Json::array({-0.03, 0.03});
  const CommandRun r = verify(doc, "zmp_y.json");
  EXPECT_EQ(r.exit, 2) << r.err;
  EXPECT_NE(r.err.find("problem.zmp.y"), std::string::npos) << r.err;
}

TEST_F(VerifyIntegrity, AZeroUrdfLimitIsAnErrorUnlessTheProblemGivesIt) {
  std::string urdf = slurp(kSource + "/models/hoap3/hoap3.urdf");
  // r_knee's limit line is the fourth of the right leg (URDF order: hip yaw, roll, pitch, knee).
  const std::string knee = "<joint name=\"r_knee\"";
  const size_t at = urdf.find(knee);
  ASSERT_NE(at, std::string::npos);
  const size_t v = urdf.find("velocity=\"5\"", at);
  ASSERT_NE(v, std::string::npos);
  urdf.replace(v, 12, "velocity=\"0\"");
  std::ofstream(dir / "zero_velocity.urdf") << urdf;
  std::string problem = slurp(kSource + "/models/hoap3/step5cm.yaml");
  problem = std::regex_replace(problem, std::regex("urdf: hoap3.urdf"),
                               "urdf: " + (dir / "zero_velocity.urdf").string());
  std::ofstream(dir / "zero_velocity.yaml") << problem;
  const CommandRun r = safeplan("plan " + (dir / "zero_velocity.yaml").string() + " -o " +
                                (dir / "zero_velocity.json").string());
  EXPECT_EQ(r.exit, 2) << r.err;
  EXPECT_NE(r.err.find("zero_velocity.urdf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("joint r_knee"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limits: {r_knee: {velocity: VALUE}}"), std::string::npos) << r.err;

  std::ofstream(dir / "zero_velocity.yaml", std::ios::app)
      << "\nlimits:\n  r_knee: {velocity: 5}\n";
  const CommandRun given = safeplan("plan " + (dir / "zero_velocity.yaml").string() +
                                    " --splits 16 -o " + (dir / "zero_velocity.json").string());
  EXPECT_EQ(given.exit, 0) << given.err;
}

}  // namespace
