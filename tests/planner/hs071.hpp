// A small program with a known optimum for the solver's tests (test_kkt_factor.cpp,
// test_stuck_rule.cpp).
#pragma once

#include <limits>
#include <utility>
#include <vector>

#include "runtime/planner/solver_nlp.hpp"

namespace safemotion::planner::testing {

// Hock and Schittkowski's problem 71 (Ipopt's own example): 4 variables in [1, 5], x1 x2 x3 x4
// >= 25, sum of squares = 40, minimise x1 x4 (x1 + x2 + x3) + x3.
class Hs071 : public SolverNlp {
 public:
  int num_variables() const override { return 4; }
  int num_constraints() const override { return 2; }
  void variable_bounds(std::vector<double>& lo, std::vector<double>& hi) const override {
    lo.assign(4, 1.0);
    hi.assign(4, 5.0);
  }
  void constraint_bounds(std::vector<double>& lo, std::vector<double>& hi) const override {
    lo = {25.0, 40.0};
    hi = {std::numeric_limits<double>::infinity(), 40.0};
  }
  bool cost(const double* x, double& value, double* gradient) override {
    value = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    if (gradient) {
      gradient[0] = x[3] * (2 * x[0] + x[1] + x[2]);
      gradient[1] = x[0] * x[3];
      gradient[2] = x[0] * x[3] + 1;
      gradient[3] = x[0] * (x[0] + x[1] + x[2]);
    }
    return true;
  }
  bool constraints(const double* x, double* g) override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return true;
  }
  const std::vector<std::pair<int, int>>& jacobian_structure() const override { return structure_; }
  bool jacobian_values(const double* x, double* v) override {
    v[0] = x[1] * x[2] * x[3], v[1] = x[0] * x[2] * x[3], v[2] = x[0] * x[1] * x[3];
    v[3] = x[0] * x[1] * x[2];
    for (int i = 0; i < 4; ++i) v[4 + i] = 2 * x[i];
    return true;
  }

 private:
  std::vector<std::pair<int, int>> structure_ = {{0, 0}, {0, 1}, {0, 2}, {0, 3},
                                                 {1, 0}, {1, 1}, {1, 2}, {1, 3}};
};

}  // namespace safemotion::planner::testing
