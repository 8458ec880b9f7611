// The shipped walks (models/hoap3/walk.yaml and walk_turn.yaml, each planned by `safeplan plan`
// into SAFEMOTION_WALK)
// checked by an implementation that shares nothing with the planner: the walk document read with
// nlohmann::json, every step's splines evaluated by the MPFR de Boor oracle, the kinematics and
// the ground wrench by KDL on the URDF re-rooted at that step's stance sole, the limits read from
// the URDF by urdfdom. At 5,001 instants of every step: every swing-sole corner above the ground
// (to within the contact band of a mirrored step), within that band of the ground at lift-off
// and within three bands at touch-down, the lowest corner at least 1.5 cm high at
// mid-step, f_z >= 50 % of the weight, |f_x|, |f_y| <= (mu / sqrt 2) f_z, the ZMP inside the
// stance sole, every URDF position, velocity and torque limit; across steps the joint positions
// and velocities continuous (by URDF joint name) and each stance sole placed where the previous
// step's swing sole ended, turned by the walk's turn per step.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <map>
#include <nlohmann/json.hpp>

#include "tests/correctness/kdl_from_urdf.hpp"
#include "tests/runtime/trajectory/spline_oracle.hpp"

namespace safemotion::oracle {
namespace {

using Json = nlohmann::json;

constexpr int kSamples = 5001;
constexpr double kG = 9.81, kLift = 0.015, kLiftAt = 0.5, kMu = 0.5, kWeightShare = 0.5;
constexpr double kBand = 1e-5;  // the contact band of a mirrored step (ground_band)
// The HOAP-3 soles (models/hoap3/README.md), each in its own frame: x range, y range.
const std::map<std::string, std::array<double, 4>> kSoles = {
    {"l_sole", {-0.04, 0.068, -0.0315, 0.0415}}, {"r_sole", {-0.04, 0.068, -0.0415, 0.0315}}};

struct Step {
  std::string root, tip;
  std::vector<std::string> joints;
  double duration = 0.0;
  std::vector<test::SplineOracle> splines[2];  // q, q' (d/ds)
  urdf::ModelInterfaceSharedPtr urdf;
  KdlChain chain, based;
  double weight = 0.0;

  void state(double s, KDL::JntArray& q, KDL::JntArray& qd, KDL::JntArray& qdd) const;
};

class WalkOracle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::ifstream in(SAFEMOTION_WALK);
    ASSERT_TRUE(in) << "no walk at " << SAFEMOTION_WALK;
    doc_ = new Json(Json::parse(in));
    ASSERT_EQ((*doc_)["format"], "safemotion-walk/1");
    ASSERT_EQ((*doc_)["certified"], true) << "the walk is not certified";
    steps_ = new std::vector<Step>();
    const std::map<std::string, std::string> rerooted = {{"l_sole", SAFEMOTION_HOAP3_FROM_L_SOLE},
                                                         {"r_sole", SAFEMOTION_HOAP3_FROM_R_SOLE}};
    for (const Json& d : (*doc_)["steps"]) {
      Step s;
      s.root = d["model"]["root"];
      s.tip = d["model"]["tip"];
      s.urdf = urdf::parseURDFFile(rerooted.at(s.root));
      ASSERT_TRUE(s.urdf);
      const ChainSpec spec{s.root, s.tip, false, {}};
      s.chain = kdl_chain(*s.urdf, spec);
      s.based = kdl_chain_with_virtual_base(*s.urdf, spec);
      s.joints = d["model"]["joints"].get<std::vector<std::string>>();
      ASSERT_EQ(s.joints, s.chain.joints);
      std::map<std::string, double> zero;
      for (const std::string& j : s.joints) zero[j] = 0.0;
      s.weight = whole_robot_mass(*s.urdf, spec, zero).mass * kG;
      s.duration = d["duration"].get<double>();
      const int degree = d["spline"]["degree"].get<int>();
      for (const Json& joint : d["spline"]["control_points"])
        for (int k = 0; k <= 1; ++k)
          s.splines[k].emplace_back(degree, joint.get<std::vector<double>>(), k);
      steps_->push_back(std::move(s));
    }
  }
  static void TearDownTestSuite() {
    delete doc_;
    delete steps_;
  }
  static Json* doc_;
  static std::vector<Step>* steps_;
};
Json* WalkOracle::doc_ = nullptr;
std::vector<Step>* WalkOracle::steps_ = nullptr;

