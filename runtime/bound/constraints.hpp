// The planner's inequality constraints as affine functions of the signals (see
// piece_enclosure.hpp), each required to satisfy g(s) <= limit for every s in [0, 1]: joint
// position, velocity and torque limits, the ZMP inside the sole (as the ratio -n_y / f_z, or
// ratio-free: x_min f_z + n_y <= 0 <= x_max f_z + n_y), and an optional swing-foot clearance.
// Every ZMP form comes with the unilateral contact row f_z >= f_min, f_min > 0: the ZMP is only
// defined, and the ratio-free rows only equivalent to it, while the ground pushes on the sole.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frontend/model.hpp"
#include "runtime/bound/piece_enclosure.hpp"
#include "runtime/kernels/kernel_set.hpp"

namespace safemotion {

struct Constraint {
  std::string name;  // e.g. "torque_max[l_knee]", "zmp_x_max"
  std::string kind;  // position, velocity, torque, zmp, contact, clearance
  Affine g;
  double limit = 0.0;  // g(s) <= limit
  /// Set: an instant constraint, g(at) <= limit at that one s (a swing sole's lift, its corners
  /// on the ground at an end); unset: g(s) <= limit for every s in [0, 1].
  std::optional<double> at;
};

/// How far above the ground (metres) a swing sole that starts or ends flat on it may be at that
/// end: the corners' heights at s = 0 (or 1) lie in [clearance, clearance + kFlatBand]. An exact
/// height cannot be certified (a solver meets equalities only to its tolerance, and a corner at
/// exactly the clearance leaves no margin); 10 micrometres is far below any sole's compliance.
inline constexpr double kFlatBand = 1e-5;

/// A polygon's corners (x, y) in a frame's z = 0 plane, metres.
using Polygon = std::vector<std::pair<double, double>>;

struct ConstraintOptions {
  bool positions = true, velocities = true, torques = true;
  std::optional<std::pair<double, double>> zmp_x, zmp_y;  // [min, max] in the root frame, metres
  bool zmp_ratio_free = false;    // the ratio-free form instead of the ratio -n_y / f_z
  double min_normal_force = 0.0;  // f_min (newtons): with any ZMP bound, f_z >= f_min > 0
  /// The stance sole (root frame; convex, corners in either order): on a 3-D chain the ZMP stays
  /// inside it (ratio-free rows, one per edge); planar chains use its x extent as zmp_x.
  Polygon sole;
  /// Coulomb friction mu > 0 at the stance sole: |f_x| <= mu f_z (planar chains); 3-D chains the
  /// inner pyramid |f_x|, |f_y| <= (mu / sqrt 2) f_z, which lies inside the cone.
  std::optional<double> friction;
  std::optional<double> clearance;  // tip z >= clearance
  /// The swing sole (tip frame): every corner's height in the root frame >= swing_clearance -
  /// swing_ground_band.
  Polygon swing_sole;
  double swing_clearance = 0.0;
  /// 0, or kFlatBand for a mirrored or periodic step whose swing sole starts flat on the ground:
  /// its end posture is the start's mirror image, which puts the new swing sole (the old stance
  /// sole) as far below the new stance plane as the old swing sole started above the old one, so
  /// the soles meet the ground to within a few kFlatBand at the exchange (docs/WALK.md). It
  /// relaxes the clearance rows over the whole step: no corner goes more than kFlatBand into the
  /// ground at any instant.
  double swing_ground_band = 0.0;
  /// With a swing sole: every corner at least swing_lift above the ground at s = swing_lift_at
  /// (instant rows), which proves the lowest corner lifts by that much in any window around it.
  std::optional<double> swing_lift;
  double swing_lift_at = 0.5;
  /// With a swing sole: the corners within kFlatBand of swing_clearance at s = 0 / s = 1 (instant
  /// rows; the clearance rows give the lower side): the sole flat on the ground at that end.
  bool swing_flat_start = false, swing_flat_end = false;
};

/// True for at least three finite corners that make a convex polygon with an area (in either
/// order): what a sole must be.
bool is_convex_polygon(const Polygon& corners);

/// True when any row needs the ground to push (a ZMP bound or friction): then f_z >= f_min > 0.
bool has_contact_rows(const ConstraintOptions& o);

/// The x range [min, max] the ZMP must stay in: zmp_x, within the sole's x extent when a sole is
/// given (a planar chain's zmp_x rows bound exactly this; a 3-D chain's sole rows imply it).
std::optional<std::pair<double, double>> zmp_x_range(const ConstraintOptions& o);

/// Every constraint of the model's limits and the options, in a fixed order (per joint in chain
/// order: position, then velocity, then torque; then ZMP (bounds, then sole edges), contact
/// (normal force, friction), clearance (tip, then swing-sole corners); then the instant rows
/// (swing sole flat at the start, at the end, lifted at swing_lift_at). A joint whose
/// velocity or effort limit is 0 (not given) gets no such constraint: callers refuse such models
/// (planner::check_constraint_set). Throws InternalError for contact rows with f_min <= 0, a sole
/// that is not a convex polygon, or friction <= 0 (the problem readers refuse them first).
std::vector<Constraint> build_constraints(const Model& model, const KernelSet& kernels,
                                          const ConstraintOptions& o);

/// True when G depends on the joint accelerations: on q'' itself or on an output of the dynamics
/// (torque, base wrench, ZMP, energy); the tip pose depends on q only.
bool depends_on_acceleration(const Affine& g, int joints, const OutputLayout& layout);

/// Signal numbers (piece_enclosure.hpp).
inline int signal_q(int joint) { return joint; }
inline int signal_qd(int n, int joint) { return n + joint; }
inline int signal_qdd(int n, int joint) { return 2 * n + joint; }
inline int signal_output(int n, int output) { return 3 * n + output; }

/// The constraints that hold over all of [0, 1] (in order), and the instant ones.
std::vector<size_t> whole_motion_rows(const std::vector<Constraint>& constraints);
std::vector<size_t> instant_rows(const std::vector<Constraint>& constraints);

/// The value of G at a point, from the signal values there.
double evaluate_affine(const Affine& g, const std::vector<double>& signals);

}  // namespace safemotion
