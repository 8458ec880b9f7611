#include "runtime/bound/trajectory_report.hpp"

#include <cmath>

#include "frontend/errors.hpp"

namespace safemotion {
namespace {

using Json = nlohmann::ordered_json;

/// [a, b] of two finite numbers; ORDERED: a < b (a [min, max] range, not a point).
std::pair<double, double> read_range(const Json& v, const std::string& source,
                                     const std::string& key, bool ordered = true) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
      !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>()) ||
      (ordered && !(v[0].get<double>() < v[1].get<double>())))
    throw UserError(
        describe(source, key, ordered ? "[min, max] with min < max" : "[x, y]", v.dump()));
  return {v[0].get<double>(), v[1].get<double>()};
}

/// The report's layout of the signals, with VALUE(signal) giving each entry.
template <class Value>
Json signal_report(const ModelWithKernels& mk, const Value& value) {
  const int n = mk.model.nq();
  const OutputLayout& l = mk.kernels->layout;
  auto range = [&](int first, int count) {
    Json a = Json::array();
    for (int i = 0; i < count; ++i) a.push_back(value(first + i));
    return a;
  };
  Json joints = Json::array();
  for (const ChainJoint& j : mk.model.joints) joints.push_back(j.name);
  Json zmp = {{"x", value(signal_output(n, l.zmp))}};
  if (l.zmp_count > 1) zmp["y"] = value(signal_output(n, l.zmp + 1));
  return {{"joints", joints},
          {"q", range(0, n)},
          {"qd", range(n, n)},
          {"qdd", range(2 * n, n)},
          {"torque", range(signal_output(n, l.torque), n)},
          {"base_wrench", range(signal_output(n, l.base_wrench), 6)},
          {"zmp", zmp},
          {"tip", {{"position", range(signal_output(n, l.tip_position), 3)}}}};
}

Json interval_json(Interval x) { return Json::array({x.lo, x.hi}); }

}  // namespace

void point_signals(const KernelSet& k, const Trajectory& t, double s, TrajectorySample& x,
                   std::vector<double>& v) {
  t.sample(s, x);
  v.resize(static_cast<size_t>(k.inputs() + k.outputs()));
  const size_t n = x.q.size();
  for (size_t i = 0; i < n; ++i) {
    v[i] = x.q[i];
    v[n + i] = x.qd[i];
    v[2 * n + i] = x.qdd[i];
  }
  k.values(v.data(), v.data() + k.inputs());
}

Polygon read_polygon(const Json& v, const std::string& source, const std::string& key) {
  Polygon out;
  if (v.is_array())
    for (const Json& c : v) out.push_back(read_range(c, source, key + "[]", false));
  if (!is_convex_polygon(out))
    throw UserError(
        describe(source, key, "a convex polygon [[x, y], ...] of at least 3 corners", v.dump()));
  return out;
}

