#include "runtime/trajectory/trajectory_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "frontend/errors.hpp"
#include "frontend/input_file.hpp"
#include "frontend/name_suggestions.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion {
namespace {

using Json = nlohmann::ordered_json;

// Degrees above this are refused on reading (no trajectory needs them).
constexpr int kMaxDegree = 20;

std::string short_text(const Json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

std::string describe_value(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " value" : " values");
    case Json::value_t::string:
      return "the string " + short_text(v);
    case Json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    default:
      return short_text(v);
  }
}

std::string number_text(double x) { return Json(x).dump(); }

// 17 significant digits: two doubles that differ print differently, even one ulp apart.
std::string digits17(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

class Validator {
 public:
  explicit Validator(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const std::string& got, const std::string& hint = "") const {
    throw UserError(describe(source_, key, expected, got, hint));
  }

  const Json& member(const Json& obj, const std::string& parent, const char* name) const {
    const std::string key = parent.empty() ? name : parent + "." + name;
    const auto it = obj.find(name);
    if (it == obj.end()) fail(key, "a value", "nothing (the key is missing)");
    return *it;
  }

  void object(const Json& v, const std::string& key) const {
    if (!v.is_object()) fail(key, "an object", describe_value(v));
  }

  std::string string(const Json& v, const std::string& key, bool nonempty) const {
    if (!v.is_string()) fail(key, "a string", describe_value(v));
    std::string s = v.get<std::string>();
    if (nonempty && s.empty()) fail(key, "a non-empty string", "\"\"");
    return s;
  }

  double number(const Json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "a number", describe_value(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "a finite number", short_text(v));
    return x;
  }

  int integer(const Json& v, const std::string& key, int lo, int hi) const {
    const std::string expected =
        "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (!v.is_number_integer()) fail(key, expected, describe_value(v));
    const auto x = v.get<std::int64_t>();
    if (x < lo || x > hi) fail(key, expected, std::to_string(x));
    return static_cast<int>(x);
  }

  const Json& array(const Json& v, const std::string& key) const {
    if (!v.is_array()) fail(key, "an array", describe_value(v));
    return v;
  }

 private:
  std::string source_;
};

std::array<double, 3> parse_triple(const Validator& val, const Json& v, const std::string& key) {
  val.array(v, key);
  if (v.size() != 3) val.fail(key, "an array of 3 numbers", describe_value(v));
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i)
    out[i] = val.number(v[i], key + "[" + std::to_string(i) + "]");
  return out;
}

/// model.frames: { NAME: { parent, xyz, rpy } }, the problem file's frames as planned. Strict
/// (unlike the rest of "model", no unknown keys kept): a misspelt key would silently move a sole.
std::vector<FrameSpec> parse_frames(const Validator& val, const Json& frames) {
  val.object(frames, "model.frames");
  std::vector<FrameSpec> out;
  for (const auto& [name, f] : frames.items()) {
    const std::string key = "model.frames." + name;
    if (name.empty()) val.fail("model.frames", "frame names", "an empty name");
    val.object(f, key);
    const std::vector<std::string> known = {"parent", "xyz", "rpy"};
    for (const auto& [field, value] : f.items())
      if (std::find(known.begin(), known.end(), field) == known.end()) {
        const std::string near = suggestion(field, known);
        val.fail(key + "." + field, "one of parent, xyz, rpy", "an unknown key",
                 near.empty() ? "" : "did you mean " + near + "?");
      }
    FrameSpec spec;
    spec.name = name;
    spec.parent = val.string(val.member(f, key, "parent"), key + ".parent", true);
    if (f.contains("xyz")) spec.xyz = parse_triple(val, f["xyz"], key + ".xyz");
    if (f.contains("rpy")) spec.rpy = parse_triple(val, f["rpy"], key + ".rpy");
    out.push_back(std::move(spec));
  }
  return out;
}

ModelReference parse_model(const Validator& val, const Json& m) {
  val.object(m, "model");
  ModelReference model;
  model.urdf = val.string(val.member(m, "model", "urdf"), "model.urdf", true);
  model.root = val.string(val.member(m, "model", "root"), "model.root", true);
  model.tip = val.string(val.member(m, "model", "tip"), "model.tip", true);
  model.plane = val.string(val.member(m, "model", "plane"), "model.plane", false);
  if (model.plane != "sagittal" && model.plane != "none") {
    val.fail("model.plane", "\"sagittal\" or \"none\"", short_text(Json(model.plane)));
  }
  const Json& locks = val.member(m, "model", "locks");
  val.object(locks, "model.locks");
  for (const auto& [name, value] : locks.items()) {
    model.locks.emplace_back(name, val.number(value, "model.locks." + name));
  }
  const Json& joints = val.array(val.member(m, "model", "joints"), "model.joints");
  if (joints.empty()) val.fail("model.joints", "at least one joint name", "an empty array");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string key = "model.joints[" + std::to_string(i) + "]";
    std::string name = val.string(joints[i], key, true);
    if (!seen.insert(name).second)
      val.fail(key, "a joint name not listed before", "\"" + name + "\" again");
    model.joints.push_back(std::move(name));
  }
  if (const auto it = m.find("accept_inertia"); it != m.end()) {
    const Json& links = val.array(*it, "model.accept_inertia");
    std::set<std::string> listed;
    for (std::size_t i = 0; i < links.size(); ++i) {
      const std::string key = "model.accept_inertia[" + std::to_string(i) + "]";
      std::string link = val.string(links[i], key, true);
      if (!listed.insert(link).second)
        val.fail(key, "a link name not listed before", "\"" + link + "\" again");
      model.accept_inertia.push_back(std::move(link));
    }
  }
  if (const auto frames = m.find("frames"); frames != m.end())
    model.frames = parse_frames(val, *frames);
  return model;
}

