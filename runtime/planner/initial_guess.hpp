// The planner's random initial guess, repeatable from a seed.
//
// Random numbers: std::mt19937_64(seed) (its sequence is fixed by the C++ standard), each
// uniform u = (next() >> 11) * 2^-53 in [0, 1), drawn in this order:
//   1. T ~ U[lo + (hi - lo)/3, lo + 2 (hi - lo)/3], the middle third of the duration bounds;
//   2. attempts (at most 16): a posture c_i ~ U[mid_i - w_i/4, mid_i + w_i/4], the middle half
//      of joint i's position range (U[-0.5, 0.5] rad without limits), joint by joint; it is
//      projected by damped minimum-norm Gauss-Newton onto
//        - the start-pose equalities (so the initial posture is exactly where the swing foot
//          must start; a swing sole flat on the ground at the start counts as z in the middle
//          of its band, pitch and roll 0), and
//        - a centred static ZMP: zmp(c) + zmp(mirror(c)) = 2 * centre of the ZMP range (the zmp
//          block's, else the stance sole's extent), per axis with one (under mirror and
//          periodic the end posture is mirror(c), so the start and end quasi-static ZMPs
//          straddle the centre; without a cyclic condition zmp(c) = centre);
//      the first attempt whose projection converges inside the joint limits is taken; if none
//      does, the last attempt's random posture is used unprojected;
//   3. noise: every free control point after the first of each joint, joint by joint in X
//      order, gets U[-0.05, 0.05] rad.
// Free control points: P[i][j] = c_i + (j / (n - 1)) (e_i - c_i) + noise, a blend from the start
// posture c to the end posture e (P[i][0] = c_i exactly; under the mirror and periodic
// conditions e = mirror(c) and P[i][n-1] = e_i by construction); the fixed ones follow from the
// cyclic map (rest: P[i][1] = c_i, ...). Without a cyclic condition e is mirror(c) projected
// the same way onto the end's pose targets and a centred static ZMP (no random numbers drawn),
// or c when there are none or the projection fails.
#pragma once

#include <cstdint>
#include <vector>

#include "frontend/model.hpp"
#include "runtime/planner/nlp.hpp"
#include "runtime/problem/problem.hpp"

namespace safemotion::planner {

/// The initial X for NLP (built for PROBLEM on MODEL) from SEED.
std::vector<double> initial_guess(const PlannerNlp& nlp, const Model& model, const Problem& problem,
                                  std::uint64_t seed);

}  // namespace safemotion::planner