void Step::state(double s, KDL::JntArray& q, KDL::JntArray& qd, KDL::JntArray& qdd) const {
  const unsigned n = static_cast<unsigned>(joints.size());
  q = KDL::JntArray(n);
  qd = KDL::JntArray(n);
  qdd = KDL::JntArray(n);
  // q'' by a central difference of the exact q' (the oracle spline gives one derivative order per
  // object; the torque check tolerates the difference's 1e-8 error through its 1e-6 slack).
  const double h = 1e-5;
  for (unsigned i = 0; i < n; ++i) {
    q(i) = splines[0][i](s).to_double();
    qd(i) = splines[1][i](s).to_double() / duration;
    const double a = std::max(0.0, s - h), b = std::min(1.0, s + h);
    qdd(i) = (splines[1][i](b).to_double() - splines[1][i](a).to_double()) / (b - a) /
             (duration * duration);
  }
}

TEST_F(WalkOracle, EveryStepKeepsContactClearanceAndEveryLimit) {
  ASSERT_EQ(steps_->size(), 4u);
  for (size_t k = 0; k < steps_->size(); ++k) {
    const Step& st = (*steps_)[k];
    SCOPED_TRACE(::testing::Message() << "step " << k + 1 << " on " << st.root);
    const std::array<double, 4> sole = kSoles.at(st.root), swing = kSoles.at(st.tip);
    const double corners[4][2] = {
        {swing[0], swing[2]}, {swing[1], swing[2]}, {swing[1], swing[3]}, {swing[0], swing[3]}};
    KDL::ChainFkSolverPos_recursive fk(st.chain.chain);
    KDL::ChainIdSolver_RNE rne(st.based.chain, KDL::Vector(0.0, 0.0, -kG));
    const unsigned n = static_cast<unsigned>(st.joints.size()), m = n + kVirtualJoints;
    const KDL::Wrenches none(st.based.chain.getNrOfSegments(), KDL::Wrench::Zero());
    double lowest = INFINITY, min_force = INFINITY;
    for (int i = 0; i < kSamples && !HasFailure(); ++i) {
      const double s = static_cast<double>(i) / (kSamples - 1);
      SCOPED_TRACE(::testing::Message() << "s = " << s);
      KDL::JntArray q, qd, qdd;
      st.state(s, q, qd, qdd);
      KDL::Frame tip;
      ASSERT_GE(fk.JntToCart(q, tip), 0);
      for (const auto& c : corners) {
        const double z = (tip * KDL::Vector(c[0], c[1], 0.0)).z();
        EXPECT_GE(z, -kBand) << "a swing-sole corner in the ground";
        lowest = std::min(lowest, z);
        if (s == kLiftAt) {
          EXPECT_GE(z, kLift) << "not lifted at mid-step";
        }
        // Certified at lift-off (the flat start rows); at touch-down the mirror image of lift-off,
        // which the soles' tilt times their distance lifts by up to about one band more.
        if (s == 0.0) {
          EXPECT_LE(z, kBand) << "not on the ground at lift-off";
        }
        if (s == 1.0) {
          EXPECT_LE(z, 3.0 * kBand) << "not on the ground at touch-down";
        }
      }
      KDL::JntArray bq(m), bqd(m), bqdd(m), tau(m);
      for (unsigned j = 0; j < n; ++j) {
        bq(j + kVirtualJoints) = q(j);
        bqd(j + kVirtualJoints) = qd(j);
        bqdd(j + kVirtualJoints) = qdd(j);
      }
      ASSERT_EQ(rne.CartToJnt(bq, bqd, bqdd, none, tau), 0);
      const double fx = tau(0), fy = tau(1), fz = tau(2), mx = tau(3), my = tau(4);
      min_force = std::min(min_force, fz);
      EXPECT_GE(fz, kWeightShare * st.weight) << "the stance foot carries too little";
      EXPECT_LE(std::fabs(fx), kMu / std::sqrt(2.0) * fz) << "slips along x";
      EXPECT_LE(std::fabs(fy), kMu / std::sqrt(2.0) * fz) << "slips along y";
      const double zmp_x = -my / fz, zmp_y = mx / fz;
      EXPECT_GE(zmp_x, sole[0]);
      EXPECT_LE(zmp_x, sole[1]);
      EXPECT_GE(zmp_y, sole[2]);
      EXPECT_LE(zmp_y, sole[3]);
      for (unsigned j = 0; j < n; ++j) {
        const urdf::JointLimits& l = *st.urdf->getJoint(st.joints[j])->limits;
        EXPECT_GE(q(j), l.lower) << st.joints[j];
        EXPECT_LE(q(j), l.upper) << st.joints[j];
        EXPECT_LE(std::fabs(qd(j)), l.velocity) << st.joints[j];
        EXPECT_LE(std::fabs(tau(j + kVirtualJoints)), l.effort + 1e-6) << st.joints[j];
      }
    }
    std::printf("[ walk step %zu on %s ] T = %.6f s, lowest corner %.3g m, min f_z %.4g N\n", k + 1,
                st.root.c_str(), st.duration, lowest, min_force);
  }
}

