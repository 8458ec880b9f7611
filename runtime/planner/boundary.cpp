#include "runtime/planner/boundary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "frontend/errors.hpp"
#include "frontend/name_suggestions.hpp"
#include "runtime/bound/constraints.hpp"

namespace safemotion::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Targets within this of an implied or constant value count as equal (m or rad).
constexpr double kSameTarget = 1e-9;
// A chain is mirror-symmetric when the mirrored pose matches to this (m, or rotation entries).
constexpr double kSymmetryTolerance = 1e-10;

struct Pose {
  std::array<double, 3> p{};
  std::array<double, 9> r{};  // row-major
};

Pose pose_at(const KernelSet& k, const std::vector<double>& q) {
  std::vector<double> in(static_cast<size_t>(k.inputs()), 0.0), out(k.outputs());
  for (size_t i = 0; i < q.size(); ++i) in[i] = q[i];
  k.values(in.data(), out.data());
  Pose t;
  for (int i = 0; i < 3; ++i) t.p[i] = out[k.layout.tip_position + i];
  for (int i = 0; i < 9; ++i) t.r[i] = out[k.layout.tip_rotation + i];
  return t;
}

/// M T^-1 M with M = diag(1, -1, 1): the mirror image of the inverse pose.
Pose mirrored_inverse(const Pose& t) {
  Pose inv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) inv.r[i * 3 + j] = t.r[j * 3 + i];
  for (int i = 0; i < 3; ++i) {
    double v = 0.0;
    for (int j = 0; j < 3; ++j) v -= inv.r[i * 3 + j] * t.p[j];
    inv.p[i] = v;
  }
  const double m[3] = {1.0, -1.0, 1.0};
  Pose out;
  for (int i = 0; i < 3; ++i) {
    out.p[i] = m[i] * inv.p[i];
    for (int j = 0; j < 3; ++j) out.r[i * 3 + j] = m[i] * inv.r[i * 3 + j] * m[j];
  }
  return out;
}

std::array<double, 9> rotation_rpy(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  return {cy * cp,
          cy * sp * sr - sy * cr,
          cy * sp * cr + sy * sr,
          sy * cp,
          sy * sp * sr + cy * cr,
          sy * sp * cr - cy * sr,
          -sp,
          cp * sr,
          cp * cr};
}

double component_of(const Pose& t, PoseComponent c, bool planar) {
  std::vector<double> out(26, 0.0);
  OutputLayout l;
  l.tip_position = 0;
  l.tip_rotation = 3;
  for (int i = 0; i < 3; ++i) out[i] = t.p[i];
  for (int i = 0; i < 9; ++i) out[3 + i] = t.r[i];
  return pose_component(c, planar, l, out.data(), nullptr);
}

std::optional<double> target_of(const PoseTarget& t, PoseComponent c) {
  switch (c) {
    case PoseComponent::X:
      return t.x;
    case PoseComponent::Y:
      return t.y;
    case PoseComponent::Z:
      return t.z;
    case PoseComponent::Roll:
      return t.roll;
    case PoseComponent::Pitch:
      return t.pitch;
    default:
      return t.yaw;
  }
}

constexpr PoseComponent kAll[] = {PoseComponent::X,    PoseComponent::Y,     PoseComponent::Z,
                                  PoseComponent::Roll, PoseComponent::Pitch, PoseComponent::Yaw};

