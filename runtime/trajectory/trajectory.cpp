#include "runtime/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "frontend/mirror_pairs.hpp"

namespace safemotion {

Trajectory::Trajectory(BSpline basis, double duration,
                       std::vector<std::vector<double>> control_points)
    : basis_(std::move(basis)), duration_(duration), ctrl_(std::move(control_points)) {
  if (!(std::isfinite(duration_) && duration_ > 0.0)) {
    throw std::invalid_argument("trajectory: duration must be finite and > 0, got " +
                                std::to_string(duration_));
  }
  for (std::size_t i = 0; i < ctrl_.size(); ++i) {
    if (static_cast<int>(ctrl_[i].size()) != basis_.num_control_points()) {
      throw std::invalid_argument("trajectory: joint " + std::to_string(i) + " has " +
                                  std::to_string(ctrl_[i].size()) + " control points, expected " +
                                  std::to_string(basis_.num_control_points()));
    }
    for (double v : ctrl_[i]) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument("trajectory: non-finite control point for joint " +
                                    std::to_string(i));
      }
    }
  }
}

double Trajectory::value_s(int joint, double s, int deriv) const {
  return basis_.evaluate(ctrl_[static_cast<std::size_t>(joint)].data(), s, deriv);
}

void Trajectory::sample(double s, TrajectorySample& out) const {
  TrajectoryDerivatives d;
  sample_with_derivatives(s, out, d);
}

TrajectorySample Trajectory::sample(double s) const {
  TrajectorySample out;
  sample(s, out);
  return out;
}

void Trajectory::sample_with_derivatives(double s, TrajectorySample& out,
                                         TrajectoryDerivatives& d) const {
  BasisSample b;
  basis_.basis(s, b);
  const std::size_t nj = ctrl_.size();
  const std::size_t m = b.value.size();
  const double inv_t = 1.0 / duration_;
  const double inv_t2 = inv_t * inv_t;
  out.q.assign(nj, 0.0);
  out.qd.assign(nj, 0.0);
  out.qdd.assign(nj, 0.0);
  d.first = b.first;
  d.dq_dp = b.value;
  d.dqd_dp.resize(m);
  d.dqdd_dp.resize(m);
  for (std::size_t a = 0; a < m; ++a) {
    d.dqd_dp[a] = b.d1[a] * inv_t;
    d.dqdd_dp[a] = b.d2[a] * inv_t2;
  }
  d.dqd_dT.assign(nj, 0.0);
  d.dqdd_dT.assign(nj, 0.0);
  for (std::size_t i = 0; i < nj; ++i) {
    double v = 0.0, v1 = 0.0, v2 = 0.0;
    for (std::size_t a = 0; a < m; ++a) {
      const double p = ctrl_[i][static_cast<std::size_t>(b.first) + a];
      v += p * b.value[a];
      v1 += p * b.d1[a];
      v2 += p * b.d2[a];
    }
    out.q[i] = v;
    out.qd[i] = v1 * inv_t;
    out.qdd[i] = v2 * inv_t2;
    d.dqd_dT[i] = -v1 * inv_t2;
    d.dqdd_dT[i] = -2.0 * v2 * inv_t2 * inv_t;
  }
}

std::vector<int> mirror_permutation(const std::vector<std::string>& joints,
                                    const std::map<std::string, std::string>& explicit_pairs) {
  return pair_mirror_joints(joints, explicit_pairs).partner;
}

const char* cyclic_name(CyclicMode mode) {
  switch (mode) {
    case CyclicMode::Mirror:
      return "mirror";
    case CyclicMode::Periodic:
      return "periodic";
    case CyclicMode::None:
    default:
      return "none";
  }
}

int CyclicMap::minimum_control_points(CyclicMode mode, int rest_order) {
  if (rest_order == 0 && mode != CyclicMode::Periodic) return 2;
  const int start = 1 + rest_order;
  const int end =
      1 + (mode == CyclicMode::None ? rest_order
                                    : std::max(rest_order, mode == CyclicMode::Periodic ? 1 : 0));
  return start + end + 1;
}

