// A walk seen from above, and how close each of its steps comes to each limit (`safeplan
// experiment walk-map FILE -o DIR`): FILE is a walk document or a trajectory document
// (view_input.hpp reads both and places every step in the world).
//
// NAME.png/.svg, the map: every stance sole where its step stands (numbered), the swing sole
// where the walk's first step lifts it and its last step sets it down, the ZMP path of every
// step and the guaranteed box of the ZMP over each interval of its certificate (as the 3-D view
// computes them: view_scene.hpp), all on the ground plane, x forward and y to the left, one
// metre the same length on both axes.
//
// NAME_margins.png/.svg: for each family of rows (joint position, velocity, torque, ZMP,
// normal force, friction, swing-sole clearance, lift), the smallest margin of each step, limit
// minus a guaranteed upper bound of the row over the whole step. The bounds are recomputed here
// by planner::fine_bounds on the rows rebuilt from the step's problem block (limits never looser
// than the URDF's: planner::document_constraints; 1,024 sub-intervals unless --splits says, the
// Taylor form where the kernels have it), not copied from the file's certificate, so a
// certificate's numbers are not taken on trust (which rows the block states is verify's business);
// a negative margin is a broken row, drawn red, and one that cannot be bounded is drawn as broken.
//
// NAME.dat and NAME_margins.dat hold their data (each header says which block is which), NAME.md
// the margins as a table with the row that sets each, NAME.gp and NAME_margins.gp the scripts.
#pragma once

#include <iosfwd>
#include <string>

#include "runtime/experiments/view_scene.hpp"

namespace safemotion::experiments {

struct WalkMapOptions {
  std::string input;       // walk or trajectory document
  std::string output_dir;  // required
  std::string name = "walk_map";
  ViewSettings settings;  // the scene's samples per step and ZMP boxes, as the 3-D view's
  int splits = 1024;      // the margins' bounds: uniform sub-intervals of each step (as verify's)
};

/// Writes the outputs (all or nothing) and prints the margins table to OUT. Throws UserError on
/// a bad file or option, before anything is written.
int run_walk_map(const WalkMapOptions& options, std::ostream& out);

}  // namespace safemotion::experiments