bool in_plane(PoseComponent c) {
  return c == PoseComponent::X || c == PoseComponent::Z || c == PoseComponent::Pitch;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::vector<std::string> joint_names(const Model& model) {
  std::vector<std::string> names;
  for (const ChainJoint& j : model.joints) names.push_back(j.name);
  return names;
}

/// A planar chain whose tip rotation is a rotation about y at every posture (checked on the
/// sample postures).
bool pure_pitch(const Model& model, const KernelSet& k) {
  if (!model.planar) return false;
  for (const std::vector<double>& q : sample_postures(model, 4)) {
    const Pose t = pose_at(k, q);
    const double off = std::fabs(t.r[1]) + std::fabs(t.r[3]) + std::fabs(t.r[5]) +
                       std::fabs(t.r[7]) + std::fabs(t.r[4] - 1.0);
    if (off > kSymmetryTolerance) return false;
  }
  return true;
}

/// TARGET's joint positions as equalities q_joint(S) = value, in name order. Throws UserError for
/// a name that is not a moving joint of the chain (with the nearest ones) or a value outside its
/// range.
void append_joint_equalities(const Problem& problem, const Model& model, const PoseTarget& target,
                             const std::string& end, double s, std::vector<PoseEquality>& out) {
  const std::vector<std::string> names = joint_names(model);
  for (const auto& [name, value] : target.joints) {
    const std::string key = "boundary." + end + ".joints." + name;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string near;
      for (const std::string& n : nearest_names(name, names, 3))
        near += (near.empty() ? "" : ", ") + n;
      throw UserError(describe(problem.source, key, "a moving joint of the chain", "'" + name + "'",
                               "the nearest are " + near));
    }
    const int j = static_cast<int>(it - names.begin());
    const JointLimits& l = model.joints[static_cast<size_t>(j)].limits;
    if (!std::isfinite(value) || (l.has_position && !(l.lower <= value && value <= l.upper)))
      throw UserError(describe(
          problem.source, key,
          "a position within the joint's range [" + number(l.lower) + ", " + number(l.upper) + "]",
          number(value)));
    PoseEquality eq;
    eq.name = end + ".joints." + name;
    eq.s = s;
    eq.target = value;
    eq.joint = j;
    out.push_back(eq);
  }
}

}  // namespace

const char* component_name(PoseComponent c) {
  switch (c) {
    case PoseComponent::X:
      return "x";
    case PoseComponent::Y:
      return "y";
    case PoseComponent::Z:
      return "z";
    case PoseComponent::Roll:
      return "roll";
    case PoseComponent::Pitch:
      return "pitch";
    default:
      return "yaw";
  }
}

bool is_angle(PoseComponent c) {
  return c == PoseComponent::Roll || c == PoseComponent::Pitch || c == PoseComponent::Yaw;
}

double pose_component(PoseComponent c, bool planar, const OutputLayout& l, const double* out,
                      double* grad) {
  if (grad)
    for (int i = 0; i < l.count; ++i) grad[i] = 0.0;
  const double* r = out + l.tip_rotation;
  // d atan2(a, b) = (b da - a db) / (a^2 + b^2)
  auto atan2_with = [&](int ia, double a, int ib, double b) {
    if (grad && ia >= 0) {
      const double d = a * a + b * b;
      grad[l.tip_rotation + ia] += b / d;
      grad[l.tip_rotation + ib] -= a / d;
    }
    return std::atan2(a, b);
  };
  switch (c) {
    case PoseComponent::X:
    case PoseComponent::Y:
    case PoseComponent::Z: {
      const int i = c == PoseComponent::X ? 0 : (c == PoseComponent::Y ? 1 : 2);
      if (grad) grad[l.tip_position + i] = 1.0;
      return out[l.tip_position + i];
    }
    case PoseComponent::Roll:
      return atan2_with(7, r[7], 8, r[8]);
    case PoseComponent::Yaw:
      return atan2_with(3, r[3], 0, r[0]);
    case PoseComponent::Pitch:
    default: {
      if (planar) return atan2_with(2, r[2], 0, r[0]);
      // atan2(-R20, h), h = hypot(R00, R10): d = (h d(-R20) + R20 dh) / (R20^2 + h^2)
      const double h = std::hypot(r[0], r[3]);
      if (grad) {
        const double d = r[6] * r[6] + h * h;
        grad[l.tip_rotation + 6] -= h / d;
        if (h > 0.0) {
          grad[l.tip_rotation + 0] += r[6] / d * (r[0] / h);
          grad[l.tip_rotation + 3] += r[6] / d * (r[3] / h);
        }
      }
      return std::atan2(-r[6], h);
    }
  }
}

double pose_residual(PoseComponent c, double value, double target) {
  const double d = value - target;
  return is_angle(c) ? std::remainder(d, 2.0 * kPi) : d;
}

