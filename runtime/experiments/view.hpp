// The motion in 3-D in the browser (`safeplan experiment view FILE -o PAGE.html`): one
// self-contained HTML file (no network at view time: hand-written WebGL, view_page.html) that
// shows the chain's links as cylinders between the body frames' origins, a sphere at every joint
// and a box for the trunk (the heaviest body), the stance and swing soles, the ground grid, the
// ZMP path on the ground and, when the file has a certificate, the guaranteed box of the ZMP over
// each of its intervals; with a time slider, play and pause, orbit (drag) and zoom (wheel).
// FILE is a trajectory document or a walk document of several (view_input.hpp); the poses are
// computed here (view_scene.hpp) and embedded, and the same FILE gives the same bytes.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "runtime/experiments/view_scene.hpp"

namespace safemotion::experiments {

struct ViewOptions {
  std::string input;   // trajectory or walk document
  std::string output;  // the page
  ViewSettings settings;
};

/// Writes the page atomically (never a partial file) and prints what it shows to OUT. Throws
/// UserError on a bad file or option, before anything is written.
int run_view(const ViewOptions& options, std::ostream& out);

/// The page of SCENE (view_scene.hpp) titled TITLE: the template with both filled in, the scene
/// as JSON that cannot close its <script> element.
std::string view_html(const nlohmann::ordered_json& scene, const std::string& title);

}  // namespace safemotion::experiments
