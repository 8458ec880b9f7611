// `safeplan experiment view` end to end, on the 12-joint 3-D step (models/hoap3/step5cm_3d.yaml,
// planned once by the ctest fixture experiments.view_plan into VIEW_STEP3D) and on the shipped
// sagittal reference step: the scene embedded in the page puts the swing sole and the ZMP where
// the point kernel's tip pose and ground wrench put them (not posture() nor the ZMP output the
// view uses); every guaranteed ZMP box contains the ZMP at dense samples of its interval; a walk
// document's steps are placed as its placements say, or chained foot to foot without them; the
// same input gives the same bytes; names that could break the page are escaped; bad input exits
// 2 naming the file and element and leaves nothing behind. The browser test is
// view_browser_test.sh.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "experiment_test_support.hpp"

namespace safemotion::experiments::testing {
namespace {

using Json = nlohmann::ordered_json;

const std::string kSource = SAFEMOTION_SOURCE_DIR;
const std::string kStep3d = VIEW_STEP3D;
const std::string kReference = kSource + "/models/hoap3/reference_step.json";
constexpr double kRounding = 1.1e-5;  // m: the scene's 1e-5 m rounding, twice, with slack

// The scene embedded in the page PATH.
Json scene_of(const std::string& path) {
  const std::string html = file_text(path);
  const std::string mark = "const SCENE = ";
  const size_t a = html.find(mark);
  if (a == std::string::npos) return nullptr;
  const size_t b = html.find(";\n", a);
  return Json::parse(html.substr(a + mark.size(), b - a - mark.size()));
}

std::array<double, 3> at(const Json& flat, size_t point) {
  return {flat[3 * point].get<double>(), flat[3 * point + 1].get<double>(),
          flat[3 * point + 2].get<double>()};
}

void expect_near3(const std::array<double, 3>& a, const std::array<double, 3>& b, double tol,
                  const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << what << ", coordinate " << i;
}

// R p + t for the row-major rotation R.
std::array<double, 3> moved(const std::array<double, 9>& r, const std::array<double, 3>& t,
                            const std::array<double, 3>& p) {
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i)
    out[i] = r[3 * i] * p[0] + r[3 * i + 1] * p[1] + r[3 * i + 2] * p[2] + t[i];
  return out;
}

std::array<double, 9> yaw(double a) {
  return {std::cos(a), -std::sin(a), 0.0, std::sin(a), std::cos(a), 0.0, 0.0, 0.0, 1.0};
}

std::vector<double> evenly(int n) {
  std::vector<double> s;
  for (int i = 0; i < n; ++i) s.push_back(static_cast<double>(i) / (n - 1));
  return s;
}

class View : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_TRUE(std::filesystem::exists(kStep3d))
        << kStep3d << " is missing: ctest plans it (its fixture experiments.view_plan)";
  }
  // Runs the view of INPUT into DIR/NAME with EXTRA options; returns its scene.
  Json view(const std::string& input, const std::string& name,
            std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"experiment", "view", input, "-o", dir.path + "/" + name};
    args.insert(args.end(), extra.begin(), extra.end());
    last = safeplan(dir.path, args);
    EXPECT_EQ(last.code, 0) << last.err;
    return scene_of(dir.path + "/" + name);
  }
  // A walk document of two copies of the 3-D step in DIR, with PLACEMENTS unless null.
  std::string walk(const std::string& name, const Json& placements) {
    Json step = Json::parse(file_text(kStep3d));
    step["model"]["urdf"] = kSource + "/models/hoap3/hoap3.urdf";
    Json w = {
        {"format", "safemotion-walk/1"}, {"steps", Json::array({step, step})}, {"note", "ignored"}};
    if (!placements.is_null()) w["placements"] = placements;
    const std::string path = dir.path + "/" + name;
    write_text(path, w.dump());
    return path;
  }
  TempDir dir;
  Outcome last;
};