MirrorPairing problem_mirror_pairing(const Problem& problem, const Model& model) {
  MirrorPairing p;
  try {
    p = pair_mirror_joints(joint_names(model), problem.mirror);
  } catch (const std::invalid_argument& e) {
    throw UserError(describe(problem.source, "mirror", "pairs of joints of the chain", e.what()));
  }
  if (problem.cyclic != CyclicMode::None && !p.unpaired.empty()) {
    std::string list;
    for (const std::string& u : p.unpaired) list += (list.empty() ? "" : ", ") + u;
    throw UserError(describe(problem.source, "trajectory.cyclic",
                             "a partner on the chain for every sided joint of a " +
                                 std::string(cyclic_name(problem.cyclic)) + " step",
                             list + ": it would mirror itself",
                             "pair them in a mirror: {JOINT: JOINT} block, or plan cyclic: none"));
  }
  bool swapped = false;  // a chain with no pair (an arm) returns to its own posture: S = I
  for (size_t i = 0; i < p.partner.size(); ++i) swapped = swapped || p.partner[i] != int(i);
  if (problem.cyclic != CyclicMode::None && swapped) {
    try {
      p.sign = mirror_signs(model, p.partner);
    } catch (const std::invalid_argument& e) {
      throw UserError(
          describe(problem.source, "mirror", "left and right joints that mirror each other",
                   e.what(), "pair them in a mirror: {JOINT: JOINT} block, or plan cyclic: none"));
    }
  }
  return p;
}

bool swing_sole_flat(const Problem& problem, const PoseTarget& target) {
  return !problem.swing_sole.empty() && target.z && *target.z == problem.swing_clearance &&
         target.pitch && *target.pitch == 0.0 && target.roll.value_or(0.0) == 0.0;
}

