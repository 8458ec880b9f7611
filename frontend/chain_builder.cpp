#include "frontend/chain_builder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <map>
#include <set>

#include "frontend/added_frames.hpp"
#include "frontend/errors.hpp"
#include "frontend/inertia_check.hpp"
#include "frontend/name_suggestions.hpp"
#include "frontend/urdf_validation.hpp"

namespace safemotion {
namespace {

Transform<double> to_transform(const urdf::Pose& p) {
  const double x = p.rotation.x, y = p.rotation.y, z = p.rotation.z, w = p.rotation.w;
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  const double qx = x / n, qy = y / n, qz = z / n, qw = w / n;
  Transform<double> t;
  t.rot(0, 0) = 1 - 2 * (qy * qy + qz * qz);
  t.rot(0, 1) = 2 * (qx * qy - qz * qw);
  t.rot(0, 2) = 2 * (qx * qz + qy * qw);
  t.rot(1, 0) = 2 * (qx * qy + qz * qw);
  t.rot(1, 1) = 1 - 2 * (qx * qx + qz * qz);
  t.rot(1, 2) = 2 * (qy * qz - qx * qw);
  t.rot(2, 0) = 2 * (qx * qz - qy * qw);
  t.rot(2, 1) = 2 * (qy * qz + qx * qw);
  t.rot(2, 2) = 1 - 2 * (qx * qx + qy * qy);
  t.pos = {p.position.x, p.position.y, p.position.z};
  return t;
}

Vec3<double> unit_axis(const urdf::Joint& joint) {
  const double n = std::sqrt(joint.axis.x * joint.axis.x + joint.axis.y * joint.axis.y +
                             joint.axis.z * joint.axis.z);
  return {joint.axis.x / n, joint.axis.y / n, joint.axis.z / n};
}

bool is_moving_type(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS ||
         type == urdf::Joint::PRISMATIC;
}

std::string type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

/// parent_T_child of a URDF joint held at VALUE.
Transform<double> joint_transform(const urdf::Joint& joint, double value) {
  Transform<double> x = to_transform(joint.parent_to_joint_origin_transform);
  if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS)
    return x * Transform<double>(axis_rotation(unit_axis(joint), std::cos(value), std::sin(value)),
                                 Vec3<double>());
  if (joint.type == urdf::Joint::PRISMATIC)
    return x * Transform<double>(Mat3<double>(), value * unit_axis(joint));
  return x;
}

/// A joint moves within the root's x-z plane when it turns about y or slides across y.
bool in_sagittal_plane(bool prismatic, const Vec3<double>& axis_in_root) {
  if (prismatic) return std::fabs(axis_in_root[1]) < 1e-9;
  return std::fabs(axis_in_root[0]) < 1e-9 && std::fabs(axis_in_root[2]) < 1e-9;
}

/// The shortest text that reads back as V, so a value just outside a limit does not print as it.
std::string exact_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Mat3<double> zero_matrix() {
  Mat3<double> z;
  for (double& v : z.m) v = 0.0;
  return z;
}

/// Mass, first moment and inertia about the body origin, summed over lumped links.
struct InertiaSum {
  double mass = 0.0;
  Vec3<double> first_moment;  // sum of m * c
  Mat3<double> about_origin = zero_matrix();

  void add(double m, const Vec3<double>& c, const Mat3<double>& inertia_com) {
    mass += m;
    first_moment = first_moment + m * c;
    const double cc = dot(c, c);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        about_origin(i, j) += inertia_com(i, j) + m * ((i == j ? cc : 0.0) - c[i] * c[j]);
  }

  Body to_body() const {
    Body b;
    b.mass = mass;
    b.inertia_com = zero_matrix();
    if (mass <= 0.0) return b;
    b.com = (1.0 / mass) * first_moment;
    const double cc = dot(b.com, b.com);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        b.inertia_com(i, j) =
            about_origin(i, j) - mass * ((i == j ? cc : 0.0) - b.com[i] * b.com[j]);
    return b;
  }
};

class ChainBuilder {
 public:
  ChainBuilder(const LoadedUrdf& urdf, const ChainOptions& options)
      : urdf_(urdf), model_(*urdf.model), options_(options) {}