TEST_F(View, TheSwingSoleAndTheZmpLieWhereTheKernelPutsThem) {
  const Json scene = view(kStep3d, "step.html", {"--samples", "41"});
  ASSERT_TRUE(scene.is_object());
  EXPECT_EQ(scene["format"], "safemotion-view/1");
  EXPECT_FALSE(scene["walk"].get<bool>());
  ASSERT_EQ(scene["steps"].size(), 1u);
  const Json& step = scene["steps"][0];
  const Json doc = Json::parse(file_text(kStep3d));
  const double duration = doc["duration"].get<double>();
  EXPECT_NEAR(scene["duration"].get<double>(), duration, 1e-6);
  EXPECT_FALSE(step["planar"].get<bool>());
  EXPECT_FALSE(step["soles_assumed"].get<bool>());
  EXPECT_TRUE(step["certified"].get<bool>());

  const Json& sole = doc["problem"]["contact"]["sole"];
  ASSERT_EQ(step["stance_sole"].size(), sole.size());
  for (size_t c = 0; c < sole.size(); ++c)
    expect_near3(at(step["stance_sole"][c], 0), {sole[c][0], sole[c][1], 0.0}, kRounding,
                 "stance sole corner " + std::to_string(c));

  const Json& f = step["frames"];
  ASSERT_EQ(f["t"].size(), 41u);
  const std::vector<double> s = evenly(41);
  const std::vector<TipAndZmp> kernel = tip_and_zmp(kStep3d, s);
  const Json& swing = doc["problem"]["swing"]["sole"];
  for (size_t i = 0; i < s.size(); ++i) {
    const std::string when = "s = " + std::to_string(s[i]);
    EXPECT_NEAR(f["t"][i].get<double>(), s[i] * duration, 1e-6) << when;
    const Json& chain = f["chain"][i];
    ASSERT_EQ(chain.size(), 3u * 14) << "root, 12 joints, tip";
    expect_near3(at(chain, 0), {0, 0, 0}, 0.0, "root at " + when);
    expect_near3(at(chain, 13), kernel[i].position, kRounding, "tip at " + when);
    for (size_t c = 0; c < swing.size(); ++c)
      expect_near3(at(f["swing"][i], c),
                   moved(kernel[i].rotation, kernel[i].position, {swing[c][0], swing[c][1], 0.0}),
                   kRounding, "swing corner " + std::to_string(c) + " at " + when);
    expect_near3(at(f["zmp"][i], 0), {kernel[i].zmp_x, kernel[i].zmp_y, 0.0}, kRounding,
                 "ZMP at " + when);
    // The trunk's rotation (after its centre) is a rotation.
    const Json& r = f["trunk"][i];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        double d = 0.0;
        for (int k = 0; k < 3; ++k)
          d += r[3 + 3 * k + a].get<double>() * r[3 + 3 * k + b].get<double>();
        EXPECT_NEAR(d, a == b ? 1.0 : 0.0, 1e-4) << "trunk axes at " << when;
      }
  }
  EXPECT_NE(last.out.find("5 ZMP boxes (K = 5 intervals, N_b = 64, taylor4)"), std::string::npos)
      << last.out;
}

TEST_F(View, EveryZmpBoxContainsTheZmpOverItsInterval) {
  const Json scene = view(kStep3d, "step.html", {"--samples", "2"});
  const Json& items = scene["steps"][0]["boxes"]["items"];
  ASSERT_EQ(items.size(), 5u) << "the certificate's intervals";
  const double duration = scene["duration"].get<double>();
  const std::vector<double> s = evenly(2001);
  const std::vector<TipAndZmp> kernel = tip_and_zmp(kStep3d, s);
  int checked = 0;
  for (size_t b = 0; b < items.size(); ++b) {
    ASSERT_TRUE(items[b]["corners"].is_array()) << "box " << b << " is unbounded";
    const Json& c = items[b]["corners"];
    const double x0 = c[0][0], y0 = c[0][1], x1 = c[2][0], y1 = c[2][1];
    EXPECT_LT(x1 - x0, 0.05) << "box " << b << " is not tight";
    EXPECT_NEAR(items[b]["from"].get<double>(), b * duration / 5, 1e-6);
    EXPECT_NEAR(items[b]["to"].get<double>(), (b + 1) * duration / 5, 1e-6);
    for (size_t i = 0; i < s.size(); ++i) {
      if (s[i] < b / 5.0 || s[i] > (b + 1) / 5.0) continue;
      ++checked;
      EXPECT_GE(kernel[i].zmp_x, x0 - kRounding) << "s = " << s[i];
      EXPECT_LE(kernel[i].zmp_x, x1 + kRounding) << "s = " << s[i];
      EXPECT_GE(kernel[i].zmp_y, y0 - kRounding) << "s = " << s[i];
      EXPECT_LE(kernel[i].zmp_y, y1 + kRounding) << "s = " << s[i];
    }
  }
  EXPECT_GE(checked, 2001);
}

TEST_F(View, TheSameInputGivesTheSameBytes) {
  view(kStep3d, "a.html", {"--samples", "11"});
  std::filesystem::create_directory(dir.path + "/other");
  view(kStep3d, "other/b.html", {"--samples", "11"});
  const std::string a = file_text(dir.path + "/a.html");
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a == file_text(dir.path + "/other/b.html"));
}

