#include "frontend/mirror_signs.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "frontend/chain_pose.hpp"

namespace safemotion {
namespace {

// Central-difference step (radians or metres): large enough that rounding (1e-16 / h) is far
// below the truncation error (h^2), which the loose match below absorbs.
constexpr double kStep = 1e-4;
// A sign matches when the derivatives agree to this fraction of their size; the other sign then
// misses by about twice their size. The legs' small differences are the deviation's business.
constexpr double kMatch = 0.1;

/// M T^-1 M, M = diag(1, -1, 1).
Transform<double> mirrored_inverse(const Transform<double>& t) {
  Transform<double> inv = inverse(t);
  const double m[3] = {1.0, -1.0, 1.0};
  for (int i = 0; i < 3; ++i) {
    inv.pos[i] *= m[i];
    for (int j = 0; j < 3; ++j) inv.rot(i, j) *= m[i] * m[j];
  }
  return inv;
}

/// The 12 numbers of a pose: position, then the rotation row by row.
std::vector<double> flat(const Transform<double>& t) {
  std::vector<double> v{t.pos[0], t.pos[1], t.pos[2]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v.push_back(t.rot(i, j));
  return v;
}

/// d flat(F(q)) / d q_j at q = 0 by central differences.
template <class F>
std::vector<double> derivative(const Model& model, int j, F&& f) {
  std::vector<double> q(static_cast<size_t>(model.nq()), 0.0);
  q[static_cast<size_t>(j)] = kStep;
  const std::vector<double> up = flat(f(q));
  q[static_cast<size_t>(j)] = -kStep;
  const std::vector<double> down = flat(f(q));
  std::vector<double> d(up.size());
  for (size_t i = 0; i < d.size(); ++i) d[i] = (up[i] - down[i]) / (2.0 * kStep);
  return d;
}

double distance(const std::vector<double>& a, const std::vector<double>& b, double sign) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - sign * b[i]) * (a[i] - sign * b[i]);
  return std::sqrt(s);
}

double norm(const std::vector<double>& a) { return distance(a, a, 0.0); }

}  // namespace

std::vector<double> mirrored_posture(const std::vector<double>& q, const std::vector<int>& partner,
                                     const std::vector<int>& sign) {
  std::vector<double> out(q.size());
  for (size_t i = 0; i < q.size(); ++i) out[i] = sign[i] * q[static_cast<size_t>(partner[i])];
  return out;
}

std::vector<int> mirror_signs(const Model& model, const std::vector<int>& partner) {
  const int n = model.nq();
  std::vector<int> sign(static_cast<size_t>(n), 1);
  const auto name = [&](int i) { return model.joints[static_cast<size_t>(i)].name; };
  for (int j = 0; j < n; ++j) {
    const int m = partner[static_cast<size_t>(j)];
    const std::vector<double> image = derivative(model, j, [&](const std::vector<double>& q) {
      return mirrored_inverse(chain_tip_pose(model, q));
    });
    const std::vector<double> direct = derivative(
        model, m, [&](const std::vector<double>& q) { return chain_tip_pose(model, q); });
    const double size = std::fmax(norm(image), norm(direct));
    const double same = distance(image, direct, 1.0), opposite = distance(image, direct, -1.0);
    if (!(std::fmin(same, opposite) <= kMatch * size))
      throw std::invalid_argument(
          "joint " + name(m) + " does not move as the mirror image of " + name(j) +
          " (neither its value nor its negative turns the tip as the reflection does)");
    sign[static_cast<size_t>(m)] = same <= opposite ? 1 : -1;
  }
  for (int i = 0; i < n; ++i)
    if (sign[static_cast<size_t>(i)] != sign[static_cast<size_t>(partner[static_cast<size_t>(i)])])
      throw std::invalid_argument("joints " + name(i) + " and " +
                                  name(partner[static_cast<size_t>(i)]) +
                                  " mirror each other with opposite signs");
  return sign;
}

std::vector<std::vector<double>> sample_postures(const Model& model, int count) {
  std::mt19937_64 rng(20240611);
  std::vector<std::vector<double>> out;
  for (int c = 0; c < count; ++c) {
    std::vector<double> q;
    for (const ChainJoint& j : model.joints) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      const double lo = j.limits.has_position ? j.limits.lower : -1.0;
      const double hi = j.limits.has_position ? j.limits.upper : 1.0;
      q.push_back(lo + (hi - lo) * u);
    }
    out.push_back(std::move(q));
  }
  return out;
}

MirrorDeviation mirror_deviation(const Model& model, const std::vector<int>& partner,
                                 const std::vector<int>& sign) {
  MirrorDeviation d;
  for (const std::vector<double>& q : sample_postures(model, 4)) {
    const Transform<double> expect = mirrored_inverse(chain_tip_pose(model, q)),
                            got = chain_tip_pose(model, mirrored_posture(q, partner, sign));
    for (int i = 0; i < 3; ++i) {
      d.position = std::fmax(d.position, std::fabs(expect.pos[i] - got.pos[i]));
      for (int j = 0; j < 3; ++j)
        d.rotation = std::fmax(d.rotation, std::fabs(expect.rot(i, j) - got.rot(i, j)));
    }
  }
  return d;
}

}  // namespace safemotion
