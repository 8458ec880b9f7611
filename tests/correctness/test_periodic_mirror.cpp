// The 3-D mirror (issue 16, part 1) checked by an implementation that shares nothing with the
// planner: a periodic step on the HOAP-3's 12-joint legs (tests/data/step3d_periodic.yaml, planned
// by `safeplan plan` into SAFEMOTION_PERIODIC_STEP) read with nlohmann::json, its splines
// evaluated by the MPFR de Boor oracle, the swing sole's pose by KDL's forward kinematics. A
// periodic step ends in the mirror image of its start: the tip pose at the end is M T0^-1 M (T0
// the start's, M the reflection y -> -y), and so is its rate of change, so the next step, rooted
// at the other sole, starts where this one ends. Swapping the joints' values without flipping
// roll and yaw would put the foot 7.8 cm to the wrong side and turned.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <nlohmann/json.hpp>

#include "tests/correctness/kdl_from_urdf.hpp"
#include "tests/runtime/trajectory/spline_oracle.hpp"

namespace safemotion::oracle {
namespace {

using Json = nlohmann::json;

class PeriodicMirror : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ifstream in(SAFEMOTION_PERIODIC_STEP);
    ASSERT_TRUE(in) << "no plan at " << SAFEMOTION_PERIODIC_STEP;
    doc_ = Json::parse(in);
    ASSERT_EQ(doc_["certified"], true) << "the plan is not certified";
    urdf_ = urdf::parseURDFFile(SAFEMOTION_HOAP3_FROM_L_SOLE);
    ASSERT_TRUE(urdf_);
    chain_ = kdl_chain(*urdf_, ChainSpec{"l_sole", "r_sole", false, {}});
    ASSERT_EQ(doc_["model"]["joints"].get<std::vector<std::string>>(), chain_.joints);
    const int degree = doc_["spline"]["degree"].get<int>();
    for (const Json& joint : doc_["spline"]["control_points"])
      splines_.emplace_back(degree, joint.get<std::vector<double>>(), 0);
  }

  /// root_T_tip at normalised time S.
  KDL::Frame tip(double s) const {
    KDL::JntArray q(static_cast<unsigned>(splines_.size()));
    for (unsigned i = 0; i < splines_.size(); ++i) q(i) = splines_[i](s).to_double();
    KDL::ChainFkSolverPos_recursive fk(chain_.chain);
    KDL::Frame f;
    EXPECT_GE(fk.JntToCart(q, f), 0);
    return f;
  }

  Json doc_;
  urdf::ModelInterfaceSharedPtr urdf_;
  KdlChain chain_;
  std::vector<test::SplineOracle> splines_;
};

/// M F^-1 M.
KDL::Frame mirrored_inverse(const KDL::Frame& f) {
  const KDL::Frame inv = f.Inverse();
  const double m[3] = {1.0, -1.0, 1.0};
  KDL::Frame out;
  for (int i = 0; i < 3; ++i) {
    out.p(i) = m[i] * inv.p(i);
    for (int j = 0; j < 3; ++j) out.M(i, j) = m[i] * inv.M(i, j) * m[j];
  }
  return out;
}

/// The largest entry of A - B (positions in metres, rotation entries), scaled by 1 / SCALE.
double difference(const KDL::Frame& a, const KDL::Frame& b, double scale = 1.0) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i) {
    d = std::max(d, std::fabs(a.p(i) - b.p(i)) / scale);
    for (int j = 0; j < 3; ++j) d = std::max(d, std::fabs(a.M(i, j) - b.M(i, j)) / scale);
  }
  return d;
}

TEST_F(PeriodicMirror, TheEndPoseIsTheMirrorImageOfTheStart) {
  const KDL::Frame start = tip(0.0), end = tip(1.0);
  EXPECT_NEAR(start.p.x(), -0.05, 1e-7);
  EXPECT_NEAR(start.p.y(), -0.078, 1e-7);
  EXPECT_NEAR(end.p.x(), 0.05, 1e-7);  // the foot lands in front, on its own side
  EXPECT_NEAR(end.p.y(), -0.078, 1e-7);
  EXPECT_NEAR(end.p.z(), 0.0, 1e-7);
  EXPECT_LE(difference(end, mirrored_inverse(start)), 1e-7);
}

TEST_F(PeriodicMirror, TheFootsRateOfChangeIsMirroredToo) {
  // One-sided differences over h at each end: first order, so the tolerance is a few h times the
  // pose's second derivative.
  const double h = 1e-6;
  const KDL::Frame start = tip(0.0), after = tip(h);
  const KDL::Frame end = tip(1.0), before = tip(1.0 - h);
  const KDL::Frame image = mirrored_inverse(start), image_after = mirrored_inverse(after);
  double worst = 0.0, size = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double want = (image_after.p(i) - image.p(i)) / h, got = (end.p(i) - before.p(i)) / h;
    worst = std::max(worst, std::fabs(want - got));
    size = std::max(size, std::fabs(want));
    for (int j = 0; j < 3; ++j) {
      const double w = (image_after.M(i, j) - image.M(i, j)) / h,
                   g = (end.M(i, j) - before.M(i, j)) / h;
      worst = std::max(worst, std::fabs(w - g));
      size = std::max(size, std::fabs(w));
    }
  }
  EXPECT_GT(size, 1e-2) << "the foot does not move at the ends: the test would prove nothing";
  EXPECT_LE(worst, 1e-3 * size);
}

}  // namespace
}  // namespace safemotion::oracle
