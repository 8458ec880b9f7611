#include "runtime/experiments/view_input.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "frontend/errors.hpp"
#include "runtime/experiments/stick_kinematics.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::experiments {
namespace {

using Json = nlohmann::ordered_json;

/// V as the message's "got": its JSON text, cut short.
std::string shown(const Json& v) {
  std::string text = v.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

/// Three finite numbers at KEY of the placement P, or DEFAULT_VALUE when P has no such key and
/// one is given.
Vec3<double> three_numbers(const std::string& file, const Json& p, const std::string& element,
                           const char* key, const Vec3<double>* default_value) {
  const auto v = p.find(key);
  const std::string where = element + "." + key;
  if (v == p.end()) {
    if (default_value) return *default_value;
    throw UserError(describe(file, where, "3 finite numbers", "nothing (the key is missing)"));
  }
  const bool ok =
      v->is_array() && v->size() == 3 && std::all_of(v->begin(), v->end(), [](const Json& x) {
        return x.is_number() && std::isfinite(x.get<double>());
      });
  if (!ok) throw UserError(describe(file, where, "3 finite numbers", shown(*v)));
  return {(*v)[0].get<double>(), (*v)[1].get<double>(), (*v)[2].get<double>()};
}

Transform<double> placement(const std::string& file, const Json& p, size_t k,
                            const std::string& root) {
  const std::string element = "placements[" + std::to_string(k) + "]";
  if (!p.is_object())
    throw UserError(describe(file, element, "an object {\"stance\", \"xyz\", \"rpy\"}", shown(p)));
  const auto stance = p.find("stance");
  if (stance != p.end() && !(stance->is_string() && stance->get<std::string>() == root))
    throw UserError(describe(file, element + ".stance",
                             "\"" + root + "\" (steps[" + std::to_string(k) + "].model.root)",
                             shown(*stance)));
  const Vec3<double> zero;
  const Vec3<double> xyz = three_numbers(file, p, element, "xyz", nullptr);
  const Vec3<double> rpy = three_numbers(file, p, element, "rpy", &zero);
  return {rpy_rotation(rpy[0], rpy[1], rpy[2]), xyz};
}

/// Where step T's tip frame is at its end, in its root frame.
Transform<double> tip_at_end(const ExperimentTrajectory& t) {
  return posture(t.mk.model, t.doc.trajectory.sample(1.0).q).tip;
}

ViewInput read_walk(const std::string& file, const Json& doc, const std::string& base_dir,
                    const KernelNeeds& needs) {
  ViewInput in{file, true, {}};
  const auto steps = doc.find("steps");
  if (steps == doc.end() || !steps->is_array() || steps->empty())
    throw UserError(describe(file, "steps", "a non-empty array of trajectory documents",
                             steps == doc.end() ? "nothing (the key is missing)" : shown(*steps)));
  const auto placements = doc.find("placements");
  if (placements != doc.end() && !(placements->is_array() && placements->size() == steps->size()))
    throw UserError(
        describe(file, "placements",
                 "an array of " + std::to_string(steps->size()) + " placements (one per step)",
                 placements->is_array() ? "an array of " + std::to_string(placements->size())
                                        : shown(*placements)));
  double start = 0.0;
  Transform<double> next;  // where the previous step's tip ends, the world origin at first
  for (size_t k = 0; k < steps->size(); ++k) {
    const std::string source = file + ": steps[" + std::to_string(k) + "]";
    ExperimentTrajectory t =
        load_experiment_trajectory(parse_trajectory((*steps)[k], source), source, base_dir, needs);
    const Transform<double> pose =
        placements == doc.end() ? next : placement(file, (*placements)[k], k, t.doc.model.root);
    next = pose * tip_at_end(t);
    const double duration = t.doc.trajectory.duration();
    in.steps.push_back({std::move(t), pose, start});
    start += duration;
  }
  return in;
}

}  // namespace

double ViewInput::duration() const {
  return steps.empty() ? 0.0 : steps.back().start + steps.back().t.doc.trajectory.duration();
}

ViewInput read_view_input(const std::string& file, const KernelNeeds& needs) {
  const Json doc = read_json_file(file);
  const std::string dir = std::filesystem::path(file).parent_path().string();
  const std::string base_dir = dir.empty() ? "." : dir;
  const std::string expected =
      std::string("\"") + kTrajectoryFormat + "\" or \"" + kWalkFormat + "\"";
  if (!doc.is_object()) throw UserError(describe(file, "(top level)", "a JSON object", shown(doc)));
  const auto format = doc.find("format");
  if (format == doc.end())
    throw UserError(describe(file, "format", expected, "nothing (the key is missing)"));
  if (*format == kWalkFormat) return read_walk(file, doc, base_dir, needs);
  if (*format != kTrajectoryFormat)
    throw UserError(describe(file, "format", expected, shown(*format)));
  ViewInput in{file, false, {}};
  in.steps.push_back(
      {load_experiment_trajectory(parse_trajectory(doc, file), file, base_dir, needs), {}, 0.0});
  return in;
}

}  // namespace safemotion::experiments
