// The trajectory file: write then read gives identical values (bit for bit), other tools' keys
// survive, rewriting is byte-identical, malformed files give a UserError naming the file and the
// key, writes are atomic, and the shipped reference step is valid and cyclic.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "frontend/errors.hpp"
#include "runtime/trajectory/atomic_write.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

class TrajectoryFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string dir = (fs::temp_directory_path() / "safemotion-trajfile-XXXXXX").string();
    ASSERT_NE(mkdtemp(dir.data()), nullptr);
    dir_ = dir;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static std::string slurp(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  static TrajectoryDocument sample_document() {
    ModelReference model;
    model.urdf = "models/hoap3/hoap3.urdf";
    model.root = "l_sole";
    model.tip = "r_sole";
    model.plane = "sagittal";
    model.locks = {{"r_hip_yaw", 0.1}, {"l_hip_yaw", -0.0}};
    model.joints = {"a", "b"};
    const double tiny = std::numeric_limits<double>::denorm_min();
    const double huge = std::numeric_limits<double>::max();
    Trajectory traj(
        BSpline(3, 6), 0.6000000000000001,
        {{0.1, 1.0 / 3.0, -0.0, tiny, huge, 3.141592653589793}, {1e-300, -2.5, 7, 0, -1e17, 0.3}});
    TrajectoryDocument doc{model, traj, Json::object()};
    doc.extra["problem"] = {{"zmp", {-0.04, 0.068}}, {"step", 0.05}};
    doc.extra["solver"] = {{"status", "Solve_Succeeded"}, {"iterations", 42}};
    doc.extra["zz_other_tool"] = Json::array({1, "two", nullptr});
    doc.extra["model"] = {{"comment", "kept"}};
    doc.extra["spline"] = {{"origin", "hand-set"}};
    return doc;
  }

  fs::path dir_;
};

// model.frames, written only when there are frames (older files and tools see no new key), reads
// back as written and rebuilds the same chain options, naming the trajectory file in messages.
TEST_F(TrajectoryFile, FramesRoundTrip) {
  TrajectoryDocument doc = sample_document();
  EXPECT_FALSE(to_json(doc)["model"].contains("frames"));
  doc.model.frames = {{"swing", "r_foot", {0.01, -0.0, -0.04}, {0.1, -0.2, 0.3}},
                      {"stance", "l_foot", {0, 0, -0.04}, {0, 0, 0}}};
  const std::string file = path("frames.json");
  write_trajectory_file(file, doc);
  const TrajectoryDocument back = read_trajectory_file(file);
  EXPECT_EQ(back.model.frames, doc.model.frames);
  EXPECT_TRUE(std::signbit(back.model.frames[0].xyz[1]));
  const ChainOptions options = chain_options(back.model);
  EXPECT_EQ(options.frames, doc.model.frames);
  EXPECT_EQ(options.frames_file, file);
  EXPECT_EQ(options.frames_key, "model.frames");
}

