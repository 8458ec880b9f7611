// The fixed description of a serial chain extracted from a URDF (Pinocchio's "Model"):
// constants only, no working memory. Built once by build_chain(); read by every algorithm.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "frontend/spatial.hpp"

namespace safemotion {

enum class JointType { Revolute, Prismatic };

struct JointLimits {
  bool has_position = true;  // false for a continuous joint
  double lower = 0.0, upper = 0.0;
  double velocity = 0.0, effort = 0.0;  // 0 means "not given" (URDF's default)
};

/// One moving joint of the chain. Body i (i >= 1) moves with joint i-1 of `joints`:
/// prev_T_body(q) = placement * motion(axis, q).
struct ChainJoint {
  std::string name;       // URDF joint name
  std::string urdf_type;  // "revolute", "continuous" or "prismatic"
  JointType type = JointType::Revolute;
  /// True when the chain crosses this joint from the URDF child to the URDF parent. The axis is
  /// then negated, which keeps q, q', q'' and the torque in the URDF's own convention.
  bool reversed = false;
  Transform<double> placement;  // previous body frame -> joint frame at q = 0
  Vec3<double> axis;            // unit axis in the joint (= body) frame, as the chain uses it
  Vec3<double> axis_in_root;    // the same axis in the root frame at the zero configuration
  JointLimits limits;
  double mass_moved = 0.0;  // total mass of the bodies from this joint to the tip
};

/// A rigid body of the chain: every URDF link rigidly attached to it lumped together.
struct Body {
  double mass = 0.0;
  Vec3<double> com;                // centre of mass, body frame
  Mat3<double> inertia_com;        // rotational inertia about the centre of mass, body frame axes
  std::vector<std::string> links;  // URDF links lumped into this body, first the chain link
};

struct LockedJoint {
  std::string name;
  double value = 0.0;
  bool on_chain = false;      // locked on the root-tip path (else: off-chain, held at value)
  std::string reason;         // "--lock", "--plane sagittal", "off-chain" or "off-chain mimic"
  bool out_of_range = false;  // outside the URDF <limit> (only with --allow-out-of-range-locks)
  bool prismatic = false;     // its value is in metres (else radians)
};

/// A frame added to the URDF before the chain is built (a problem file's `frames:`, safegen's
/// --frame): a massless link NAME attached to PARENT (a URDF link or another added frame) by a
/// fixed joint "frame:NAME" with the origin xyz, rpy, exactly as a hand-written <link> and
/// <joint type="fixed"> would be. It lets model.root and model.tip (and so the soles, given in
/// their frames) sit where the URDF has no link.
struct FrameSpec {
  std::string name, parent;
  std::array<double, 3> xyz{};  // metres, in the parent's frame
  std::array<double, 3> rpy{};  // radians, URDF's fixed-axis roll, pitch, yaw

  bool operator==(const FrameSpec& o) const {
    return name == o.name && parent == o.parent && xyz == o.xyz && rpy == o.rpy;
  }
  bool operator!=(const FrameSpec& o) const { return !(*this == o); }
};

struct ChainOptions {
  std::string root, tip;
  bool sagittal = false;                              // --plane sagittal
  std::vector<std::pair<std::string, double>> locks;  // --lock NAME=VALUE, in command-line order
  /// Where `locks` were written, for messages: empty for the command line (--lock NAME), else
  /// the problem or trajectory file whose model.locks holds them. (The braces keep the older
  /// four-member aggregate initialisations free of -Wmissing-field-initializers.)
  std::string locks_file{};
  /// --allow-out-of-range-locks: hold a joint outside its URDF <limit> range anyway. Off, that is
  /// a user error: the lumped dynamics would be those of a posture the robot cannot take.
  bool allow_out_of_range_locks = false;
  /// --accept-inertia LINK / model.accept_inertia: links whose inertia is used as given although
  /// no rigid body has it (frontend/inertia_check.hpp); written where `locks` are.
  std::vector<std::string> accept_inertia{};
  /// Frames added to the URDF first (frontend/added_frames.hpp), so root and tip may name them.
  std::vector<FrameSpec> frames{};
  /// Where `frames` were written, for messages: empty for the command line (--frame NAME=...),
  /// else the file, and in FRAMES_KEY the key that holds them ("frames" in a problem file,
  /// "model.frames" in a trajectory file).
  std::string frames_file{}, frames_key{};
};

struct Model {
  std::string urdf_path;
  std::string robot_name;
  ChainOptions options;
  std::vector<ChainJoint> joints;   // chain order, root to tip
  std::vector<Body> bodies;         // joints.size() + 1 entries; bodies[0] is fixed to the ground
  Transform<double> tip_placement;  // last body frame -> tip link frame
  std::vector<LockedJoint> locked;  // every non-fixed URDF joint that does not move in this model
  std::vector<std::string> merged_fixed;  // fixed URDF joints merged into a body
  double gravity = 9.81;                  // m/s^2, along -z of the root frame
  /// True when every chain joint moves in the root's x-z plane (revolute axes along y, prismatic
  /// axes across y): the motion is sagittal and the ZMP has an x component only.
  bool planar = false;
  /// What building the chain took on trust and the user must be told, one "FILE: ..." line each
  /// (impossible inertias lumped or accepted as given). Not part of the model's dynamics.
  std::vector<std::string> warnings;

  int nq() const { return static_cast<int>(joints.size()); }
  double total_mass() const;
};

}  // namespace safemotion
