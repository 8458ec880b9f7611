// From a Problem and its model to the pieces of the NLP: joint-limit overrides, the constraint
// options, the planning margin, the NLP spec; and the "problem" block of a trajectory file,
// written by the planner and read back by `safeplan verify`.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "frontend/model.hpp"
#include "runtime/bound/constraints.hpp"
#include "runtime/kernels/model_kernels.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/nlp.hpp"
#include "runtime/problem/problem.hpp"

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

/// The normal-force minimum in newtons: BOUND (a fraction of MODEL's weight, or newtons), or
/// kDefaultNormalMin when the problem names none.
double normal_force_minimum(const std::optional<ForceBound>& bound, const Model& model);

/// The constraint options a problem states (ZMP range and form with its normal-force minimum,
/// clearance) for MODEL.
ConstraintOptions problem_constraint_options(const Problem& problem, const Model& model);

/// Every chain joint of MODEL has a velocity and an effort limit > 0 when OPTIONS asks for those
/// rows (a URDF's velocity="0" or effort="0" means "not given": the problem file must give it);
/// a UserError naming the URDF and the joint's <limit> otherwise. Needs no kernels, so a command
/// can refuse before compiling them.
void check_stated_limits(const Model& model, const ConstraintOptions& options);

/// What every constraint set must satisfy before it is planned, certified, evaluated or bounded
/// (each a UserError naming SOURCE, or the URDF, and the key):
///  - check_stated_limits;
///  - a model with torque or balance rows has a total mass > 0;
///  - DEGREE >= 2 when any row depends on q'' (torque, ZMP, contact): q' of a degree-1 spline jumps
///    at its knots and q'' is impulsive there, which no bound of q'' on the pieces sees.
/// DEGREE_KEY names the spline degree in SOURCE ("trajectory.degree", "spline.degree").
void check_constraint_set(const std::vector<Constraint>& constraints, const Model& model,
                          const KernelSet& kernels, const ConstraintOptions& options, int degree,
                          const std::string& source, const std::string& degree_key);

/// SHA-256 of the canonical text of CONSTRAINTS (each row's name, kind, terms, offset and limit,
/// exact hex) and of the end conditions PROBLEM (a trajectory file's "problem" block) states
/// (cyclic, rest, rest_acceleration): what a certificate was made for. It detects an edited or
/// mismatched file, not a forged one: anyone can compute it.
std::string constraint_set_hash(const std::vector<Constraint>& constraints,
                                const nlohmann::ordered_json& problem);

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

/// The solver's program for PROBLEM on MK with METHOD's discretisation, as plan() builds it: the
/// rows with the real limits (checked as a plan's are), tightened by the margin, those KEEP
/// accepts (every row when KEEP is empty), and the boundary equalities. Throws UserError as
/// plan(). (For the steps a walk solves together: plan.cpp's image, step_pair.cpp.)
std::unique_ptr<PlannerNlp> planning_nlp(const Problem& problem, const ModelWithKernels& mk,
                                         MethodKind method,
                                         const std::function<bool(const Constraint&)>& keep = {});

/// The trajectory file's "problem" block: zmp {x, y, form}, contact {normal_min (newtons)},
/// clearance, limits {NAME | all:
/// {lower, upper, velocity, effort}}, start and end targets, duration bounds, cyclic mode
/// (mirror, periodic, none), rest and rest_acceleration (booleans), spline size, source. Readable
/// by constraint_options (trajectory_report.hpp) and limits_from_json.
nlohmann::ordered_json problem_json(const Problem& problem, const Model& model);

/// The limit overrides of a "problem" block (its "limits" key, "all" for every joint, as the
/// "*" entry; none when absent). Throws
/// UserError naming SOURCE and the key on a malformed entry.
std::map<std::string, LimitOverride> limits_from_json(const nlohmann::ordered_json& problem,
                                                      const std::string& source);

/// The constraints of a trajectory document, with their real limits.
struct DocumentConstraints {
  /// What the file states: the URDF's limits with the "problem" block's overrides, its ZMP,
  /// contact and clearance options. The certificate in the file was made for these.
  std::vector<Constraint> stated;
  /// The same rows with no limit looser than the robot's: each override (and the normal-force
  /// minimum) may only tighten the URDF's limits (and kDefaultNormalMin). What eval, bound and
  /// verify check.
  std::vector<Constraint> checked;
  /// One line for each override that would loosen a limit (verify fails on any).
  std::vector<std::string> loosened;
  ConstraintOptions options;       // of the checked rows
  nlohmann::ordered_json problem;  // the "problem" block they come from (for the hash)
};

/// The constraints a trajectory document states and those checked for it (see above); runs
/// check_constraint_set with the spline's degree. A zmp.y bound on a planar chain is a UserError.
/// WALK_STEP: DOC is a step of a walk document whose structure and continuity the caller checks
/// (check_walk_structure, walk_continuity), so a turning walk's exchange_ends may give its
/// clearance rows the ground band; stated by any other document, exchange_ends is reported as
/// loosened and its rows are checked without the band.
DocumentConstraints document_constraints(const TrajectoryDocument& doc, const ModelWithKernels& mk,
                                         const std::string& source, bool walk_step = false);

/// The constraints PROBLEM (a problem file the user trusts) states for the document's
/// trajectory (read from SOURCE): stated and checked are the same, nothing is loosened. Throws
/// UserError naming the problem file when its model is not the document's.
DocumentConstraints problem_document_constraints(const Problem& problem,
                                                 const TrajectoryDocument& doc,
                                                 const ModelWithKernels& mk,
                                                 const std::string& source);

/// The start and end targets of a "problem" block (unset when absent).
PoseTarget pose_target_from_json(const nlohmann::ordered_json& problem, const char* key,
                                 const std::string& source);

}  // namespace safemotion::planner