TEST_F(View, AWalkPlacesEachStepWhereItsPlacementSays) {
  const double turn = 0.3;
  const std::array<double, 3> offset{0.05, -0.078, 0.0};
  const Json placements =
      Json::array({{{"stance", "l_sole"}, {"xyz", {0, 0, 0}}},
                   {{"stance", "l_sole"}, {"xyz", offset}, {"rpy", {0, 0, turn}}}});
  const Json scene = view(walk("walk.json", placements), "walk.html", {"--samples", "21"});
  ASSERT_TRUE(scene["walk"].get<bool>());
  ASSERT_EQ(scene["steps"].size(), 2u);
  const Json &first = scene["steps"][0], &second = scene["steps"][1];
  const double duration = first["duration"].get<double>();
  EXPECT_NEAR(second["start"].get<double>(), duration, 1e-6);
  EXPECT_NEAR(scene["duration"].get<double>(), 2 * duration, 2e-6);
  EXPECT_EQ(second["name"], "step 2");
  EXPECT_NEAR(second["frames"]["t"][0].get<double>(), duration, 1e-6);
  for (const char* key : {"chain", "swing", "zmp"})
    for (size_t i = 0; i < 21; ++i) {
      const Json &a = first["frames"][key][i], &b = second["frames"][key][i];
      for (size_t p = 0; p < a.size() / 3; ++p)
        expect_near3(
            at(b, p), moved(yaw(turn), offset, at(a, p)), 3 * kRounding,
            std::string(key) + " point " + std::to_string(p) + ", sample " + std::to_string(i));
    }
  for (size_t b = 0; b < 5; ++b)
    for (size_t c = 0; c < 4; ++c)
      expect_near3(at(second["boxes"]["items"][b]["corners"][c], 0),
                   moved(yaw(turn), offset, at(first["boxes"]["items"][b]["corners"][c], 0)),
                   3 * kRounding, "box " + std::to_string(b));
}

TEST_F(View, WithoutPlacementsEachStepStartsWhereThePreviousTipEnds) {
  const Json scene = view(walk("chained.json", nullptr), "chained.html", {"--samples", "11"});
  ASSERT_EQ(scene["steps"].size(), 2u);
  const TipAndZmp end = tip_and_zmp(kStep3d, {1.0})[0];
  const Json& second = scene["steps"][1];
  const Json doc = Json::parse(file_text(kStep3d));
  const Json& sole = doc["problem"]["contact"]["sole"];
  for (size_t c = 0; c < sole.size(); ++c)
    expect_near3(at(second["stance_sole"][c], 0),
                 moved(end.rotation, end.position, {sole[c][0], sole[c][1], 0.0}), kRounding,
                 "step 2's stance sole corner " + std::to_string(c));
  expect_near3(at(second["frames"]["chain"][0], 0), end.position, kRounding, "step 2's root");
}

TEST_F(View, ASagittalStepWithoutCertificateOrSoles) {
  const Json scene = view(kReference, "reference.html", {"--samples", "11"});
  const Json& step = scene["steps"][0];
  EXPECT_TRUE(step["planar"].get<bool>());
  EXPECT_TRUE(step["soles_assumed"].get<bool>());
  EXPECT_TRUE(step["certified"].is_null());
  EXPECT_FALSE(step.contains("boxes"));
  // The sole assumed spans the file's ZMP x range.
  EXPECT_NEAR(step["stance_sole"][0][0].get<double>(), -0.04, 1e-9);
  EXPECT_NEAR(step["stance_sole"][1][0].get<double>(), 0.068, 1e-9);
  const std::vector<TipAndZmp> kernel = tip_and_zmp(kReference, evenly(11));
  for (size_t i = 0; i < 11; ++i) {
    EXPECT_NEAR(step["frames"]["zmp"][i][0].get<double>(), kernel[i].zmp_x, kRounding);
    EXPECT_EQ(step["frames"]["zmp"][i][1].get<double>(), 0.0) << "a sagittal chain's ZMP: x only";
  }
  EXPECT_NE(last.out.find("no certificate, no ZMP boxes; soles assumed"), std::string::npos)
      << last.out;
}

TEST_F(View, NamesThatCouldBreakThePageAreEscaped) {
  const std::string odd = dir.path + "/a&b</script>";
  std::filesystem::create_directories(odd);
  Json step = Json::parse(file_text(kStep3d));
  step["model"]["urdf"] = kSource + "/models/hoap3/hoap3.urdf";
  write_text(odd + "/step.json", step.dump());
  const Json scene = view(odd + "/step.json", "odd.html", {"--samples", "3"});
  ASSERT_TRUE(scene.is_object()) << "the scene does not parse";
  EXPECT_EQ(scene["source"], odd + "/step.json");
  const std::string html = file_text(dir.path + "/odd.html");
  EXPECT_NE(html.find("<title>safemotion view: " + dir.path + "/a&amp;b&lt;/script&gt;/step.json"),
            std::string::npos);
  size_t closes = 0;
  for (size_t p = html.find("</script>"); p != std::string::npos; p = html.find("</script>", p + 1))
    ++closes;
  EXPECT_EQ(closes, 2u) << "the page's own two script elements only";
}

