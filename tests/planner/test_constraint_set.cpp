// The checks every constraint set passes before it is planned or certified
// (planner::check_constraint_set) and the contact row every ZMP form carries: a pulling contact,
// a massless model, a degree-1 spline or a joint without a stated limit never certifies.
#include <gtest/gtest.h>

#include <string>

#include "frontend/errors.hpp"
#include "runtime/planner/setup.hpp"
#include "step_problem.hpp"

namespace safemotion::planner {
namespace {

using testing::step_model;
using testing::step_problem;

std::string user_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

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

}  // namespace
}  // namespace safemotion::planner
