#include "runtime/planner/step_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "runtime/bound/trajectory_report.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

/// Keeps the smaller (or, with LARGEST, the larger) value and its s.
void keep(std::optional<StepFigures::At>& slot, double value, double s, bool largest) {
  if (!slot || (largest ? value > slot->value : value < slot->value))
    slot = StepFigures::At{value, s};
}

std::string format(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

Json at_json(const StepFigures::At& a) { return {{"value", a.value}, {"s", a.s}}; }

/// The lowest corner height among CORNERS (rows g = -height) at signals V.
double lowest(const std::vector<const Constraint*>& corners, const std::vector<double>& v) {
  double h = INFINITY;
  for (const Constraint* c : corners) h = std::min(h, -evaluate_affine(c->g, v));
  return h;
}

}  // namespace

StepFigureSampler::StepFigureSampler(const Model& model, const KernelSet& kernels,
                                     const std::vector<Constraint>& constraints)
    : kernels_(kernels) {
  f_.weight = model.total_mass() * model.gravity;
  const OutputLayout& l = kernels.layout;
  fx_ = signal_output(kernels.joints, l.base_wrench);
  fy_ = fx_ + 1;
  fz_ = fx_ + 2;
  f_.planar = l.zmp_count < 2;
  for (const Constraint& c : constraints) {
    contact_ = contact_ || c.name == "normal_force_min";
    friction_ = friction_ || starts_with(c.name, "friction_");
    if (starts_with(c.name, "swing_clearance[")) corners_.push_back(&c);
    if (starts_with(c.name, "swing_lift[")) lifts_.push_back(&c);
  }
}

void StepFigureSampler::add(double s, const std::vector<double>& v) {
  if (contact_) keep(f_.min_normal_force, v[fz_], s, false);
  if (friction_) {
    const double t = f_.planar ? std::fabs(v[fx_]) : std::max(std::fabs(v[fx_]), std::fabs(v[fy_]));
    keep(f_.max_friction_ratio, t / v[fz_], s, true);
  }
  if (corners_.empty()) return;
  const double h = lowest(corners_, v);
  keep(f_.lowest_corner, h, s, false);
  keep(f_.highest_lift, h, s, true);
}

StepFigures StepFigureSampler::finish(const Trajectory& trajectory) const {
  StepFigures f = f_;
  if (!lifts_.empty()) {
    const double s = *lifts_.front()->at;
    TrajectorySample x;
    std::vector<double> v;
    point_signals(kernels_, trajectory, s, x, v);
    f.lift_at_instant = StepFigures::At{lowest(lifts_, v), s};
  }
  return f;
}

Json step_figures_json(const StepFigures& f) {
  Json j = Json::object();
  if (f.min_normal_force) {
    j["min_normal_force"] = at_json(*f.min_normal_force);
    j["weight"] = f.weight;
  }
  if (f.max_friction_ratio) j["max_friction_ratio"] = at_json(*f.max_friction_ratio);
  if (f.lowest_corner) j["lowest_swing_corner"] = at_json(*f.lowest_corner);
  if (f.highest_lift) j["highest_lift"] = at_json(*f.highest_lift);
  if (f.lift_at_instant) j["lift_at_instant"] = at_json(*f.lift_at_instant);
  return j;
}

std::string step_figures_lines(const StepFigures& f, double duration) {
  const auto when = [&](const StepFigures::At& a) {
    return " at s = " + format("%.3f", a.s) + " (t = " + format("%.4g", a.s * duration) + " s)";
  };
  std::string out;
  if (f.min_normal_force) {
    out += "  contact     normal force >= " + format("%.4g", f.min_normal_force->value) + " N (" +
           format("%.1f", 100.0 * f.min_normal_force->value / f.weight) + " % of the weight)" +
           when(*f.min_normal_force) + "\n";
    if (f.max_friction_ratio)
      out += std::string("              friction ratio ") +
             (f.planar ? "|f_x| / f_z" : "max(|f_x|, |f_y|) / f_z") +
             " <= " + format("%.4f", f.max_friction_ratio->value) + when(*f.max_friction_ratio) +
             "\n";
  }
  if (f.lowest_corner) {
    out += "  swing sole  lowest corner " + format("%.4g", f.lowest_corner->value) + " m" +
           when(*f.lowest_corner) + "; lifted up to " + format("%.4f", f.highest_lift->value) +
           " m" + when(*f.highest_lift) + "\n";
    if (f.lift_at_instant)
      out += "              every corner >= " + format("%.4f", f.lift_at_instant->value) +
             " m at the lift instant s = " + format("%.3f", f.lift_at_instant->s) + "\n";
  }
  return out;
}

}  // namespace safemotion::planner
