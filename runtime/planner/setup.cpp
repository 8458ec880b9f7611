#include "runtime/planner/setup.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "codegen/model_hash.hpp"
#include "codegen/text_escape.hpp"
#include "frontend/errors.hpp"
#include "runtime/bound/trajectory_report.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void apply(ChainJoint& joint, const LimitOverride& o, const std::string& source,
           const std::string& key) {
  JointLimits& l = joint.limits;
  auto finite = [&](const std::optional<double>& v, const char* field) {
    if (v && !std::isfinite(*v))
      throw UserError(describe(source, key + "." + field, "a finite number", number(*v)));
  };
  finite(o.lower, "lower");
  finite(o.upper, "upper");
  finite(o.velocity, "velocity");
  finite(o.effort, "effort");
  if (!l.has_position && (o.lower.has_value() != o.upper.has_value()))
    throw UserError(describe(source, key,
                             "both lower and upper for the continuous joint " + joint.name,
                             o.lower ? "lower only" : "upper only"));
  if (o.lower) l.lower = *o.lower;
  if (o.upper) l.upper = *o.upper;
  if (o.lower || o.upper) l.has_position = true;
  if (l.has_position && !(l.lower <= l.upper))
    throw UserError(describe(source, key, "lower <= upper for joint " + joint.name,
                             "lower " + number(l.lower) + ", upper " + number(l.upper)));
  if (o.velocity) {
    if (!(*o.velocity > 0.0))
      throw UserError(
          describe(source, key + ".velocity", "a velocity limit > 0", number(*o.velocity)));
    l.velocity = *o.velocity;
  }
  if (o.effort) {
    if (!(*o.effort > 0.0))
      throw UserError(describe(source, key + ".effort", "an effort limit > 0", number(*o.effort)));
    l.effort = *o.effort;
  }
}

Json range_json(const std::pair<double, double>& r) { return Json::array({r.first, r.second}); }

Json polygon_json(const Polygon& corners) {
  Json j = Json::array();
  for (const auto& c : corners) j.push_back(range_json(c));
  return j;
}

Json target_json(const PoseTarget& t) {
  Json j = Json::object();
  if (t.x) j["x"] = *t.x;
  if (t.y) j["y"] = *t.y;
  if (t.z) j["z"] = *t.z;
  if (t.roll) j["roll"] = *t.roll;
  if (t.pitch) j["pitch"] = *t.pitch;
  if (t.yaw) j["yaw"] = *t.yaw;
  if (!t.joints.empty()) j["joints"] = t.joints;
  return j;
}

std::optional<double> optional_number(const Json& obj, const char* name, const std::string& source,
                                      const std::string& key) {
  const auto it = obj.find(name);
  if (it == obj.end()) return std::nullopt;
  if (!it->is_number()) throw UserError(describe(source, key + "." + name, "a number", it->dump()));
  return it->get<double>();
}

}  // namespace

Model apply_limit_overrides(Model model, const std::map<std::string, LimitOverride>& limits,
                            const std::string& source) {
  std::string names;
  for (const ChainJoint& j : model.joints) names += (names.empty() ? "" : ", ") + j.name;
  for (const auto& [name, o] : limits) {
    if (name == "*") continue;
    bool found = false;
    for (const ChainJoint& j : model.joints) found = found || j.name == name;
    if (!found)
      throw UserError(describe(source, "limits." + name, "a joint of the chain (" + names + ")",
                               "'" + name + "'", "use all for every joint"));
  }
  if (const auto it = limits.find("*"); it != limits.end())
    for (ChainJoint& j : model.joints) apply(j, it->second, source, "limits.all");
  for (ChainJoint& j : model.joints)
    if (const auto it = limits.find(j.name); it != limits.end())
      apply(j, it->second, source, "limits." + j.name);
  return model;
}

void check_problem_against_model(const Problem& problem, const KernelSet& kernels) {
  if (problem.zmp_y && kernels.layout.zmp_count < 2)
    throw UserError(
        describe(problem.source, "zmp.y", "no y range for a planar chain (its ZMP has x only)",
                 "[" + number(problem.zmp_y->first) + ", " + number(problem.zmp_y->second) + "]",
                 "remove zmp.y, or plan on a 3-D chain (plane: none)"));
}

double normal_force_minimum(const std::optional<ForceBound>& bound, const Model& model) {
  const ForceBound b = bound.value_or(kDefaultNormalMin);
  if (!b.fraction_of_weight) return b.value;
  if (!(model.total_mass() > 0.0))
    throw UserError(describe(model.urdf_path, "(model)",
                             "a chain with mass > 0 for its contact constraints",
                             "total mass " + number(model.total_mass()) + " kg"));
  return b.value * model.total_mass() * model.gravity;
}

