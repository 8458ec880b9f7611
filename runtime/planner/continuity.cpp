#include "runtime/planner/continuity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "frontend/errors.hpp"
#include "frontend/mirror_signs.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

std::string number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

bool flag(const Json& problem, const char* key, const std::string& source) {
  const auto it = problem.find(key);
  if (it == problem.end()) return false;
  if (!it->is_boolean())
    throw UserError(describe(source, std::string("problem.") + key, "true or false", it->dump()));
  return it->get<bool>();
}

CyclicMode cyclic_mode(const Json& problem, const std::string& source) {
  const auto it = problem.find("cyclic");
  if (it == problem.end()) return CyclicMode::None;
  for (const CyclicMode m : {CyclicMode::Mirror, CyclicMode::Periodic, CyclicMode::None})
    if (it->is_string() && it->get<std::string>() == cyclic_name(m)) return m;
  throw UserError(
      describe(source, "problem.cyclic", "one of mirror, periodic or none", it->dump()));
}

/// The mirror partners the file's "problem" block states (its explicit pairs, the others by
/// name).
std::vector<int> file_mirror_permutation(const std::vector<std::string>& joints,
                                         const Json& problem, const std::string& source) {
  std::map<std::string, std::string> pairs;
  if (problem.contains("mirror")) {
    const Json& m = problem["mirror"];
    if (!m.is_object())
      throw UserError(describe(source, "problem.mirror", "an object {JOINT: JOINT}", m.dump()));
    for (const auto& [a, b] : m.items()) {
      if (!b.is_string())
        throw UserError(describe(source, "problem.mirror." + a, "a joint name", b.dump()));
      pairs[a] = b.get<std::string>();
    }
  }
  try {
    return mirror_permutation(joints, pairs);
  } catch (const std::invalid_argument& e) {
    throw UserError(describe(source, "problem.mirror", "pairs of the file's joints", e.what()));
  }
}

std::vector<int> trusted_mirror_permutation(const std::vector<std::string>& joints,
                                            const Problem& trusted) {
  try {
    return mirror_permutation(joints, trusted.mirror);
  } catch (const std::invalid_argument& e) {
    throw UserError(
        describe(trusted.source, "mirror", "pairs of the trajectory's joints", e.what()));
  }
}

}  // namespace

double end_derivative(const Trajectory& trajectory, int joint, int order, bool at_end) {
  const int p = trajectory.basis().degree(), n = trajectory.basis().num_control_points();
  const int spans = n - p;
  // Knot j of the clamped uniform vector is knot(j) / N, exactly.
  const auto knot = [&](int j) { return std::clamp(j - p, 0, spans); };
  std::vector<double> q = trajectory.control_points(joint);
  for (int k = 1; k <= order; ++k) {
    if (k > p) return 0.0;
    for (int i = 0; i + k < n; ++i) {
      const int width = knot(i + p + 1) - knot(i + k);
      q[static_cast<size_t>(i)] = (p - k + 1) * static_cast<double>(spans) *
                                  (q[static_cast<size_t>(i + 1)] - q[static_cast<size_t>(i)]) /
                                  width;
    }
  }
  return q[static_cast<size_t>(at_end ? n - 1 - order : 0)];
}

