#include "runtime/cli/figure_commands.hpp"

#include <iostream>
#include <memory>

#include "runtime/experiments/step_history.hpp"
#include "runtime/experiments/stick_figure.hpp"
#include "runtime/experiments/view.hpp"
#include "runtime/experiments/walk_map.hpp"
#include "runtime/experiments/zmp_enclosure.hpp"
#include "runtime/experiments/zmp_history.hpp"
#include "runtime/kernels/kernel_set.hpp"

namespace safemotion::experiments {

namespace {

/// The options zmp-history and step-history share: a classical and a safe plan, drawn with the
/// grid, intervals and bounds of their files unless given.
template <class Options>
void add_plan_pair_options(CLI::App* cmd, Options& o) {
  cmd->add_option("--classical", o.classical, "classical plan (trajectory file)");
  cmd->add_option("--safe", o.safe, "safe plan (trajectory file)");
  cmd->add_option("-o", o.output_dir, "write NAME.{dat,md,gp,png,svg} here");
  cmd->add_option("--name", o.name, "output file stem")->capture_default_str();
  cmd->add_option("--samples", o.samples, "dense samples per curve")
      ->capture_default_str()
      ->check(CLI::Range(2, 1 << 22));
  cmd->add_option("--grid", o.grid, "grid points N (default: the classical file's)")
      ->check(CLI::Range(1, 1 << 16));
  cmd->add_option("--intervals", o.intervals, "intervals K (default: the safe file's)")
      ->check(CLI::Range(1, 1 << 16));
  cmd->add_option("--splits", o.splits, "N_b (default: the safe file's)")
      ->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--form", o.form, "inclusion form of the boxes (default: the safe file's)")
      ->check(CLI::IsMember({"natural", "centered", "taylor"}));
  cmd->add_option("--order", o.order, "Taylor order for --form taylor")
      ->check(CLI::Range(1, kMaxTaylorOrder));
}

/// The options view and walk-map share: the scene's instants per step and its ZMP boxes.
void add_scene_options(CLI::App* cmd, ViewSettings& s) {
  cmd->add_option("--samples", s.samples, "instants per step, both ends included")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--box-splits", s.box_splits,
                  "ZMP boxes: sub-intervals per certificate interval, at least")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 16));
}

}  // namespace

Command add_zmp_history_experiment(CLI::App& experiment) {
  auto o = std::make_shared<ZmpHistoryOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "zmp-history",
      "figures 2 and 5: the ZMP of a classical plan (grid nodes) and a safe plan (interval boxes)");
  add_plan_pair_options(cmd, *o);
  return {cmd, [o] { return run_zmp_history(*o, std::cout); }};
}

Command add_step_history_experiment(CLI::App& experiment) {
  auto o = std::make_shared<StepHistoryOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "step-history",
      "the physical step: swing-sole height, normal force, friction ratio and ZMP of a classical "
      "plan (grid nodes) and a safe plan (interval boxes)");
  add_plan_pair_options(cmd, *o);
  return {cmd, [o] { return run_step_history(*o, std::cout); }};
}

Command add_zmp_enclosure_experiment(CLI::App& experiment) {
  auto o = std::make_shared<ZmpEnclosureOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "zmp-enclosure", "figure 4: the ZMP enclosure over K intervals for several N_b and forms");
  cmd->add_option("--trajectory", o->trajectory, "trajectory file (JSON)")->capture_default_str();
  cmd->add_option("-o", o->output_dir, "write NAME.{dat,md,gp,png,svg} here");
  cmd->add_option("--name", o->name, "output file stem")->capture_default_str();
  cmd->add_option("--intervals", o->intervals, "intervals K")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--splits", o->splits, "N_b values, e.g. 1,4,16,128")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--forms", o->forms, "forms (natural,centered,taylor2,...; default: all)")
      ->delimiter(',');
  cmd->add_option("--samples", o->samples, "dense samples of the ZMP")
      ->capture_default_str()
      ->check(CLI::Range(2, 1 << 22));
  cmd->add_option("--reference-splits", o->reference_splits, "sub-intervals of the actual widths")
      ->capture_default_str()
      ->check(CLI::Range(16, 1 << 20));
  return {cmd, [o] { return run_zmp_enclosure(*o, std::cout); }};
}

Command add_stick_experiment(CLI::App& experiment) {
  auto o = std::make_shared<StickOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "stick", "figures 3, 6 and 7: the motions as stick figures (filmstrip and animated SVG)");
  cmd->add_option("--trajectory", o->trajectories, "trajectory file (one row each; repeat)")
      ->required();
  cmd->add_option("--label", o->labels, "a label per --trajectory (default: its method)");
  cmd->add_option("-o", o->output_dir, "write NAME.{dat,md,gp,png,svg}, NAME_animated.svg here");
  cmd->add_option("--name", o->name, "output file stem")->capture_default_str();
  cmd->add_option("--frames", o->frames, "filmstrip frames per motion")
      ->capture_default_str()
      ->check(CLI::Range(2, 64));
  cmd->add_option("--keyframes", o->keyframes, "animation key frames per motion")
      ->capture_default_str()
      ->check(CLI::Range(2, 2000));
  cmd->add_option("--slowdown", o->slowdown, "animation: times slower than real time")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1000.0));
  return {cmd, [o] { return run_stick(*o, std::cout); }};
}

Command add_view_experiment(CLI::App& experiment) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "view",
      "the motion in 3-D in the browser: one self-contained HTML file (WebGL, no network) with "
      "the robot's links, the soles, the ZMP path and its certified boxes, a time slider and "
      "play; drag to orbit, wheel to zoom");
  cmd->footer(
      "FILE is a trajectory document or a walk document (\"format\": \"safemotion-walk/1\": "
      "\"steps\", one trajectory document each, and \"placements\", the world pose of each "
      "step's root frame; without placements each step starts where the previous one's tip "
      "ends). The page's URL fragment #t=SECONDS (or #t=PERCENT%), &az=DEG, &el=DEG, &zoom=F "
      "chooses the instant and the camera. Example:\n"
      "  safeplan experiment view step.json -o step.html && chromium step.html");
  cmd->add_option("FILE", o->input, "trajectory or walk document (JSON)")->required();
  cmd->add_option("-o", o->output, "the page to write (HTML)")->required();
  add_scene_options(cmd, o->settings);
  return {cmd, [o] { return run_view(*o, std::cout); }};
}

Command add_walk_map_experiment(CLI::App& experiment) {
  auto o = std::make_shared<WalkMapOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "walk-map",
      "a walk seen from above (stance soles, swing sole, ZMP path and its guaranteed boxes) and "
      "the smallest margin of each family of rows per step, bounded again over each whole step");
  cmd->footer(
      "FILE is a walk document (safeplan plan of a problem with a walk block) or a trajectory "
      "document. Writes NAME.{dat,md,gp,png,svg} (the map) and NAME_margins.{dat,gp,png,svg} "
      "into DIR, all or nothing. Example:\n"
      "  safeplan plan models/hoap3/walk.yaml -o walk.json\n"
      "  safeplan experiment walk-map walk.json -o out/walk");
  cmd->add_option("FILE", o->input, "walk or trajectory document (JSON)")->required();
  cmd->add_option("-o", o->output_dir, "write the figures here")->required();
  cmd->add_option("--name", o->name, "output file stem")->capture_default_str();
  add_scene_options(cmd, o->settings);
  cmd->add_option("--splits", o->splits, "margins: sub-intervals of each step bounded")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 20));
  return {cmd, [o] { return run_walk_map(*o, std::cout); }};
}

}  // namespace safemotion::experiments
