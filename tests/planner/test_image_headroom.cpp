// The headroom a walk's step 1 is solved again with when its mirror image breaks rows on the
// other sole (runtime/planner/walk.hpp, image_headroom): each broken torque or velocity row
// tightens the mirrored joint's limit by kHeadroomFactor times its excess, a broken ZMP row
// shrinks the stance sole (and a range row its range), anything else gives the uniform headroom,
// which never loosens a limit already lowered, and headroom adds up over solves.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frontend/chain_builder.hpp"
#include "frontend/mirror_pairs.hpp"
#include "frontend/urdf_loader.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/planner/walk.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

/// The HOAP-3's 12-joint legs from the left sole to the right.
const Model& legs() {
  static const Model m = [] {
    ChainOptions options;
    options.root = "l_sole";
    options.tip = "r_sole";
    return build_chain(load_urdf(std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3/hoap3.urdf"),
                       options);
  }();
  return m;
}

double effort(const Problem& p, const std::string& joint) {
  for (const ChainJoint& j : apply_limit_overrides(legs(), p.limits, p.source).joints)
    if (j.name == joint) return j.limits.effort;
  ADD_FAILURE() << "no joint " << joint;
  return 0.0;
}

Problem step() {
  Problem p;
  p.source = "walk.yaml";
  p.sole = {{-0.04, -0.0315}, {0.068, -0.0315}, {0.068, 0.0415}, {-0.04, 0.0415}};
  return p;
}

/// An image certified on the other sole whose rows ROWS (name, kind) were broken by EXCESS.
PlanResult image(const std::vector<std::pair<std::string, std::string>>& rows,
                 const std::vector<double>& excess) {
  PlanResult r;
  Certificate c;
  for (size_t i = 0; i < rows.size(); ++i) {
    Constraint row;
    row.name = rows[i].first;
    row.kind = rows[i].second;
    row.limit = 1.0;
    r.constraints.push_back(row);
    CertificateEntry e;
    e.constraint = static_cast<int>(i);
    e.limit = 1.0;
    e.bound = 1.0 + excess[i];
    c.entries.push_back(e);
  }
  c.failure = "a row is broken";
  r.certificate = c;
  return r;
}

MirrorPairing pairing() { return problem_mirror_pairing(step(), legs()); }

TEST(ImageHeadroom, ABrokenTorqueTightensTheMirroredJointOnly) {
  const Problem before = step();
  Json headroom = Json::object();
  std::string broke;
  const Problem after =
      image_headroom(before, legs(), pairing(), image({{"torque_min[r_knee]", "torque"}}, {0.03}),
                     false, headroom, broke);
  EXPECT_NEAR(effort(after, "l_knee"), effort(before, "l_knee") - kHeadroomFactor * 0.03, 1e-12);
  EXPECT_EQ(effort(after, "r_knee"), effort(before, "r_knee"));
  EXPECT_EQ(effort(after, "l_ankle_roll"), effort(before, "l_ankle_roll"));
  EXPECT_EQ(after.sole, before.sole);
  EXPECT_NE(broke.find("torque_min[r_knee] by 0.03"), std::string::npos) << broke;
  EXPECT_TRUE(headroom["limits"].contains("l_knee")) << headroom.dump();
}

TEST(ImageHeadroom, TheSpreadLowersEveryOtherTorqueAndAZmpRowShrinksTheSole) {
  const Problem before = step();
  Json headroom = Json::object();
  std::string broke;
  const Problem after = image_headroom(
      before, legs(), pairing(),
      image({{"torque_max[l_hip_pitch]", "torque"}, {"zmp_sole[2]", "zmp"}}, {0.05, 0.004}), true,
      headroom, broke);
  EXPECT_NEAR(effort(after, "r_hip_pitch"), effort(before, "r_hip_pitch") - 0.1, 1e-12);
  EXPECT_NEAR(effort(after, "l_knee"), effort(before, "l_knee") * (1.0 - kHeadroomSpread), 1e-12);
  EXPECT_NE(after.sole, before.sole);
  EXPECT_DOUBLE_EQ(headroom.value("sole", 0.0), kHeadroomSole);
  EXPECT_DOUBLE_EQ(headroom.value("spread", 0.0), kHeadroomSpread);
  // A corner kHeadroomSole further in, on both axes of this rectangle.
  EXPECT_NEAR(after.sole[0].first, before.sole[0].first + kHeadroomSole, 1e-12);
  EXPECT_NEAR(after.sole[0].second, before.sole[0].second + kHeadroomSole, 1e-12);
}

TEST(ImageHeadroom, HeadroomAddsUpOverSolves) {
  const Problem before = step();
  Json headroom = Json::object();
  std::string broke;
  const Problem once =
      image_headroom(before, legs(), pairing(), image({{"qd_max[r_knee]", "velocity"}}, {0.1}),
                     false, headroom, broke);
  const Problem twice =
      image_headroom(once, legs(), pairing(), image({{"qd_min[r_knee]", "velocity"}}, {0.1}), false,
                     headroom, broke);
  double real = 0.0, now = 0.0;
  for (const ChainJoint& j : legs().joints)
    if (j.name == "l_knee") real = j.limits.velocity;
  for (const ChainJoint& j : apply_limit_overrides(legs(), twice.limits, twice.source).joints)
    if (j.name == "l_knee") now = j.limits.velocity;
  EXPECT_NEAR(now, real - 2 * kHeadroomFactor * 0.1, 1e-12);
}

TEST(ImageHeadroom, TheUniformHeadroomNeverLoosensALimitAlreadyLowered) {
  const Problem before = step();
  Json headroom = Json::object();
  std::string broke;
  // The knee's row first (lowered by 1 N m), then a row only the uniform headroom answers.
  const Problem after = image_headroom(
      before, legs(), pairing(),
      image({{"torque_min[r_knee]", "torque"}, {"swing_corner[0]", "clearance"}}, {0.5, 0.01}),
      false, headroom, broke);
  EXPECT_NEAR(effort(after, "l_knee"), effort(before, "l_knee") - 1.0, 1e-12);
  EXPECT_NEAR(effort(after, "r_knee"), effort(before, "r_knee") * (1.0 - kHeadroomEffort), 1e-12);
}

TEST(ImageHeadroom, ABrokenZmpRangeRowNarrowsTheRange) {
  Problem before = step();
  before.zmp_y = std::pair{-0.03, 0.03};
  Json headroom = Json::object();
  std::string broke;
  const Problem after = image_headroom(
      before, legs(), pairing(), image({{"zmp_y_max", "zmp"}}, {0.001}), false, headroom, broke);
  ASSERT_TRUE(after.zmp_y);
  EXPECT_NEAR(after.zmp_y->first, -0.03 + kHeadroomSole, 1e-15);
  EXPECT_NEAR(after.zmp_y->second, 0.03 - kHeadroomSole, 1e-15);
  EXPECT_NE(after.sole, before.sole);
}

TEST(ImageHeadroom, AnyOtherBrokenRowGivesTheUniformHeadroom) {
  const Problem before = step();
  for (const auto& row :
       std::vector<std::pair<std::string, std::string>>{{"swing_corner[0]", "clearance"},
                                                        {"normal_min", "contact"},
                                                        {"q_max[r_knee]", "position"}}) {
    Json headroom = Json::object();
    std::string broke;
    const Problem after =
        image_headroom(before, legs(), pairing(), image({row}, {0.01}), false, headroom, broke);
    for (const ChainJoint& j : legs().joints)
      EXPECT_NEAR(effort(after, j.name), j.limits.effort * (1.0 - kHeadroomEffort), 1e-12)
          << row.first << " " << j.name;
    EXPECT_NE(after.sole, before.sole) << row.first;
  }
  // An image that is not certified for want of a bound, with no broken entry, too.
  PlanResult unbounded;
  unbounded.message = "the interval bound failed";
  Json headroom = Json::object();
  std::string broke;
  const Problem after =
      image_headroom(before, legs(), pairing(), unbounded, false, headroom, broke);
  EXPECT_NEAR(effort(after, "l_knee"), effort(before, "l_knee") * (1.0 - kHeadroomEffort), 1e-12);
  EXPECT_EQ(broke, "the interval bound failed");
}

}  // namespace
}  // namespace safemotion::planner
