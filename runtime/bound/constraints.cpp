#include "runtime/bound/constraints.hpp"

#include <algorithm>
#include <cmath>

#include "frontend/errors.hpp"
#include "runtime/numeric/interval.hpp"

namespace safemotion {
namespace {

/// n . p <= d: the half-planes whose intersection is inside a convex polygon. Each edge's
/// normal is computed in double (so the line turns by an ulp or so) and its offset is the lower
/// bound of n . v over both of the edge's corners, so the half-plane never reaches outside them.
struct HalfPlane {
  double nx, ny, d;
};

std::vector<HalfPlane> inner_half_planes(const Polygon& sole) {
  if (!is_convex_polygon(sole))
    throw InternalError("build_constraints: the sole is not a convex polygon with an area");
  // The turning direction from the cross products of consecutive edges (the same test as
  // is_convex_polygon, which every reader applies): > 0 counter-clockwise.
  const size_t k = sole.size();
  double turn = 0.0;
  for (size_t i = 0; i < k && turn == 0.0; ++i) {
    const auto& [x0, y0] = sole[i];
    const auto& [x1, y1] = sole[(i + 1) % k];
    const auto& [x2, y2] = sole[(i + 2) % k];
    turn = (x1 - x0) * (y2 - y1) - (y1 - y0) * (x2 - x1);
  }
  const double orientation = turn > 0.0 ? 1.0 : -1.0;
  std::vector<HalfPlane> out;
  for (size_t i = 0; i < k; ++i) {
    const auto& [x0, y0] = sole[i];
    const auto& [x1, y1] = sole[(i + 1) % k];
    HalfPlane h{orientation * (y1 - y0), -orientation * (x1 - x0), 0.0};
    const auto dot_down = [&](double x, double y) {
      const Interval v = Interval(h.nx) * Interval(x) + Interval(h.ny) * Interval(y);
      return v.lo;
    };
    h.d = std::min(dot_down(x0, y0), dot_down(x1, y1));
    out.push_back(h);
  }
  return out;
}

}  // namespace

std::vector<Constraint> build_constraints(const Model& model, const KernelSet& kernels,
                                          const ConstraintOptions& o) {
  const int n = model.nq();
  const OutputLayout& l = kernels.layout;
  std::vector<Constraint> out;
  auto add = [&](const std::string& name, const std::string& kind, Affine g, double limit) {
    out.push_back({name, kind, std::move(g), limit, std::nullopt});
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
  const bool planar = l.zmp_count < 2;
  const std::optional<std::pair<double, double>> zmp_x = planar ? zmp_x_range(o) : o.zmp_x;
  if (zmp_x) zmp("x", *zmp_x, l.zmp, ny, 1.0);
  if (o.zmp_y && !planar) zmp("y", *o.zmp_y, l.zmp + 1, nx, -1.0);
  if (!o.sole.empty() && !planar) {
    // n . zmp <= d with zmp = (-n_y, n_x) / f_z, times f_z > 0: -n.x n_y + n.y n_x - d f_z <= 0.
    const std::vector<HalfPlane> edges = inner_half_planes(o.sole);
    for (size_t e = 0; e < edges.size(); ++e)
      add("zmp_sole[" + std::to_string(e) + "]", "zmp",
          {{{ny, -edges[e].nx}, {nx, edges[e].ny}, {fz, -edges[e].d}}, 0.0}, 0.0);
  }
  if (has_contact_rows(o)) {
    if (!(o.min_normal_force > 0.0))
      throw InternalError("build_constraints: contact rows need a normal force minimum > 0");
    add("normal_force_min", "contact", {{{fz, -1.0}}, 0.0}, -o.min_normal_force);
  }
  if (o.friction) {
    if (!(*o.friction > 0.0)) throw InternalError("build_constraints: friction must be > 0");
    // The inner pyramid of a 3-D chain: mu / sqrt 2 rounded down, so it stays inside the cone.
    const double mu = planar ? *o.friction : std::nextafter(*o.friction / std::sqrt(2.0), 0.0);
    const int fx = signal_output(n, l.base_wrench), fy = signal_output(n, l.base_wrench + 1);
    add("friction_x_max", "contact", {{{fx, 1.0}, {fz, -mu}}, 0.0}, 0.0);
    add("friction_x_min", "contact", {{{fx, -1.0}, {fz, -mu}}, 0.0}, 0.0);
    if (!planar) {
      add("friction_y_max", "contact", {{{fy, 1.0}, {fz, -mu}}, 0.0}, 0.0);
      add("friction_y_min", "contact", {{{fy, -1.0}, {fz, -mu}}, 0.0}, 0.0);
    }
  }
  if (o.clearance)
    add("clearance", "clearance", {{{signal_output(n, l.tip_position + 2), -1.0}}, 0.0},
        -*o.clearance);
  // A corner c of the swing sole is at height p_z + R_20 c_x + R_21 c_y (R row-major, tip frame
  // to root frame).
  const int pz = signal_output(n, l.tip_position + 2);
  const int r20 = signal_output(n, l.tip_rotation + 6), r21 = signal_output(n, l.tip_rotation + 7);
  // Heights enter as -h <= -minimum or h <= maximum (SIGN), for every s or at one instant.
  const auto corners = [&](const std::string& prefix, double sign, double limit,
                           std::optional<double> at) {
    for (size_t c = 0; c < o.swing_sole.size(); ++c) {
      const auto [cx, cy] = o.swing_sole[c];
      add(prefix + "[" + std::to_string(c) + "]", "clearance",
          {{{pz, sign}, {r20, sign * cx}, {r21, sign * cy}}, 0.0}, limit);
      out.back().at = at;
    }
  };
  corners("swing_clearance", -1.0, -(o.swing_clearance - o.swing_ground_band), std::nullopt);
  const double flat = o.swing_clearance + kFlatBand;
  if (o.swing_flat_start) corners("swing_flat_start", 1.0, flat, 0.0);
  if (o.swing_flat_end) corners("swing_flat_end", 1.0, flat, 1.0);
  if (o.swing_lift) corners("swing_lift", -1.0, -*o.swing_lift, o.swing_lift_at);
  return out;
}

bool is_convex_polygon(const Polygon& corners) {
  const std::size_t k = corners.size();
  if (k < 3) return false;
  for (const auto& [x, y] : corners)
    if (!std::isfinite(x) || !std::isfinite(y)) return false;
  // Every turn in one direction, and one turn in all (a pentagram turns one way twice).
  int positive = 0, negative = 0;
  double turning = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const auto& [x0, y0] = corners[i];
    const auto& [x1, y1] = corners[(i + 1) % k];
    const auto& [x2, y2] = corners[(i + 2) % k];
    const double ax = x1 - x0, ay = y1 - y0, bx = x2 - x1, by = y2 - y1;
    const double cross = ax * by - ay * bx;
    positive += cross > 0.0;
    negative += cross < 0.0;
    turning += std::atan2(cross, ax * bx + ay * by);
  }
  return (positive > 0) != (negative > 0) && std::fabs(std::fabs(turning) - 2.0 * M_PI) < 1e-6;
}

bool has_contact_rows(const ConstraintOptions& o) {
  return o.zmp_x || o.zmp_y || !o.sole.empty() || o.friction;
}

std::optional<std::pair<double, double>> zmp_x_range(const ConstraintOptions& o) {
  if (o.sole.empty()) return o.zmp_x;
  std::pair<double, double> e{o.sole[0].first, o.sole[0].first};
  for (const auto& [x, y] : o.sole) e = {std::min(e.first, x), std::max(e.second, x)};
  if (o.zmp_x) e = {std::max(e.first, o.zmp_x->first), std::min(e.second, o.zmp_x->second)};
  return e;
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

std::vector<size_t> whole_motion_rows(const std::vector<Constraint>& constraints) {
  std::vector<size_t> out;
  for (size_t c = 0; c < constraints.size(); ++c)
    if (!constraints[c].at) out.push_back(c);
  return out;
}

std::vector<size_t> instant_rows(const std::vector<Constraint>& constraints) {
  std::vector<size_t> out;
  for (size_t c = 0; c < constraints.size(); ++c)
    if (constraints[c].at) out.push_back(c);
  return out;
}

double evaluate_affine(const Affine& g, const std::vector<double>& signals) {
  double v = g.offset;
  for (const auto& [k, w] : g.terms) v += w * signals[k];
  return v;
}

}  // namespace safemotion
