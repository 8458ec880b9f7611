#include "runtime/experiments/view_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "frontend/errors.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/experiments/stick_kinematics.hpp"

namespace safemotion::experiments {
namespace {

using Json = nlohmann::ordered_json;
using V3 = Vec3<double>;

// Without a sole in the file: a rectangle this long (centred on the root) and this wide, as the
// stick figure assumes; along the ZMP x range when the file gives one.
constexpr std::pair<double, double> kDefaultSoleX{-0.05, 0.05};
constexpr double kDefaultSoleHalfWidth = 0.03;
// The trunk box reaches this far beyond the body's joints and centre of mass, so that a body
// whose joints lie on a line still gets a box.
constexpr double kTrunkPadding = 0.015;

/// X rounded to 1 / SCALE (a power of ten), with -0 as 0; null when not finite.
Json rounded(double x, double scale) {
  if (!std::isfinite(x)) return nullptr;
  const double r = std::round(x * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}
Json length(double x) { return rounded(x, 1e5); }
Json seconds(double x) { return rounded(x, 1e6); }

void append(Json& a, const V3& p) {
  for (int i = 0; i < 3; ++i) a.push_back(length(p[i]));
}
Json point(const V3& p) {
  Json a = Json::array();
  append(a, p);
  return a;
}

struct Soles {
  Polygon stance, swing;
  bool assumed = false;
};

Soles soles(const ExperimentTrajectory& t) {
  const auto x = t.zmp_x.value_or(kDefaultSoleX);
  const Polygon rectangle = {{x.first, -kDefaultSoleHalfWidth},
                             {x.second, -kDefaultSoleHalfWidth},
                             {x.second, kDefaultSoleHalfWidth},
                             {x.first, kDefaultSoleHalfWidth}};
  Soles s{t.options.sole, t.options.swing_sole, false};
  if (s.stance.empty()) s.stance = rectangle, s.assumed = true;
  if (s.swing.empty()) s.swing = rectangle, s.assumed = true;
  return s;
}

/// The trunk's box in its body frame: the box, along the body's axes, that holds where the body
/// meets the chain (its frame origin, and its child joint or the tip) and its centre of mass, as
/// the stick figure draws the trunk from the hips to the centre of mass.
struct TrunkBox {
  V3 centre, half;
};
TrunkBox trunk_box(const Model& model, size_t body) {
  const V3 child =
      body < model.joints.size() ? model.joints[body].placement.pos : model.tip_placement.pos;
  V3 lo = model.bodies[body].com, hi = lo;
  for (const V3& p : {V3(), child})
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  TrunkBox b;
  for (int i = 0; i < 3; ++i) {
    b.centre[i] = 0.5 * (lo[i] + hi[i]);
    b.half[i] = 0.5 * (hi[i] - lo[i]) + kTrunkPadding;
  }
  return b;
}

Json frames(const ViewStep& step, int samples, size_t trunk, const V3& trunk_centre,
            const Polygon& swing) {
  const ExperimentTrajectory& t = step.t;
  const Transform<double>& world = step.world_T_root;
  const int z = zmp_signal(t);
  const bool has_y = t.mk.kernels->layout.zmp_count > 1;
  Json ts = Json::array(), chain = Json::array(), box = Json::array(), corners = Json::array(),
       zmp = Json::array();
  for (int i = 0; i < samples; ++i) {
    const double s = split_point(0.0, 1.0, i, samples - 1);
    const Posture p = posture(t.mk.model, t.doc.trajectory.sample(s).q);
    ts.push_back(seconds(step.start + s * t.doc.trajectory.duration()));
    Json c = Json::array();
    for (const Transform<double>& b : p.bodies) append(c, world * b.pos);
    append(c, world * p.tip.pos);
    chain.push_back(std::move(c));
    const Transform<double> trunk_pose = world * p.bodies[trunk];
    Json b = point(trunk_pose * trunk_centre);
    for (double r : trunk_pose.rot.m) b.push_back(length(r));
    box.push_back(std::move(b));
    Json w = Json::array();
    for (const auto& [x, y] : swing) append(w, world * (p.tip * V3(x, y, 0.0)));
    corners.push_back(std::move(w));
    const std::vector<double> v = signals_at(t, s);
    zmp.push_back(point(world * V3(v[z], has_y ? v[z + 1] : 0.0, 0.0)));
  }
  return {{"t", ts}, {"chain", chain}, {"trunk", box}, {"swing", corners}, {"zmp", zmp}};
}

/// The integer KEY of the certificate CERT of FILE, or FALLBACK when absent.
int certificate_int(const std::string& file, const Json& cert, const char* key, int fallback) {
  constexpr long kMax = 1 << 20;
  const auto v = cert.find(key);
  if (v == cert.end()) return fallback;
  if (!v->is_number_integer() || v->get<long>() < 1 || v->get<long>() > kMax)
    throw UserError(describe(file, std::string("certificate.") + key,
                             "an integer from 1 to " + std::to_string(kMax), v->dump()));
  return v->get<int>();
}

/// The guaranteed ZMP box of each of the certificate's intervals, or nothing without one: with
/// its form, and at least MIN_SPLITS sub-intervals (its rows bound the ZMP's distance to the
/// sole's edges without a division, which its own splits bound well; the ratio -n / f_z needs
/// finer ones).
std::optional<Json> zmp_boxes(const ViewStep& step, const Polygon& stance, int min_splits) {
  const ExperimentTrajectory& t = step.t;
  const auto cert = t.doc.extra.find("certificate");
  if (cert == t.doc.extra.end() || !cert->is_object()) return std::nullopt;
  const int intervals = certificate_int(t.file, *cert, "intervals", 0);
  if (intervals < 1) return std::nullopt;
  std::string form;
  if (const auto f = cert->find("form"); f != cert->end()) {
    const bool known = f->is_string() && (*f == "natural" || *f == "centered" || *f == "taylor");
    if (!known)
      throw UserError(
          describe(t.file, "certificate.form", "natural, centered or taylor", f->dump()));
    form = f->get<std::string>();
  }
  const int splits = std::max(certificate_int(t.file, *cert, "splits", 0), min_splits);
  const IntervalSetting b =
      interval_setting(t, intervals, splits, form, certificate_int(t.file, *cert, "order", 0));

  const int z = zmp_signal(t);
  const bool has_y = t.mk.kernels->layout.zmp_count > 1;
  std::vector<Affine> zmp = {Affine{{{z, 1.0}}, 0.0}};
  if (has_y) zmp.push_back(Affine{{{z + 1, 1.0}}, 0.0});
  // A sagittal chain's certificate says nothing about y: its boxes span the sole across.
  double y_lo = std::numeric_limits<double>::infinity(), y_hi = -y_lo;
  for (const auto& corner : stance)
    y_lo = std::min(y_lo, corner.second), y_hi = std::max(y_hi, corner.second);
  const Interval across(y_lo, y_hi);

  const InputEnclosures inputs(t.doc.trajectory);
  IntervalBounder bounder(*t.mk.kernels, inputs);
  const double duration = t.doc.trajectory.duration();
  Json items = Json::array();
  for (int i = 0; i < b.intervals; ++i) {
    const double s0 = split_point(0.0, 1.0, i, b.intervals),
                 s1 = split_point(0.0, 1.0, i + 1, b.intervals);
    const std::vector<Bound> e = bounder.uniform(zmp, s0, s1, b.settings);
    const Interval x = e[0].enclosure, y = has_y ? e[1].enclosure : across;
    Json corners = nullptr;
    if (std::isfinite(x.lo) && std::isfinite(x.hi) && std::isfinite(y.lo) && std::isfinite(y.hi)) {
      corners = Json::array();
      for (const auto& [cx, cy] : {std::pair{x.lo, y.lo}, {x.hi, y.lo}, {x.hi, y.hi}, {x.lo, y.hi}})
        corners.push_back(point(step.world_T_root * V3(cx, cy, 0.0)));
    }
    items.push_back({{"from", seconds(step.start + s0 * duration)},
                     {"to", seconds(step.start + s1 * duration)},
                     {"corners", corners}});
  }
  return Json{{"setting", b.label}, {"items", items}};
}

Json step_json(const ViewStep& step, const std::string& name, const ViewSettings& settings) {
  const ExperimentTrajectory& t = step.t;
  const Model& model = t.mk.model;
  const Soles sole = soles(t);
  const size_t trunk = heaviest_body(model);
  Json j;
  j["name"] = name;
  j["root"] = t.doc.model.root;
  j["tip"] = t.doc.model.tip;
  j["method"] = t.method;
  const auto cert = t.doc.extra.find("certificate");
  j["certified"] = cert != t.doc.extra.end() && cert->is_object() && cert->contains("certified") &&
                           (*cert)["certified"].is_boolean()
                       ? Json((*cert)["certified"])
                       : Json(nullptr);
  j["planar"] = t.mk.kernels->layout.zmp_count < 2;
  j["start"] = seconds(step.start);
  j["duration"] = seconds(t.doc.trajectory.duration());
  Json stance = Json::array();
  for (const auto& [x, y] : sole.stance) stance.push_back(point(step.world_T_root * V3(x, y, 0.0)));
  j["stance_sole"] = stance;
  j["soles_assumed"] = sole.assumed;
  j["trunk_body"] = trunk;
  const TrunkBox box = trunk_box(model, trunk);
  j["trunk_half"] = point(box.half);
  if (auto boxes = zmp_boxes(step, sole.stance, settings.box_splits))
    j["boxes"] = std::move(*boxes);
  j["frames"] = frames(step, settings.samples, trunk, box.centre, sole.swing);
  return j;
}

}  // namespace

nlohmann::ordered_json view_scene(const ViewInput& input, const ViewSettings& settings) {
  if (settings.samples < 2 || settings.box_splits < 1)
    throw InternalError("view_scene: fewer than 2 samples per step or no box splits");
  Json steps = Json::array();
  for (size_t k = 0; k < input.steps.size(); ++k)
    steps.push_back(step_json(input.steps[k],
                              input.walk ? "step " + std::to_string(k + 1) : input.file, settings));
  return {
      {"format", "safemotion-view/1"},         {"source", input.file},        {"walk", input.walk},
      {"duration", seconds(input.duration())}, {"samples", settings.samples}, {"steps", steps}};
}

}  // namespace safemotion::experiments