TEST_F(TrajectoryFile, RoundTripIsExact) {
  const TrajectoryDocument doc = sample_document();
  const std::string file = path("traj.json");
  write_trajectory_file(file, doc);
  const TrajectoryDocument back = read_trajectory_file(file);
  EXPECT_EQ(back.model.urdf, doc.model.urdf);
  EXPECT_EQ(back.model.root, doc.model.root);
  EXPECT_EQ(back.model.tip, doc.model.tip);
  EXPECT_EQ(back.model.plane, doc.model.plane);
  EXPECT_EQ(back.model.joints, doc.model.joints);
  ASSERT_EQ(back.model.locks.size(), 2u);
  EXPECT_EQ(back.model.locks[0].first, "r_hip_yaw");
  EXPECT_EQ(back.model.locks[1].first, "l_hip_yaw");
  EXPECT_TRUE(std::signbit(back.model.locks[1].second));
  EXPECT_EQ(std::memcmp(&back.trajectory.control_points()[0][0],
                        &doc.trajectory.control_points()[0][0], 6 * sizeof(double)),
            0);
  EXPECT_EQ(back.trajectory.control_points(), doc.trajectory.control_points());
  EXPECT_TRUE(std::signbit(back.trajectory.control_points(0)[2]));
  EXPECT_EQ(back.trajectory.duration(), doc.trajectory.duration());
  EXPECT_EQ(back.trajectory.basis().degree(), 3);
  EXPECT_EQ(back.trajectory.basis().knots(), doc.trajectory.basis().knots());
  // Other tools' keys survive, at every level.
  EXPECT_EQ(back.extra["problem"], doc.extra["problem"]);
  EXPECT_EQ(back.extra["solver"]["iterations"], 42);
  EXPECT_EQ(back.extra["zz_other_tool"], doc.extra["zz_other_tool"]);
  EXPECT_EQ(back.extra["model"]["comment"], "kept");
  EXPECT_EQ(back.extra["spline"]["origin"], "hand-set");
  // "format" comes first; rewriting what was read is byte-identical.
  const std::string text = slurp(file);
  EXPECT_EQ(text.rfind("{\n  \"format\": \"safemotion-trajectory/1\"", 0), 0u) << text;
  const std::string again = path("again.json");
  write_trajectory_file(again, back);
  EXPECT_EQ(slurp(again), text);
  // No temporary file is left behind.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos);
  }
  EXPECT_EQ(files, 2);
}

TEST_F(TrajectoryFile, AcceptedInertiasAreWrittenOnlyWhenThereAreAny) {
  TrajectoryDocument doc = sample_document();
  EXPECT_EQ(to_json(doc)["model"].count("accept_inertia"), 0u);  // older files stay as they were
  doc.model.accept_inertia = {"gripper", "l_hand"};
  const std::string file = path("traj.json");
  write_trajectory_file(file, doc);
  TrajectoryDocument back = read_trajectory_file(file);
  EXPECT_EQ(back.model.accept_inertia, doc.model.accept_inertia);
  EXPECT_EQ(chain_options(back.model).accept_inertia, doc.model.accept_inertia);
  // The document as read holds the key too; cleared in the reference, it is not written back.
  back.model.accept_inertia.clear();
  EXPECT_EQ(to_json(back)["model"].count("accept_inertia"), 0u);
}

TEST_F(TrajectoryFile, WriteFailureIsAUserErrorAndLeavesNothing) {
  const std::string file = path("missing-dir/traj.json");
  try {
    write_trajectory_file(file, sample_document());
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    // The message names the file and says which directory is missing.
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(file + ": (file): expected a file in an existing directory", 0), 0u)
        << what;
    EXPECT_NE(what.find("no directory '" + path("missing-dir") + "'"), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::is_empty(dir_));
  // Overwriting an existing file replaces it whole.
  const std::string target = path("traj.json");
  std::ofstream(target) << "old";
  write_trajectory_file(target, sample_document());
  EXPECT_NO_THROW(read_trajectory_file(target));
}

// A symbolic link planted at the output path is replaced by the file, never written through: the
// file it points to keeps its content (issue 17). The temporary file beside the output is
// created exclusively, so a link planted at a temporary name is not followed either: it is
// simply not the name used.
TEST_F(TrajectoryFile, APlantedSymlinkIsReplacedNotFollowed) {
  const std::string victim = path("victim.txt"), target = path("traj.json");
  std::ofstream(victim) << "precious";
  ASSERT_EQ(::symlink(victim.c_str(), target.c_str()), 0);
  write_trajectory_file(target, sample_document());
  EXPECT_EQ(slurp(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(target));
  EXPECT_NO_THROW(read_trajectory_file(target));

  // A dangling link (to where an attacker wants a file created) is replaced too.
  const std::string dangling = path("dangling.json"), nowhere = path("created-through-link");
  ASSERT_EQ(::symlink(nowhere.c_str(), dangling.c_str()), 0);
  write_file_atomically(dangling, "text\n");
  EXPECT_FALSE(fs::exists(nowhere));
  EXPECT_EQ(slurp(dangling), "text\n");

  // The temporary file is a new regular file even where every name it might take is a link:
  // write_temporary_file never opens a name that exists.
  const std::string prefix = path("out.tmp-");
  for (int i = 0; i < 8; ++i) {
    const std::string tmp = write_temporary_file(prefix, "fresh", path("out"));
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(tmp))) << tmp;
    EXPECT_EQ(slurp(tmp), "fresh");
    fs::remove(tmp);
    ASSERT_EQ(::symlink(victim.c_str(), tmp.c_str()), 0);  // taken now: the next one differs
  }
  EXPECT_EQ(slurp(victim), "precious");
}

