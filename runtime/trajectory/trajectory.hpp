// Joint trajectories on a clamped uniform B-spline with duration T (docs/DESIGN.md, section 3):
//   q_i(s) = sum_j P[i][j] B_j(s),  q-dot_i = q_i'(s) / T,  q-ddot_i = q_i''(s) / T^2,  s = t / T,
// in double, with exact derivatives with respect to the control points and T; and the cyclic
// and rest conditions as a map from the planner's free parameters X to the control points.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runtime/trajectory/bspline.hpp"

namespace safemotion {

/// q, q-dot, q-ddot of every joint at one s (chain order).
struct TrajectorySample {
  std::vector<double> q, qd, qdd;
};

/// Derivatives of a TrajectorySample. q_i depends only on joint i's control points
/// P[i][first .. first+p], with weights independent of i:
///   dq_i/dP[i][first+a] = dq_dp[a] = B(s),  dqd_i/dP = dqd_dp[a] = B'(s)/T,
///   dqdd_i/dP = dqdd_dp[a] = B''(s)/T^2,
/// and on T: dqd_i/dT = -q_i'/T^2, dqdd_i/dT = -2 q_i''/T^3 (dq_i/dT = 0).
struct TrajectoryDerivatives {
  int first = 0;
  std::vector<double> dq_dp, dqd_dp, dqdd_dp;  // p + 1 entries
  std::vector<double> dqd_dT, dqdd_dT;         // one per joint
};

class Trajectory {
 public:
  /// control_points[i] holds joint i's n control points. Throws std::invalid_argument on a size
  /// mismatch, a non-finite value, or a duration that is not finite and > 0.
  Trajectory(BSpline basis, double duration, std::vector<std::vector<double>> control_points);

  const BSpline& basis() const { return basis_; }
  double duration() const { return duration_; }
  int num_joints() const { return static_cast<int>(ctrl_.size()); }
  const std::vector<std::vector<double>>& control_points() const { return ctrl_; }
  const std::vector<double>& control_points(int joint) const {
    return ctrl_[static_cast<std::size_t>(joint)];
  }

  /// d^deriv q_joint / ds^deriv at s (derivatives with respect to normalised time).
  double value_s(int joint, double s, int deriv = 0) const;
  double q(int joint, double s) const { return value_s(joint, s, 0); }
  double qd(int joint, double s) const { return value_s(joint, s, 1) / duration_; }
  double qdd(int joint, double s) const { return value_s(joint, s, 2) / (duration_ * duration_); }

  /// Every joint at s in [0, 1].
  TrajectorySample sample(double s) const;
  void sample(double s, TrajectorySample& out) const;

  /// The sample and its derivatives with respect to the control points and T.
  void sample_with_derivatives(double s, TrajectorySample& out, TrajectoryDerivatives& d) const;

 private:
  BSpline basis_;
  double duration_;
  std::vector<std::vector<double>> ctrl_;
};

/// The joint that mirrors each joint (frontend/mirror_pairs.hpp): by EXPLICIT pairs, the others
/// by name; a joint with no partner in the list maps to itself. Throws std::invalid_argument on
/// duplicate names or a bad explicit pair.
std::vector<int> mirror_permutation(const std::vector<std::string>& joints,
                                    const std::map<std::string, std::string>& explicit_pairs = {});

enum class CyclicMode {
  None,      // no end condition between the start and the end
  Mirror,    // positions: q(1) = M q(0), M the mirror permutation (the paper's)
  Periodic,  // positions and velocities: q(1) = M q(0) and q'(1) = M q'(0)
};

/// "none", "mirror", "periodic".
const char* cyclic_name(CyclicMode mode);

/// The planner's parameters X -> (T, control points), eliminating the control points that the
/// end conditions fix. X[0] = T; then, joint by joint in chain order, the free control points of
/// the joint in increasing order. Every free control point is one parameter; a fixed one is a
/// linear combination of parameters (Term), exact by construction. With n control points
/// P[i][0..n-1], degree p, N = n - p uniform knot spans (q'(0) = p N (P1 - P0), q'(1) =
/// p N (P[n-1] - P[n-2]); q''(0) = 0 given q'(0) = 0 iff P2 = P1, likewise at the end):
/// and s(i) = +1 or -1 the sign joint i takes in the mirrored posture (frontend/mirror_signs.hpp):
///   Mirror    P[i][n-1] = s(i) P[m(i)][0]                        (free: P0 .. P[n-2])
///   Periodic  P[i][n-1] = s(i) P[m(i)][0], P[i][n-2] = s(i) (2 P[m(i)][0] - P[m(i)][1])
///             (so P[i][n-1] - P[i][n-2] = s(i) (P[m(i)][1] - P[m(i)][0]))  (free: P0 .. P[n-3])
///   rest order r (1: q' = 0 at both ends, 2: also q'' = 0): P[i][1..r] = P[i][0] and, at the end,
///     cyclic  P[i][n-1-r .. n-1] = s(i) P[m(i)][0] (the periodic velocity condition then holds),
///     None    P[i][n-1-r .. n-2] = P[i][n-1].
/// Under None without rest every control point is free.
class CyclicMap {
 public:
  /// P[i][j] = sum of weight * X[parameter] over its terms.
  struct Term {
    int parameter = 0;
    double weight = 1.0;
  };

