#include "frontend/urdf_validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "frontend/errors.hpp"

namespace safemotion {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string link_element(const std::string& name) { return "link '" + name + "'"; }
std::string joint_element(const std::string& name) { return "joint '" + name + "'"; }

bool finite_pose(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
         std::isfinite(p.position.z) && std::isfinite(p.rotation.x) &&
         std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

bool within(double v, double limit) { return std::fabs(v) <= limit; }

/// An <origin> no further than kMaxLength along any axis (finite_pose checked first).
void check_origin_length(const urdf::Pose& p, const std::string& file, const std::string& element) {
  if (within(p.position.x, kMaxLength) && within(p.position.y, kMaxLength) &&
      within(p.position.z, kMaxLength))
    return;
  throw UserError(describe(
      file, element + " <origin>", "xyz within " + fmt(kMaxLength) + " m (docs/LIMITS.md)",
      "xyz=\"" + fmt(p.position.x) + " " + fmt(p.position.y) + " " + fmt(p.position.z) + "\""));
}

void validate_link(const urdf::Link& link, const std::string& file,
                   std::vector<std::string>& warnings) {
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  const std::string element = link_element(link.name) + " <inertial>";
  if (!std::isfinite(in.mass) || in.mass < 0.0)
    throw UserError(describe(file, element, "a finite mass >= 0 kg", "mass " + fmt(in.mass)));
  if (!within(in.mass, kMaxMass))
    throw UserError(describe(file, element,
                             "a mass of at most " + fmt(kMaxMass) + " kg (docs/LIMITS.md)",
                             "mass " + fmt(in.mass)));
  if (!finite_pose(in.origin))
    throw UserError(describe(file, element, "a finite <origin>", "a non-finite value"));
  check_origin_length(in.origin, file, link_element(link.name) + " <inertial>");
  const double entries[] = {in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz};
  for (double e : entries)
    if (!std::isfinite(e))
      throw UserError(describe(file, element, "finite inertia entries", "a non-finite value"));
  for (double e : entries)
    if (!within(e, kMaxInertia))
      throw UserError(
          describe(file, element + " <inertia>",
                   "entries of at most " + fmt(kMaxInertia) + " kg m^2 (docs/LIMITS.md)", fmt(e)));
  // Whether the inertia is a rigid body's is checked when the chain is built (inertia_check.hpp):
  // only then is it known whether the link is on the chain, where an impossible inertia is an
  // error, or lumped into a chain body, where it may be harmless.
  const bool any_inertia =
      std::any_of(std::begin(entries), std::end(entries), [](double e) { return e != 0.0; });
  if (in.mass == 0.0 && any_inertia)
    warnings.push_back(file + ": " + element +
                       ": zero mass but non-zero inertia; treated as massless");
}

void validate_joint(const urdf::Joint& joint, const std::string& file) {
  const std::string element = joint_element(joint.name);
  if (!finite_pose(joint.parent_to_joint_origin_transform))
    throw UserError(
        describe(file, element + " <origin>", "finite xyz and rpy", "a non-finite value"));
  check_origin_length(joint.parent_to_joint_origin_transform, file, element);
  if (joint.mimic && !(within(joint.mimic->multiplier, kMaxMimicFactor) &&
                       within(joint.mimic->offset, kMaxMimicFactor)))
    throw UserError(
        describe(file, element + " <mimic>",
                 "a multiplier and an offset within " + fmt(kMaxMimicFactor) + " (docs/LIMITS.md)",
                 "multiplier=\"" + fmt(joint.mimic->multiplier) + "\" offset=\"" +
                     fmt(joint.mimic->offset) + "\""));
  const bool moving = joint.type == urdf::Joint::REVOLUTE ||
                      joint.type == urdf::Joint::CONTINUOUS || joint.type == urdf::Joint::PRISMATIC;
  if (!moving) return;
  const urdf::Vector3& a = joint.axis;
  const double norm = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  if (!std::isfinite(norm) || norm < 1e-12)
    throw UserError(describe(file, element + " <axis>", "a non-zero finite direction",
                             "xyz=\"" + fmt(a.x) + " " + fmt(a.y) + " " + fmt(a.z) + "\""));
  if (joint.type == urdf::Joint::CONTINUOUS || !joint.limits) return;
  const urdf::JointLimits& lim = *joint.limits;
  if (!std::isfinite(lim.lower) || !std::isfinite(lim.upper) || lim.lower > lim.upper)
    throw UserError(describe(file, element + " <limit>", "lower <= upper",
                             "lower=" + fmt(lim.lower) + " upper=" + fmt(lim.upper)));
  if (!(lim.effort >= 0.0) || !(lim.velocity >= 0.0))
    throw UserError(describe(file, element + " <limit>", "effort >= 0 and velocity >= 0",
                             "effort=" + fmt(lim.effort) + " velocity=" + fmt(lim.velocity)));
}

/// urdfdom accepts some graphs that are not trees (a link with two parent joints, a joint that
/// is its own link's parent, a ring detached from the root): walking them would never end.
void validate_tree(const urdf::ModelInterface& model, const std::string& file) {
  std::map<std::string, std::string> parent_joint_of;
  for (const auto& [name, joint] : model.joints_) {
    if (joint->parent_link_name == joint->child_link_name)
      throw UserError(describe(file, joint_element(name), "different parent and child links",
                               "link '" + joint->child_link_name + "' as both"));
    auto [it, fresh] = parent_joint_of.emplace(joint->child_link_name, name);
    if (!fresh)
      throw UserError(describe(file, link_element(joint->child_link_name),
                               "one parent joint (a tree)",
                               "two: '" + it->second + "' and '" + name + "'",
                               "a kinematic loop cannot be described in URDF"));
  }
  if (!model.root_link_) throw UserError(describe(file, "robot", "a root link", "none"));
  std::set<std::string> reached;
  std::vector<const urdf::Link*> stack{model.root_link_.get()};
  while (!stack.empty()) {
    const urdf::Link* l = stack.back();
    stack.pop_back();
    if (!reached.insert(l->name).second) continue;
    for (const auto& child : l->child_links) stack.push_back(child.get());
  }
  for (const auto& [name, link] : model.links_)
    if (!reached.count(name))
      throw UserError(describe(file, link_element(name),
                               "a link connected to the root link '" + model.root_link_->name + "'",
                               "a link in a detached part of the graph (a ring of joints?)"));
}

}  // namespace

void validate_urdf(const urdf::ModelInterface& model, const std::string& file,
                   std::vector<std::string>& warnings) {
  validate_tree(model, file);
  for (const auto& [name, link] : model.links_) validate_link(*link, file, warnings);
  for (const auto& [name, joint] : model.joints_) validate_joint(*joint, file);
}

}  // namespace safemotion
