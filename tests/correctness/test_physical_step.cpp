// The main job's physical step (models/hoap3/step5cm_physical.yaml, planned by `safeplan plan`
// into the file SAFEMOTION_PHYSICAL_STEP) checked by an implementation that shares nothing with
// the planner: the trajectory file read with nlohmann::json, its splines evaluated by the MPFR de
// Boor oracle (tests/runtime/trajectory/spline_oracle.hpp), the kinematics and the ground wrench
// by KDL (forward kinematics, and recursive Newton-Euler on a virtual 6-dof base), the limits
// read from the URDF by urdfdom. At 20,001 instants: every swing-sole corner at z >= 0, the
// lowest corner at least 1.5 cm high at the lift instant, f_z >= 50 % of the weight,
// |f_x| <= 0.5 f_z, the ZMP inside the stance sole, every URDF position, velocity and torque
// limit kept; at both ends the joints and the swing sole at rest and the sole flat on the ground.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainfksolvervel_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <nlohmann/json.hpp>

#include "tests/correctness/kdl_from_urdf.hpp"
#include "tests/runtime/trajectory/spline_oracle.hpp"

namespace safemotion::oracle {
namespace {

using Json = nlohmann::json;

constexpr int kSamples = 20001;
constexpr double kG = 9.81;
constexpr double kLift = 0.015, kLiftAt = 0.5, kMu = 0.5, kWeightShare = 0.5;
constexpr double kFlatBand = 1e-5;
// The HOAP-3 soles (models/hoap3/README.md), each in its own sole frame.
const double kStanceSole[2][2] = {{-0.04, 0.068}, {-0.0315, 0.0415}};  // x range, y range
const double kSwingCorners[4][2] = {
    {-0.04, -0.0415}, {0.068, -0.0415}, {0.068, 0.0315}, {-0.04, 0.0315}};

struct State {
  KDL::JntArray q, qd, qdd;
};

class PhysicalStep : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ifstream in(SAFEMOTION_PHYSICAL_STEP);
    ASSERT_TRUE(in) << "no plan at " << SAFEMOTION_PHYSICAL_STEP;
    doc_ = Json::parse(in);
    ASSERT_EQ(doc_["certified"], true) << "the plan is not certified";
    urdf_ = urdf::parseURDFFile(SAFEMOTION_HOAP3_FROM_L_SOLE);
    ASSERT_TRUE(urdf_);
    const ChainSpec spec{"l_sole", "r_sole", true, {}};
    chain_ = kdl_chain(*urdf_, spec);
    based_ = kdl_chain_with_virtual_base(*urdf_, spec);
    joints_ = doc_["model"]["joints"].get<std::vector<std::string>>();
    ASSERT_EQ(joints_, chain_.joints);
    std::map<std::string, double> zero;
    for (const std::string& j : joints_) zero[j] = 0.0;
    weight_ = whole_robot_mass(*urdf_, spec, zero).mass * kG;
    duration_ = doc_["duration"].get<double>();
    const int degree = doc_["spline"]["degree"].get<int>();
    const Json& points = doc_["spline"]["control_points"];
    ASSERT_EQ(points.size(), joints_.size());
    for (const Json& joint : points)
      for (int d = 0; d <= 2; ++d)
        splines_[d].emplace_back(degree, joint.get<std::vector<double>>(), d);
  }

  State state(double s) const {
    const unsigned n = static_cast<unsigned>(joints_.size());
    State x{KDL::JntArray(n), KDL::JntArray(n), KDL::JntArray(n)};
    for (unsigned i = 0; i < n; ++i) {
      x.q(i) = splines_[0][i](s).to_double();
      x.qd(i) = splines_[1][i](s).to_double() / duration_;
      x.qdd(i) = splines_[2][i](s).to_double() / (duration_ * duration_);
    }
    return x;
  }

  /// The swing-sole corners' heights in the stance-sole frame.
  std::vector<double> corner_heights(const State& x) const {
    KDL::ChainFkSolverPos_recursive fk(chain_.chain);
    KDL::Frame tip;
    EXPECT_GE(fk.JntToCart(x.q, tip), 0);
    std::vector<double> z;
    for (const auto& c : kSwingCorners) z.push_back((tip * KDL::Vector(c[0], c[1], 0.0)).z());
    return z;
  }