  /// mirror[i] is joint i's partner (an involution: mirror[mirror[i]] == i) and sign[i] its sign
  /// (+1 or -1, the same for both of a pair; empty: all +1); both ignored for None. rest_order is
  /// 0, 1 or 2. Throws std::invalid_argument when the mirror is not a permutation of 0..nj-1
  /// that is its own inverse, the signs do not fit it, or num_control_points <
  /// minimum_control_points.
  CyclicMap(CyclicMode mode, std::vector<int> mirror, int num_control_points, int rest_order = 0,
            std::vector<int> sign = {});

  /// The fewest control points the conditions allow: 2 for Mirror and None without rest (the
  /// spline itself needs degree + 1); otherwise the points tied to the start posture (1 + r),
  /// those tied to the end (1 + max(r, 1 for Periodic); 1 + r under None) and one more that is
  /// free to move (4 for Periodic, 5 with rest, 7 with rest order 2).
  static int minimum_control_points(CyclicMode mode, int rest_order);

  CyclicMode mode() const { return mode_; }
  int rest_order() const { return rest_; }
  int num_joints() const { return static_cast<int>(mirror_.size()); }
  int num_control_points() const { return n_; }
  const std::vector<int>& mirror() const { return mirror_; }
  const std::vector<int>& sign() const { return sign_; }
  /// Free control points per joint (the same for every joint): n - 1 for Mirror, n for None.
  int num_free() const { return static_cast<int>(free_j_.size()); }
  /// 1 + num_joints * num_free: 19 for the HOAP-3 sagittal chain, degree 3, 4 control points.
  int num_parameters() const { return 1 + num_joints() * num_free(); }

  static constexpr int kDurationIndex = 0;
  /// Control point j of joint i in terms of X.
  const std::vector<Term>& terms(int joint, int j) const {
    return terms_[static_cast<std::size_t>(joint * n_ + j)];
  }
  /// The index in X that control point j of joint i equals, or -1 when it is a combination.
  int parameter_index(int joint, int j) const;
  /// The control point (joint, j) that parameter k >= 1 is.
  std::pair<int, int> free_point(int k) const;

  /// The trajectory for parameters x (num_parameters() values).
  Trajectory to_trajectory(const BSpline& basis, const std::vector<double>& x) const;
  /// Control points from x, without building a Trajectory.
  std::vector<std::vector<double>> control_points(const std::vector<double>& x) const;
  /// The parameters of a trajectory (its fixed control points are ignored; see cyclic_residual).
  std::vector<double> to_parameters(const Trajectory& trajectory) const;
  /// max_i |P[i][n-1] - s(i) P[mirror(i)][0]| (0 for None): how far a trajectory's positions are
  /// from cyclic (planner/continuity.hpp checks every condition).
  double cyclic_residual(const Trajectory& trajectory) const;

  /// Chain rule through the map: given dF/dP[i][j] and dF/dT, return dF/dX (dF/dX[k] = sum of
  /// weight * dF/dP[i][j] over the terms of X[k], plus dF/dT for k = 0).
  std::vector<double> chain_gradient(const std::vector<std::vector<double>>& df_dp,
                                     double df_dT) const;

 private:
  CyclicMode mode_;
  std::vector<int> mirror_;
  std::vector<int> sign_;
  int n_;
  int rest_;
  std::vector<int> free_j_;               // the free control point indices of a joint
  std::vector<std::vector<Term>> terms_;  // joint-major, n per joint
};

}  // namespace safemotion