bool check_continuity(const TrajectoryDocument& doc, const Model& model, const std::string& source,
                      const Problem* trusted, Json& report, std::vector<std::string>& problems) {
  const Json empty = Json::object();
  const Json& problem = doc.extra.contains("problem") && doc.extra["problem"].is_object()
                            ? doc.extra["problem"]
                            : empty;
  const CyclicMode mode = cyclic_mode(problem, source);
  const bool rest = flag(problem, "rest", source);
  const bool rest_acceleration = flag(problem, "rest_acceleration", source);

  const Trajectory& t = doc.trajectory;
  // A problem file the user trusts states the pairing too: its map, not the file's.
  const std::vector<int> mirror = trusted
                                      ? trusted_mirror_permutation(doc.model.joints, *trusted)
                                      : file_mirror_permutation(doc.model.joints, problem, source);
  // The signs of the mirrored posture, from the chain (never from the file).
  std::vector<int> sign(mirror.size(), 1);
  std::string unmirrored;
  bool swapped = false;
  for (size_t i = 0; i < mirror.size(); ++i) swapped = swapped || mirror[i] != int(i);
  if (swapped && static_cast<int>(mirror.size()) == model.nq()) {
    try {
      sign = mirror_signs(model, mirror);
    } catch (const std::invalid_argument& e) {
      unmirrored = e.what();
    }
  }
  const double T = t.duration();
  const int n = t.basis().num_control_points();
  double position = 0.0, velocity = 0.0, still = 0.0, acceleration = 0.0;
  for (int i = 0; i < t.num_joints(); ++i) {
    const int m = mirror[static_cast<size_t>(i)];
    const double s = sign[static_cast<size_t>(i)];
    position = std::fmax(position, std::fabs(t.control_points(i)[static_cast<size_t>(n - 1)] -
                                             s * t.control_points(m)[0]));
    const double v0 = end_derivative(t, i, 1, false) / T, v1 = end_derivative(t, i, 1, true) / T;
    velocity = std::fmax(velocity, std::fabs(v1 - s * end_derivative(t, m, 1, false) / T));
    still = std::fmax(still, std::fmax(std::fabs(v0), std::fabs(v1)));
    const double a0 = end_derivative(t, i, 2, false), a1 = end_derivative(t, i, 2, true);
    acceleration = std::fmax(acceleration, std::fmax(std::fabs(a0), std::fabs(a1)) / (T * T));
  }
  // A pairing the chain does not mirror under: no cyclic condition can hold.
  if (!unmirrored.empty()) position = velocity = std::numeric_limits<double>::quiet_NaN();

  // Who states which conditions: the file's problem block, and the user's problem file.
  struct Stated {
    std::string by;
    CyclicMode mode;
    bool rest, rest_acceleration;
  };
  std::vector<Stated> stated = {{"the problem block", mode, rest, rest_acceleration}};
  if (trusted)
    stated.push_back(
        {trusted->source, trusted->cyclic, trusted->rest_order >= 1, trusted->rest_order >= 2});
  struct Residual {
    const char* name;
    double value;
    const char* what;
    bool (*required)(const Stated&);
  };
  const Residual residuals[] = {
      {"position", position, "max |q(T) - M q(0)| (rad)",
       [](const Stated& s) { return s.mode != CyclicMode::None; }},
      {"velocity", velocity, "max |q'(T) - M q'(0)| (rad/s)",
       [](const Stated& s) { return s.mode == CyclicMode::Periodic; }},
      {"rest_velocity", still, "max |q'(0)|, |q'(T)| (rad/s)",
       [](const Stated& s) { return s.rest; }},
      {"rest_acceleration", acceleration, "max |q''(0)|, |q''(T)| (rad/s^2)",
       [](const Stated& s) { return s.rest_acceleration; }}};
  const auto condition = [](const Stated& s, const std::string& residual) {
    if (residual == "rest_velocity") return std::string("rest");
    if (residual == "rest_acceleration") return residual;
    return std::string("cyclic ") + cyclic_name(s.mode);
  };
  report = Json::object();
  report["stated"] = {
      {"cyclic", cyclic_name(mode)}, {"rest", rest}, {"rest_acceleration", rest_acceleration}};
  if (trusted)
    report["problem_file"] = {{"cyclic", cyclic_name(trusted->cyclic)},
                              {"rest", trusted->rest_order >= 1},
                              {"rest_acceleration", trusted->rest_order >= 2}};
  report["tolerance"] = kContinuityTolerance;
  Json signs = Json::object();
  for (size_t i = 0; i < sign.size(); ++i)
    if (sign[i] < 0) signs[doc.model.joints[i]] = -1;
  report["mirror_signs_negative"] = signs;
  if (!unmirrored.empty()) report["unmirrored"] = unmirrored;
  bool ok = true;
  Json values = Json::object(), required = Json::array();
  for (const Residual& r : residuals) {
    values[r.name] = r.value;
    bool listed = false;
    for (const Stated& s : stated) {
      if (!r.required(s)) continue;
      if (!listed) required.push_back(r.name);
      listed = true;
      if (r.value <= kContinuityTolerance) continue;  // NaN fails
      ok = false;
      problems.push_back("continuity: " + s.by + " states " + condition(s, r.name) + " but " +
                         (std::isnan(r.value)
                              ? "the chain is no mirror image of itself: " + unmirrored
                              : std::string(r.what) + " = " + number(r.value) + " > " +
                                    number(kContinuityTolerance)));
    }
  }
  report["residuals"] = values;
  report["required"] = required;
  report["ok"] = ok;
  return ok;
}

}  // namespace safemotion::planner
