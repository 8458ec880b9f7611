// Impossible inertias (frontend/inertia_check.hpp): off the chain lumped as given with a warning,
// and then the model is the one whose chain body was lumped by hand (tests/data/
// gripper_arm_lumped.urdf, the oracle); on the chain an error unless accepted; a chain body that
// lumping makes impossible refused. Also: urdfdom's repeated warnings come once, with a count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "frontend/chain_builder.hpp"
#include "frontend/errors.hpp"
#include "frontend/inertia_check.hpp"
#include "frontend/newton_euler.hpp"
#include "frontend/urdf_loader.hpp"
#include "tests/user_error.hpp"

namespace safemotion {
namespace {

const std::string kData = std::string(SAFEMOTION_SOURCE_DIR) + "/tests/data/";
const std::string kGripperArm = kData + "gripper_arm.urdf";

Model chain(const std::string& urdf, const std::string& tip, std::vector<std::string> accept = {}) {
  ChainOptions options;
  options.root = "base";
  options.tip = tip;
  options.accept_inertia = std::move(accept);
  return build_chain(load_urdf(urdf), options);
}

using safemotion::test_support::user_error;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double max_abs(const Mat3<double>& m) {
  double x = 0.0;
  for (double v : m.m) x = std::max(x, std::fabs(v));
  return x;
}

/// Bodies (mass, centre of mass, inertia), joints and tip of A and B agree within rounding.
void expect_same_dynamics(const Model& a, const Model& b) {
  ASSERT_EQ(a.nq(), b.nq());
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    SCOPED_TRACE("body " + std::to_string(i));
    EXPECT_NEAR(a.bodies[i].mass, b.bodies[i].mass, 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.bodies[i].com[k], b.bodies[i].com[k], 1e-15);
    const double scale = max_abs(a.bodies[i].inertia_com);
    for (int k = 0; k < 9; ++k)
      EXPECT_NEAR(a.bodies[i].inertia_com.m[k], b.bodies[i].inertia_com.m[k], 1e-12 * scale);
  }
  for (int j = 0; j < a.nq(); ++j) {
    for (int k = 0; k < 9; ++k)
      EXPECT_EQ(a.joints[j].placement.rot.m[k], b.joints[j].placement.rot.m[k]);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(a.joints[j].placement.pos[k], b.joints[j].placement.pos[k]);
  }
  // What the kernels compute, at a state away from rest.
  const double q[] = {0.4, -0.7}, qd[] = {1.3, -2.1}, qdd[] = {-3.0, 5.5};
  NewtonEulerData<double> da(a), db(b);
  newton_euler(a, q, qd, qdd, da);
  newton_euler(b, q, qd, qdd, db);
  for (int j = 0; j < a.nq(); ++j)
    EXPECT_NEAR(da.torque[j], db.torque[j], 1e-12 * std::max(1.0, std::fabs(da.torque[j])));
  EXPECT_NEAR(da.zmp_x, db.zmp_x, 1e-12);
}

TEST(InertiaDefect, NamesThePrincipalMomentsAndHowFarOff) {
  Mat3<double> i;
  i(0, 0) = 1.0, i(1, 1) = 1.0, i(2, 2) = 2.06;
  const std::string d = inertia_defect(i);
  EXPECT_TRUE(contains(d, "principal moments 1, 1, 2.06")) << d;
  EXPECT_TRUE(contains(d, "by 3%")) << d;
  i(2, 2) = 2.0;  // a thin plate: the triangle inequality with equality
  EXPECT_EQ(inertia_defect(i), "");
  i(0, 0) = -0.5;
  EXPECT_TRUE(contains(inertia_defect(i), "not positive semi-definite"));
}

TEST(OffChain, ImpossibleInertiaIsLumpedAsGivenWithAWarning) {
  const Model m = chain(kGripperArm, "tip");
  ASSERT_EQ(m.warnings.size(), 1u);
  const std::string& w = m.warnings[0];
  for (const char* part : {"gripper_arm.urdf", "link 'gripper'", "0.0001, 0.0001, 0.000206",
                           "by 3%", "off the chain", "lumped as given", "link 'lower'"})
    EXPECT_TRUE(contains(w, part)) << "missing '" << part << "' in: " << w;
  // Lumping it as given is what lumping it by hand gives.
  const Model by_hand = chain(kData + "gripper_arm_lumped.urdf", "tip");
  EXPECT_TRUE(by_hand.warnings.empty());
  expect_same_dynamics(m, by_hand);
}

TEST(OnChain, ImpossibleInertiaIsAnErrorThatSaysHowToAcceptIt) {
  const std::string e = user_error([] { chain(kGripperArm, "gripper"); });
  for (const char* part :
       {"gripper_arm.urdf", "link 'gripper'", "by 3%", "on the chain", "--accept-inertia gripper"})
    EXPECT_TRUE(contains(e, part)) << "missing '" << part << "' in: " << e;
}

TEST(OnChain, AcceptedInertiaIsUsedAsGivenWithAWarning) {
  const Model m = chain(kGripperArm, "gripper", {"gripper"});
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_TRUE(contains(m.warnings[0], "link 'gripper'")) << m.warnings[0];
  EXPECT_TRUE(contains(m.warnings[0], "used as given (--accept-inertia gripper)")) << m.warnings[0];
  // The same bodies as with the gripper off the chain: only the tip frame moved.
  expect_same_dynamics(m, chain(kGripperArm, "tip"));
}

TEST(Accept, AnUnknownLinkIsAnErrorAndAValidOneAWarning) {
  const std::string e = user_error([] { chain(kGripperArm, "tip", {"griper"}); });
  EXPECT_TRUE(contains(e, "--accept-inertia griper")) << e;
  EXPECT_TRUE(contains(e, "the nearest links are gripper")) << e;
  const Model m = chain(kGripperArm, "tip", {"upper"});
  ASSERT_EQ(m.warnings.size(), 2u);
  EXPECT_TRUE(contains(m.warnings[1], "--accept-inertia upper has nothing to accept"))
      << m.warnings[1];
}

TEST(Accept, FromAFileTheMessagesNameItsModelBlock) {
  ChainOptions options;
  options.root = "base";
  options.tip = "gripper";
  options.locks_file = "plan.json";
  const LoadedUrdf urdf = load_urdf(kGripperArm);
  const std::string e = user_error([&] { build_chain(urdf, options); });
  EXPECT_TRUE(contains(e, "model.accept_inertia: [gripper] (in plan.json)")) << e;
  options.accept_inertia = {"gripper"};
  const Model m = build_chain(urdf, options);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_TRUE(contains(m.warnings[0], "used as given (model.accept_inertia of plan.json)"))
      << m.warnings[0];
}

/// base -(revolute j)- arm -(fixed)- blob: ARM and BLOB are the two links' <inertia> attributes,
/// both with their centre of mass at arm's origin, so lumping adds their inertias only.
std::string two_link_arm(const std::string& arm, const std::string& blob,
                         const std::string& blob_mass = "1") {
  return R"(<robot name="r">
  <link name="base"><inertial><mass value="1"/>
    <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
    <axis xyz="0 1 0"/></joint>
  <link name="arm"><inertial><mass value="1"/><inertia )" +
         arm + R"(/></inertial></link>
  <joint name="fix" type="fixed"><parent link="arm"/><child link="blob"/></joint>
  <link name="blob"><inertial><mass value=")" +
         blob_mass + R"("/><inertia )" + blob + R"(/></inertial></link>
</robot>)";
}