ConstraintOptions problem_constraint_options(const Problem& problem, const Model& model) {
  ConstraintOptions o;
  o.zmp_x = problem.zmp_x;
  o.zmp_y = problem.zmp_y;
  o.zmp_ratio_free = problem.zmp_ratio_free;
  o.sole = problem.sole;
  o.friction = problem.friction;
  o.clearance = problem.clearance;
  o.swing_sole = problem.swing_sole;
  o.swing_clearance = problem.swing_clearance;
  if (!problem.swing_sole.empty()) {
    o.swing_lift = problem.swing_lift;
    o.swing_lift_at = problem.swing_lift_at();
    o.swing_flat_start = problem.exchange_ends || swing_sole_flat(problem, problem.start);
    o.swing_flat_end = problem.exchange_ends || swing_sole_flat(problem, problem.end);
    if ((problem.cyclic != CyclicMode::None && o.swing_flat_start) || problem.exchange_ends)
      o.swing_ground_band = kFlatBand;
  }
  if (has_contact_rows(o)) o.min_normal_force = normal_force_minimum(problem.normal_min, model);
  return o;
}

void check_stated_limits(const Model& model, const ConstraintOptions& options) {
  for (const ChainJoint& j : model.joints) {
    const auto require = [&](bool wanted, double limit, const char* field, const char* unit) {
      if (!wanted || limit > 0.0) return;
      throw UserError(describe(
          model.urdf_path, "joint " + j.name + " <limit " + field + ">",
          std::string("a ") + field + " limit > 0 (" + unit + ")",
          std::string(field) + "=\"" + number(limit) + "\" (no limit: the motion could break it)",
          std::string("give it in the problem file: limits: {") + j.name + ": {" + field +
              ": VALUE}}"));
    };
    require(options.velocities, j.limits.velocity, "velocity",
            j.type == JointType::Prismatic ? "m/s" : "rad/s");
    require(options.torques, j.limits.effort, "effort",
            j.type == JointType::Prismatic ? "N" : "N m");
  }
}

void check_constraint_set(const std::vector<Constraint>& constraints, const Model& model,
                          const KernelSet& kernels, const ConstraintOptions& options, int degree,
                          const std::string& source, const std::string& degree_key) {
  check_stated_limits(model, options);
  const Constraint* dynamic = nullptr;
  for (const Constraint& c : constraints)
    if (!dynamic && depends_on_acceleration(c.g, model.nq(), kernels.layout)) dynamic = &c;
  if (!dynamic) return;
  if (!(model.total_mass() > 0.0))
    throw UserError(describe(model.urdf_path, "(model)",
                             "a chain with mass > 0 for its " + dynamic->kind + " constraints",
                             "total mass " + number(model.total_mass()) + " kg"));
  if (degree < 2)
    throw UserError(describe(
        source, degree_key,
        "a spline degree >= 2 for " + dynamic->kind + " constraints (" + dynamic->name +
            " depends on the joint accelerations)",
        std::to_string(degree),
        "a degree-1 spline's velocity jumps at every knot: its acceleration is impulsive there"));
}

std::string constraint_set_hash(const std::vector<Constraint>& constraints, const Json& problem) {
  std::ostringstream text;
  text << std::hexfloat;
  for (const Constraint& c : constraints) {
    text << codegen::hex_escaped(c.name, "\\ ") << ' ' << c.kind << ' ' << c.limit << ' '
         << c.g.offset;
    for (const auto& [k, w] : c.g.terms) text << ' ' << k << ':' << w;
    if (c.at) text << " at " << *c.at;
    text << '\n';
  }
  for (const char* key : {"cyclic", "rest", "rest_acceleration"})
    text << key << ' '
         << (problem.is_object() && problem.contains(key) ? problem[key].dump() : "none") << '\n';
  // Only when given, so that the hashes of files without a mirror map stay what they were.
  if (problem.is_object() && problem.contains("mirror"))
    text << "mirror " << problem["mirror"].dump() << '\n';
  return codegen::hash_text(text.str());
}

double tightened_limit(double limit, double margin) {
  return limit - margin * std::fmax(1.0, std::fabs(limit));
}

std::vector<Constraint> tightened(std::vector<Constraint> constraints, double margin) {
  for (Constraint& c : constraints) c.limit = tightened_limit(c.limit, margin);
  return constraints;
}

