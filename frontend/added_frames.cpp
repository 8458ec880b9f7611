#include "frontend/added_frames.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "frontend/errors.hpp"
#include "frontend/name_suggestions.hpp"
#include "frontend/urdf_validation.hpp"

namespace safemotion {
namespace {

std::string quoted(const std::string& name) { return "'" + name + "'"; }

/// The frames, checked against the URDF and each other before anything is added.
class FrameCheck {
 public:
  FrameCheck(const LoadedUrdf& urdf, const ChainOptions& options)
      : urdf_(urdf), model_(*urdf.model), options_(options) {}

  void run() const {
    if (options_.frames.size() > kMaxAddedFrames) {
      const auto [file, element] = frame_element(options_, urdf_.path, "", "");
      throw UserError(describe(file, options_.frames_file.empty() ? "--frame" : options_.frames_key,
                               "at most " + std::to_string(kMaxAddedFrames) + " frames",
                               std::to_string(options_.frames.size()) + " frames",
                               "docs/LIMITS.md"));
    }
    std::set<std::string> names;
    for (const FrameSpec& f : options_.frames) {
      check_name(f);
      if (!names.insert(f.name).second)
        fail(f, "", "a name no other frame has", quoted(f.name) + " again");
      check_finite(f, "xyz", f.xyz);
      for (double x : f.xyz)
        if (std::fabs(x) > kMaxLength)
          fail(f, "xyz",
               "offsets within " + std::to_string(static_cast<int>(kMaxLength)) +
                   " m (docs/LIMITS.md)",
               std::to_string(x));
      check_finite(f, "rpy", f.rpy);
    }
    for (const FrameSpec& f : options_.frames) check_parent(f);
    for (const FrameSpec& f : options_.frames) check_acyclic(f);
  }

 private:
  [[noreturn]] void fail(const FrameSpec& f, const std::string& field, const std::string& expected,
                         const std::string& got, const std::string& hint = "") const {
    const auto [file, element] = frame_element(options_, urdf_.path, f.name, field);
    throw UserError(describe(file, element, expected, got, hint));
  }

  void check_name(const FrameSpec& f) const {
    if (f.name.empty()) fail(f, "", "a frame name", "an empty name");
    if (model_.getLink(f.name))
      fail(f, "", "a name that is not a link of robot '" + model_.getName() + "'",
           quoted(f.name) + " (a link of " + urdf_.path + ")",
           "rename the frame; to use the link itself, name it as model.root or model.tip");
    const std::string joint = frame_joint_name(f.name);
    if (model_.getJoint(joint))
      fail(f, "", "a name whose fixed joint '" + joint + "' is not a joint of the URDF",
           quoted(f.name) + " (" + urdf_.path + " has a joint '" + joint + "')",
           "rename the frame");
  }

  void check_finite(const FrameSpec& f, const std::string& field,
                    const std::array<double, 3>& v) const {
    for (double x : v)
      if (!std::isfinite(x)) fail(f, field, "three finite numbers", "a non-finite value");
  }

  const FrameSpec* frame(const std::string& name) const {
    for (const FrameSpec& f : options_.frames)
      if (f.name == name) return &f;
    return nullptr;
  }

  void check_parent(const FrameSpec& f) const {
    if (model_.getLink(f.parent) || frame(f.parent)) return;
    std::vector<std::string> names;
    for (const auto& [n, l] : model_.links_) names.push_back(n);
    for (const FrameSpec& other : options_.frames)
      if (other.name != f.name) names.push_back(other.name);
    fail(f, "parent", "a link of robot '" + model_.getName() + "' or another frame",
         quoted(f.parent), "the nearest are " + nearest_names_text(f.parent, names));
  }

  /// Following the parents from F must reach a URDF link: a frame that (through others) hangs
  /// from itself has no place in the tree.
  void check_acyclic(const FrameSpec& f) const {
    std::string path = f.name;
    const FrameSpec* at = &f;
    for (std::size_t step = 0; step <= options_.frames.size(); ++step) {
      path += " -> " + at->parent;
      if (at->parent == f.name)
        fail(f, "parent", "a URDF link, or a frame that does not hang from this one",
             quoted(f.parent) + " (a cycle: " + path + ")",
             "attach one of these frames to a link of the URDF");
      at = frame(at->parent);
      if (!at) return;
    }
    // A cycle that does not pass through F is reported at a frame on it.
  }

  const LoadedUrdf& urdf_;
  const urdf::ModelInterface& model_;
  const ChainOptions& options_;
};

/// A link or joint of the copy: a new object with the same description and no tree pointers
/// (initTree sets them). Inertials, limits and the like stay shared: nothing changes them.
std::shared_ptr<urdf::Link> untied(const urdf::Link& link) {
  auto out = std::make_shared<urdf::Link>(link);
  out->parent_joint.reset();
  out->child_joints.clear();
  out->child_links.clear();
  out->setParent(nullptr);
  return out;
}

std::shared_ptr<urdf::Joint> fixed_joint(const FrameSpec& f) {
  auto joint = std::make_shared<urdf::Joint>();
  joint->name = frame_joint_name(f.name);
  joint->type = urdf::Joint::FIXED;
  joint->parent_link_name = f.parent;
  joint->child_link_name = f.name;
  urdf::Pose& origin = joint->parent_to_joint_origin_transform;
  origin.position = urdf::Vector3(f.xyz[0], f.xyz[1], f.xyz[2]);
  // The rotation urdfdom's parser gives <origin rpy="...">: a frame equals the hand-written link.
  origin.rotation.setFromRPY(f.rpy[0], f.rpy[1], f.rpy[2]);
  return joint;
}

}  // namespace

std::string frame_joint_name(const std::string& frame) { return "frame:" + frame; }

std::pair<std::string, std::string> frame_element(const ChainOptions& options,
                                                  const std::string& urdf_path,
                                                  const std::string& name,
                                                  const std::string& field) {
  if (options.frames_file.empty()) return {urdf_path, "--frame " + name};
  return {options.frames_file,
          options.frames_key + "." + name + (field.empty() ? "" : "." + field)};
}

LoadedUrdf with_frames(const LoadedUrdf& urdf, const ChainOptions& options) {
  if (options.frames.empty()) return urdf;
  FrameCheck(urdf, options).run();
  const urdf::ModelInterface& from = *urdf.model;
  auto model = std::make_shared<urdf::ModelInterface>();
  model->name_ = from.name_;
  model->materials_ = from.materials_;
  for (const auto& [name, link] : from.links_) model->links_[name] = untied(*link);
  for (const auto& [name, joint] : from.joints_)
    model->joints_[name] = std::make_shared<urdf::Joint>(*joint);
  for (const FrameSpec& f : options.frames) {
    auto link = std::make_shared<urdf::Link>();
    link->name = f.name;
    model->links_[f.name] = link;
    model->joints_[frame_joint_name(f.name)] = fixed_joint(f);
  }
  // urdfdom's own wiring, as for a parsed file: the checks above leave it nothing to refuse.
  std::map<std::string, std::string> parent_of;
  try {
    model->initTree(parent_of);
    model->initRoot(parent_of);
  } catch (const urdf::ParseError& e) {
    throw InternalError(std::string("with_frames: urdfdom refused the extended tree: ") + e.what());
  }
  LoadedUrdf out = urdf;
  out.model = std::move(model);
  return out;
}

}  // namespace safemotion