// The certificate is computed for the exact knots j/N, so a stored knot must be exactly the
// double nearest j/N. What the planner writes (BSpline::knots, printed by nlohmann, which
// round-trips doubles) reads back for every span count up to 24; the same knot one ulp either
// way, or 1e-13 off, is refused, the message giving the expected double in 17 digits.
TEST_F(TrajectoryFile, KnotsMustBeTheDoublesNearestJOverN) {
  const int p = 3;
  for (int spans = 1; spans <= 24; ++spans) {
    SCOPED_TRACE("N = " + std::to_string(spans));
    const int n = spans + p;
    TrajectoryDocument doc = sample_document();
    doc.trajectory = Trajectory(BSpline(p, n), 1.0,
                                std::vector<std::vector<double>>(2, std::vector<double>(n, 0.1)));
    const Json planned = Json::parse(to_json(doc).dump(2));
    ASSERT_NO_THROW(parse_trajectory(planned, "planned.json"));
    for (int j = 1; j < spans; ++j) {
      const std::size_t i = static_cast<std::size_t>(p + j);
      const double nearest = static_cast<double>(j) / spans;
      char digits[32];
      std::snprintf(digits, sizeof digits, "%.17g", nearest);
      const double inf = std::numeric_limits<double>::infinity();
      for (const double moved :
           {std::nextafter(nearest, -inf), std::nextafter(nearest, inf), nearest + 1e-13}) {
        Json bad = planned;
        bad["spline"]["knots"][i] = moved;
        try {
          parse_trajectory(bad, "bad.json");
          ADD_FAILURE() << "knot " << i << " = " << moved << " accepted";
        } catch (const UserError& e) {
          const std::string msg = e.what();
          const std::string key = "bad.json: spline.knots[" + std::to_string(i) + "]: expected ";
          EXPECT_EQ(msg.rfind(key, 0), 0u) << msg;
          EXPECT_NE(msg.find(std::to_string(j) + "/" + std::to_string(spans)), std::string::npos)
              << msg;
          EXPECT_NE(msg.find(digits), std::string::npos) << msg;
        }
      }
    }
  }
}

struct BadCase {
  const char* name;
  std::function<void(Json&)> mutate;  // applied to a valid document (degree 3, 4 points)
  const char* key;                    // the element the message must name
  const char* detail;                 // and a part of the message, or ""
};

