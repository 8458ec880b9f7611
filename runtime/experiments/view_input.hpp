// What `safeplan experiment view` reads: a trajectory document (one step, its root frame placed at
// the world origin), or a walk document (docs/DESIGN.md, section 9) whose every step is a
// complete trajectory document, each placed in the world:
//
//   {"format": "safemotion-walk/1",
//    "steps": [TRAJECTORY_DOCUMENT, ...],  // step k's model.root is its stance sole
//    "placements": [{"stance": LINK, "xyz": [x, y, z], "rpy": [roll, pitch, yaw]}, ...],
//    ...}                                  // other keys: not read here
//
// placements[k] is the world pose of step k's root frame (world z = 0 is the ground; rpy as in
// URDF, default 0; stance, when given, must be step k's model.root). Without "placements" each
// step's root frame is put where the previous step's tip frame ends (the first at the origin),
// the chain of footholds the steps themselves describe. Step k starts when step k-1 ends.
// The URDF path of every step is relative to the walk document's folder.
#pragma once

#include <string>
#include <vector>

#include "frontend/spatial.hpp"
#include "runtime/experiments/experiment_files.hpp"

namespace safemotion::experiments {

inline constexpr const char* kWalkFormat = "safemotion-walk/1";

struct ViewStep {
  ExperimentTrajectory t;          // t.file names it: "walk.json: steps[2]", or the file
  Transform<double> world_T_root;  // where its root (stance sole) frame is
  double start = 0.0;              // seconds from the start of the whole motion
};

struct ViewInput {
  std::string file;
  bool walk = false;  // a walk document (else a trajectory document)
  std::vector<ViewStep> steps;
  double duration() const;
};

/// Reads FILE, either format, with each step's model and kernels (NEEDS: which parts beyond the
/// values). Throws UserError naming the file and the element ("walk.json: placements[2].xyz:
/// expected 3 finite numbers, got ...").
ViewInput read_view_input(const std::string& file, const KernelNeeds& needs = {});

}  // namespace safemotion::experiments
