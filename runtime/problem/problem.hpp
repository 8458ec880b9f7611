// A planning problem (docs/DESIGN.md, section 3): what `safeplan plan` solves. Read from a YAML
// problem file (runtime/problem/problem_file.hpp); command-line flags override its fields.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/kernels/model_kernels.hpp"
#include "runtime/trajectory/trajectory.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion {

/// Components of the tip pose in the root frame that must hold (unset ones are free). Angles in
/// radians: roll, pitch, yaw of the tip rotation R = Rz(yaw) Ry(pitch) Rx(roll).
struct PoseTarget {
  std::optional<double> x, y, z, roll, pitch, yaw;
  std::map<std::string, double> joints;  // joint name -> position (rad or m) at that end
};

/// Overrides of a joint's URDF limits (unset fields keep the URDF's).
struct LimitOverride {
  std::optional<double> lower, upper, velocity, effort;
};

/// A force bound: newtons, or a fraction of the robot's weight (a file's "50%").
struct ForceBound {
  double value = 0.0;
  bool fraction_of_weight = false;
};

/// The normal-force minimum a ZMP bound comes with when the problem names none: 5 % of the robot's
/// weight. A positive floor is what makes the ZMP meaningful (the ground can only push); 5 % is
/// this project's choice, small enough for the paper's steps (their stance foot carries about
/// half the weight) and large enough that the sole is not about to lift off.
inline constexpr ForceBound kDefaultNormalMin{0.05, true};

enum class CostKind { Time, Energy };
enum class MethodKind { Classical, Safe };

struct Discretisation {
  MethodKind method = MethodKind::Safe;
  int grid = 15;                 // classical: grid points on [0, 1], ends included
  int intervals = 5;             // safe: K equal intervals of [0, 1]
  int splits = 128;              // safe: N_b uniform sub-intervals per interval
  std::string form = "natural";  // natural | centered | taylor
  int order = 2;                 // Taylor order for form taylor
  double tol = 0.0;  // > 0: adaptive bisection to this tolerance instead of uniform splits
};

struct SolverSettings {
  double tol = 1e-8;         // Ipopt tol
  int max_iterations = 500;  // Ipopt max_iter
  int restarts = 1;          // IpoptSettings::restarts: new starts after Ipopt gives up
  double margin = 1e-6;      // limits are tightened by this much while planning (relative to
                             // each limit's scale), so the certificate holds with no tolerance
  /// solver.start: classical: a safe solve starts from the classical solve (grid points
  /// discretisation.grid) of the same problem from the random guess, when that one converges.
  /// The classical rows are smooth and cheap; the safe rows' max over sub-intervals switches
  /// between pieces, which slows Ipopt far from a solution (models/hoap3/step5cm_physical.yaml).
  bool classical_start = false;
  /// The stall rule (IpoptSettings): stop at the best feasible point when its cost has not
  /// improved by stall_change (relative) over 10 iterations that hover within stall_hover
  /// (relative) above it or stall_hover_below (relative; unset: stall_hover) below it.
  /// Termination only: the result is certified like any other.
  double stall_change = 1e-8;
  double stall_hover = 1e-6;
  std::optional<double> stall_hover_below;
};

/// walk: several steps, alternating the stance sole (runtime/planner/walk.hpp).
struct WalkSettings {
  int steps = 1;  // walk.steps: the first on model.root, then on model.tip, and so on
  /// walk.turn: the yaw (rad, + to the left) the walk turns by at every step; 0 walks straight.
  double turn = 0.0;
};

struct Problem {
  std::string source;    // the problem file, for messages
  ModelReference model;  // urdf resolved relative to the problem file
  int degree = 3;
  int control_points = 4;
  CyclicMode cyclic = CyclicMode::Mirror;
  int rest_order = 0;  // boundary.rest: 1, q' = 0 at both ends; with rest_acceleration 2, q'' too
  PoseTarget start, end;                         // tip pose at s = 0 and s = 1
  std::pair<double, double> duration{0.1, 5.0};  // bounds on T, seconds
  std::map<std::string, LimitOverride> limits;   // by joint name; "*" applies to every joint
  std::optional<std::pair<double, double>> zmp_x, zmp_y;  // [min, max], root frame, metres
  bool zmp_ratio_free = true;                             // the ratio-free ZMP form
  std::optional<ForceBound> normal_min;         // contact.normal_min: f_z >= it (kDefaultNormalMin)
  std::optional<double> friction;               // contact.friction: Coulomb mu at the stance sole
  std::vector<std::pair<double, double>> sole;  // contact.sole: root frame, metres
  std::vector<std::pair<double, double>> swing_sole;  // swing.sole: tip frame, metres
  double swing_clearance = 0.0;                       // swing.clearance: every corner z >= it
  /// swing.lift: the lowest corner reaches this height somewhere in swing.lift_window. Planned
  /// and certified as every corner at least this high at the window's centre (swing_lift_at):
  /// a sufficient condition, the same rows for every method.
  std::optional<double> swing_lift;
  std::pair<double, double> swing_lift_window{0.3, 0.7};
  double swing_lift_at() const {
    return 0.5 * (swing_lift_window.first + swing_lift_window.second);
  }
  std::optional<double> clearance;  // minimum tip height
  CostKind cost = CostKind::Time;
  Discretisation discretisation;
  SolverSettings solver;
  std::uint64_t seed = 1;  // random initial guess
  /// mirror: explicit left/right joint pairs (each pair once); the others pair by name
  /// (frontend/mirror_pairs.hpp).
  std::map<std::string, std::string> mirror;
  /// mirror_tolerance: how far (metres, radians) the chain may be from an exact mirror image of
  /// itself for a mirrored or periodic step's end pose to follow from its start pose.
  std::pair<double, double> mirror_tolerance{1e-3, 1e-3};
  std::optional<WalkSettings> walk;
  /// A turning walk's step (runtime/planner/walk.hpp): both ends are exchanges of feet, so the
  /// swing sole is flat on the ground at both (rows swing_flat_start and swing_flat_end, whatever
  /// the targets) and its clearance rows allow the ground band (ConstraintOptions).
  bool exchange_ends = false;
};

/// The kernels a solve of PROBLEM calls beyond the values, Jacobian and interval ones: the Taylor
/// kernels for the safe method's centred and Taylor forms.
inline KernelNeeds kernel_needs(const Problem& problem) {
  const Discretisation& d = problem.discretisation;
  return {d.method == MethodKind::Safe && d.form != "natural"};
}

}  // namespace safemotion
