#include "runtime/experiments/stick_kinematics.hpp"

#include "frontend/newton_euler.hpp"

namespace safemotion::experiments {

Posture posture(const Model& model, const std::vector<double>& q) {
  Posture p;
  Transform<double> pose;  // root_T_body i
  p.bodies.push_back(pose);
  p.coms.push_back(pose * model.bodies[0].com);
  for (int i = 1; i <= model.nq(); ++i) {
    pose = pose * joint_motion(model.joints[i - 1], q[i - 1]);
    p.bodies.push_back(pose);
    p.joints.push_back(pose.pos);
    p.coms.push_back(pose * model.bodies[i].com);
  }
  p.tip = pose * model.tip_placement;
  return p;
}

size_t heaviest_body(const Model& model) {
  size_t heaviest = 0;
  for (size_t i = 1; i < model.bodies.size(); ++i)
    if (model.bodies[i].mass > model.bodies[heaviest].mass) heaviest = i;
  return heaviest;
}

StickFrame stick_frame(const Model& model, const Posture& posture, double heel, double toe) {
  auto xz = [](const Vec3<double>& v) { return Point2{v[0], v[2]}; };
  StickFrame f;
  f.chain.push_back({0.0, 0.0});
  for (const Vec3<double>& j : posture.joints) f.chain.push_back(xz(j));
  f.chain.push_back(xz(posture.tip.pos));
  f.hip = static_cast<size_t>(model.nq() / 2);
  f.stance_heel = {heel, 0.0};
  f.stance_toe = {toe, 0.0};
  f.swing_heel = xz(posture.tip * Vec3<double>(heel, 0.0, 0.0));
  f.swing_toe = xz(posture.tip * Vec3<double>(toe, 0.0, 0.0));
  const size_t heaviest = heaviest_body(model);
  f.trunk_base = heaviest == 0 ? Point2{0.0, 0.0} : xz(posture.joints[heaviest - 1]);
  f.trunk_com = xz(posture.coms[heaviest]);
  return f;
}

}  // namespace safemotion::experiments
