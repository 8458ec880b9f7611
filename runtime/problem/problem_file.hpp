// The problem file (docs/DESIGN.md, section 3): YAML describing what `safeplan plan` solves.
//
//   model:          { urdf: PATH (relative to this file), root: LINK, tip: LINK,
//                     plane: sagittal | none, locks: { JOINT: RAD, ... },
//                     accept_inertia: [LINK, ...] }                             (required)
//                   accept_inertia: links whose inertia no rigid body has, used as given
//                   (frontend/inertia_check.hpp: on the chain they are refused otherwise)
//   frames:         { NAME: { parent: LINK, xyz: [X, Y, Z], rpy: [R, P, Y] }, ... }
//                   massless links added to the URDF on fixed joints (xyz metres and rpy
//                   radians in the parent's frame, default 0), so model.root and model.tip
//                   (and the soles, given in their frames) may name them; PARENT is a URDF link
//                   or another frame (any order, no cycles); recorded in the trajectory file
//   trajectory:     { degree: P >= 1, control_points: N >= P + 1 (at most 1000),
//                     cyclic: mirror | periodic | none }
//                   mirror: q(T) = M q(0) (positions, the paper's; M swaps left and right);
//                   periodic: also q'(T) = M q'(0); none: no condition between the ends;
//                   P >= 2 with torque, ZMP or contact rows (q'' of a degree-1 spline is
//                   impulsive at its knots)
//   boundary:       { start: POSE, end: POSE, rest: BOOL, rest_acceleration: BOOL }
//                   POSE = any of x, y, z (m), roll, pitch, yaw (rad), the tip pose in the root
//                   frame; rest: q' = 0 at the start and the end; rest_acceleration (with rest):
//                   q'' = 0 there too. Periodic needs N >= 4, rest N >= 5, rest_acceleration
//                   N >= 7 (CyclicMap::minimum_control_points), a UserError on
//                   trajectory.control_points otherwise
//   duration:       [MIN, MAX]                  bounds on T, 0 < MIN < MAX, seconds
//   limits:         { JOINT | all: { lower, upper, velocity, effort } }  any subset per entry;
//                                               overrides of the URDF's; lower < upper, the
//                                               others > 0; a joint's entry wins over "all"
//   zmp:            { x: [MIN, MAX], y: [MIN, MAX], form: ratio | ratio_free }  at least x or y
//   contact:        { friction: MU > 0, normal_min: NEWTONS | PERCENT%, sole: POLYGON }
//                                               the stance sole (the root frame): the ground's
//                                               normal force stays >= normal_min (> 0; default
//                                               5% of the robot's weight) whenever a zmp bound,
//                                               a sole or friction is given; |f_t| <= mu f_z; the
//                                               ZMP inside the sole (planar chains: its x extent)
//   swing:          { sole: POLYGON, clearance: METRES, lift: METRES, lift_window: [A, B] }
//                                               every corner of the swing sole (the tip frame)
//                                               stays >= clearance high (default 0); with lift,
//                                               every corner >= lift at s = (A + B) / 2 (default
//                                               window [0.3, 0.7]); a start or end flat on the
//                                               ground (z = clearance, pitch and roll 0) holds
//                                               every corner within 1e-5 m of the clearance
//   POLYGON         [[x, y], [x, y], [x, y], ...]  convex, at least 3 corners, metres
//   clearance:      NUMBER                      minimum tip height, metres
//   boundary.start.joints / boundary.end.joints: { JOINT: POSITION, ... }  joint positions (rad,
//                                               or m) at that end, equalities like the pose's
//   cost:           time | energy
//   discretisation: { method: classical | safe, grid: 2..10000, intervals: 1..10000,
//                     splits: 1..2^20,
//                     form: natural | centered | taylor, order: 1..4, tol: >= 0 }
//   solver:         { tol: > 0, max_iterations: >= 1, restarts: >= 0, margin: >= 0,
//                     start: random | classical, stall_change: (0, 0.01],
//                     stall_hover: (0, 0.01], stall_hover_below: (0, 0.01] }
//                                               start classical: a safe solve starts where the
//                                               classical one (from the random guess) ends;
//                                               stall_*: the stall rule (ipopt_solver.hpp)
//   seed:           NON-NEGATIVE INTEGER
//   mirror:         { JOINT: JOINT, ... }      explicit left/right pairs for cyclic mirror and
//                                               periodic; other joints pair by name
//                                               (frontend/mirror_pairs.hpp)
//   mirror_tolerance: [METRES, RADIANS]         the legs may differ from exact mirror images by
//                                               this much (default [0.001, 0.001])
//
// Only `model` is required; every other key and sub-key is optional and defaults to the field's
// initialiser in Problem (runtime/problem/problem.hpp). Everything is validated: an unknown key
// (with a suggestion for a near miss), a duplicate key, a wrong type (quoted scalars are strings,
// not numbers), or an inconsistent range is a UserError naming the file, the line and column when
// known, and the full key path, e.g.
//   "step.yaml:12:11: duration: expected [min, max] with 0 < min < max (seconds), got [2, 1]"
//   "step.yaml:20:3: discretisation.splts: unknown key; hint: did you mean splits?"
// Checks that need the built model (frame parents and names, joint names in `locks` and `limits`
// exist in the chain, each lock within its joint's URDF range unless --allow-out-of-range-locks,
// zmp.y only for a 3-D chain, limits merged with the URDF's) are the caller's.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "runtime/problem/problem.hpp"

namespace safemotion {

/// Validate and convert a parsed YAML document. `source` names it in messages; `base_dir` is the
/// directory model.urdf is relative to (empty: the working directory). The resolved URDF path
/// (lexically normal) must name an existing file.
Problem parse_problem(const YAML::Node& doc, const std::string& source,
                      const std::string& base_dir);

/// Read, parse and validate a problem file (exactly one YAML document). Throws UserError.
Problem read_problem_file(const std::string& path);

/// The same from the file's TEXT: PATH names it in messages, BASE_DIR as in parse_problem.
Problem parse_problem_text(const std::string& text, const std::string& path,
                           const std::string& base_dir);

/// The first half of parse_problem_text: TEXT's one YAML document, not yet validated (to change
/// keys before parse_problem: key_override.hpp). Throws UserError naming PATH.
YAML::Node parse_problem_document(const std::string& text, const std::string& path);

/// parse_problem_document of the file PATH, read within the problem file's size limit.
YAML::Node read_problem_document(const std::string& path);

/// The directory the model.urdf of the problem file PATH is relative to, for parse_problem.
std::string problem_base_dir(const std::string& path);

}  // namespace safemotion
