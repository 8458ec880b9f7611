#include "codegen/chain_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "codegen/interpreter.hpp"
#include "codegen/text_escape.hpp"
#include "frontend/mirror_pairs.hpp"
#include "frontend/mirror_signs.hpp"

namespace safemotion {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string axis_text(const Vec3<double>& a) {
  const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (std::fabs(std::fabs(a[i]) - 1.0) < 1e-9)
      return std::string(a[i] > 0 ? "+" : "-") + names[i];
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f %.3f %.3f)", a[0], a[1], a[2]);
  return buf;
}

nlohmann::json vec_json(const Vec3<double>& v) { return {v[0], v[1], v[2]}; }

/// NAME for the human summary.
std::string shown(const std::string& name) { return codegen::hex_escaped(name, "\\"); }

std::vector<std::string> joint_names(const Model& m) {
  std::vector<std::string> names;
  for (const ChainJoint& j : m.joints) names.push_back(j.name);
  return names;
}

/// The pairing by name with the mirrored posture's signs from the chain, when it pairs any joints
/// and the chain mirrors under it (else the signs stay +1 and WHY_UNSIGNED says why).
struct SignedPairs : MirrorPairing {
  std::string why_unsigned;
};
SignedPairs signed_pairs(const Model& m) {
  SignedPairs p;
  static_cast<MirrorPairing&>(p) = pair_mirror_joints(joint_names(m));
  bool swapped = false;
  for (size_t i = 0; i < p.partner.size(); ++i) swapped = swapped || p.partner[i] != int(i);
  if (!swapped) return p;
  try {
    p.sign = mirror_signs(m, p.partner);
  } catch (const std::invalid_argument& e) {
    p.why_unsigned = e.what();
  }
  return p;
}

}  // namespace

std::string chain_summary(const Model& m) {
  std::string out;
  out += "robot '" + shown(m.robot_name) + "' from " + shown(m.urdf_path) + "\n";
  out += "chain " + shown(m.options.root) + " -> " + shown(m.options.tip) + ": " +
         std::to_string(m.nq()) + " moving joints" +
         (m.planar ? " (sagittal: every axis along the root y axis)" : "") + "\n";
  out += format("total mass %.4f kg; ", m.total_mass()) +
         format("gravity %.5g m/s^2 along -z of ", m.gravity) + shown(m.options.root) + "\n\n";
  // The joint column as wide as the longest name shown (real robots' names run to 30 and more).
  int width = 18;
  for (const ChainJoint& j : m.joints)
    width = std::max(width, static_cast<int>(shown(j.name).size()));
  std::vector<char> buffer(static_cast<size_t>(width) + 256);
  char* line = buffer.data();
  std::snprintf(line, buffer.size(), "  %-2s %-*s %-10s %-4s %-7s %-20s %-8s %-8s %-9s\n", "#",
                width, "joint", "type", "dir", "axis", "position limits deg", "vel", "effort",
                "moves kg");
  out += line;
  for (int i = 0; i < m.nq(); ++i) {
    const ChainJoint& j = m.joints[i];
    std::string limits = "none";
    if (j.limits.has_position) {
      const double s = j.type == JointType::Revolute ? kDegPerRad : 1.0;
      char buf[64];
      std::snprintf(buf, sizeof buf, "[%.1f, %.1f]%s", j.limits.lower * s, j.limits.upper * s,
                    j.type == JointType::Revolute ? "" : " m");
      limits = buf;
    }
    std::snprintf(line, buffer.size(), "  %-2d %-*s %-10s %-4s %-7s %-20s %-8.3g %-8.3g %-9.4f\n",
                  i + 1, width, shown(j.name).c_str(), j.urdf_type.c_str(),
                  j.reversed ? "rev" : "fwd", axis_text(j.axis_in_root).c_str(), limits.c_str(),
                  j.limits.velocity, j.limits.effort, j.mass_moved);
    out += line;
  }
  out +=
      "\n  axis: in the root frame at the zero configuration; dir rev: crossed child to parent "
      "(URDF sign kept)\n";
  if (!m.locked.empty()) {
    out += "\nlocked joints:\n";
    for (const LockedJoint& l : m.locked)
      out += "  " + shown(l.name) + " = " + format("%.6g", l.value) +
             (l.prismatic ? " m (" : " rad (") + l.reason + (l.on_chain ? ", on the chain" : "") +
             (l.out_of_range ? ", outside its range: --allow-out-of-range-locks" : "") + ")\n";
  }
  if (!m.options.frames.empty()) {
    out += "\nadded frames (massless, on fixed joints; the URDF unchanged):\n";
    for (const FrameSpec& f : m.options.frames) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " at xyz (%.6g %.6g %.6g) m, rpy (%.6g %.6g %.6g) rad\n",
                    f.xyz[0], f.xyz[1], f.xyz[2], f.rpy[0], f.rpy[1], f.rpy[2]);
      out += "  " + shown(f.name) + " on " + shown(f.parent) + buf;
    }
  }
  const SignedPairs pairs = signed_pairs(m);
  const std::vector<std::string> names = joint_names(m);
  bool sided = false;  // any joint paired with another, or named as sided without a partner
  for (size_t i = 0; i < names.size(); ++i)
    sided = sided || pairs.partner[i] != static_cast<int>(i) || pairs.how[i] == "unpaired";
  if (!sided) {
    // An arm, say: a list of joints that mirror themselves would only be noise.
    out +=
        "\nmirror pairs for cyclic steps: none (no left/right joint names; a problem file's "
        "mirror: map can give pairs)\n";
  } else {
    out +=
        "\nmirror pairs for cyclic steps (by name; a problem file's mirror: map overrides; "
        "(-): the value changes sign in the mirror image):\n";
    if (!pairs.why_unsigned.empty())
      out += "  no mirror image under these pairs: " + pairs.why_unsigned + "\n";
  }
  std::string itself;
  for (size_t i = 0; i < names.size(); ++i) {
    const size_t k = static_cast<size_t>(pairs.partner[i]);
    const char* flip = pairs.sign[i] < 0 ? " (-)" : "";
    if (k == i)
      itself += (itself.empty() ? "" : ", ") + shown(names[i]) + flip +
                (pairs.how[i] == "unpaired" ? " (sided, no partner)" : "");
    else if (k > i)
      out += "  " + shown(names[i]) + " <-> " + shown(names[k]) + flip + "\n";
  }
  if (sided && !itself.empty()) out += "  itself: " + itself + "\n";
  out += "\nbodies (links lumped, fixed joints merged: " + std::to_string(m.merged_fixed.size()) +
         "):\n";
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    std::string links;
    for (const std::string& l : m.bodies[b].links) links += (links.empty() ? "" : ", ") + shown(l);
    out +=
        "  " + std::to_string(b) +
        (b == 0 ? " (root, fixed to the ground)" : " (after " + shown(m.joints[b - 1].name) + ")") +
        format(": %.4f kg: ", m.bodies[b].mass) + links + "\n";
  }
  return out;
}

