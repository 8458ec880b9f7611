// A dense, damped BFGS approximation of the Lagrangian's Hessian, handed to Ipopt as its "exact"
// Hessian. The planner has ~20 variables: a dense n x n matrix costs nothing, while Ipopt's own
// limited-memory model with a long history solves the KKT system for 2 x history extra
// right-hand sides per iteration, which was most of a solve's time (docs/PERFORMANCE.md).
//
// Powell's damping (Nocedal and Wright, Numerical Optimization, procedure 18.2) keeps the matrix
// positive definite when the step's curvature s'y is small or negative, as it is across the safe
// rows' kinks. The first update, when its s'y > 0, scales the identity by y'y / s'y first
// (ibid., eq. 6.20).
#pragma once

#include <vector>

namespace safemotion::planner {

class DenseBfgs {
 public:
  explicit DenseBfgs(int n);

  /// The secant pair: s = x_new - x_old, y = grad L(x_new) - grad L(x_old) (same multipliers).
  /// Ignored when s is zero or the pair carries no finite curvature.
  void update(const std::vector<double>& s, const std::vector<double>& y);

  /// The lower triangle, row by row: (0,0), (1,0), (1,1), (2,0), ...
  void lower_triangle(double* values) const;
  /// The rows and columns of lower_triangle's entries, for an n x n matrix.
  static void structure(int n, int* rows, int* cols);

  int size() const { return n_; }

 private:
  int n_;
  bool scaled_ = false;
  std::vector<double> b_;  // row-major n x n, symmetric
};

}  // namespace safemotion::planner
