// The tip's pose in the root frame at joint values q, by the Newton-Euler code's own joint
// transforms (frontend/newton_euler.hpp: joint_motion), for the checks that need a pose without
// kernels (the mirror signs, where a walk's next stance sole is).
#pragma once

#include <vector>

#include "frontend/newton_euler.hpp"

namespace safemotion {

inline Transform<double> chain_tip_pose(const Model& model, const std::vector<double>& q) {
  Transform<double> pose;
  for (int i = 0; i < model.nq(); ++i)
    pose = pose * joint_motion(model.joints[static_cast<size_t>(i)], q[static_cast<size_t>(i)]);
  return pose * model.tip_placement;
}

}  // namespace safemotion
