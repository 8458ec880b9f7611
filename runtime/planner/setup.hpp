// From a Problem and its model to the pieces of the NLP: joint-limit overrides, the constraint
// options, the planning margin, the NLP spec; and the "problem" block of a trajectory file,
// written by the planner and read back by `safeplan verify`.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "frontend/model.hpp"
#include "runtime/constraints.hpp"
#include "runtime/model_kernels.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/nlp.hpp"
#include "runtime/problem.hpp"

namespace safemotion::planner {

/// MODEL with its joint limits overridden: the "*" entry first (every joint; the problem file's
/// limits.all), then the named joints. Throws UserError naming SOURCE and "limits.NAME" for a name
/// that is not a joint of the chain, or for a joint whose resulting lower limit exceeds its upper
/// one, or a velocity or effort limit that is not finite and > 0.
Model apply_limit_overrides(Model model, const std::map<std::string, LimitOverride>& limits,
                            const std::string& source);

/// Checks of a problem that need the built model: zmp.y only for a chain whose ZMP has a y
/// component (a 3-D chain). Throws UserError naming problem.source and the key.
void check_problem_against_model(const Problem& problem, const KernelSet& kernels);

/// The constraint options a problem states (ZMP range and form, clearance).
ConstraintOptions problem_constraint_options(const Problem& problem);

/// LIMIT tightened by the planning margin: limit - margin * max(1, |limit|).
double tightened_limit(double limit, double margin);
std::vector<Constraint> tightened(std::vector<Constraint> constraints, double margin);

/// Bounds on each joint's control points: the position limits widened by half their width on
/// each side (a box that keeps the solver near the joint ranges without binding at a solution:
/// q(s) itself is limited by the position constraints); unbounded for a continuous joint.
std::vector<std::pair<double, double>> control_point_bounds(const Model& model);

/// The NLP for PROBLEM on MODEL (limits already overridden) with the planning constraints
/// PLANNING and the equalities BOUNDARY.
NlpSpec make_nlp_spec(const Problem& problem, const Model& model, std::vector<Constraint> planning,
                      const BoundaryChoice& boundary);

/// The trajectory file's "problem" block: zmp {x, y, form}, clearance, limits {NAME | all:
/// {lower, upper, velocity, effort}}, start and end targets, duration bounds, cyclic mode, spline
/// size, source. Readable by constraint_options (trajectory_report.hpp) and limits_from_json.
nlohmann::ordered_json problem_json(const Problem& problem);

/// The limit overrides of a "problem" block (its "limits" key, "all" for every joint, as the
/// "*" entry; none when absent). Throws
/// UserError naming SOURCE and the key on a malformed entry.
std::map<std::string, LimitOverride> limits_from_json(const nlohmann::ordered_json& problem,
                                                      const std::string& source);

/// The constraints with their real limits that a trajectory document states: the model's limits
/// with the "problem" block's overrides, its ZMP and clearance options (what `safeplan eval`,
/// `bound` and `verify` check).
std::vector<Constraint> document_constraints(const TrajectoryDocument& doc,
                                             const ModelWithKernels& mk, const std::string& source);

/// The start and end targets of a "problem" block (unset when absent).
PoseTarget pose_target_from_json(const nlohmann::ordered_json& problem, const char* key,
                                 const std::string& source);

}  // namespace safemotion::planner