Model arm_chain(const std::string& xml, std::vector<std::string> accept = {}) {
  ChainOptions options;
  options.root = "base";
  options.tip = "arm";
  options.accept_inertia = std::move(accept);
  return build_chain(load_urdf_string(xml, "arm.urdf"), options);
}

const char* kSmallArm = R"(ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0")";
const char* kFarOffBlob = R"(ixx="0.01" iyy="0.01" izz="0.1" ixy="0" ixz="0" iyz="0")";

TEST(OffChain, ABodyThatLumpingMakesImpossibleIsRefused) {
  const std::string xml = two_link_arm(kSmallArm, kFarOffBlob);
  const std::string e = user_error([&] { arm_chain(xml); });
  for (const char* part :
       {"arm.urdf", "link 'blob'", "impossible too", "link 'arm'", "--accept-inertia blob"})
    EXPECT_TRUE(contains(e, part)) << "missing '" << part << "' in: " << e;
  // Accepted, the body is used as it is, and the warning says that it is no rigid body.
  const Model m = arm_chain(xml, {"blob"});
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_TRUE(contains(m.warnings[0], "no rigid body either")) << m.warnings[0];
}

TEST(OffChain, AcceptingOneLinkOfABodyDoesNotAcceptAnother) {
  // A second impossible link, blob2, lumped into the same body as blob: accepting blob alone
  // leaves blob2 refused, by name; accepting both uses the body as it is.
  std::string xml = two_link_arm(kSmallArm, kFarOffBlob);
  xml.replace(xml.find("</robot>"), 8,
              std::string(R"(
  <joint name="fix2" type="fixed"><parent link="arm"/><child link="blob2"/></joint>
  <link name="blob2"><inertial><mass value="1"/><inertia )") +
                  kFarOffBlob + "/></inertial></link>\n</robot>");
  const std::string e = user_error([&] { arm_chain(xml, {"blob"}); });
  for (const char* part : {"link 'blob2'", "impossible too", "--accept-inertia blob2"})
    EXPECT_TRUE(contains(e, part)) << "missing '" << part << "' in: " << e;
  const Model m = arm_chain(xml, {"blob", "blob2"});
  EXPECT_EQ(m.warnings.size(), 2u);
}