BoundaryChoice boundary_equalities(const Problem& problem, const Model& model, const KernelSet& k) {
  BoundaryChoice out;
  if (problem.cyclic != CyclicMode::None && swing_sole_flat(problem, problem.start) &&
      swing_sole_flat(problem, problem.end))
    throw UserError(describe(
        problem.source, "boundary.end",
        "no end pose flat on the ground under the " + std::string(cyclic_name(problem.cyclic)) +
            " condition (it follows from the start's)",
        "z = swing.clearance and pitch 0 at both ends",
        "the mirrored end posture lands the new swing sole up to " + number(kFlatBand) +
            " m below the ground where the start is up to that much above it: drop boundary.end"));
  const bool planar = pure_pitch(model, k);
  out.planar = planar;
  const Pose zero = pose_at(k, std::vector<double>(static_cast<size_t>(model.nq()), 0.0));

  // Which components each end keeps, before the mirror condition.
  struct Wanted {
    const char* end;
    const PoseTarget* target;
    double s;
  };
  const Wanted ends[2] = {{"start", &problem.start, 0.0}, {"end", &problem.end, 1.0}};
  std::vector<PoseEquality> candidates[2];
  const double clearance_scale = std::fmax(1.0, std::fabs(problem.swing_clearance) + kFlatBand);
  const bool any_flat =
      swing_sole_flat(problem, problem.start) || swing_sole_flat(problem, problem.end);
  if (any_flat && 2.0 * problem.solver.margin * clearance_scale >= kFlatBand)
    throw UserError(describe(problem.source, "solver.margin",
                             "a margin below " + number(0.5 * kFlatBand) +
                                 " for a swing sole flat on the ground at an end",
                             number(problem.solver.margin),
                             "the clearance and flat-end rows, each tightened by the margin, leave "
                             "no height in the " +
                                 number(kFlatBand) + " m band"));
  for (int e = 0; e < 2; ++e) {
    const bool flat = swing_sole_flat(problem, *ends[e].target);
    for (PoseComponent c : kAll) {
      const std::optional<double> t = target_of(*ends[e].target, c);
      if (!t) continue;
      const std::string name = std::string(ends[e].end) + "." + component_name(c);
      if (flat &&
          (c == PoseComponent::Z || c == PoseComponent::Pitch || c == PoseComponent::Roll)) {
        out.notes.push_back(
            name + " dropped: the swing sole flat on the ground instead (rows swing_flat_" +
            ends[e].end + ", every corner within " + number(kFlatBand) + " m above the clearance)");
        continue;
      }
      if (planar && !in_plane(c)) {
        const double constant = component_of(zero, c, planar);
        if (std::fabs(pose_residual(c, constant, *t)) > kSameTarget)
          throw UserError(describe(problem.source, name,
                                   "the planar chain's constant tip " +
                                       std::string(component_name(c)) + " " + number(constant) +
                                       " (or no target)",
                                   number(*t), "a sagittal chain moves in the x-z plane only"));
        out.notes.push_back(name + " dropped: constant on a planar chain");
        continue;
      }
      candidates[e].push_back({name, ends[e].s, c, *t});
    }
  }
  out.equalities = candidates[0];
  append_joint_equalities(problem, model, problem.start, "start", 0.0, out.equalities);

  // The end pose the cyclic condition implies, when the start pose is fully given.
  std::optional<Pose> implied;
  if (problem.cyclic != CyclicMode::None) {
    bool complete = true;
    for (PoseComponent c : kAll)
      if ((!planar || in_plane(c)) && !target_of(problem.start, c)) complete = false;
    const MirrorPairing mirror = out.mirror = problem_mirror_pairing(problem, model);
    bool identity = true;
    for (size_t i = 0; i < mirror.partner.size(); ++i)
      identity = identity && mirror.partner[i] == int(i);
    const MirrorDeviation d =
        identity ? MirrorDeviation{} : mirror_deviation(model, mirror.partner, mirror.sign);
    const auto [position_tol, angle_tol] = problem.mirror_tolerance;
    const bool symmetric = d.position <= position_tol && d.rotation <= angle_tol;
    const std::string deviation = number(d.position) + " m and " + number(d.rotation) + " rad";
    if (!symmetric && !candidates[1].empty())
      throw UserError(describe(
          problem.source, "mirror_tolerance",
          "legs that mirror each other to within " + number(position_tol) + " m and " +
              number(angle_tol) + " rad, for end targets under the " + cyclic_name(problem.cyclic) +
              " condition",
          "legs that differ by " + deviation,
          "the mirrored end posture cannot reach the end targets: raise mirror_tolerance, drop "
          "the end targets, or plan cyclic: none"));
    if (!symmetric) out.notes.push_back("the chain is not mirror-symmetric (" + deviation + ")");
    if (symmetric && d.position + d.rotation > kSymmetryTolerance)
      out.notes.push_back("the legs mirror each other to within " + deviation +
                          ": the end pose follows from the start pose to that accuracy");
    if (complete && symmetric) {
      const PoseTarget& s = problem.start;
      Pose t0;
      t0.p = {*s.x, s.y.value_or(zero.p[1]), *s.z};
      t0.r = planar ? rotation_rpy(0.0, *s.pitch, 0.0) : rotation_rpy(*s.roll, *s.pitch, *s.yaw);
      implied = identity ? t0 : mirrored_inverse(t0);
    }
  }
  int dropped = 0;
  for (const PoseEquality& eq : candidates[1]) {
    if (implied) {
      const double v = component_of(*implied, eq.component, planar);
      if (std::fabs(pose_residual(eq.component, v, eq.target)) <= kSameTarget) {
        out.notes.push_back(eq.name +
                            " dropped: implied by the start pose under the mirror "
                            "condition");
        ++dropped;
        continue;
      }
      out.notes.push_back(eq.name + " kept: differs from the mirror image of the start pose (" +
                          number(v) + ")");
    }
    out.equalities.push_back(eq);
  }
  if (problem.cyclic != CyclicMode::None && !problem.end.joints.empty())
    throw UserError(
        describe(problem.source, "boundary.end.joints",
                 "no end joint positions under the " + std::string(cyclic_name(problem.cyclic)) +
                     " condition",
                 std::to_string(problem.end.joints.size()) + " given",
                 "the end posture is the start's mirror image: give start.joints only"));
  append_joint_equalities(problem, model, problem.end, "end", 1.0, out.equalities);
  out.end_implied = dropped > 0 && dropped == static_cast<int>(candidates[1].size());
  return out;
}

}  // namespace safemotion::planner