void check_knots(const Validator& val, const Json& knots, const BSpline& basis) {
  const int p = basis.degree();
  const int n = basis.num_control_points();
  const int spans = basis.num_spans();
  const std::size_t count = static_cast<std::size_t>(n + p + 1);
  if (knots.size() != count) {
    val.fail("spline.knots", "a clamped knot vector of " + std::to_string(count) + " values",
             std::to_string(knots.size()),
             "degree " + std::to_string(p) + " and " + std::to_string(n) +
                 " control points need n + p + 1 knots");
  }
  std::vector<double> t(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::string key = "spline.knots[" + std::to_string(i) + "]";
    t[i] = val.number(knots[i], key);
    if (i > 0 && t[i] < t[i - 1]) {
      val.fail(key, "a non-decreasing knot vector",
               number_text(t[i]) + " after " + number_text(t[i - 1]));
    }
  }
  for (int i = 0; i <= p; ++i) {
    const std::size_t a = static_cast<std::size_t>(i), b = count - 1 - a;
    if (t[a] != 0.0) {
      val.fail("spline.knots[" + std::to_string(a) + "]",
               "0 (clamped: the first " + std::to_string(p + 1) + " knots are 0)",
               number_text(t[a]));
    }
    if (t[b] != 1.0) {
      val.fail("spline.knots[" + std::to_string(b) + "]",
               "1 (clamped: the last " + std::to_string(p + 1) + " knots are 1)",
               number_text(t[b]));
    }
  }
  // The certificate is computed for the exact rational knots j/N, so a stored knot that is not
  // the double nearest j/N (IEEE division is correctly rounded) describes another spline.
  for (int j = 1; j < spans; ++j) {
    const std::size_t i = static_cast<std::size_t>(p + j);
    const double nearest = static_cast<double>(j) / static_cast<double>(spans);
    if (t[i] != nearest) {
      val.fail("spline.knots[" + std::to_string(i) + "]",
               "the uniform knot " + std::to_string(j) + "/" + std::to_string(spans) +
                   " stored as the double nearest it, " + digits17(nearest),
               digits17(t[i]),
               "safemotion splines are clamped and uniform, and certified for the exact knots "
               "j/N; write the knots as safeplan does (double(j) / double(N))");
    }
  }
}

Trajectory parse_spline(const Validator& val, const Json& s, double duration,
                        std::size_t num_joints) {
  val.object(s, "spline");
  const int p = val.integer(val.member(s, "spline", "degree"), "spline.degree", 1, kMaxDegree);
  const Json& cps = val.array(val.member(s, "spline", "control_points"), "spline.control_points");
  if (cps.size() != num_joints) {
    val.fail("spline.control_points",
             std::to_string(num_joints) + " arrays (one per joint in model.joints)",
             std::to_string(cps.size()));
  }
  std::vector<std::vector<double>> ctrl(num_joints);
  std::size_t n = 0;
  for (std::size_t i = 0; i < num_joints; ++i) {
    const std::string key = "spline.control_points[" + std::to_string(i) + "]";
    const Json& row = val.array(cps[i], key);
    if (i == 0 && row.size() < static_cast<std::size_t>(p + 1)) {
      val.fail(key,
               "at least " + std::to_string(p + 1) + " numbers (degree " + std::to_string(p) + ")",
               std::to_string(row.size()));
    }
    if (i == 0 && row.size() > static_cast<std::size_t>(kMaxControlPoints)) {
      val.fail(key, "at most " + std::to_string(kMaxControlPoints) + " numbers (docs/LIMITS.md)",
               std::to_string(row.size()));
    }
    if (i == 0) n = row.size();
    if (row.size() != n) {
      val.fail(key, std::to_string(n) + " numbers (as many as spline.control_points[0])",
               std::to_string(row.size()));
    }
    for (std::size_t j = 0; j < n; ++j) {
      ctrl[i].push_back(val.number(row[j], key + "[" + std::to_string(j) + "]"));
    }
  }
  BSpline basis(p, static_cast<int>(n));
  check_knots(val, val.array(val.member(s, "spline", "knots"), "spline.knots"), basis);
  return Trajectory(std::move(basis), duration, std::move(ctrl));
}