std::vector<std::pair<double, double>> control_point_bounds(const Model& model) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> out;
  for (const ChainJoint& j : model.joints) {
    if (!j.limits.has_position) {
      out.emplace_back(-inf, inf);
      continue;
    }
    const double w = j.limits.upper - j.limits.lower;
    out.emplace_back(j.limits.lower - 0.5 * w, j.limits.upper + 0.5 * w);
  }
  return out;
}

NlpSpec make_nlp_spec(const Problem& problem, const Model& model, std::vector<Constraint> planning,
                      const BoundaryChoice& boundary) {
  NlpSpec spec;
  spec.degree = problem.degree;
  spec.control_points = problem.control_points;
  spec.cyclic = problem.cyclic;
  spec.rest_order = problem.rest_order;
  const MirrorPairing mirror = problem_mirror_pairing(problem, model);
  spec.mirror = mirror.partner;
  spec.mirror_sign = mirror.sign;
  spec.duration = problem.duration;
  spec.control_point_bounds = control_point_bounds(model);
  spec.constraints = std::move(planning);
  spec.equalities = boundary.equalities;
  spec.planar_pitch = boundary.planar;
  spec.cost = problem.cost;
  spec.discretisation = problem.discretisation;
  return spec;
}

std::unique_ptr<PlannerNlp> planning_nlp(const Problem& problem, const ModelWithKernels& mk,
                                         MethodKind method,
                                         const std::function<bool(const Constraint&)>& keep) {
  Problem p = problem;
  p.discretisation.method = method;
  const KernelSet& kernels = *mk.kernels;
  check_problem_against_model(p, kernels);
  const Model model = apply_limit_overrides(mk.model, p.limits, p.source);
  const ConstraintOptions options = problem_constraint_options(p, model);
  std::vector<Constraint> rows = build_constraints(model, kernels, options);
  check_constraint_set(rows, model, kernels, options, p.degree, p.source, "trajectory.degree");
  if (keep) rows.erase(std::remove_if(rows.begin(), rows.end(), std::not_fn(keep)), rows.end());
  return std::make_unique<PlannerNlp>(kernels,
                                      make_nlp_spec(p, model, tightened(rows, p.solver.margin),
                                                    boundary_equalities(p, model, kernels)));
}

Json problem_json(const Problem& p, const Model& model) {
  Json j = Json::object();
  if (!p.source.empty()) j["source"] = p.source;
  const ConstraintOptions o = problem_constraint_options(p, model);
  if (has_contact_rows(o)) {
    Json z = Json::object();
    if (p.zmp_x) z["x"] = range_json(*p.zmp_x);
    if (p.zmp_y) z["y"] = range_json(*p.zmp_y);
    z["form"] = p.zmp_ratio_free ? "ratio_free" : "ratio";
    j["zmp"] = z;
    Json c = {{"normal_min", o.min_normal_force}};
    if (p.friction) c["friction"] = *p.friction;
    if (!p.sole.empty()) c["sole"] = polygon_json(p.sole);
    j["contact"] = c;
  }
  if (!p.swing_sole.empty()) {
    Json w = {{"sole", polygon_json(p.swing_sole)}, {"clearance", p.swing_clearance}};
    if (o.swing_lift) {
      w["lift"] = *o.swing_lift;
      w["lift_window"] = range_json(p.swing_lift_window);
      w["lift_at"] = o.swing_lift_at;
    }
    w["flat"] = {{"start", o.swing_flat_start}, {"end", o.swing_flat_end}, {"band", kFlatBand}};
    if (o.swing_ground_band > 0.0) w["ground_band"] = o.swing_ground_band;  // for the reader
    j["swing"] = w;
  }
  if (p.clearance) j["clearance"] = *p.clearance;
  Json limits = Json::object();
  for (const auto& [name, o] : p.limits) {
    Json l = Json::object();
    if (o.lower) l["lower"] = *o.lower;
    if (o.upper) l["upper"] = *o.upper;
    if (o.velocity) l["velocity"] = *o.velocity;
    if (o.effort) l["effort"] = *o.effort;
    limits[name == "*" ? "all" : name] = l;
  }
  j["limits"] = limits;
  j["start"] = target_json(p.start);
  j["end"] = target_json(p.end);
  j["duration"] = range_json(p.duration);
  j["cyclic"] = cyclic_name(p.cyclic);
  j["rest"] = p.rest_order >= 1;
  j["rest_acceleration"] = p.rest_order >= 2;
  j["degree"] = p.degree;
  j["control_points"] = p.control_points;
  if (!p.mirror.empty()) j["mirror"] = p.mirror;
  if (p.exchange_ends) j["exchange_ends"] = true;
  return j;
}

