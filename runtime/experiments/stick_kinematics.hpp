// The chain's posture for drawing: every body frame's pose and origin (the joints, in chain
// order), the tip, each body's centre of mass, in the root (stance sole) frame, by the same joint
// transforms as the Newton-Euler code (frontend/newton_euler.hpp: joint_motion), so the drawing and
// the dynamics cannot disagree about the geometry.
#pragma once

#include <vector>

#include "frontend/model.hpp"

namespace safemotion::experiments {

struct Posture {
  std::vector<Transform<double>> bodies;  // root_T_body i (i = 0..n; body 0 is the root's)
  std::vector<Vec3<double>> joints;       // origin of body i (i = 1..n): joint i-1's position
  Transform<double> tip;                  // root_T_tip
  std::vector<Vec3<double>> coms;         // centre of mass of body i (i = 0..n)
};

/// The posture at joint values Q (model.nq() of them).
Posture posture(const Model& model, const std::vector<double>& q);

/// The heaviest body (the trunk of a leg chain; the first of equals): what the figures draw as
/// the trunk.
size_t heaviest_body(const Model& model);

/// A point of the sagittal x-z plane of the root frame.
struct Point2 {
  double x = 0.0, z = 0.0;
};

/// What a stick figure draws at one instant, projected onto the x-z plane.
struct StickFrame {
  double t = 0.0, s = 0.0;
  std::vector<Point2> chain;  // root origin, the joints, the tip origin
  size_t hip = 0;  // chain[0..hip]: the stance leg (root to the middle joint); chain[hip..]: swing
  Point2 stance_heel, stance_toe, swing_heel, swing_toe;  // the soles
  Point2 trunk_base, trunk_com;  // the heaviest body: its frame origin and centre of mass
  double zmp = 0.0;              // ZMP x on the ground
};

/// The stick frame of POSTURE, with the soles spanning [HEEL, TOE] along each sole's x axis.
StickFrame stick_frame(const Model& model, const Posture& posture, double heel, double toe);

}  // namespace safemotion::experiments