TEST(OffChain, NonFiniteAndNegativeMassesStayErrors) {
  EXPECT_TRUE(contains(user_error([&] { arm_chain(two_link_arm(kSmallArm, kSmallArm, "-1")); }),
                       "link 'blob'"));
  // urdfdom itself refuses a "nan" (and validate_urdf any non-finite value it lets through).
  const std::string nan_inertia = R"(ixx="nan" iyy="1" izz="1" ixy="0" ixz="0" iyz="0")";
  const std::string e = user_error([&] { arm_chain(two_link_arm(kSmallArm, nan_inertia)); });
  EXPECT_TRUE(contains(e, "blob") && contains(e, "ixx")) << e;
  // Even accepted: acceptance is for inertias that are finite but impossible.
  EXPECT_TRUE(contains(
      user_error([&] { arm_chain(two_link_arm(kSmallArm, nan_inertia), {"blob"}); }), "ixx"));
}

TEST(Massless, AnImpossibleInertiaWithoutMassIsDroppedNotChecked) {
  const LoadedUrdf urdf = load_urdf_string(two_link_arm(kFarOffBlob, kSmallArm), "arm.urdf");
  ChainOptions options;
  options.root = "base";
  options.tip = "arm";
  // With mass, arm's inertia is refused on the chain; massless, it is dropped with a warning.
  EXPECT_THROW(build_chain(urdf, options), UserError);
  std::string xml = two_link_arm(kFarOffBlob, kSmallArm);
  const std::string arm_mass = R"(<link name="arm"><inertial><mass value="1"/>)";
  xml.replace(xml.find(arm_mass), arm_mass.size(),
              R"(<link name="arm"><inertial><mass value="0"/>)");
  const LoadedUrdf massless = load_urdf_string(xml, "arm.urdf");
  ASSERT_EQ(massless.warnings.size(), 1u);
  EXPECT_TRUE(contains(massless.warnings[0], "treated as massless")) << massless.warnings[0];
  EXPECT_TRUE(build_chain(massless, options).warnings.empty());
}

TEST(UrdfdomWarnings, ARepeatedWarningIsPrintedOnceWithItsCount) {
  // urdfdom warns about an undefined material once per use (and more): three visuals of one
  // link give one line with a count, not a line per use.
  const std::string visual =
      R"(<visual><geometry><box size="1 1 1"/></geometry><material name="paint"/></visual>)";
  std::string xml = two_link_arm(kSmallArm, kSmallArm);
  const std::string arm = R"(<link name="arm">)";
  xml.replace(xml.find(arm), arm.size(), arm + visual + visual + visual);
  const LoadedUrdf urdf = load_urdf_string(xml, "arm.urdf");
  std::vector<std::string> about_paint;
  for (const std::string& w : urdf.warnings)
    if (contains(w, "material 'paint' undefined")) about_paint.push_back(w);
  ASSERT_EQ(about_paint.size(), 1u) << "every repeated warning once";
  EXPECT_TRUE(contains(about_paint[0], "arm.urdf: urdfdom: ")) << about_paint[0];
  EXPECT_TRUE(contains(about_paint[0], " times)")) << about_paint[0];
}

}  // namespace
}  // namespace safemotion