  Model build() {
    check_link(options_.root, "--root");
    check_link(options_.tip, "--tip");
    check_accepted_links();
    find_path();
    read_locks();
    if (options_.sagittal) lock_out_of_plane();
    for (const urdf::Joint* j : path_) check_chain_joint(*j);
    walk();
    Model m = finish();
    check_inertias(defective_, urdf_.path, options_, m);
    return m;
  }

 private:
  void check_link(const std::string& name, const std::string& flag) const {
    if (model_.getLink(name)) return;
    std::vector<std::string> names;
    for (const auto& [n, l] : model_.links_) names.push_back(n);
    throw UserError(describe(urdf_.path, flag, "a link of robot '" + model_.getName() + "'",
                             "'" + name + "'",
                             "the nearest links are " + nearest_names_text(name, names)));
  }

  /// Every --accept-inertia / model.accept_inertia entry names a link of the URDF.
  void check_accepted_links() const {
    std::vector<std::string> names;
    for (const auto& [n, l] : model_.links_) names.push_back(n);
    const bool command_line = options_.locks_file.empty();
    for (const std::string& link : options_.accept_inertia)
      if (!model_.getLink(link))
        throw UserError(describe(command_line ? urdf_.path : options_.locks_file,
                                 command_line ? "--accept-inertia " + link : "model.accept_inertia",
                                 "a link of robot '" + model_.getName() + "'", "'" + link + "'",
                                 "the nearest links are " + nearest_names_text(link, names)));
  }

  /// Joints from the root link to the tip link, in order, and whether each is crossed backwards.
  void find_path() {
    auto ancestry = [&](const std::string& link) {
      std::vector<const urdf::Joint*> up;  // joints from LINK up to the URDF root
      for (auto l = model_.getLink(link); l->parent_joint;
           l = model_.getLink(l->parent_joint->parent_link_name))
        up.push_back(l->parent_joint.get());
      return up;
    };
    std::vector<const urdf::Joint*> from_root = ancestry(options_.root),
                                    from_tip = ancestry(options_.tip);
    while (!from_root.empty() && !from_tip.empty() && from_root.back() == from_tip.back()) {
      from_root.pop_back();
      from_tip.pop_back();
    }
    for (const urdf::Joint* j : from_root) {
      path_.push_back(j);
      reversed_[j->name] = true;
    }
    for (auto it = from_tip.rbegin(); it != from_tip.rend(); ++it) {
      path_.push_back(*it);
      reversed_[(*it)->name] = false;
    }
    path_links_.insert(options_.root);
    for (const urdf::Joint* j : path_) {
      path_links_.insert(j->parent_link_name);
      path_links_.insert(j->child_link_name);
    }
  }

  /// The file and element a message about the lock of joint NAME names: the URDF and the flag
  /// on the command line, or the problem or trajectory file and its key.
  std::pair<std::string, std::string> lock_element(const std::string& name) const {
    if (options_.locks_file.empty()) return {urdf_.path, "--lock " + name};
    return {options_.locks_file, "model.locks." + name};
  }

  void read_locks() {
    for (const auto& [name, value] : options_.locks) {
      const auto [file, element] = lock_element(name);
      const auto joint = model_.getJoint(name);
      if (!joint) {
        std::vector<std::string> names;
        for (const auto& [n, j] : model_.joints_)
          if (is_moving_type(j->type)) names.push_back(n);
        throw UserError(
            describe(file, element, "a moving joint of robot '" + model_.getName() + "'",
                     "no joint named '" + name + "'",
                     "the nearest moving joints are " + nearest_names_text(name, names)));
      }
      if (!is_moving_type(joint->type))
        throw UserError(describe(file, element, "a revolute, continuous or prismatic joint",
                                 "a " + type_name(joint->type) + " joint"));
      if (!std::isfinite(value))
        throw UserError(describe(file, element, "a finite value", "a non-finite value"));
      lock_value_[name] = value;
      lock_reason_[name] = "--lock";
    }
  }

  /// --plane sagittal: chain joints whose axis is not along the root frame's y at the zero
  /// configuration are locked at 0 (unless the user locked them already).
  void lock_out_of_plane() {
    Mat3<double> root_R_frame;  // orientation of the current link frame at q = 0
    for (const urdf::Joint* j : path_) {
      const Mat3<double> step = to_transform(j->parent_to_joint_origin_transform).rot;
      const bool rev = reversed_.at(j->name);
      const Mat3<double> root_R_joint = rev ? root_R_frame : root_R_frame * step;
      if (is_moving_type(j->type) && !lock_value_.count(j->name)) {
        if (!in_sagittal_plane(j->type == urdf::Joint::PRISMATIC, root_R_joint * unit_axis(*j))) {
          lock_value_[j->name] = 0.0;
          lock_reason_[j->name] = "--plane sagittal";
        }
      }
      root_R_frame = rev ? root_R_frame * transpose(step) : root_R_joint;
    }
  }

