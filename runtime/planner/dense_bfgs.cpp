#include "runtime/planner/dense_bfgs.hpp"

#include <cmath>

namespace safemotion::planner {

DenseBfgs::DenseBfgs(int n) : n_(n), b_(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0) {
  for (int i = 0; i < n; ++i) b_[static_cast<size_t>(i * n + i)] = 1.0;
}

void DenseBfgs::update(const std::vector<double>& s, const std::vector<double>& y_in) {
  const size_t n = static_cast<size_t>(n_);
  double ss = 0.0, sy = 0.0, yy = 0.0;
  for (size_t i = 0; i < n; ++i) {
    ss += s[i] * s[i];
    sy += s[i] * y_in[i];
    yy += y_in[i] * y_in[i];
  }
  if (!(ss > 0.0) || !std::isfinite(sy) || !std::isfinite(yy)) return;
  if (!scaled_ && sy > 0.0) {
    for (double& v : b_) v *= yy / sy;
    scaled_ = true;
  }
  std::vector<double> bs(n, 0.0);
  double sbs = 0.0;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) bs[i] += b_[i * n + j] * s[j];
    sbs += s[i] * bs[i];
  }
  if (!(sbs > 0.0)) return;
  // Damping: r = theta y + (1 - theta) B s with s'r >= 0.2 s'Bs.
  const double theta = sy >= 0.2 * sbs ? 1.0 : 0.8 * sbs / (sbs - sy);
  std::vector<double> r(n);
  double sr = 0.0;
  for (size_t i = 0; i < n; ++i) {
    r[i] = theta * y_in[i] + (1.0 - theta) * bs[i];
    sr += s[i] * r[i];
  }
  if (!(sr > 0.0)) return;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) b_[i * n + j] += r[i] * r[j] / sr - bs[i] * bs[j] / sbs;
  scaled_ = true;  // only the identity is scaled
}

void DenseBfgs::structure(int n, int* rows, int* cols) {
  int k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      rows[k] = i;
      cols[k] = j;
      ++k;
    }
}

void DenseBfgs::lower_triangle(double* values) const {
  size_t k = 0;
  const size_t n = static_cast<size_t>(n_);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j <= i; ++j) values[k++] = b_[i * n + j];
}

}  // namespace safemotion::planner
