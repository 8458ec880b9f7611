// A walk (docs/DESIGN.md, section 9): `walk: {steps: N}` in a problem file plans N steps, the
// stance alternating between the chain's root sole (steps 1, 3, ...) and its tip sole (steps
// 2, 4, ...), into a walk document
//   {"format": "safemotion-walk/1", "certified", "duration", "problem", "continuity",
//    "placements": [{"stance", "xyz", "rpy"}, ...], "steps": [TRAJECTORY, ...]}
// whose every step is a complete trajectory document with its own certificate, its chain rooted
// at that step's stance sole, and placements[k] the world pose of step k's stance sole (the
// first one's frame is the world's).
//
// How: one step solved, not one NLP over the whole walk. The walk's problem is a mirrored step
// (cyclic: mirror) from rest to rest: it ends in the mirror image of its start posture (left
// and right joints swapped, roll and yaw turned the other way: frontend/mirror_signs.hpp). The
// next step, on the other sole, is that step's mirror image, q'_j(t) = s_j q_m(j)(t): it starts
// exactly where the first ended (the same numbers, the sign flip is exact) and ends where the
// first began. So the steps alternate between two postures, both at rest, and step k + 2 is step
// k again, one stride further on. The mirror image is certified on its own chain (rooted at the
// other sole, its own kernels) by the same rows as a plan (certify_given). A robot that is not
// its own mirror image can fail there (the HOAP-3's chest is 0.9 mm off centre: the image of a
// step solved alone exceeds torque limits by up to 3 %), so step 1's safe solve holds the image's
// dynamic rows too (PlanOptions::image: torques, ZMP, contact, on the other sole's chain). If the
// image still fails, step 1 is solved again, from where the last solve ended, with headroom for
// the rows the image broke (image_headroom below), and both are certified with the real limits.
// Tried and rejected: a sequence of solves, each from where the previous one ended, failed at
// the first exchange of feet (the greedy first step ends with the body over its stance foot, from
// which the other foot cannot take the load at rest); solving the other sole from the image
// reached the other sole's limits and failed on the first. A turning walk (walk.turn) is not
// mirrored: its first two steps are solved as one program (step_pair.hpp). The price of
// rest-to-rest steps: the joint velocities are zero at each support exchange, but the accelerations
// are not (q'' = 0 too would need the centre of mass over both soles at once). The load changes
// feet at once: the accelerations, torques and ZMP jump there, as in any model without a
// double-support phase, and each step's certificate covers its own closed interval.
//
// At the exchange the soles meet the ground to within a few kFlatBand
// (ConstraintOptions::swing_ground_band, docs/WALK.md): the mirror lands the new swing sole up to
// kFlatBand below the stance plane where the old one may leave up to that much above it.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/planner/plan.hpp"