  void check_chain_joint(const urdf::Joint& j) const {
    const std::string element = "joint '" + j.name + "'";
    if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR ||
        j.type == urdf::Joint::UNKNOWN)
      throw UserError(
          describe(urdf_.path, element,
                   "a revolute, continuous, prismatic or fixed joint on the chain from '" +
                       options_.root + "' to '" + options_.tip + "'",
                   "a " + type_name(j.type) + " joint",
                   "choose --root/--tip so that the chain does not cross it"));
    if (j.mimic && is_moving_type(j.type) && !lock_value_.count(j.name))
      throw UserError(describe(
          urdf_.path, element, "an independent joint on the chain",
          "a <mimic> of joint '" + j.mimic->joint_name + "'",
          "mimic joints on the chain are not supported yet; --lock it to plan without it"));
  }

  bool moves_in_chain(const urdf::Joint& j) const {
    return reversed_.count(j.name) && is_moving_type(j.type) && !lock_value_.count(j.name);
  }

  /// Value at which a joint that does not move in this model is held.
  double held_value(const urdf::Joint& j, int depth = 0) {
    if (!is_moving_type(j.type)) return 0.0;
    if (auto it = lock_value_.find(j.name); it != lock_value_.end()) return it->second;
    if (j.mimic && depth < 32) {
      const auto master = model_.getJoint(j.mimic->joint_name);
      if (!master)
        throw UserError(describe(urdf_.path, "joint '" + j.name + "' <mimic>",
                                 "the name of an existing joint", "'" + j.mimic->joint_name + "'"));
      if (moves_in_chain(*master))
        throw UserError(
            describe(urdf_.path, "joint '" + j.name + "' <mimic>",
                     "an off-chain joint that mimics an off-chain or locked joint",
                     "a mimic of chain joint '" + master->name + "'",
                     "bodies moved by a chain joint through a mimic are not supported yet"));
      return j.mimic->multiplier * held_value(*master, depth + 1) + j.mimic->offset;
    }
    return 0.0;
  }