// Copy the keys of `from` that `to` does not have yet, in order.
void append_missing(Json& to, const Json& from) {
  if (!from.is_object()) return;
  for (const auto& [key, value] : from.items()) {
    if (to.find(key) == to.end()) to[key] = value;
  }
}

}  // namespace

ChainOptions chain_options(const ModelReference& model) {
  ChainOptions options;
  options.root = model.root;
  options.tip = model.tip;
  options.sagittal = model.plane == "sagittal";
  options.locks = model.locks;
  options.locks_file = model.source;
  options.allow_out_of_range_locks = model.allow_out_of_range_locks;
  options.accept_inertia = model.accept_inertia;
  options.frames = model.frames;
  options.frames_file = model.source;
  options.frames_key = model.frames_key;
  return options;
}

TrajectoryDocument parse_trajectory(const Json& doc, const std::string& source) {
  const Validator val(source);
  if (!doc.is_object()) val.fail("(top level)", "a JSON object", describe_value(doc));
  const Json& format = val.member(doc, "", "format");
  if (!format.is_string() || format.get<std::string>() != kTrajectoryFormat) {
    val.fail("format", std::string("\"") + kTrajectoryFormat + "\"", describe_value(format));
  }
  ModelReference model = parse_model(val, val.member(doc, "", "model"));
  model.source = source;
  const double duration = val.number(val.member(doc, "", "duration"), "duration");
  if (!(duration > 0.0)) val.fail("duration", "a duration > 0 (seconds)", number_text(duration));
  Trajectory trajectory =
      parse_spline(val, val.member(doc, "", "spline"), duration, model.joints.size());
  return TrajectoryDocument{std::move(model), std::move(trajectory), doc};
}

Json parse_json_text(const std::string& text, const std::string& source) {
  check_json_depth(text, source, "(document)");
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw UserError(describe(source, "(document)", "valid JSON", e.what()));
  }
}

Json read_json_file(const std::string& path) {
  return parse_json_text(read_input_file(path, "trajectory or walk document", kMaxTrajectoryBytes),
                         path);
}

TrajectoryDocument read_trajectory_file(const std::string& path) {
  return parse_trajectory(read_json_file(path), path);
}

TrajectoryDocument parse_trajectory_text(const std::string& text, const std::string& source) {
  return parse_trajectory(parse_json_text(text, source), source);
}

Json to_json(const TrajectoryDocument& doc) {
  const Trajectory& traj = doc.trajectory;
  if (static_cast<int>(doc.model.joints.size()) != traj.num_joints()) {
    throw std::invalid_argument(
        "trajectory document: model.joints has " + std::to_string(doc.model.joints.size()) +
        " names, the trajectory " + std::to_string(traj.num_joints()) + " joints");
  }
  const Json empty = Json::object();
  const Json& extra = doc.extra.is_object() ? doc.extra : empty;
  auto sub = [&](const char* key) -> const Json& {
    const auto it = extra.find(key);
    return it != extra.end() && it->is_object() ? *it : empty;
  };

  Json model = Json::object();
  model["urdf"] = doc.model.urdf;
  model["root"] = doc.model.root;
  model["tip"] = doc.model.tip;
  model["plane"] = doc.model.plane;
  Json locks = Json::object();
  for (const auto& [name, value] : doc.model.locks) locks[name] = value;
  model["locks"] = std::move(locks);
  if (!doc.model.frames.empty()) {
    Json frames = Json::object();
    for (const FrameSpec& f : doc.model.frames)
      frames[f.name] = {{"parent", f.parent}, {"xyz", f.xyz}, {"rpy", f.rpy}};
    model["frames"] = std::move(frames);
  }
  model["joints"] = doc.model.joints;
  if (!doc.model.accept_inertia.empty()) model["accept_inertia"] = doc.model.accept_inertia;
  append_missing(model, sub("model"));
  // Never from the document as read: an acceptance must be the model reference's own.
  if (doc.model.accept_inertia.empty()) model.erase("accept_inertia");

  Json spline = Json::object();
  spline["degree"] = traj.basis().degree();
  spline["knots"] = traj.basis().knots();
  spline["control_points"] = traj.control_points();
  append_missing(spline, sub("spline"));

  Json out = Json::object();
  out["format"] = kTrajectoryFormat;
  out["model"] = std::move(model);
  out["duration"] = traj.duration();
  out["spline"] = std::move(spline);
  append_missing(out, extra);
  return out;
}

std::string trajectory_file_text(const TrajectoryDocument& doc) {
  return to_json(doc).dump(2) + "\n";
}

void write_trajectory_file(const std::string& path, const TrajectoryDocument& doc) {
  write_file_atomically(path, trajectory_file_text(doc));
}

}  // namespace safemotion
