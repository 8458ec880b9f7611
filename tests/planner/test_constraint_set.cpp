// The checks every constraint set passes before it is planned or certified
// (planner::check_constraint_set) and the contact row every ZMP form carries: a pulling contact,
// a massless model, a degree-1 spline or a joint without a stated limit never certifies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "frontend/errors.hpp"
#include "runtime/planner/setup.hpp"
#include "step_problem.hpp"
#include "tests/user_error.hpp"

namespace safemotion::planner {
namespace {

using testing::step_model;
using testing::step_problem;

using safemotion::test_support::user_error;

const Constraint* find(const std::vector<Constraint>& cs, const std::string& name) {
  for (const Constraint& c : cs)
    if (c.name == name) return &c;
  return nullptr;
}

TEST(ConstraintSet, EveryZmpFormCarriesAPositiveNormalForceMinimum) {
  Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  const double weight = mk.model.total_mass() * mk.model.gravity;
  for (const bool ratio_free : {false, true}) {
    p.zmp_ratio_free = ratio_free;
    const std::vector<Constraint> cs =
        build_constraints(mk.model, *mk.kernels, problem_constraint_options(p, mk.model));
    const Constraint* fz = find(cs, "normal_force_min");
    ASSERT_NE(fz, nullptr) << (ratio_free ? "ratio-free" : "ratio");
    // -f_z <= -f_min: the default minimum is 5 % of the weight.
    EXPECT_DOUBLE_EQ(fz->limit, -0.05 * weight);
    EXPECT_EQ(fz->g.terms.size(), 1u);
    EXPECT_EQ(fz->g.terms[0].second, -1.0);
  }
  p.normal_min = ForceBound{0.5, true};
  EXPECT_DOUBLE_EQ(
      find(build_constraints(mk.model, *mk.kernels, problem_constraint_options(p, mk.model)),
           "normal_force_min")
          ->limit,
      -0.5 * weight);
  p.normal_min = ForceBound{12.0, false};
  EXPECT_EQ(find(build_constraints(mk.model, *mk.kernels, problem_constraint_options(p, mk.model)),
                 "normal_force_min")
                ->limit,
            -12.0);
}

TEST(ConstraintSet, AZmpBoundWithoutAPositiveMinimumIsABug) {
  const ModelWithKernels mk = step_model(step_problem(MethodKind::Safe, CostKind::Time));
  ConstraintOptions o;
  o.zmp_x = std::make_pair(-0.04, 0.068);
  o.zmp_ratio_free = false;
  EXPECT_THROW(build_constraints(mk.model, *mk.kernels, o), InternalError);
}

TEST(ConstraintSet, DegreeOneIsRefusedWhenARowNeedsAccelerations) {
  const Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  const ConstraintOptions o = problem_constraint_options(p, mk.model);
  const std::vector<Constraint> cs = build_constraints(mk.model, *mk.kernels, o);
  EXPECT_EQ(user_error([&] {
              check_constraint_set(cs, mk.model, *mk.kernels, o, 2, "f.yaml", "trajectory.degree");
            }),
            "");
  const std::string m = user_error([&] {
    check_constraint_set(cs, mk.model, *mk.kernels, o, 1, "f.yaml", "trajectory.degree");
  });
  EXPECT_EQ(m.rfind("f.yaml: trajectory.degree: expected a spline degree >= 2", 0), 0u) << m;

  // Kinematic rows alone (positions, velocities, the tip's height) do not need q''.
  ConstraintOptions kinematic;
  kinematic.torques = false;
  kinematic.clearance = 0.0;
  const std::vector<Constraint> k = build_constraints(mk.model, *mk.kernels, kinematic);
  EXPECT_EQ(user_error([&] {
              check_constraint_set(k, mk.model, *mk.kernels, kinematic, 1, "f.yaml", "d");
            }),
            "");
}

TEST(ConstraintSet, AMasslessModelWithTorqueOrBalanceRowsIsRefused) {
  const Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  Model massless = mk.model;
  for (Body& b : massless.bodies) b.mass = 0.0;
  ConstraintOptions o;
  o.zmp_x = p.zmp_x;
  o.min_normal_force = 1.0;
  const std::vector<Constraint> cs = build_constraints(massless, *mk.kernels, o);
  const std::string m =
      user_error([&] { check_constraint_set(cs, massless, *mk.kernels, o, 3, "f.yaml", "d"); });
  EXPECT_NE(m.find("mass > 0"), std::string::npos) << m;
  EXPECT_NE(m.find("total mass 0 kg"), std::string::npos) << m;
}

TEST(ConstraintSet, AJointWithoutAVelocityOrEffortLimitIsRefused) {
  const Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  for (const bool velocity : {true, false}) {
    Model m = mk.model;
    (velocity ? m.joints[2].limits.velocity : m.joints[2].limits.effort) = 0.0;
    const ConstraintOptions o = problem_constraint_options(p, m);
    const std::vector<Constraint> cs = build_constraints(m, *mk.kernels, o);
    const std::string e =
        user_error([&] { check_constraint_set(cs, m, *mk.kernels, o, 3, "f.yaml", "d"); });
    const std::string field = velocity ? "velocity" : "effort";
    EXPECT_NE(e.find("joint " + m.joints[2].name + " <limit " + field + ">"), std::string::npos)
        << e;
    EXPECT_NE(e.find("limits: {" + m.joints[2].name + ": {" + field + ": VALUE}}"),
              std::string::npos)
        << e;
    // The problem file giving it is what makes the model acceptable again.
    std::map<std::string, LimitOverride> given;
    (velocity ? given[m.joints[2].name].velocity : given[m.joints[2].name].effort) = 3.0;
    const Model fixed = apply_limit_overrides(m, given, "f.yaml");
    EXPECT_EQ(user_error([&] {
                check_constraint_set(build_constraints(fixed, *mk.kernels, o), fixed, *mk.kernels,
                                     o, 3, "f.yaml", "d");
              }),
              "");
  }
}

/// Signals (zeros) with the base wrench (f_x, f_y, f_z, n_x, n_y) and tip pose set: what the
/// contact and clearance rows read.
std::vector<double> signals(const ModelWithKernels& mk, const std::vector<double>& wrench,
                            double tip_z, const double (&rotation)[9]) {
  const int n = mk.model.nq();
  const OutputLayout& l = mk.kernels->layout;
  std::vector<double> v(static_cast<size_t>(3 * n + l.count), 0.0);
  for (size_t i = 0; i < wrench.size(); ++i)
    v[signal_output(n, l.base_wrench + int(i))] = wrench[i];
  v[signal_output(n, l.tip_position + 2)] = tip_z;
  for (int i = 0; i < 9; ++i) v[signal_output(n, l.tip_rotation + i)] = rotation[i];
  return v;
}

bool all_hold(const std::vector<Constraint>& cs, const std::string& prefix,
              const std::vector<double>& v) {
  for (const Constraint& c : cs)
    if (c.name.rfind(prefix, 0) == 0 && !(evaluate_affine(c.g, v) <= c.limit)) return false;
  return true;
}

constexpr double kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

TEST(ConstraintSet, TheSolePolygonRowsHoldExactlyForAZmpInsideTheSole) {
  Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  p.model.plane = "none";
  const ModelWithKernels mk = step_model(p);
  ASSERT_EQ(mk.kernels->layout.zmp_count, 2);
  ConstraintOptions o;
  o.min_normal_force = 1.0;
  // A pentagon, clockwise: the rows must not depend on the corners' order.
  o.sole = {{-0.04, 0.04}, {0.06, 0.03}, {0.07, -0.02}, {0.0, -0.03}, {-0.05, -0.01}};
  const std::vector<Constraint> cs = build_constraints(mk.model, *mk.kernels, o);
  ASSERT_EQ(5, std::count_if(cs.begin(), cs.end(),
                             [](const Constraint& c) { return c.name.rfind("zmp_sole", 0) == 0; }));
  // An independent point-in-polygon test (same side of every edge as the centroid).
  const auto inside = [&](double x, double y) {
    double cx = 0, cy = 0;
    for (const auto& [a, b] : o.sole) cx += a / 5, cy += b / 5;
    for (size_t i = 0; i < 5; ++i) {
      const auto [x0, y0] = o.sole[i];
      const auto [x1, y1] = o.sole[(i + 1) % 5];
      const auto side = [&](double px, double py) {
        return (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0);
      };
      if (side(x, y) * side(cx, cy) < 0) return false;
    }
    return true;
  };
  int checked = 0;
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 40; ++j) {
      const double x = -0.06 + 0.14 * i / 60, y = -0.045 + 0.1 * j / 40, fz = 40.0;
      // zmp = (-n_y, n_x) / f_z
      const std::vector<double> v = signals(mk, {0, 0, fz, y * fz, -x * fz}, 0.0, kIdentity);
      const double margin = 1e-9;  // away from the edges, where rounding decides
      bool near_edge = false;
      for (const double dx : {-margin, margin})
        for (const double dy : {-margin, margin})
          near_edge = near_edge || inside(x + dx, y + dy) != inside(x, y);
      if (near_edge) continue;
      EXPECT_EQ(all_hold(cs, "zmp_sole", v), inside(x, y)) << x << ", " << y;
      ++checked;
    }
  EXPECT_GT(checked, 2000);
}

TEST(ConstraintSet, FrictionRowsAreTheConeOnAPlaneAndAnInnerPyramidIn3D) {
  Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  const ModelWithKernels planar = step_model(p);
  p.model.plane = "none";
  const ModelWithKernels spatial = step_model(p);
  ConstraintOptions o;
  o.min_normal_force = 1.0;
  o.friction = 0.5;
  const std::vector<Constraint> a = build_constraints(planar.model, *planar.kernels, o);
  EXPECT_TRUE(all_hold(a, "friction", signals(planar, {20.0, 0, 40.0}, 0, kIdentity)));
  EXPECT_FALSE(all_hold(a, "friction", signals(planar, {20.001, 0, 40.0}, 0, kIdentity)));
  EXPECT_FALSE(all_hold(a, "friction", signals(planar, {-20.001, 0, 40.0}, 0, kIdentity)));
  const std::vector<Constraint> b = build_constraints(spatial.model, *spatial.kernels, o);
  // Every force the pyramid accepts is inside the cone |f_t| <= mu f_z; the pyramid's corner
  // direction just touches it.
  for (int k = 0; k < 360; ++k) {
    const double t = k * M_PI / 180, fz = 40.0;
    for (const double r : {0.35, 0.5}) {
      const double fx = r * fz * std::cos(t), fy = r * fz * std::sin(t);
      if (all_hold(b, "friction", signals(spatial, {fx, fy, fz}, 0, kIdentity))) {
        EXPECT_LE(std::hypot(fx, fy), 0.5 * fz);
      }
    }
  }
  const double side = std::nextafter(0.5 / std::sqrt(2.0), 0.0) * 40.0;
  EXPECT_TRUE(all_hold(b, "friction", signals(spatial, {side, side, 40.0}, 0, kIdentity)));
  EXPECT_FALSE(all_hold(b, "friction", signals(spatial, {0.36 * 40, 0, 40.0}, 0, kIdentity)));
}

TEST(ConstraintSet, SwingSoleRowsAreTheCornersHeights) {
  const Problem p = step_problem(MethodKind::Safe, CostKind::Time);
  const ModelWithKernels mk = step_model(p);
  ConstraintOptions o;
  o.swing_sole = {{-0.04, -0.0415}, {0.068, -0.0415}, {0.068, 0.0315}, {-0.04, 0.0315}};
  o.swing_clearance = 0.002;
  const std::vector<Constraint> cs = build_constraints(mk.model, *mk.kernels, o);
  // The sole pitched toe-down by 0.1 rad about the tip's y axis, its origin 1 cm high: the toe
  // corners are at 0.01 - 0.068 sin 0.1 = 0.0032 m, the heel corners at 0.01 + 0.04 sin 0.1.
  const double c = std::cos(0.1), s = std::sin(0.1);
  const double pitched[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  const std::vector<double> v = signals(mk, {}, 0.01, pitched);
  std::vector<double> heights;
  for (const Constraint& k : cs)
    if (k.name.rfind("swing_clearance", 0) == 0) {
      heights.push_back(-evaluate_affine(k.g, v));
      EXPECT_EQ(k.limit, -0.002);
    }
  ASSERT_EQ(heights.size(), 4u);
  EXPECT_NEAR(heights[0], 0.01 + 0.04 * s, 1e-15);
  EXPECT_NEAR(heights[1], 0.01 - 0.068 * s, 1e-15);
  EXPECT_NEAR(heights[2], 0.01 - 0.068 * s, 1e-15);
  EXPECT_NEAR(heights[3], 0.01 + 0.04 * s, 1e-15);
}

}  // namespace
}  // namespace safemotion::planner