namespace {

/// Each joint's mirror partner by name, and how it was found (central, name, unpaired).
nlohmann::json mirror_json(const Model& m) {
  const SignedPairs pairs = signed_pairs(m);
  const std::vector<std::string> names = joint_names(m);
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < names.size(); ++i)
    out.push_back({{"joint", names[i]},
                   {"partner", names[static_cast<size_t>(pairs.partner[i])]},
                   {"how", pairs.how[i]},
                   {"sign", pairs.sign[i]}});
  return out;
}

}  // namespace

nlohmann::json chain_json(const Model& m) {
  nlohmann::json joints = nlohmann::json::array();
  for (const ChainJoint& j : m.joints) {
    nlohmann::json limits = {{"velocity", j.limits.velocity}, {"effort", j.limits.effort}};
    if (j.limits.has_position) {
      limits["lower"] = j.limits.lower;
      limits["upper"] = j.limits.upper;
    }
    joints.push_back({{"name", j.name},
                      {"type", j.urdf_type},
                      {"reversed", j.reversed},
                      {"axis", vec_json(j.axis)},
                      {"axis_in_root", vec_json(j.axis_in_root)},
                      {"limits", limits},
                      {"mass_moved", j.mass_moved}});
  }
  nlohmann::json locked = nlohmann::json::array();
  for (const LockedJoint& l : m.locked)
    locked.push_back({{"name", l.name},
                      {"value", l.value},
                      {"on_chain", l.on_chain},
                      {"reason", l.reason},
                      {"out_of_range", l.out_of_range}});
  nlohmann::json bodies = nlohmann::json::array();
  for (const Body& b : m.bodies)
    bodies.push_back({{"mass", b.mass},
                      {"com", vec_json(b.com)},
                      {"inertia", b.inertia_com.m},
                      {"links", b.links}});
  nlohmann::json out = {{"urdf", m.urdf_path},
                        {"robot", m.robot_name},
                        {"root", m.options.root},
                        {"tip", m.options.tip},
                        {"planar", m.planar},
                        {"gravity", m.gravity},
                        {"total_mass", m.total_mass()},
                        {"joints", joints},
                        {"locked", locked},
                        {"mirror", mirror_json(m)},
                        {"merged_fixed", m.merged_fixed},
                        {"bodies", bodies}};
  if (!m.options.frames.empty()) {
    nlohmann::json frames = nlohmann::json::array();
    for (const FrameSpec& f : m.options.frames)
      frames.push_back({{"name", f.name}, {"parent", f.parent}, {"xyz", f.xyz}, {"rpy", f.rpy}});
    out["frames"] = frames;
  }
  return out;
}

nlohmann::json evaluation_json(const Model& m, const codegen::Program& program,
                               const std::vector<double>& q, const std::vector<double>& qd,
                               const std::vector<double>& qdd) {
  std::vector<double> inputs = q;
  inputs.insert(inputs.end(), qd.begin(), qd.end());
  inputs.insert(inputs.end(), qdd.begin(), qdd.end());
  const std::vector<double> values = codegen::interpret(program, inputs);
  std::map<std::string, std::vector<double>> groups;
  for (size_t o = 0; o < program.outputs.size(); ++o)
    groups[program.outputs[o].group].push_back(values[o]);

  nlohmann::json names = nlohmann::json::array();
  for (const ChainJoint& j : m.joints) names.push_back(j.name);
  nlohmann::json zmp = {{"x", groups["zmp"].at(0)}};
  if (groups["zmp"].size() > 1) zmp["y"] = groups["zmp"][1];
  return {{"joints", names},
          {"q", q},
          {"qd", qd},
          {"qdd", qdd},
          {"torque", groups["torque"]},
          {"base_wrench", groups["base_wrench"]},
          {"zmp", zmp},
          {"tip", {{"position", groups["tip_position"]}, {"rotation", groups["tip_rotation"]}}},
          {"energy_integrand", groups["energy"].at(0)}};
}

std::string json_text(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace safemotion