ConstraintOptions constraint_options(const Json& doc, const std::string& source) {
  ConstraintOptions o;
  if (!doc.contains("problem")) return o;
  const Json& p = doc["problem"];
  if (!p.is_object()) throw UserError(describe(source, "problem", "an object", p.dump()));
  if (p.contains("zmp")) {
    const Json& z = p["zmp"];
    if (z.contains("x")) o.zmp_x = read_range(z["x"], source, "problem.zmp.x");
    if (z.contains("y")) o.zmp_y = read_range(z["y"], source, "problem.zmp.y");
    if (z.contains("form")) {
      const std::string form = z["form"].is_string() ? z["form"].get<std::string>() : "";
      if (form != "ratio" && form != "ratio_free")
        throw UserError(
            describe(source, "problem.zmp.form", "\"ratio\" or \"ratio_free\"", z["form"].dump()));
      o.zmp_ratio_free = form == "ratio_free";
    }
  }
  if (p.contains("contact")) {
    const Json& c = p["contact"];
    const auto positive = [](const Json& v) { return v.is_number() && v.get<double>() > 0.0; };
    if (!c.is_object() || !c.contains("normal_min") || !positive(c["normal_min"]))
      throw UserError(
          describe(source, "problem.contact.normal_min", "a force > 0 in newtons",
                   c.is_object() && c.contains("normal_min") ? c["normal_min"].dump() : "nothing"));
    o.min_normal_force = c["normal_min"].get<double>();
    if (c.contains("friction")) {
      if (!positive(c["friction"]))
        throw UserError(describe(source, "problem.contact.friction", "a coefficient > 0",
                                 c["friction"].dump()));
      o.friction = c["friction"].get<double>();
    }
    if (c.contains("sole")) o.sole = read_polygon(c["sole"], source, "problem.contact.sole");
  }
  if (p.contains("swing")) {
    const Json& w = p["swing"];
    if (!w.is_object() || !w.contains("sole") || !w.contains("clearance") ||
        !w["clearance"].is_number())
      throw UserError(
          describe(source, "problem.swing", "{\"sole\": [...], \"clearance\": METRES}", w.dump()));
    o.swing_sole = read_polygon(w["sole"], source, "problem.swing.sole");
    o.swing_clearance = w["clearance"].get<double>();
    if (w.contains("lift")) {
      const bool ok = w["lift"].is_number() && w.contains("lift_at") && w["lift_at"].is_number() &&
                      w["lift_at"].get<double>() >= 0.0 && w["lift_at"].get<double>() <= 1.0;
      if (!ok)
        throw UserError(describe(source, "problem.swing",
                                 "lift (metres) with lift_at (normalised time in [0, 1])",
                                 w.dump()));
      o.swing_lift = w["lift"].get<double>();
      o.swing_lift_at = w["lift_at"].get<double>();
    }
    if (w.contains("flat")) {
      const Json& f = w["flat"];
      const auto flag = [&](const char* key) {
        if (!f.is_object() || !f.contains(key) || !f[key].is_boolean())
          throw UserError(describe(source, std::string("problem.swing.flat.") + key,
                                   "true or false", f.dump()));
        return f[key].get<bool>();
      };
      o.swing_flat_start = flag("start");
      o.swing_flat_end = flag("end");
    }
    // Derived from the file's own conditions like the planner derives it, never read from it.
    // A turning walk's step states that both its ends are exchanges of feet, flat at both.
    const bool cyclic = p.contains("cyclic") && p["cyclic"].is_string() &&
                        (p["cyclic"] == "mirror" || p["cyclic"] == "periodic");
    const bool exchange = p.contains("exchange_ends") && p["exchange_ends"] == true &&
                          o.swing_flat_start && o.swing_flat_end;
    if ((cyclic && o.swing_flat_start) || exchange) o.swing_ground_band = kFlatBand;
  }
  if (p.contains("clearance")) {
    if (!p["clearance"].is_number())
      throw UserError(
          describe(source, "problem.clearance", "a height in metres", p["clearance"].dump()));
    o.clearance = p["clearance"].get<double>();
  }
  return o;
}

Json evaluate_report(const ModelWithKernels& mk, const Trajectory& t,
                     const std::vector<Constraint>& constraints, double s) {
  TrajectorySample x;
  std::vector<double> v;
  point_signals(*mk.kernels, t, s, x, v);
  Json r = {{"s", s}, {"t", s * t.duration()}};
  r.update(signal_report(mk, [&](int k) { return v[k]; }));
  Json values = Json::object(), limits = Json::object();
  for (const Constraint& c : constraints) {
    values[c.name] = evaluate_affine(c.g, v);
    limits[c.name] = c.limit;
  }
  r["constraints"] = values;
  r["limits"] = limits;
  return r;
}

Json bound_report(const ModelWithKernels& mk, const Trajectory& t,
                  const std::vector<Constraint>& constraints, double s0, double s1,
                  const BoundSettings& settings, double tol) {
  const InputEnclosures inputs(t);
  IntervalBounder bounder(*mk.kernels, inputs);
  const int signals = mk.kernels->inputs() + mk.kernels->outputs();
  std::vector<Affine> gs;
  for (int k = 0; k < signals; ++k) gs.push_back({{{k, 1.0}}, 0.0});
  for (const Constraint& c : constraints) gs.push_back(c.g);
  const std::vector<Bound> b = bounder.uniform(gs, s0, s1, settings);

  Json r = {
      {"from", s0}, {"to", s1}, {"form", form_name(settings.form)}, {"splits", settings.splits}};
  if (settings.form == Form::Taylor) r["order"] = settings.order;
  r.update(signal_report(mk, [&](int k) { return interval_json(b[k].enclosure); }));
  Json enclosures = Json::object(), limits = Json::object();
  for (size_t c = 0; c < constraints.size(); ++c) {
    limits[constraints[c].name] = constraints[c].limit;
    if (tol > 0.0) {
      const auto a = bounder.adaptive(constraints[c].g, s0, s1, settings, tol,
                                      -std::numeric_limits<double>::infinity());
      enclosures[constraints[c].name] = {{"max", interval_json({a.lower, a.upper})},
                                         {"evaluations", a.evaluations}};
    } else {
      enclosures[constraints[c].name] = interval_json(b[signals + c].enclosure);
    }
  }
  r["constraints"] = enclosures;
  r["limits"] = limits;
  r["evaluations"] = bounder.evaluations();
  return r;
}

}  // namespace safemotion