  /// Whether VALUE, at which joint J is held, lies outside J's URDF <limit>. Unless the user
  /// allowed it, that is an error: the bodies would be lumped in a posture the robot cannot take,
  /// so the certified dynamics would not be the robot's. REASON says who chose the value.
  bool out_of_range(const urdf::Joint& j, double value, const std::string& reason) const {
    if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::PRISMATIC) return false;
    if (!j.limits || (j.limits->lower <= value && value <= j.limits->upper)) return false;
    if (options_.allow_out_of_range_locks) return true;
    const std::string range =
        "[" + exact_text(j.limits->lower) + ", " + exact_text(j.limits->upper) + "]";
    const std::string unit = j.type == urdf::Joint::PRISMATIC ? " m" : " rad";
    auto expected = [&](const std::string& file) {
      return "a value within the joint's range " + range + unit +
             (file == urdf_.path ? " (its <limit>)" : " (its <limit> in " + urdf_.path + ")");
    };
    const std::string opt_in =
        "--allow-out-of-range-locks computes the dynamics of that posture anyway";
    if (reason == "--lock") {
      const auto [file, element] = lock_element(j.name);
      throw UserError(describe(file, element, expected(file), exact_text(value),
                               "lock it within " + range + "; " + opt_in));
    }
    const bool command_line = options_.locks_file.empty();
    std::string why, lock_what = j.name;
    if (reason == "--plane sagittal") {
      why = std::string(" (") + (command_line ? "--plane sagittal" : "model.plane sagittal") +
            " holds the chain joints that leave the sagittal plane at 0)";
    } else if (reason == "off-chain mimic") {
      why = " (its <mimic> of '" + j.mimic->joint_name + "': " + exact_text(j.mimic->multiplier) +
            " * that joint + " + exact_text(j.mimic->offset) + ")";
      lock_what = j.mimic->joint_name + " or " + j.name;
    } else {
      why = " (a joint off the chain is held at 0 unless locked; the robot is never at 0 there)";
    }
    const std::string lock_it =
        command_line ? "--lock " + j.name + "=VALUE" : "model.locks." + j.name + ": VALUE";
    throw UserError(describe(
        urdf_.path, "joint '" + j.name + "'", expected(urdf_.path), exact_text(value) + why,
        (lock_what == j.name ? "lock it within " + range
                             : "lock " + lock_what + " so that " + j.name + " is within " + range) +
            " (e.g. " + lock_it + "); " + opt_in));
  }

  /// A held joint places the bodies beyond it: at a value that is not finite (a mimic of a mimic
  /// can overflow), or a prismatic one further than kMaxLength, their inertias and the dynamics
  /// built from them would not be numbers.
  void check_held_value(const urdf::Joint& j, double value) const {
    const bool prismatic = j.type == urdf::Joint::PRISMATIC;
    if (std::isfinite(value) && (!prismatic || std::fabs(value) <= kMaxLength)) return;
    const auto given = lock_reason_.find(j.name);
    const auto [file, element] =
        given != lock_reason_.end() && given->second == "--lock"
            ? lock_element(j.name)
            : std::pair<std::string, std::string>{urdf_.path, "joint '" + j.name + "'"};
    throw UserError(
        describe(file, element,
                 prismatic ? "a held value within " + exact_text(kMaxLength) + " m (docs/LIMITS.md)"
                           : "a finite held value",
                 exact_text(value) + (j.mimic ? " (from its <mimic>)" : "")));
  }

  struct Visit {
    std::string link;
    int body;
    Transform<double> body_T_link;
  };

  /// Visits every link from the root, assigning it to a chain body with its pose in that body.
  void walk() {
    std::map<std::string, int> chain_index;
    for (const urdf::Joint* j : path_)
      if (moves_in_chain(*j)) chain_index[j->name] = static_cast<int>(chain_index.size());
    const int n = static_cast<int>(chain_index.size());
    if (n == 0)
      throw UserError(
          describe(urdf_.path, "chain '" + options_.root + "' -> '" + options_.tip + "'",
                   "at least one moving (unlocked revolute, continuous or prismatic) joint",
                   options_.root == options_.tip ? "the same link twice" : "none",
                   "choose --root and --tip further apart"));
    if (n > kMaxChainJoints)
      throw UserError(describe(
          urdf_.path, "chain '" + options_.root + "' -> '" + options_.tip + "'",
          "at most " + std::to_string(kMaxChainJoints) + " moving joints (docs/LIMITS.md)",
          std::to_string(n),
          "the dynamics of a longer chain take minutes and gigabytes to generate; lock joints "
          "(--lock) or choose --root and --tip closer together"));
    joints_.resize(n);
    sums_.resize(n + 1);
    links_.resize(n + 1);

    std::deque<Visit> queue{{options_.root, 0, Transform<double>()}};
    std::set<std::string> seen{options_.root};
    while (!queue.empty()) {
      const Visit v = queue.front();
      queue.pop_front();
      const auto link = model_.getLink(v.link);
      lump(*link, v.body, v.body_T_link);
      if (v.link == options_.tip) tip_placement_ = v.body_T_link;

      std::vector<std::pair<const urdf::Joint*, bool>> edges;  // joint, crossed backwards
      if (link->parent_joint) edges.emplace_back(link->parent_joint.get(), true);
      for (const auto& j : link->child_joints) edges.emplace_back(j.get(), false);
      std::sort(edges.begin(), edges.end(),
                [](const auto& a, const auto& b) { return a.first->name < b.first->name; });
      for (const auto& [joint, backwards] : edges) {
        const std::string next = backwards ? joint->parent_link_name : joint->child_link_name;
        if (!seen.insert(next).second) continue;
        queue.push_back(cross(*joint, backwards, v, chain_index));
      }
    }
  }

  Visit cross(const urdf::Joint& j, bool backwards, const Visit& from,
              const std::map<std::string, int>& chain_index) {
    const std::string next = backwards ? j.parent_link_name : j.child_link_name;
    if (auto it = chain_index.find(j.name); it != chain_index.end()) {
      ChainJoint& cj = joints_[it->second];
      cj.name = j.name;
      cj.urdf_type = type_name(j.type);
      cj.type = j.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
      cj.reversed = backwards;
      const Transform<double> x = to_transform(j.parent_to_joint_origin_transform);
      cj.placement = backwards ? from.body_T_link : from.body_T_link * x;
      cj.axis = backwards ? -unit_axis(j) : unit_axis(j);
      cj.limits.has_position = j.type != urdf::Joint::CONTINUOUS && j.limits;
      if (j.limits) {
        cj.limits.lower = j.limits->lower;
        cj.limits.upper = j.limits->upper;
        cj.limits.velocity = j.limits->velocity;
        cj.limits.effort = j.limits->effort;
      }
      return {next, it->second + 1, backwards ? inverse(x) : Transform<double>()};
    }
    const double value = held_value(j);
    check_held_value(j, value);
    if (j.type == urdf::Joint::FIXED) {
      merged_fixed_.push_back(j.name);
    } else {
      const auto given = lock_reason_.find(j.name);
      const std::string reason =
          given != lock_reason_.end() ? given->second : (j.mimic ? "off-chain mimic" : "off-chain");
      locked_.push_back({j.name, value, reversed_.count(j.name) > 0, reason,
                         out_of_range(j, value, reason), j.type == urdf::Joint::PRISMATIC});
    }
    const Transform<double> x = joint_transform(j, value);
    return {next, from.body, from.body_T_link * (backwards ? inverse(x) : x)};
  }

  void lump(const urdf::Link& link, int body, const Transform<double>& body_T_link) {
    links_[body].push_back(link.name);
    if (!link.inertial || link.inertial->mass == 0.0) return;
    const urdf::Inertial& in = *link.inertial;
    const Transform<double> body_T_inertial = body_T_link * to_transform(in.origin);
    Mat3<double> local;
    local(0, 0) = in.ixx, local(1, 1) = in.iyy, local(2, 2) = in.izz;
    local(0, 1) = local(1, 0) = in.ixy;
    local(0, 2) = local(2, 0) = in.ixz;
    local(1, 2) = local(2, 1) = in.iyz;
    const Mat3<double>& r = body_T_inertial.rot;
    // Lumped as given even when no rigid body has it: check_inertias() decides afterwards whether
    // that is an error, and warns when it is not.
    sums_[body].add(in.mass, body_T_inertial.pos, r * local * transpose(r));
    if (std::string defect = inertia_defect(local); !defect.empty())
      defective_.push_back({link.name, body, path_links_.count(link.name) > 0, std::move(defect)});
  }

  Model finish() {
    Model m;
    m.urdf_path = urdf_.path;
    m.robot_name = model_.getName();
    m.options = options_;
    m.joints = joints_;
    for (size_t b = 0; b < sums_.size(); ++b) {
      m.bodies.push_back(sums_[b].to_body());
      m.bodies.back().links = links_[b];
    }
    m.tip_placement = tip_placement_;
    m.locked = locked_;
    m.merged_fixed = merged_fixed_;

    Transform<double> root_T_body;
    m.planar = true;
    for (ChainJoint& j : m.joints) {
      root_T_body = root_T_body * j.placement;
      j.axis_in_root = root_T_body.rot * j.axis;
      if (!in_sagittal_plane(j.type == JointType::Prismatic, j.axis_in_root)) m.planar = false;
    }
    for (int i = m.nq() - 1; i >= 0; --i)
      m.joints[i].mass_moved =
          m.bodies[i + 1].mass + (i + 1 < m.nq() ? m.joints[i + 1].mass_moved : 0.0);
    return m;
  }

  const LoadedUrdf& urdf_;
  const urdf::ModelInterface& model_;
  ChainOptions options_;
  std::vector<const urdf::Joint*> path_;
  std::map<std::string, bool> reversed_;  // path joints only
  std::set<std::string> path_links_;      // the links of the root-tip path ("on the chain")
  std::map<std::string, double> lock_value_;
  std::map<std::string, std::string> lock_reason_;
  std::vector<ChainJoint> joints_;
  std::vector<InertiaSum> sums_;
  std::vector<std::vector<std::string>> links_;
  Transform<double> tip_placement_;
  std::vector<LockedJoint> locked_;
  std::vector<std::string> merged_fixed_;
  std::vector<DefectiveInertia> defective_;  // massive links whose inertia no rigid body has
};

}  // namespace

Model build_chain(const LoadedUrdf& urdf, const ChainOptions& options) {
  const LoadedUrdf extended = with_frames(urdf, options);  // URDF itself when there are none
  return ChainBuilder(extended, options).build();
}

}  // namespace safemotion
