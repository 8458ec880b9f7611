// The planner's nonlinear program, independent of any solver (docs/DESIGN.md section 3; the
// paper, sections III and IV):
//
//   variables   X = (T, free control points), CyclicMap order; T within the duration bounds,
//               each control point within its joint's box (NlpSpec::control_point_bounds);
//   cost        T (time), or T * integral_0^1 Gamma^T Gamma ds (energy) by Gauss-Legendre
//               quadrature on every knot span, with its exact gradient (product rule with T);
//   equalities  tip-pose components at s = 0 and s = 1 minus their targets (boundary.hpp);
//   inequalities, for every constraint g(s) <= limit:
//     classical  g(s_k) at N grid points s_k = k / (N - 1) (ends included), gradient at s_k;
//     safe       the guaranteed upper bound of max g over each of K equal intervals, by uniform
//                splitting into N_b sub-intervals with the chosen form (or adaptive bisection
//                to a tolerance), gradient = the gradient of g at the middle of the
//                sub-interval that gave the maximum (paper eq. 21).
//
// Gradients at one s: the B-spline inputs' derivatives with respect to the control points and T
// (Trajectory::sample_with_derivatives), the outputs' through the derivative kernel's Jacobian
// d(outputs)/d(inputs), chained to X through the cyclic map's terms. The Jacobian is
// computed dense (rows x variables, row-major) and handed to a solver in its structural
// pattern: a row depends on the control points of the knot spans its point or interval touches,
// of the joints its signals involve (q_i, q-dot_i, q-ddot_i: joint i; a kernel output: every
// joint; the tip pose depends on q only), and on T when q-dot, q-ddot or a dynamic output is
// involved. With one cubic segment a position row has 4 entries, a velocity row 5, a torque or
// ZMP row 19.
//
// Instant constraints (Constraint::at) are one row each, g at that s for either method, after
// the others.
//
// Rows: the equalities first, then the inequalities over the whole motion, grouped by grid point
// or interval k and, within a group, in the constraint order (of those constraints: row =
// equalities + k * whole-motion constraints + c); then one row per instant constraint.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "runtime/bound/constraints.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/evaluation_threads.hpp"
#include "runtime/planner/solver_nlp.hpp"
#include "runtime/problem/problem.hpp"
#include "runtime/trajectory/trajectory.hpp"

namespace safemotion::planner {

struct NlpSpec {
  int degree = 3;
  int control_points = 4;
  CyclicMode cyclic = CyclicMode::Mirror;
  int rest_order = 0;            // CyclicMap: 1 q' = 0, 2 also q'' = 0 at the ends
  std::vector<int> mirror;       // joint partners (mirror_permutation)
  std::vector<int> mirror_sign;  // their signs in the mirrored posture (empty: all +1)
  std::pair<double, double> duration{0.1, 5.0};  // bounds on T
  /// Per joint, bounds on every one of its control points (empty: unbounded).
  std::vector<std::pair<double, double>> control_point_bounds;
  std::vector<Constraint> constraints;  // g(s) <= limit, the limits the solver is given
  std::vector<PoseEquality> equalities;
  bool planar_pitch = false;  // pitch by the planar formula (BoundaryChoice::planar)
  CostKind cost = CostKind::Time;
  Discretisation discretisation;
  int quadrature_points = 20;  // Gauss-Legendre nodes per knot span (energy)
};

/// Work done, for the solver block of a result.
struct NlpCounters {
  long cost_evaluations = 0;        // cost values (with gradient)
  long constraint_evaluations = 0;  // constraint vectors at a new X
  long jacobian_evaluations = 0;    // constraint Jacobians
  long interval_evaluations = 0;    // piece enclosures (interval or Taylor kernel calls)
  long point_evaluations = 0;       // double or derivative kernel calls
};

/// An inequality row: constraint CONSTRAINT (spec order) at grid point or interval INDEX, over
/// [s0, s1] (s0 == s1 for a grid point; INDEX -1 and s0 == s1 == at for an instant constraint).
struct InequalityRow {
  int constraint = 0;
  int index = 0;
  double s0 = 0.0, s1 = 0.0;
};

/// Gauss-Legendre nodes and weights on [0, 1] (N points, exact for degree 2N - 1).
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

class PlannerNlp : public SolverNlp {
 public:
  /// Throws std::invalid_argument on an inconsistent spec (joint counts, discretisation).
  PlannerNlp(const KernelSet& kernels, NlpSpec spec);

  const NlpSpec& spec() const { return spec_; }
  const BSpline& basis() const { return basis_; }
  const CyclicMap& map() const { return map_; }
  const KernelSet& kernels() const { return kernels_; }
  const std::vector<InequalityRow>& rows() const { return rows_; }

  int num_variables() const override { return map_.num_parameters(); }
  int num_equalities() const { return static_cast<int>(spec_.equalities.size()); }
  int num_inequalities() const { return static_cast<int>(rows_.size()); }
  int num_constraints() const override { return num_equalities() + num_inequalities(); }

  /// Bounds on X (infinite where unbounded) and on the constraint rows: equalities [0, 0],
  /// inequalities [-inf, limit].
  void variable_bounds(std::vector<double>& lo, std::vector<double>& hi) const override;
  void constraint_bounds(std::vector<double>& lo, std::vector<double>& hi) const override;

