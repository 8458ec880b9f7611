// The paper's figures 3, 6 and 7 (`safeplan experiment stick`): the planned motions drawn as stick
// figures in the sagittal x-z plane of the stance sole: a filmstrip (N frames evenly spaced in
// time, side by side, one row per motion; PNG and SVG by gnuplot) and an animated SVG (SMIL, one
// figure per motion, side by side, each at its own duration times a slow-down factor). Each frame
// shows the ground, the stance sole and the swing sole (both spanning the ZMP bounds of the file,
// the foot's length), the leg chain through every joint, the trunk (the heaviest body, from its
// frame origin to its centre of mass) and the ZMP on the ground.
//
// Outputs in output_dir: NAME.dat (gnuplot blocks, described in its header), NAME.md (per motion:
// duration, swing-sole height, ZMP range), NAME.gp, NAME.png, NAME.svg, NAME_animated.svg.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "runtime/experiments/stick_kinematics.hpp"

namespace safemotion::experiments {

struct StickOptions {
  std::vector<std::string> trajectories;  // one row (and one animated figure) each
  std::vector<std::string> labels;        // one per trajectory, or none (then the method)
  std::string output_dir;
  std::string name = "stick";
  int frames = 8;         // filmstrip frames per motion
  int keyframes = 61;     // animation key frames per motion
  double slowdown = 4.0;  // the animation plays this many times slower than real time
};

int run_stick(const StickOptions& options, std::ostream& out);

/// One motion, sampled: its label, duration and frames at evenly spaced s in [0, 1].
struct StickMotion {
  std::string label;
  double duration = 0.0;
  std::vector<StickFrame> frames;
};

/// The animated SVG (SMIL) of MOTIONS (their key frames), side by side; each loops over its own
/// duration times SLOWDOWN.
std::string animated_svg(const std::vector<StickMotion>& motions, double slowdown);

}  // namespace safemotion::experiments