namespace safemotion::planner {

inline constexpr const char* kWalkFormat = "safemotion-walk/1";

/// True when DOC is a walk document: an object whose "format" is kWalkFormat. Any other JSON,
/// a "format" of another type among them, is not (and is read as a trajectory document, whose
/// reader says what is wrong with it).
inline bool is_walk_document(const nlohmann::ordered_json& doc) {
  if (!doc.is_object()) return false;
  const auto format = doc.find("format");
  return format != doc.end() && *format == kWalkFormat;
}

/// The headroom step 1 is solved again with when its mirror image fails on the other sole
/// (plan_walk, up to kWalkPasses solves in all): a torque or velocity limit the image broke by e
/// makes the mirrored joint's limit kHeadroomFactor e lower in step 1 (and, the first time, every
/// other effort limit kHeadroomSpread lower); a broken ZMP row, the stance sole kHeadroomSole
/// (metres) smaller on every side; any other broken row, every effort limit kHeadroomEffort lower
/// and the sole kHeadroomSole smaller. Planning only: both steps are certified with the real limits
/// and sole.
inline constexpr double kHeadroomFactor = 2.0, kHeadroomSpread = 0.01, kHeadroomEffort = 0.05,
                        kHeadroomSole = 0.002;
inline constexpr int kWalkPasses = 4;

/// SOLVE (step 1's problem, as last solved on MODEL) with headroom for what its mirror IMAGE
/// (certified on the other sole: its constraints and certificate) broke, added to SOLVE's own.
/// A torque or velocity row of joint J that the image broke by e makes the same limit of J's
/// partner by PAIRING (the joint J mirrors) kHeadroomFactor e lower: the image's value there is
/// the partner's, up to the robot's asymmetry. A broken ZMP row makes the stance sole
/// kHeadroomSole smaller on every side (and a broken ZMP range row, zmp_x_max etc., its range
/// kHeadroomSole narrower at both ends). With SPREAD, every other effort limit is kHeadroomSpread
/// lower too: the asymmetry moves every stance torque, and a row at its limit that the image kept
/// would break in the next solve's. Any other broken row, an image not certified for another
/// reason, or a limit that would fall below half its value gives the uniform headroom: every
/// effort limit kHeadroomEffort lower (never above what is lowered already) and the sole
/// kHeadroomSole smaller. HEADROOM records what was tightened ({"limits": {joint: {"effort" |
/// "velocity": value}}, "sole": metres, "zmp_x" | "zmp_y": range, "spread" or "uniform"}),
/// BROKE what the image broke, for the user.
Problem image_headroom(const Problem& solve, const Model& model, const MirrorPairing& pairing,
                       const PlanResult& image, bool spread, nlohmann::ordered_json& headroom,
                       std::string& broke);

/// Step K's problem (0-based) of the walk WALK: WALK itself for even K; for odd K the stance and
/// swing swapped (model root and tip, contact.sole and swing.sole) and the pose targets and ZMP
/// y range mirrored (y, roll and yaw negated).
Problem walk_step_problem(const Problem& walk, int k);

/// The mirror image of STEP (a trajectory on the chain FROM) on the chain TO, whose joints are
/// the same URDF joints: joint j of TO follows sign(j) times the partner of j (by PAIRING, over
/// FROM's joints). Throws UserError naming SOURCE when TO has a joint FROM lacks.
Trajectory mirrored_step(const Trajectory& step, const Model& from, const MirrorPairing& pairing,
                         const Model& to, const std::string& source);

/// The kernels for one step's chain (its model block): the caller keeps them, one per chain.
using StepKernels = std::function<const ModelWithKernels&(const Problem&)>;

struct WalkResult {
  std::vector<Problem> problems;    // step 1's and step 2's (the others repeat them)
  std::vector<PlanResult> results;  // the same two: the solve, and its mirror image certified
  bool certified = false;           // both certified and the walk continuous
  int exit_code = 1;                // 0 only when certified
  std::string message;
  nlohmann::ordered_json document;  // the walk document, when both steps have a document
  /// Solves of step 1: 1, or more with headroom for its image. A turning walk's pair: 1; 2 when
  /// it failed and the pair of half the turn was solved (and failed); 3 when this turn's pair
  /// was then solved again from that one's solution (continued_from_turn: that half turn).
  int passes = 0;
  double continued_from_turn = 0.0;
  std::vector<std::string> image_failures;  // per solve whose image failed: the rows it broke
  double solve_seconds = 0.0;               // their wall time (kernels not included)
  double certify_seconds = 0.0;             // wall time certifying the images on the other sole
};

/// Plans WALK (walk.steps >= 1). Throws UserError as plan().
WalkResult plan_walk(const Problem& walk, const StepKernels& kernels, const PlanOptions& options);

/// What makes consecutive STEPS one robot's walk, from their own documents: every step states
/// cyclic mirror, rest and a swing sole flat at its start (so the feet meet the ground at each
/// exchange); step k + 1 runs from step k's tip to its root on the same robot (URDF, plane,
/// locks, accepted inertias, frames) and stands on the outline step k swung. Appends one line per
/// failure to PROBLEMS.
void check_walk_structure(const std::vector<TrajectoryDocument>& steps,
                          std::vector<std::string>& problems);

/// The joint positions' and velocities' jumps between consecutive STEPS (by joint name; a joint
/// missing from either side is a jump of infinity) against kContinuityTolerance:
/// {"tolerance", "transitions": [{"after_step", "position", "velocity", "ok"}], "ok"}. Appends
/// one line per failed transition to PROBLEMS.
nlohmann::ordered_json walk_continuity(const std::vector<TrajectoryDocument>& steps,
                                       std::vector<std::string>& problems);

/// Writes the walk document atomically to PATH, every step's URDF path relative to PATH's
/// directory.
void write_walk(const std::string& path, const WalkResult& walk);

}  // namespace safemotion::planner
