// The end conditions a trajectory file's "problem" block states, re-checked from its control
// points by `safeplan verify` (docs/DESIGN.md, section 9): a file that says periodic or rest must
// be it.
//
// With n control points P[i][0..n-1], degree p, N = n - p uniform knot spans, duration T, M
// the mirror permutation of the file's joints (mirror_permutation) and s(i) the signs of the
// mirrored posture derived from the chain (frontend/mirror_signs.hpp), the residuals are
//   position           max_i |q_i(T) - s(i) q_m(i)(0)| = max_i |P[i][n-1] - s(i) P[m(i)][0]|
//   velocity           max_i |q-dot_i(T) - s(i) q-dot_m(i)(0)|                     (rad/s)
//   rest_velocity      max_i max(|q-dot_i(0)|, |q-dot_i(T)|)                       (rad/s)
//   rest_acceleration  max_i max(|q-ddot_i(0)|, |q-ddot_i(T)|)                     (rad/s^2)
// with the end derivatives from the derivative control points (q'(0) = p N (P1 - P0), ...).
// Which ones must vanish: position for cyclic mirror and periodic, velocity for periodic,
// rest_velocity for rest: true, rest_acceleration for rest_acceleration: true; the report
// {stated {cyclic, rest, rest_acceleration}, problem_file {...}, tolerance, residuals,
// required, ok} gives them all. Each required residual above kContinuityTolerance fails the
// verification, whether the file states the condition or a trusted problem file (verify
// --problem) does. A file without those keys states no condition (cyclic none, no rest).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/problem/problem.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::planner {

/// Radians (per second, per second squared): far above the rounding of the exact elimination
/// (about 1e-15 p N / T), far below anything a robot could feel.
inline constexpr double kContinuityTolerance = 1e-9;

/// d^order q_joint / ds^order at s = 0 (at_end false) or s = 1, from the control points.
double end_derivative(const Trajectory& trajectory, int joint, int order, bool at_end);

/// MODEL is the chain the file's joints name (the signs come from it). Writes the residuals and
/// what is required to REPORT; appends one line per failed requirement
/// to PROBLEMS. The requirements are the file's and, when TRUSTED (a problem file the user gave)
/// is not null, also that problem's. True when every requirement holds. Throws UserError naming
/// SOURCE and the key when problem.cyclic, problem.rest or problem.rest_acceleration is
/// malformed.
bool check_continuity(const TrajectoryDocument& doc, const Model& model, const std::string& source,
                      const Problem* trusted, nlohmann::ordered_json& report,
                      std::vector<std::string>& problems);

}  // namespace safemotion::planner