TEST_F(View, BadInputExitsTwoNamingTheElementAndWritesNothing) {
  Json step = Json::parse(file_text(kStep3d));
  step["model"]["urdf"] = kSource + "/models/hoap3/hoap3.urdf";
  const Json ok_place = {{"xyz", {0, 0, 0}}};
  auto walk_of = [&](const Json& steps, const Json& placements) {
    Json w = {{"format", "safemotion-walk/1"}, {"steps", steps}};
    if (!placements.is_null()) w["placements"] = placements;
    return w.dump();
  };
  Json broken = step;
  broken["certificate"]["intervals"] = 0;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{", "bad.json: (document): expected valid JSON"},
      {"[1, 2]", "bad.json: (top level): expected a JSON object, got [1,2]"},
      {"{}",
       "bad.json: format: expected \"safemotion-trajectory/1\" or \"safemotion-walk/1\", "
       "got nothing"},
      {R"({"format": "safemotion-walk/2"})", "bad.json: format: expected"},
      {R"({"format": "safemotion-walk/1"})",
       "bad.json: steps: expected a non-empty array of trajectory documents, got nothing"},
      {walk_of(Json::array(), nullptr), "bad.json: steps: expected a non-empty array"},
      {walk_of(Json::array({step, {{"format", "safemotion-trajectory/1"}}}), nullptr),
       "bad.json: steps[1]: model: expected"},
      {walk_of(Json::array({step, step}), Json::array({ok_place})),
       "bad.json: placements: expected an array of 2 placements (one per step), got an array "
       "of 1"},
      {walk_of(Json::array({step}), Json::array({3})),
       "bad.json: placements[0]: expected an object"},
      {walk_of(Json::array({step}), Json::array({{{"xyz", {0, 0}}}})),
       "bad.json: placements[0].xyz: expected 3 finite numbers, got [0,0]"},
      {walk_of(Json::array({step, step}), Json::array({ok_place, {{"xyz", {0, "a", 0}}}})),
       "bad.json: placements[1].xyz: expected 3 finite numbers, got [0,\"a\",0]"},
      {walk_of(Json::array({step}), Json::array({{{"rpy", {0, 0, 0}}}})),
       "bad.json: placements[0].xyz: expected 3 finite numbers, got nothing"},
      {walk_of(Json::array({step}), Json::array({{{"xyz", {0, 0, 0}}, {"rpy", {0, nullptr, 0}}}})),
       "bad.json: placements[0].rpy: expected 3 finite numbers"},
      {walk_of(Json::array({step}), Json::array({{{"stance", "r_sole"}, {"xyz", {0, 0, 0}}}})),
       "bad.json: placements[0].stance: expected \"l_sole\" (steps[0].model.root), got "
       "\"r_sole\""},
      {walk_of(Json::array({broken}), nullptr),
       "bad.json: steps[0]: certificate.intervals: expected an integer from 1 to 1048576, got 0"},
  };
  for (const auto& [text, message] : cases) {
    write_text(dir.path + "/bad.json", text);
    const Outcome r = safeplan(
        dir.path, {"experiment", "view", dir.path + "/bad.json", "-o", dir.path + "/page.html"});
    EXPECT_EQ(r.code, 2) << text.substr(0, 80);
    EXPECT_NE(r.err.find(dir.path + "/" + message), std::string::npos)
        << "expected: " << message << "\ngot: " << r.err;
    EXPECT_EQ(directory_names(dir.path), std::vector<std::string>{"bad.json"}) << r.err;
  }
  const Outcome missing = safeplan(
      dir.path, {"experiment", "view", dir.path + "/none.json", "-o", dir.path + "/p.html"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("none.json: (file): expected a readable"), std::string::npos);
  const Outcome nowhere =
      safeplan(dir.path, {"experiment", "view", kStep3d, "-o", dir.path + "/no/p.html"});
  EXPECT_EQ(nowhere.code, 2);
  EXPECT_NE(nowhere.err.find("no directory"), std::string::npos) << nowhere.err;
  for (const char* samples : {"1", "x"}) {
    const Outcome r = safeplan(dir.path, {"experiment", "view", kStep3d, "-o", dir.path + "/p.html",
                                          "--samples", samples});
    EXPECT_EQ(r.code, 2) << samples;
  }
  EXPECT_EQ(directory_names(dir.path), std::vector<std::string>{"bad.json"});
}

TEST_F(View, HelpNamesBothFormatsAndTheFragment) {
  const Outcome r = safeplan(dir.path, {"experiment", "view", "--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* text : {"safemotion-walk/1", "placements", "#t=SECONDS", "--samples"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

}  // namespace
}  // namespace safemotion::experiments::testing
