#include "runtime/constraints.hpp"

#include "frontend/errors.hpp"

namespace safemotion {

std::vector<Constraint> build_constraints(const Model& model, const KernelSet& kernels,
                                          const ConstraintOptions& o) {
  const int n = model.nq();
  const OutputLayout& l = kernels.layout;
  std::vector<Constraint> out;
  auto add = [&](const std::string& name, const std::string& kind, Affine g, double limit) {
    out.push_back({name, kind, std::move(g), limit});
  };
  for (int j = 0; j < n; ++j) {
    const ChainJoint& joint = model.joints[j];
    const std::string tag = "[" + joint.name + "]";
    if (o.positions && joint.limits.has_position) {
      add("q_max" + tag, "position", {{{signal_q(j), 1.0}}, 0.0}, joint.limits.upper);
      add("q_min" + tag, "position", {{{signal_q(j), -1.0}}, 0.0}, -joint.limits.lower);
    }
    if (o.velocities && joint.limits.velocity > 0.0) {
      add("qd_max" + tag, "velocity", {{{signal_qd(n, j), 1.0}}, 0.0}, joint.limits.velocity);
      add("qd_min" + tag, "velocity", {{{signal_qd(n, j), -1.0}}, 0.0}, joint.limits.velocity);
    }
    if (o.torques && joint.limits.effort > 0.0) {
      const int t = signal_output(n, l.torque + j);
      add("torque_max" + tag, "torque", {{{t, 1.0}}, 0.0}, joint.limits.effort);
      add("torque_min" + tag, "torque", {{{t, -1.0}}, 0.0}, joint.limits.effort);
    }
  }
  const int fz = signal_output(n, l.base_wrench + 2);
  const int nx = signal_output(n, l.base_wrench + 3), ny = signal_output(n, l.base_wrench + 4);
  // ZMP x = -n_y / f_z, y = n_x / f_z (root frame, sole plane z = 0).
  auto zmp = [&](const std::string& axis, const std::pair<double, double>& range, int ratio_output,
                 int moment, double moment_sign) {
    if (!o.zmp_ratio_free) {
      const int r = signal_output(n, ratio_output);
      add("zmp_" + axis + "_max", "zmp", {{{r, 1.0}}, 0.0}, range.second);
      add("zmp_" + axis + "_min", "zmp", {{{r, -1.0}}, 0.0}, -range.first);
      return;
    }
    // zmp = -moment_sign * moment / f_z, so with f_z > 0 (the contact row below):
    // zmp <= max  <=>  -moment_sign * moment - max f_z <= 0, and likewise for min.
    add("zmp_" + axis + "_max", "zmp", {{{moment, -moment_sign}, {fz, -range.second}}, 0.0}, 0.0);
    add("zmp_" + axis + "_min", "zmp", {{{moment, moment_sign}, {fz, range.first}}, 0.0}, 0.0);
  };
  if (o.zmp_x) zmp("x", *o.zmp_x, l.zmp, ny, 1.0);
  if (o.zmp_y && l.zmp_count > 1) zmp("y", *o.zmp_y, l.zmp + 1, nx, -1.0);
  if ((o.zmp_x || o.zmp_y) && !(o.min_normal_force > 0.0))
    throw InternalError("build_constraints: a ZMP bound needs a normal force minimum > 0");
  if (o.zmp_x || o.zmp_y)
    add("normal_force_min", "contact", {{{fz, -1.0}}, 0.0}, -o.min_normal_force);
  if (o.clearance)
    add("clearance", "clearance", {{{signal_output(n, l.tip_position + 2), -1.0}}, 0.0},
        -*o.clearance);
  return out;
}

bool depends_on_acceleration(const Affine& g, int joints, const OutputLayout& layout) {
  for (const auto& [k, w] : g.terms) {
    if (w == 0.0 || k < signal_qdd(joints, 0)) continue;
    const int output = k - signal_output(joints, 0);
    const bool tip_pose =
        output >= layout.tip_position && output < layout.tip_rotation + 9 && output >= 0;
    if (!tip_pose) return true;
  }
  return false;
}

double evaluate_affine(const Affine& g, const std::vector<double>& signals) {
  double v = g.offset;
  for (const auto& [k, w] : g.terms) v += w * signals[k];
  return v;
}

}  // namespace safemotion
