// The paper's 5 cm step on the HOAP-3 sagittal chain (section V), built in code for the planner
// tests and the figures tool.
#pragma once

#include <string>

#include "runtime/kernels/model_kernels.hpp"
#include "runtime/problem/problem.hpp"

namespace safemotion::planner::testing {

/// Stance l_sole (root), swing r_sole (tip), --plane sagittal; the swing sole from 5 cm behind
/// to 5 cm in front of the stance sole, flat on the ground; ZMP in [-0.04, 0.068] m
/// (ratio-free); URDF limits; cyclic mirror; degree 3, 4 control points; T in [0.1, 5] s for
/// the time cost and [1, 5] s for the energy cost. (With the URDF limits the shortest step
/// within T >= 0.1 is T = 0.1 itself; with T >= 0.1 the energy tends to a nearly passive fall
/// with T = 0.1 and E ~ 1.5e-5, on which L-BFGS needs hundreds of iterations.)
inline Problem step_problem(MethodKind method, CostKind cost, double step = 0.05) {
  Problem p;
  p.source = "step_problem";
  p.model.urdf = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/hoap3.urdf";
  p.model.root = "l_sole";
  p.model.tip = "r_sole";
  p.model.plane = "sagittal";
  p.start.x = -step;
  p.start.z = 0.0;
  p.start.pitch = 0.0;
  p.end.x = step;
  p.end.z = 0.0;
  p.end.pitch = 0.0;
  p.zmp_x = std::make_pair(-0.04, 0.068);
  p.zmp_ratio_free = true;
  p.cost = cost;
  if (cost == CostKind::Energy) p.duration = {1.0, 5.0};
  p.discretisation.method = method;
  return p;
}

inline ModelWithKernels step_model(const Problem& p) {
  return load_model_with_kernels(p.model, ".", p.source, shipped_kernels());
}

}  // namespace safemotion::planner::testing
