// What the 3-D view (`safeplan experiment view`) draws, computed here so that the page only
// draws and interpolates: the scene as JSON, every length in metres in the world frame (z up,
// z = 0 the ground), rounded to 10 micrometres and times to a microsecond, so that the same input
// gives the same bytes.
//
//   {"format": "safemotion-view/1", "source": FILE, "walk": BOOL, "duration": SECONDS,
//    "samples": N,
//    "steps": [{"name", "root", "tip", "method", "certified" (null without a certificate),
//               "planar" (a sagittal chain: the ZMP has an x only, drawn at y = 0),
//               "start", "duration" (seconds),
//               "stance_sole": [[x, y, z], ...],
//               "soles_assumed" (no contact.sole / swing.sole in the file: a rectangle 6 cm
//                                wide along the ZMP x range, or 10 cm long without one),
//               "trunk_body": I, "trunk_half": [hx, hy, hz] (the heaviest body's box, from
//                                 its joints to its centre of mass, along its axes),
//               "boxes": {"setting": TEXT, "items": [{"from", "to", "corners": [[x, y, z] x 4]
//                          or null when unbounded}]}          (only with a certificate),
//               "frames": {"t": [...],                          // N instants, both ends
//                          "chain": [[x, y, z, ...], ...],      // root, every body origin, tip
//                          "trunk": [[cx, cy, cz, r00, r01, ..., r22], ...],  // centre, rotation
//                          "swing": [[x, y, z, ...], ...],      // the swing sole's corners
//                          "zmp": [[x, y, z], ...]}}, ...]}
//
// The chain's points are body origins from posture() (stick_kinematics.hpp), so the view and the
// dynamics share their geometry; the ZMP is the double kernel's (as zmp-history samples it); the
// boxes are the guaranteed enclosures of the ZMP over each of the certificate's intervals, with
// its form and at least box_splits sub-intervals (IntervalBounder::uniform, as zmp-history draws
// them): the certificate's sole rows bound the ZMP's distance to the sole's edges (free of the
// ratio -n / f_z), not its coordinates, and the ratio needs finer splits to be bounded tightly
// (the 3-D step's Taylor-4 boxes are unbounded with its 8, within 0.2 mm of the 1024-split ones
// with 64).
#pragma once

#include <nlohmann/json.hpp>

#include "runtime/experiments/view_input.hpp"

namespace safemotion::experiments {

struct ViewSettings {
  int samples = 200;    // instants per step (>= 2), both ends included
  int box_splits = 64;  // the ZMP boxes' sub-intervals per interval, at least
};

nlohmann::ordered_json view_scene(const ViewInput& input, const ViewSettings& settings);

}  // namespace safemotion::experiments