  /// The ground's force and moment (about the stance-sole origin) and the joint torques.
  void dynamics(const State& x, KDL::Vector& force, KDL::Vector& moment,
                std::vector<double>& torque) const {
    const unsigned n = static_cast<unsigned>(joints_.size()), m = n + kVirtualJoints;
    KDL::JntArray q(m), qd(m), qdd(m), tau(m);
    for (unsigned i = 0; i < n; ++i) {
      q(i + kVirtualJoints) = x.q(i);
      qd(i + kVirtualJoints) = x.qd(i);
      qdd(i + kVirtualJoints) = x.qdd(i);
    }
    KDL::ChainIdSolver_RNE rne(based_.chain, KDL::Vector(0.0, 0.0, -kG));
    const KDL::Wrenches none(based_.chain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_EQ(rne.CartToJnt(q, qd, qdd, none, tau), 0);
    force = KDL::Vector(tau(0), tau(1), tau(2));
    moment = KDL::Vector(tau(3), tau(4), tau(5));
    torque.clear();
    for (unsigned i = 0; i < n; ++i) torque.push_back(tau(i + kVirtualJoints));
  }

  Json doc_;
  urdf::ModelInterfaceSharedPtr urdf_;
  KdlChain chain_, based_;
  std::vector<std::string> joints_;
  std::vector<test::SplineOracle> splines_[3];
  double weight_ = 0.0, duration_ = 0.0;
};

TEST_F(PhysicalStep, KeepsContactClearanceAndEveryLimitAtEveryInstant) {
  double lowest = INFINITY, min_force = INFINITY, max_ratio = 0.0, lift = -INFINITY;
  for (int k = 0; k < kSamples && !HasFailure(); ++k) {
    const double s = static_cast<double>(k) / (kSamples - 1);
    SCOPED_TRACE(::testing::Message() << "s = " << s);
    const State x = state(s);
    const std::vector<double> z = corner_heights(x);
    for (double h : z) EXPECT_GE(h, 0.0) << "a swing-sole corner under the ground";
    lowest = std::min(lowest, *std::min_element(z.begin(), z.end()));
    if (s == kLiftAt) lift = *std::min_element(z.begin(), z.end());
    KDL::Vector f, m;
    std::vector<double> tau;
    dynamics(x, f, m, tau);
    EXPECT_GE(f.z(), kWeightShare * weight_) << "the stance foot carries too little";
    EXPECT_LE(std::fabs(f.x()), kMu * f.z()) << "the stance foot slips";
    const double zmp_x = -m.y() / f.z();
    EXPECT_GE(zmp_x, kStanceSole[0][0]);
    EXPECT_LE(zmp_x, kStanceSole[0][1]);
    min_force = std::min(min_force, f.z());
    max_ratio = std::max(max_ratio, std::fabs(f.x()) / f.z());
    for (size_t i = 0; i < joints_.size(); ++i) {
      const urdf::JointLimits& l = *urdf_->getJoint(joints_[i])->limits;
      EXPECT_GE(x.q(i), l.lower) << joints_[i];
      EXPECT_LE(x.q(i), l.upper) << joints_[i];
      EXPECT_LE(std::fabs(x.qd(i)), l.velocity) << joints_[i];
      EXPECT_LE(std::fabs(tau[i]), l.effort) << joints_[i];
    }
  }
  EXPECT_GE(lift, kLift) << "the lowest corner at the lift instant";
  std::printf(
      "[ physical step ] T = %.6f s, lowest corner %.3g m, lift %.5f m at s = 0.5, "
      "min f_z %.4g N (%.1f %% of %.4g N), max |f_x|/f_z %.4f\n",
      duration_, lowest, lift, min_force, 100.0 * min_force / weight_, weight_, max_ratio);
}

TEST_F(PhysicalStep, StartsAndEndsAtRestWithTheSwingSoleStillAndFlat) {
  KDL::ChainFkSolverVel_recursive fk(chain_.chain);
  for (const double s : {0.0, 1.0}) {
    SCOPED_TRACE(::testing::Message() << "s = " << s);
    const State x = state(s);
    for (unsigned i = 0; i < x.qd.rows(); ++i) EXPECT_EQ(x.qd(i), 0.0) << joints_[i];
    KDL::FrameVel tip;
    ASSERT_GE(fk.JntToCart(KDL::JntArrayVel(x.q, x.qd), tip), 0);
    EXPECT_NEAR(tip.GetFrame().p.x(), s == 0.0 ? -0.05 : 0.05, 1e-6) << "the step length";
    EXPECT_EQ(tip.GetTwist().vel.Norm(), 0.0);
    EXPECT_EQ(tip.GetTwist().rot.Norm(), 0.0);
    for (double h : corner_heights(x)) {
      EXPECT_GE(h, 0.0);
      EXPECT_LE(h, kFlatBand) << "the swing sole is not flat on the ground";
    }
  }
}

}  // namespace
}  // namespace safemotion::oracle