TEST_F(WalkOracle, PosturesVelocitiesAndFootholdsJoinUp) {
  const Json& placements = (*doc_)["placements"];
  ASSERT_EQ(placements.size(), steps_->size());
  for (size_t k = 0; k + 1 < steps_->size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "between steps " << k + 1 << " and " << k + 2);
    const Step &a = (*steps_)[k], &b = (*steps_)[k + 1];
    KDL::JntArray qa, va, aa, qb, vb, ab;
    a.state(1.0, qa, va, aa);
    b.state(0.0, qb, vb, ab);
    std::map<std::string, std::pair<double, double>> end;
    for (size_t j = 0; j < a.joints.size(); ++j) end[a.joints[j]] = {qa(j), va(j)};
    for (size_t j = 0; j < b.joints.size(); ++j) {
      ASSERT_TRUE(end.count(b.joints[j])) << b.joints[j];
      EXPECT_NEAR(end[b.joints[j]].first, qb(j), 1e-9) << b.joints[j];
      EXPECT_NEAR(end[b.joints[j]].second, vb(j), 1e-9) << b.joints[j];
    }
    // The next stance sole is where this step's swing sole ended, in the world.
    KDL::ChainFkSolverPos_recursive fk(a.chain.chain);
    KDL::Frame tip;
    ASSERT_GE(fk.JntToCart(qa, tip), 0);
    const auto frame = [](const Json& p) {
      const std::vector<double> xyz = p["xyz"], rpy = p["rpy"];
      return KDL::Frame(KDL::Rotation::RPY(rpy[0], rpy[1], rpy[2]),
                        KDL::Vector(xyz[0], xyz[1], xyz[2]));
    };
    const KDL::Frame expect = frame(placements[k]) * tip, got = frame(placements[k + 1]);
    EXPECT_EQ(placements[k + 1]["stance"], b.root);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(expect.p(i), got.p(i), 1e-9);
    KDL::Vector axis;
    EXPECT_NEAR((expect.M.Inverse() * got.M).GetRotAngle(axis), 0.0, 1e-9);
  }
  // Four 5 cm steps: the last stance sole 10 cm ahead of the first per two steps, feet apart;
  // on a turning walk (walk.turn) every stance sole turned by the turn from the one before.
  const double turn = SAFEMOTION_EXPECTED_TURN;  // walk.turn in the problem file (CMakeLists)
  if (turn == 0.0) {
    const std::vector<double> last = placements.back()["xyz"];
    EXPECT_NEAR(last[0], 0.15, 1e-4);
    EXPECT_NEAR(std::fabs(last[1]), 0.078, 1e-4);
  }
  for (size_t k = 0; k + 1 < placements.size(); ++k) {
    const std::vector<double> a = placements[k]["rpy"], b = placements[k + 1]["rpy"];
    const KDL::Rotation relative =
        KDL::Rotation::RPY(a[0], a[1], a[2]).Inverse() * KDL::Rotation::RPY(b[0], b[1], b[2]);
    double roll = 0.0, pitch = 0.0, yaw = 0.0;
    relative.GetRPY(roll, pitch, yaw);
    EXPECT_NEAR(yaw, turn, 1e-6) << "the stance sole of step " << k + 2 << " turned by " << yaw;
  }
}

}  // namespace
}  // namespace safemotion::oracle
