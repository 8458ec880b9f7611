// The physical step's instant rows (swing sole lifted at one instant, flat on the ground at the
// ends) through the command line: planned and verified, and refused when a file drops or moves
// one of their certificate entries or the rows themselves, and when a flat start is asked with
// a mirrored end. One plan of models/hoap3/step5cm_physical.yaml.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "safeplan_runner.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using safemotion::testing::CommandRun;
using safemotion::testing::slurp;

const std::string kSource = SAFEMOTION_SOURCE_DIR;

class PhysicalCertificate : public ::testing::Test {
 protected:
  static fs::path dir;
  static Json plan;

  static CommandRun safeplan(const std::string& args) {
    return safemotion::testing::run_safeplan(SAFEPLAN_EXECUTABLE, args, dir);
  }
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("safemotion_physical_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const CommandRun r = safeplan("plan " + kSource + "/models/hoap3/step5cm_physical.yaml -o " +
                                  (dir / "plan.json").string());
    ASSERT_EQ(r.exit, 0) << r.err;
    plan = Json::parse(slurp(dir / "plan.json"));
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }

  static CommandRun verify(Json doc, const std::string& name) {
    doc["model"]["urdf"] = kSource + "/models/hoap3/hoap3.urdf";
    std::ofstream(dir / name) << doc.dump(2);
    return safeplan("verify " + (dir / name).string() + " --samples 2000");
  }
  /// The plan with the certificate entries for CONSTRAINT passed through EDIT (return false to
  /// drop one).
  template <class Edit>
  static Json with_entries(const std::string& constraint, Edit edit) {
    Json doc = plan;
    Json kept = Json::array();
    for (Json e : doc["certificate"]["entries"])
      if (e["constraint"] != constraint || edit(e)) kept.push_back(e);
    doc["certificate"]["entries"] = kept;
    return doc;
  }
};

fs::path PhysicalCertificate::dir;
Json PhysicalCertificate::plan;

TEST_F(PhysicalCertificate, ThePlanHasOneInstantEntryPerRowAndVerifies) {
  int lift = 0, flat = 0;
  for (const Json& e : plan["certificate"]["entries"]) {
    const std::string name = e["constraint"];
    if (name.rfind("swing_lift[", 0) == 0) {
      EXPECT_EQ(e["at"], 0.5);
      EXPECT_FALSE(e.contains("interval"));
      ++lift;
    }
    if (name.rfind("swing_flat_", 0) == 0) {
      EXPECT_EQ(e["at"], name.rfind("swing_flat_start", 0) == 0 ? 0.0 : 1.0);
      EXPECT_EQ(e["limit"], 1e-5);
      ++flat;
    }
  }
  EXPECT_EQ(lift, 4);
  EXPECT_EQ(flat, 8);
  EXPECT_EQ(plan["problem"]["swing"]["lift_at"], 0.5);
  EXPECT_EQ(plan["problem"]["swing"]["flat"]["start"], true);
  const CommandRun r = verify(plan, "untouched.json");
  EXPECT_EQ(r.exit, 0) << r.err;
  const std::string checked = Json::parse(r.out)["coverage"]["checked"].dump();
  for (const char* family : {"swing sole lifted", "flat on the ground", "Coulomb friction"})
    EXPECT_NE(checked.find(family), std::string::npos) << family << " in " << checked;
}

TEST_F(PhysicalCertificate, ADroppedInstantEntryIsRefused) {
  bool first = true;
  const CommandRun r = verify(with_entries("swing_lift[0]",
                                           [&](Json&) {
                                             const bool keep = !first;
                                             first = false;
                                             return keep;
                                           }),
                              "dropped.json");
  EXPECT_NE(r.exit, 0);
  EXPECT_NE(r.err.find("no single entry for swing_lift[0] at its instant"), std::string::npos)
      << r.err;
}

TEST_F(PhysicalCertificate, AMovedInstantEntryIsRefused) {
  const CommandRun r = verify(with_entries("swing_lift[1]",
                                           [](Json& e) {
                                             e["at"] = 0.4;
                                             return true;
                                           }),
                              "moved.json");
  EXPECT_NE(r.exit, 0);
  EXPECT_NE(r.err.find("swing_lift[1] at s = 0.4"), std::string::npos) << r.err;
}

TEST_F(PhysicalCertificate, AnInstantEntryOverAnIntervalIsRefused) {
  const CommandRun r = verify(with_entries("swing_flat_end[2]",
                                           [](Json& e) {
                                             e.erase("at");
                                             e["interval"] = 4;
                                             e["from"] = 0.8;
                                             e["to"] = 1.0;
                                             return true;
                                           }),
                              "widened.json");
  EXPECT_NE(r.exit, 0);
  EXPECT_NE(r.err.find("which the file states at s = 1.0 only"), std::string::npos) << r.err;
}

TEST_F(PhysicalCertificate, DroppingTheRowsFromTheProblemBlockIsRefused) {
  for (const char* edit : {"lift", "flat"}) {
    Json doc = plan;
    if (std::string(edit) == "lift")
      doc["problem"]["swing"].erase("lift");
    else
      doc["problem"]["swing"]["flat"] = {{"start", false}, {"end", false}, {"band", 1.0}};
    const CommandRun r = verify(doc, std::string(edit) + ".json");
    EXPECT_NE(r.exit, 0) << edit;
    EXPECT_NE(r.err.find("the constraint set differs"), std::string::npos) << edit << r.err;
  }
}

// A periodic step flat on the ground at both ends: the end follows from the start under the
// mirror, to within the contact band below the ground, so a flat end above it as well leaves
// only an exact contact. (Without the end pose the step plans: models/hoap3/walk.yaml.)
TEST_F(PhysicalCertificate, AFlatStartWithAMirroredEndIsRefusedWithTheReason) {
  std::string text = slurp(kSource + "/models/hoap3/step5cm_physical.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("cyclic: none", "cyclic: periodic");
  replace("urdf: hoap3.urdf", "urdf: " + kSource + "/models/hoap3/hoap3.urdf");
  std::ofstream(dir / "periodic.yaml") << text;
  const CommandRun r = safeplan("plan " + (dir / "periodic.yaml").string() + " -o " +
                                (dir / "periodic.json").string());
  EXPECT_EQ(r.exit, 2) << r.err;
  EXPECT_NE(r.err.find("boundary.end: expected no end pose flat on the ground under the "
                       "periodic condition"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("drop boundary.end"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "periodic.json"));
}

}  // namespace
