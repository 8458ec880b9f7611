// The planner's equality constraints: components of the swing-foot (tip) pose at s = 0 and
// s = 1 (docs/DESIGN.md, section 3), as functions of the kernel outputs with their gradients, and
// the choice of which of them to hand the solver.
//
// Angles: roll, pitch, yaw of the tip rotation R = Rz(yaw) Ry(pitch) Rx(roll), row-major R_ij:
//   roll = atan2(R21, R22), pitch = atan2(-R20, hypot(R00, R10)), yaw = atan2(R10, R00);
// for a planar (sagittal) chain R is a rotation about y, R = [[c,0,s],[0,1,0],[-s,0,c]], and
// pitch = atan2(R02, R00), valid over the whole circle. The residual of an angle is wrapped to
// [-pi, pi].
//
// Which equalities are kept:
//  - a planar chain's tip y, roll and yaw are constant: a target for one of them is checked
//    against that constant (UserError if it differs) and dropped;
//  - with CyclicMode::Mirror or Periodic the final posture is the initial one with the legs
//    swapped and the roll and yaw joints turned the other way (frontend/mirror_signs.hpp). When
//    the chain is left-right symmetric (checked numerically: pose(S q) = M pose(q)^-1 M for
//    sample postures, M the reflection y -> -y, to within the problem's
//    mirror_tolerance), the final tip pose is M T0^-1 M for the initial tip pose T0 (to within
//    the deviation, which a note states); an end component that equals that image of a fully
//    specified start pose is implied and dropped (otherwise its Jacobian row would repeat a start
//    row's information, or, on legs that differ slightly, contradict it). Beyond the tolerance,
//    end targets under a mirror condition are refused (UserError): the mirrored end posture
//    cannot reach them.
#pragma once

#include <string>
#include <vector>

#include "frontend/mirror_pairs.hpp"
#include "frontend/mirror_signs.hpp"
#include "frontend/model.hpp"
#include "runtime/kernels/kernel_set.hpp"
#include "runtime/problem/problem.hpp"

namespace safemotion::planner {

enum class PoseComponent { X, Y, Z, Roll, Pitch, Yaw };

const char* component_name(PoseComponent c);
bool is_angle(PoseComponent c);

/// One equality: COMPONENT of the tip pose at s (0 or 1) equals TARGET.
struct PoseEquality {
  std::string name;  // "start.x", "end.pitch", "start.joints.NAME", ...
  double s = 0.0;
  PoseComponent component = PoseComponent::X;
  double target = 0.0;
  int joint = -1;  // >= 0: q_joint(s) = target (boundary.start.joints), not a pose component
};

/// The value of a pose component from the kernel outputs OUT (layout L), and, when GRAD is not
/// null, its derivative with respect to each output (GRAD has layout.count entries, overwritten).
double pose_component(PoseComponent c, bool planar, const OutputLayout& l, const double* out,
                      double* grad);

/// value - target, wrapped to [-pi, pi] for an angle.
double pose_residual(PoseComponent c, double value, double target);

struct BoundaryChoice {
  std::vector<PoseEquality> equalities;  // what the solver gets, start first
  bool end_implied = false;              // every end target was implied by the mirror condition
  bool planar = false;  // pitch by the planar formula (a planar chain whose tip turns about y)
  std::vector<std::string> notes;  // what was dropped, and why
  MirrorPairing mirror;            // under a mirror or periodic condition: pairs and signs
};

/// True when PROBLEM has a swing sole and TARGET puts it flat at the clearance height (z =
/// swing.clearance, pitch 0, roll 0 or not given): that end's z, pitch and roll equalities are
/// then replaced by the instant rows swing_flat_start / swing_flat_end (constraints.hpp), every
/// corner within kFlatBand above the clearance, which a solver can meet with a margin.
bool swing_sole_flat(const Problem& problem, const PoseTarget& target);

/// The equalities for PROBLEM's start and end targets on MODEL (kernels K). Throws UserError
/// (naming problem.source) for a target a planar chain cannot reach (y, roll, yaw not its
/// constants), and for a swing sole flat on the ground at both ends under a mirror or periodic
/// condition (the mirrored end posture puts the new swing sole as far below the ground as the
/// old one started above it, within the band ConstraintOptions::swing_ground_band allows: an
/// end flat above the ground as well would leave only an exact 0, which no solver reaches).
BoundaryChoice boundary_equalities(const Problem& problem, const Model& model, const KernelSet& k);

/// The mirror pairing of the chain's joints for PROBLEM: its explicit `mirror` map, the others by
/// name (frontend/mirror_pairs.hpp), with the signs of the mirrored posture derived from the
/// chain (frontend/mirror_signs.hpp) under a mirror or periodic condition. Throws UserError
/// (naming problem.source) for a map that names a joint off the chain or pairs one twice, and,
/// with cyclic mirror or periodic, for a sided joint whose partner is not on the chain (it would
/// mirror itself, silently) and for a pair that does not move as mirror images.
MirrorPairing problem_mirror_pairing(const Problem& problem, const Model& model);

}  // namespace safemotion::planner