CyclicMap::CyclicMap(CyclicMode mode, std::vector<int> mirror, int num_control_points,
                     int rest_order, std::vector<int> sign)
    : mode_(mode),
      mirror_(std::move(mirror)),
      sign_(std::move(sign)),
      n_(num_control_points),
      rest_(rest_order) {
  if (sign_.empty()) sign_.assign(mirror_.size(), 1);
  if (rest_ < 0 || rest_ > 2)
    throw std::invalid_argument("cyclic map: the rest order must be 0, 1 or 2, got " +
                                std::to_string(rest_));
  const int minimum = minimum_control_points(mode_, rest_);
  if (n_ < minimum) {
    throw std::invalid_argument("cyclic map: needs at least " + std::to_string(minimum) +
                                " control points per joint, got " + std::to_string(n_));
  }
  const int nj = num_joints();
  for (int i = 0; i < nj; ++i) {
    const int k = mirror_[static_cast<std::size_t>(i)];
    if (k < 0 || k >= nj || mirror_[static_cast<std::size_t>(k)] != i) {
      throw std::invalid_argument("cyclic map: the mirror is not an involution of the joints");
    }
    const int s = sign_.size() == mirror_.size() ? sign_[static_cast<std::size_t>(i)] : 0;
    if ((s != 1 && s != -1) || sign_[static_cast<std::size_t>(k)] != s)
      throw std::invalid_argument("cyclic map: the signs must be +1 or -1, the same for a pair");
  }
  // Which control points each condition fixes: [1, r] from the start, [end_first, n-1] (or
  // [end_first, n-2] under None, whose last point stays free) from the end.
  const bool cyclic = mode_ != CyclicMode::None;
  const int tied_end = cyclic ? std::max(rest_, mode_ == CyclicMode::Periodic ? 1 : 0) : rest_;
  const int end_first = n_ - 1 - tied_end;
  const int end_last = cyclic ? n_ - 1 : n_ - 2;
  const auto fixed = [&](int j) {
    return (j >= 1 && j <= rest_) || (j >= end_first && j <= end_last);
  };
  for (int j = 0; j < n_; ++j)
    if (!fixed(j)) free_j_.push_back(j);
  std::vector<int> slot(static_cast<std::size_t>(n_), -1);  // j -> position among the free
  for (std::size_t f = 0; f < free_j_.size(); ++f)
    slot[static_cast<std::size_t>(free_j_[f])] = static_cast<int>(f);
  const auto param = [&](int joint, int j) {
    return 1 + joint * num_free() + slot[static_cast<std::size_t>(j)];
  };
  terms_.assign(static_cast<std::size_t>(nj * n_), {});
  for (int i = 0; i < nj; ++i) {
    const int m = mirror_[static_cast<std::size_t>(i)];
    const double s = sign_[static_cast<std::size_t>(i)];
    for (int j = 0; j < n_; ++j) {
      std::vector<Term>& t = terms_[static_cast<std::size_t>(i * n_ + j)];
      if (!fixed(j)) {
        t = {{param(i, j), 1.0}};
      } else if (j <= rest_) {
        t = {{param(i, 0), 1.0}};
      } else if (!cyclic) {
        t = {{param(i, n_ - 1), 1.0}};
      } else if (j == n_ - 1 || rest_ > 0) {
        t = {{param(m, 0), s}};
      } else {  // Periodic, j = n - 2: P[n-1] - P[n-2] = s (P[m][1] - P[m][0])
        t = {{param(m, 0), 2.0 * s}, {param(m, 1), -s}};
      }
    }
  }
}

int CyclicMap::parameter_index(int joint, int j) const {
  const std::vector<Term>& t = terms(joint, j);
  return t.size() == 1 && t[0].weight == 1.0 ? t[0].parameter : -1;
}

std::pair<int, int> CyclicMap::free_point(int k) const {
  if (k < 1 || k >= num_parameters())
    throw std::invalid_argument("cyclic map: no free control point " + std::to_string(k));
  return {(k - 1) / num_free(), free_j_[static_cast<std::size_t>((k - 1) % num_free())]};
}

std::vector<std::vector<double>> CyclicMap::control_points(const std::vector<double>& x) const {
  if (static_cast<int>(x.size()) != num_parameters()) {
    throw std::invalid_argument("cyclic map: expected " + std::to_string(num_parameters()) +
                                " parameters, got " + std::to_string(x.size()));
  }
  std::vector<std::vector<double>> p(static_cast<std::size_t>(num_joints()),
                                     std::vector<double>(static_cast<std::size_t>(n_)));
  for (int i = 0; i < num_joints(); ++i) {
    for (int j = 0; j < n_; ++j) {
      double v = 0.0;
      for (const Term& t : terms(i, j)) v += t.weight * x[static_cast<std::size_t>(t.parameter)];
      p[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = v;
    }
  }
  return p;
}

Trajectory CyclicMap::to_trajectory(const BSpline& basis, const std::vector<double>& x) const {
  if (basis.num_control_points() != n_) {
    throw std::invalid_argument("cyclic map: the basis has " +
                                std::to_string(basis.num_control_points()) +
                                " control points, the map " + std::to_string(n_));
  }
  std::vector<std::vector<double>> p = control_points(x);
  return Trajectory(basis, x[kDurationIndex], std::move(p));
}

std::vector<double> CyclicMap::to_parameters(const Trajectory& trajectory) const {
  if (trajectory.num_joints() != num_joints() || trajectory.basis().num_control_points() != n_) {
    throw std::invalid_argument("cyclic map: the trajectory's shape does not match the map");
  }
  std::vector<double> x(static_cast<std::size_t>(num_parameters()));
  x[kDurationIndex] = trajectory.duration();
  for (int k = 1; k < num_parameters(); ++k) {
    const auto [i, j] = free_point(k);
    x[static_cast<std::size_t>(k)] = trajectory.control_points(i)[static_cast<std::size_t>(j)];
  }
  return x;
}

double CyclicMap::cyclic_residual(const Trajectory& trajectory) const {
  if (mode_ == CyclicMode::None) return 0.0;
  double worst = 0.0;
  for (int i = 0; i < num_joints(); ++i) {
    const double last = trajectory.control_points(i)[static_cast<std::size_t>(n_ - 1)];
    const double first = sign_[static_cast<std::size_t>(i)] *
                         trajectory.control_points(mirror_[static_cast<std::size_t>(i)])[0];
    worst = std::fmax(worst, std::fabs(last - first));
  }
  return worst;
}

std::vector<double> CyclicMap::chain_gradient(const std::vector<std::vector<double>>& df_dp,
                                              double df_dT) const {
  std::vector<double> g(static_cast<std::size_t>(num_parameters()), 0.0);
  g[kDurationIndex] = df_dT;
  for (int i = 0; i < num_joints(); ++i) {
    for (int j = 0; j < n_; ++j) {
      for (const Term& t : terms(i, j))
        g[static_cast<std::size_t>(t.parameter)] +=
            t.weight * df_dp[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    }
  }
  return g;
}

}  // namespace safemotion
