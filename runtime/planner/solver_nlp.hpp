// What a solver sees of a nonlinear program: variables with bounds, a cost with its gradient,
// constraint rows with bounds and a sparse Jacobian. PlannerNlp (one step on one chain) and
// JoinedNlp (several steps sharing variables) provide it; the Ipopt adapter takes either.
#pragma once

#include <utility>
#include <vector>

namespace safemotion::planner {

class SolverNlp {
 public:
  virtual ~SolverNlp() = default;

  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  /// Bounds on X (infinite where unbounded) and on the rows (equal for an equality).
  virtual void variable_bounds(std::vector<double>& lo, std::vector<double>& hi) const = 0;
  virtual void constraint_bounds(std::vector<double>& lo, std::vector<double>& hi) const = 0;
  /// The cost at x and, when GRADIENT is not null, its gradient. False when x gives no value.
  virtual bool cost(const double* x, double& value, double* gradient) = 0;
  /// Every row's value at x. False when x gives no value or one is not finite.
  virtual bool constraints(const double* x, double* g) = 0;
  /// The structural nonzeros (row, column), each pair once.
  virtual const std::vector<std::pair<int, int>>& jacobian_structure() const = 0;
  /// The Jacobian's values at x in jacobian_structure()'s order.
  virtual bool jacobian_values(const double* x, double* values) = 0;
  /// In OUT, the same motion as x traversed FACTOR times slower (every duration multiplied by
  /// FACTOR, nothing else changed); false when the program cannot say. The stall rule tries
  /// such points as candidates (IpoptSettings::slowed_factors): they are checked like any other.
  virtual bool slowed(const double* x, double factor, std::vector<double>& out) const {
    (void)x, (void)factor, (void)out;
    return false;
  }
  /// Per row, an earlier row whose value and gradient are exactly this one's negated at every x
  /// (g and -g at one instant: a limit's upper and lower side), or -1; empty when there is none.
  /// The Ipopt adapter hands such a pair over as one row with both bounds, which halves the
  /// rows of the KKT system it factorises at every iteration (docs/PERFORMANCE.md).
  virtual std::vector<int> negated_rows() const { return {}; }
};

}  // namespace safemotion::planner