TEST_F(TrajectoryFile, MalformedFilesNameTheKey) {
  TrajectoryDocument base = sample_document();
  base.trajectory = Trajectory(BSpline(3, 4), 0.6, {{0, 0.1, 0.2, 0.3}, {0, -0.1, -0.2, -0.3}});
  const Json valid = to_json(base);
  const std::vector<BadCase> cases = {
      {"format_wrong", [](Json& d) { d["format"] = "safemotion-trajectory/2"; }, "format",
       "expected \"safemotion-trajectory/1\""},
      {"format_missing", [](Json& d) { d.erase("format"); }, "format", "the key is missing"},
      {"model_not_object", [](Json& d) { d["model"] = 3; }, "model", "expected an object"},
      {"urdf_missing", [](Json& d) { d["model"].erase("urdf"); }, "model.urdf", ""},
      {"root_empty", [](Json& d) { d["model"]["root"] = ""; }, "model.root", ""},
      {"plane_bad", [](Json& d) { d["model"]["plane"] = "coronal"; }, "model.plane", "coronal"},
      {"lock_not_number", [](Json& d) { d["model"]["locks"]["l_hip_yaw"] = "a"; },
       "model.locks.l_hip_yaw", "expected a number"},
      {"joints_empty", [](Json& d) { d["model"]["joints"] = Json::array(); }, "model.joints", ""},
      {"frames_not_object", [](Json& d) { d["model"]["frames"] = Json::array(); }, "model.frames",
       "expected an object"},
      {"frame_not_object", [](Json& d) { d["model"]["frames"]["sole"] = "l_foot"; },
       "model.frames.sole", "expected an object"},
      {"frame_parent_missing",
       [](Json& d) {
         d["model"]["frames"]["sole"] = {{"xyz", {0, 0, -0.04}}};
       },
       "model.frames.sole.parent", "the key is missing"},
      {"frame_unknown_key",
       [](Json& d) {
         d["model"]["frames"]["sole"] = {{"parent", "l_foot"}, {"rpi", {0, 0, 0}}};
       },
       "model.frames.sole.rpi", "did you mean rpy?"},
      {"frame_xyz_length",
       [](Json& d) {
         d["model"]["frames"]["sole"] = {{"parent", "l_foot"}, {"xyz", {0, -0.04}}};
       },
       "model.frames.sole.xyz", "an array of 3 numbers"},
      {"frame_rpy_not_number",
       [](Json& d) {
         d["model"]["frames"]["sole"] = {{"parent", "l_foot"}, {"rpy", {0, "pi", 0}}};
       },
       "model.frames.sole.rpy[1]", "a number"},
      {"joints_duplicate",
       [](Json& d) {
         d["model"]["joints"] = {"a", "a"};
       },
       "model.joints[1]", ""},
      {"accept_inertia_string", [](Json& d) { d["model"]["accept_inertia"] = "gripper"; },
       "model.accept_inertia", "expected an array"},
      {"accept_inertia_empty_name", [](Json& d) { d["model"]["accept_inertia"] = {""}; },
       "model.accept_inertia[0]", "non-empty"},
      {"accept_inertia_duplicate",
       [](Json& d) {
         d["model"]["accept_inertia"] = {"gripper", "gripper"};
       },
       "model.accept_inertia[1]", "again"},
      {"duration_zero", [](Json& d) { d["duration"] = 0.0; }, "duration", "> 0"},
      {"duration_negative", [](Json& d) { d["duration"] = -0.5; }, "duration", "> 0"},
      {"duration_string", [](Json& d) { d["duration"] = "fast"; }, "duration", "a number"},
      {"duration_missing", [](Json& d) { d.erase("duration"); }, "duration", ""},
      {"degree_zero", [](Json& d) { d["spline"]["degree"] = 0; }, "spline.degree", ""},
      {"degree_fraction", [](Json& d) { d["spline"]["degree"] = 2.5; }, "spline.degree",
       "an integer"},
      {"rows_count", [](Json& d) { d["spline"]["control_points"].erase(1); },
       "spline.control_points", "expected 2 arrays"},
      {"row_length", [](Json& d) { d["spline"]["control_points"][1].erase(0); },
       "spline.control_points[1]", "expected 4 numbers"},
      {"row_short",
       [](Json& d) {
         d["spline"]["control_points"] = {{0, 1, 2}, {0, 1, 2}};
       },
       "spline.control_points[0]", "at least 4"},
      {"point_not_number", [](Json& d) { d["spline"]["control_points"][0][2] = nullptr; },
       "spline.control_points[0][2]", "got null"},
      {"knots_count", [](Json& d) { d["spline"]["knots"].erase(0); }, "spline.knots",
       "expected a clamped knot vector of 8 values, got 7"},
      {"knots_missing", [](Json& d) { d["spline"].erase("knots"); }, "spline.knots", ""},
      {"knots_decreasing", [](Json& d) { d["spline"]["knots"][5] = 0.5; }, "spline.knots[5]",
       "non-decreasing"},
      {"knots_not_clamped", [](Json& d) { d["spline"]["knots"][3] = 0.1; }, "spline.knots[3]",
       "clamped"},
      {"knots_not_uniform",
       [](Json& d) {
         d["spline"]["degree"] = 2;
         d["spline"]["knots"] = {0, 0, 0, 0.4, 1, 1, 1};
       },
       "spline.knots[3]", "the uniform knot 1/2"},
      {"top_level_array", [](Json& d) { d = Json::array({1}); }, "(top level)", ""},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    Json doc = valid;
    c.mutate(doc);
    const std::string file = path(std::string(c.name) + ".json");
    std::ofstream(file) << doc.dump(2);
    try {
      read_trajectory_file(file);
      ADD_FAILURE() << "expected a UserError";
    } catch (const UserError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(file + ": " + c.key + ": expected ", 0), 0u) << msg;
      EXPECT_NE(msg.find(c.detail), std::string::npos) << msg;
    }
  }
  // Text that is not valid JSON (NaN, a number beyond the doubles), and a missing file.
  const std::vector<std::pair<std::string, std::string>> raw = {
      {"{\"format\": ", "(document)"},
      {"{\"format\": NaN}", "(document)"},
      {"{\"duration\": 1e999}", "(document)"},
  };
  for (const auto& [text, key] : raw) {
    const std::string file = path("raw.json");
    std::ofstream(file) << text;
    try {
      read_trajectory_file(file);
      ADD_FAILURE() << "expected a UserError for " << text;
    } catch (const UserError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(file + ": " + key + ": expected valid JSON", 0), 0u)
          << e.what();
    }
  }
  EXPECT_THROW(read_trajectory_file(path("nonexistent.json")), UserError);
}