  /// The cost at x and its gradient (num_variables entries). False when x gives no trajectory or
  /// the value is not finite.
  bool cost(const double* x, double& value, double* gradient) override;

  /// Every row's value at x (num_constraints entries). False when x gives no trajectory or a
  /// value is not finite (an unbounded enclosure).
  bool constraints(const double* x, double* g) override;
  /// The dense Jacobian at x, row-major (num_constraints x num_variables).
  bool jacobian(const double* x, double* jac);
  /// The structural nonzeros (row, column), row by row in increasing column order, and the
  /// Jacobian's values there (jacobian_structure().size() entries). Entries outside the
  /// structure are exactly 0.
  const std::vector<std::pair<int, int>>& jacobian_structure() const override { return structure_; }
  bool jacobian_values(const double* x, double* values) override;
  /// X with T multiplied by FACTOR.
  bool slowed(const double* x, double factor, std::vector<double>& out) const override;
  /// Rows at one instant (a classical grid point's group, or instant constraints at the same s)
  /// whose functions are each other's negation term by term: value and gradient are then
  /// negated exactly. None between the safe method's interval rows (an upper bound of -g is not
  /// the negated upper bound of g).
  std::vector<int> negated_rows() const override { return negated_; }

  /// Where each inequality row's gradient is taken at x (the grid point, or the middle of the
  /// worst sub-interval), after constraints(x).
  const std::vector<double>& gradient_points() const { return eval_.points; }

  /// Every constraint function's value g(s) at x (spec.constraints order), in double.
  std::vector<double> point_values(const double* x, double s);

  Trajectory trajectory(const double* x) const;
  const NlpCounters& counters() const { return counters_; }

  /// Shares the safe rows' enclosures (sub-interval by sub-interval with uniform splitting,
  /// interval by interval with adaptive bisection) and the Jacobian's gradients (point by point)
  /// among THREADS; nullptr: this thread alone. The values do not depend on it.
  /// THREADS must outlive its use here, and serve one evaluation at a time.
  void set_threads(EvaluationThreads* threads);

 private:
  /// Signals at one s and, with gradients, d(signal)/dX (signals x variables, row-major).
  struct Point {
    std::vector<double> signals;
    std::vector<double> dsignals;
  };
  /// One thread's scratch for point() and what it counted there.
  struct Scratch {
    TrajectorySample sample;
    TrajectoryDerivatives derivs;
    std::vector<double> in, jac_kernel;
    Point p;
    long points = 0;
  };
  void point(const Trajectory& t, double s, bool gradients, Point& out, Scratch& w);
  /// TASK(i, scratch) for i in [0, COUNT), on the threads when set.
  void for_each(int count, const std::function<void(int, Scratch&)>& task);
  void collect_points();                 // the scratches' point counts join counters_
  bool evaluate(const double* x);        // constraint values, cached by x
  bool dense_jacobian(const double* x);  // eval_.jac at x, cached with the values
  /// For each constraint, the sample of [s0, s1] (sub-interval ends and middles) where g is
  /// largest, the first of them on a tie: where the gradient of its row is taken.
  struct SampledMaxima {
    std::vector<double> best, at;
    std::vector<bool> found;  // at is one of the samples looked at
  };
  /// Over samples FIRST .. LAST of the SAMPLES + 1 points split_point(s0, s1, i, SAMPLES).
  void sampled_maxima(const Trajectory& t, double s0, double s1, int samples, int first, int last,
                      Scratch& w, SampledMaxima& out);
  /// INTO, over some samples, with NEXT, over the ones after them: as one pass over both.
  static void merge_maxima(SampledMaxima& into, const SampledMaxima& next);
  double equality_value(const PoseEquality& eq, const Point& p, double* grad_out) const;
  void build_structure();
  void find_negated_rows();

  const KernelSet& kernels_;
  NlpSpec spec_;
  BSpline basis_;
  CyclicMap map_;
  BoundSettings bound_settings_;
  std::vector<size_t> whole_;  // the whole-motion constraints (spec order), one per row of a group
  std::vector<Affine> gs_;     // their functions
  std::vector<InequalityRow> rows_;
  size_t grouped_rows_ = 0;   // rows_ before the instant ones
  std::vector<int> negated_;  // negated_rows()
  std::vector<std::pair<int, int>> structure_;
  std::vector<double> gl_nodes_, gl_weights_;
  NlpCounters counters_;

  struct Evaluation {
    std::vector<double> x;
    bool valid = false, ok = false, jacobian_ok = false;
    std::vector<double> g;       // every row
    std::vector<double> points;  // per inequality row
    std::vector<double> jac;
  } eval_;
  struct CostCache {
    std::vector<double> x;
    bool valid = false, ok = false;
    double value = 0.0;
    std::vector<double> gradient;
  } cost_;
  EvaluationThreads* threads_ = nullptr;
  std::vector<Scratch> scratch_;  // one per thread
  std::vector<double> sites_;     // the Jacobian's distinct points, increasing
  std::vector<Point> site_points_;
};

}  // namespace safemotion::planner