std::map<std::string, LimitOverride> limits_from_json(const Json& problem,
                                                      const std::string& source) {
  std::map<std::string, LimitOverride> out;
  if (!problem.is_object() || !problem.contains("limits")) return out;
  const Json& limits = problem["limits"];
  if (!limits.is_object())
    throw UserError(describe(source, "problem.limits", "an object", limits.dump()));
  for (const auto& [name, v] : limits.items()) {
    const std::string key = "problem.limits." + name;
    if (!v.is_object()) throw UserError(describe(source, key, "an object", v.dump()));
    LimitOverride o;
    o.lower = optional_number(v, "lower", source, key);
    o.upper = optional_number(v, "upper", source, key);
    o.velocity = optional_number(v, "velocity", source, key);
    o.effort = optional_number(v, "effort", source, key);
    out[name == "all" ? "*" : name] = o;
  }
  return out;
}

DocumentConstraints document_constraints(const TrajectoryDocument& doc, const ModelWithKernels& mk,
                                         const std::string& source, bool walk_step) {
  const Json empty = Json::object();
  const Json& problem = doc.extra.contains("problem") ? doc.extra["problem"] : empty;
  const KernelSet& kernels = *mk.kernels;
  ConstraintOptions stated_options = constraint_options(doc.extra, source);
  if (stated_options.zmp_y && kernels.layout.zmp_count < 2)
    throw UserError(describe(source, "problem.zmp.y",
                             "no y range for a planar chain (its ZMP has x only)", "a y range",
                             "a planar chain's balance across y cannot be checked"));
  const bool balance = has_contact_rows(stated_options);
  const double floor = balance ? normal_force_minimum(std::nullopt, mk.model) : 0.0;
  if (balance && stated_options.min_normal_force == 0.0) stated_options.min_normal_force = floor;

  DocumentConstraints out;
  const Model stated = apply_limit_overrides(mk.model, limits_from_json(problem, source), source);
  Model checked = stated;
  const auto tighter = [&](const std::string& joint, const char* field, double urdf, double& value,
                           bool looser) {
    if (!looser) return;
    out.loosened.push_back("problem.limits: the " + std::string(field) + " limit of " + joint +
                           " is " + number(value) + ", looser than the URDF's " + number(urdf));
    value = urdf;
  };
  for (size_t i = 0; i < checked.joints.size(); ++i) {
    const JointLimits& u = mk.model.joints[i].limits;
    JointLimits& l = checked.joints[i].limits;
    const std::string& name = checked.joints[i].name;
    if (u.has_position) {
      tighter(name, "upper", u.upper, l.upper, l.upper > u.upper);
      tighter(name, "lower", u.lower, l.lower, l.lower < u.lower);
    }
    tighter(name, "velocity", u.velocity, l.velocity, u.velocity > 0.0 && l.velocity > u.velocity);
    tighter(name, "effort", u.effort, l.effort, u.effort > 0.0 && l.effort > u.effort);
    // A limit the URDF does not give can only come from a problem file the user trusts.
    const auto untrusted = [&](const char* field, double urdf, double file) {
      if (urdf == 0.0 && file > 0.0)
        out.loosened.push_back("problem.limits: the " + std::string(field) + " limit of " + name +
                               " (" + number(file) +
                               ") comes from the trajectory file: the URDF gives none");
    };
    untrusted("velocity", u.velocity, l.velocity);
    untrusted("effort", u.effort, l.effort);
  }
  out.options = stated_options;
  out.problem = problem;
  // The ground band of a turning walk's step is backed by its walk: both its ends are the
  // neighbouring steps' postures, flat on the ground (a mirrored step's band by its cyclic
  // condition, which verify checks on the document itself).
  const bool cyclic = problem.contains("cyclic") &&
                      (problem["cyclic"] == "mirror" || problem["cyclic"] == "periodic");
  if (stated_options.swing_ground_band > 0.0 && !cyclic && !walk_step) {
    out.loosened.push_back("problem.exchange_ends: lets the swing sole go " + number(kFlatBand) +
                           " m into the ground, which only a step of a walk document may (verify "
                           "the walk)");
    out.options.swing_ground_band = 0.0;
  }
  if (balance && stated_options.min_normal_force < floor) {
    out.loosened.push_back(
        "problem.contact.normal_min: " + number(stated_options.min_normal_force) +
        " N, below the default minimum " + number(floor) + " N (" +
        number(100.0 * kDefaultNormalMin.value) + "% of the weight)");
    out.options.min_normal_force = floor;
  }
  // The chain itself from the file: frames place the root (and so the direction of gravity) and
  // the tip (and so the swing sole), accepted inertias let an impossible body be used. Neither
  // changes a limit, but both change what the limits are checked on.
  if (!doc.model.frames.empty())
    out.loosened.push_back(
        "model.frames: the trajectory file adds frames to the URDF (a root or tip frame placed by "
        "the file decides the direction of gravity and where the soles are)");
  if (!doc.model.accept_inertia.empty()) {
    std::string links;
    for (const std::string& l : doc.model.accept_inertia) links += (links.empty() ? "" : ", ") + l;
    out.loosened.push_back(
        "model.accept_inertia: the trajectory file accepts the impossible inertias of " + links);
  }
  out.stated = build_constraints(stated, kernels, stated_options);
  out.checked = build_constraints(checked, kernels, out.options);
  check_constraint_set(out.checked, checked, kernels, out.options, doc.trajectory.basis().degree(),
                       source, "spline.degree");
  return out;
}