TEST(ReferenceStep, IsAValidCyclicHoap3Step) {
  const TrajectoryDocument doc = read_trajectory_file(std::string(SAFEMOTION_SOURCE_DIR) +
                                                      "/models/hoap3/reference_step.json");
  EXPECT_EQ(doc.model.urdf, "hoap3.urdf");  // relative to the trajectory file
  EXPECT_EQ(doc.model.root, "l_sole");
  EXPECT_EQ(doc.model.tip, "r_sole");
  EXPECT_EQ(doc.model.plane, "sagittal");
  EXPECT_EQ(doc.model.joints, (std::vector<std::string>{"l_ankle_pitch", "l_knee", "l_hip_pitch",
                                                        "r_hip_pitch", "r_knee", "r_ankle_pitch"}));
  const Trajectory& traj = doc.trajectory;
  EXPECT_EQ(traj.basis().degree(), 3);
  EXPECT_EQ(traj.basis().num_control_points(), 4);
  EXPECT_NEAR(traj.duration(), 0.6, 0.2);
  const CyclicMap map(CyclicMode::Mirror, mirror_permutation(doc.model.joints), 4);
  EXPECT_EQ(map.num_parameters(), 19);
  EXPECT_EQ(map.cyclic_residual(traj), 0.0);
  ASSERT_TRUE(doc.extra.contains("note"));
  EXPECT_TRUE(doc.extra["note"].is_string() || doc.extra["note"].is_array());
  // Knees bent throughout, within the URDF limits.
  for (double s = 0.0; s <= 1.0; s += 0.01) {
    EXPECT_GT(traj.q(1, s), 0.2) << s;
    EXPECT_GT(traj.q(4, s), 0.2) << s;
  }
}

}  // namespace
}  // namespace safemotion
