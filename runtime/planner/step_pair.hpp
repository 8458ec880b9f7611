// Two steps of a turning walk solved as one program (docs/WALK.md): step A on one sole, then
// step B on the other, B starting in A's end posture and ending in A's start posture. Those
// postures are variables of both (JoinedNlp shares them), so the gait repeats A, B, A, B, ...
// with the positions continuous to the bit and the velocities zero at every exchange (both are
// rest to rest), and every row of both steps is held by the same solve. A turn cannot come from
// the mirror image of one step (the image of a left turn turns right): it needs two steps whose
// postures at the exchanges are unknowns of both.
#pragma once

#include <utility>

#include "runtime/planner/plan.hpp"

namespace safemotion::planner {

struct StepPairResult {
  PlanResult a, b;     // each certified on its own chain (certify_given), when solved
  SolveOutcome solve;  // the joined safe solve (solve.x: the joined variables, a START below)
  std::optional<SolveOutcome> classical_start;
  std::string message;  // why there is no pair, when the solve failed
};

/// Solves A (on MA) and B (on MB) together. Both must be rest-to-rest steps without cyclic
/// conditions on chains with the same joints (InternalError otherwise); A's targets place the
/// feet, B's ends are A's postures. START: the safe solve begins there, without a classical
/// start (the joined variables of another pair of the same shape: a smaller turn's solve.x);
/// otherwise at A's and B's initial guesses. Throws UserError as plan().
StepPairResult plan_step_pair(const Problem& a, const ModelWithKernels& ma, const Problem& b,
                              const ModelWithKernels& mb, const PlanOptions& options,
                              const std::vector<double>* start = nullptr);

}  // namespace safemotion::planner