DocumentConstraints problem_document_constraints(const Problem& problem,
                                                 const TrajectoryDocument& doc,
                                                 const ModelWithKernels& mk,
                                                 const std::string& source) {
  const ModelReference& a = problem.model;
  const ModelReference& b = doc.model;
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool same_urdf = fs::equivalent(a.urdf, mk.model.urdf_path, ec);
  auto sorted = [](std::vector<std::pair<std::string, double>> locks) {
    std::sort(locks.begin(), locks.end());
    return locks;
  };
  auto sorted_links = [](std::vector<std::string> links) {
    std::sort(links.begin(), links.end());
    return links;
  };
  // The order a problem file lists its frames in does not change the chain.
  auto sorted_frames = [](std::vector<FrameSpec> frames) {
    std::sort(frames.begin(), frames.end(),
              [](const FrameSpec& x, const FrameSpec& y) { return x.name < y.name; });
    return frames;
  };
  // The trusted file decides which impossible inertias are acceptable, as it decides the locks.
  if (!same_urdf || a.root != b.root || a.tip != b.tip || a.plane != b.plane ||
      sorted(a.locks) != sorted(b.locks) ||
      sorted_links(a.accept_inertia) != sorted_links(b.accept_inertia) ||
      sorted_frames(a.frames) != sorted_frames(b.frames))
    throw UserError(describe(problem.source, "model",
                             "the trajectory's model (" + mk.model.urdf_path + ", root " + b.root +
                                 ", tip " + b.tip + ", plane " + b.plane +
                                 ", its locks, frames and accepted inertias)",
                             a.urdf + ", root " + a.root + ", tip " + a.tip + ", plane " + a.plane,
                             "verify a trajectory against the problem it was planned from"));
  check_problem_against_model(problem, *mk.kernels);
  DocumentConstraints out;
  const Model model = apply_limit_overrides(mk.model, problem.limits, problem.source);
  out.options = problem_constraint_options(problem, model);
  out.problem = problem_json(problem, mk.model);
  out.stated = build_constraints(model, *mk.kernels, out.options);
  out.checked = out.stated;
  check_constraint_set(out.checked, model, *mk.kernels, out.options,
                       doc.trajectory.basis().degree(), source, "spline.degree");
  return out;
}

PoseTarget pose_target_from_json(const Json& problem, const char* key, const std::string& source) {
  PoseTarget t;
  if (!problem.is_object() || !problem.contains(key)) return t;
  const Json& v = problem[key];
  const std::string k = std::string("problem.") + key;
  if (!v.is_object()) throw UserError(describe(source, k, "an object", v.dump()));
  t.x = optional_number(v, "x", source, k);
  t.y = optional_number(v, "y", source, k);
  t.z = optional_number(v, "z", source, k);
  t.roll = optional_number(v, "roll", source, k);
  t.pitch = optional_number(v, "pitch", source, k);
  t.yaw = optional_number(v, "yaw", source, k);
  if (v.contains("joints")) {
    const Json& joints = v["joints"];
    if (!joints.is_object())
      throw UserError(
          describe(source, k + ".joints", "an object {JOINT: POSITION}", joints.dump()));
    for (const auto& [name, value] : joints.items())
      if (const std::optional<double> x =
              optional_number(joints, name.c_str(), source, k + ".joints"))
        t.joints[name] = *x;
  }
  return t;
}

}  // namespace safemotion::planner
