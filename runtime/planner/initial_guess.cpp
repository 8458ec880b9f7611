#include "runtime/planner/initial_guess.hpp"

#include <cmath>
#include <random>

#include "runtime/bound/constraints.hpp"
#include "runtime/planner/boundary.hpp"

namespace safemotion::planner {
namespace {

constexpr double kNoise = 0.05;       // rad, per interior control point
constexpr int kAttempts = 16;         // random postures tried
constexpr int kNewtonSteps = 50;      // Gauss-Newton steps per attempt
constexpr double kConverged = 1e-12;  // max |residual| (m, rad, m)
constexpr double kMaxStep = 0.3;      // rad, per Gauss-Newton step
constexpr double kDamping = 1e-12;

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Solves (A + damping I) y = b for a small dense symmetric A (row-major), by Gaussian
/// elimination with partial pivoting. Returns false when singular.
bool solve_small(std::vector<double> a, std::vector<double>& b) {
  const int n = static_cast<int>(b.size());
  for (int i = 0; i < n; ++i) a[static_cast<size_t>(i * n + i)] += kDamping;
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int i = k + 1; i < n; ++i)
      if (std::fabs(a[static_cast<size_t>(i * n + k)]) >
          std::fabs(a[static_cast<size_t>(p * n + k)]))
        p = i;
    if (a[static_cast<size_t>(p * n + k)] == 0.0) return false;
    if (p != k) {
      for (int j = 0; j < n; ++j)
        std::swap(a[static_cast<size_t>(k * n + j)], a[static_cast<size_t>(p * n + j)]);
      std::swap(b[static_cast<size_t>(k)], b[static_cast<size_t>(p)]);
    }
    for (int i = k + 1; i < n; ++i) {
      const double f = a[static_cast<size_t>(i * n + k)] / a[static_cast<size_t>(k * n + k)];
      for (int j = k; j < n; ++j)
        a[static_cast<size_t>(i * n + j)] -= f * a[static_cast<size_t>(k * n + j)];
      b[static_cast<size_t>(i)] -= f * b[static_cast<size_t>(k)];
    }
  }
  for (int k = n - 1; k >= 0; --k) {
    double v = b[static_cast<size_t>(k)];
    for (int j = k + 1; j < n; ++j)
      v -= a[static_cast<size_t>(k * n + j)] * b[static_cast<size_t>(j)];
    b[static_cast<size_t>(k)] = v / a[static_cast<size_t>(k * n + k)];
  }
  return true;
}

/// The centre of the ZMP range along each axis with one: the zmp block's, else the stance sole's
/// extent.
std::vector<std::pair<int, double>> zmp_centres(const Problem& problem, int axes) {
  std::vector<std::pair<int, double>> out;
  for (int axis = 0; axis < axes; ++axis) {
    const auto& range = axis == 0 ? problem.zmp_x : problem.zmp_y;
    if (range) {
      out.push_back({axis, 0.5 * (range->first + range->second)});
    } else if (!problem.sole.empty()) {
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& corner : problem.sole) {
        const double v = axis == 0 ? corner.first : corner.second;
        lo = std::fmin(lo, v);
        hi = std::fmax(hi, v);
      }
      out.push_back({axis, 0.5 * (lo + hi)});
    }
  }
  return out;
}

/// The static residuals of a posture at one end (s = 0 or 1) and their derivatives with respect
/// to it: that end's pose equalities (a swing sole flat on the ground at that end as z in the
/// middle of its band, pitch and roll 0), and a centred static ZMP.
class PostureProjection {
 public:
  PostureProjection(const PlannerNlp& nlp, const Problem& problem, double s)
      : k_(nlp.kernels()), spec_(nlp.spec()) {
    for (const PoseEquality& e : spec_.equalities)
      if (e.s == s) start_.push_back(e);
    if (swing_sole_flat(problem, s == 0.0 ? problem.start : problem.end)) {
      start_.push_back({"flat.z", s, PoseComponent::Z, problem.swing_clearance + 0.5 * kFlatBand});
      start_.push_back({"flat.pitch", s, PoseComponent::Pitch, 0.0});
      if (!spec_.planar_pitch) start_.push_back({"flat.roll", s, PoseComponent::Roll, 0.0});
    }
    mirrored_ = s == 0.0 && spec_.cyclic != CyclicMode::None;
    zmp_ = zmp_centres(problem, k_.layout.zmp_count > 1 ? 2 : 1);
  }

  /// True when there is an end pose to reach.
  bool has_pose_targets() const { return !start_.empty(); }

  /// Joint I's sign in the mirrored posture.
  double sign(int i) const {
    return spec_.mirror_sign.empty() ? 1.0 : spec_.mirror_sign[static_cast<size_t>(i)];
  }

  int rows() const { return static_cast<int>(start_.size() + zmp_.size()); }

  /// Residuals R and Jacobian J (rows x joints, row-major) at posture C.
  void evaluate(const std::vector<double>& c, std::vector<double>& r, std::vector<double>& j) {
    const int nj = k_.joints, nin = k_.inputs(), nout = k_.outputs();
    r.assign(static_cast<size_t>(rows()), 0.0);
    j.assign(static_cast<size_t>(rows() * nj), 0.0);
    std::vector<double> in(static_cast<size_t>(nin), 0.0), out(static_cast<size_t>(nout)),
        jac(static_cast<size_t>(nin * nout)), dout(static_cast<size_t>(nout));
    std::copy(c.begin(), c.end(), in.begin());
    k_.jacobian(in.data(), out.data(), jac.data());
    int row = 0;
    for (const PoseEquality& e : start_) {
      if (e.joint >= 0) {
        r[static_cast<size_t>(row)] = c[static_cast<size_t>(e.joint)] - e.target;
        j[static_cast<size_t>(row * nj + e.joint)] = 1.0;
        ++row;
        continue;
      }
      r[static_cast<size_t>(row)] = pose_residual(
          e.component,
          pose_component(e.component, spec_.planar_pitch, k_.layout, out.data(), dout.data()),
          e.target);
      for (int o = 0; o < nout; ++o)
        for (int i = 0; i < nj; ++i)
          j[static_cast<size_t>(row * nj + i)] +=
              dout[static_cast<size_t>(o)] * jac[static_cast<size_t>(o * nin + i)];
      ++row;
    }
    std::vector<double> mout(static_cast<size_t>(nout)), mjac(jac.size());
    if (mirrored_) {
      std::vector<double> min(static_cast<size_t>(nin), 0.0);
      for (int i = 0; i < nj; ++i)
        min[static_cast<size_t>(i)] =
            sign(i) * c[static_cast<size_t>(spec_.mirror[static_cast<size_t>(i)])];
      k_.jacobian(min.data(), mout.data(), mjac.data());
    }
    for (const auto& [axis, centre] : zmp_) {
      const int o = k_.layout.zmp + axis;
      double v = out[static_cast<size_t>(o)] - (mirrored_ ? 2.0 : 1.0) * centre;
      for (int i = 0; i < nj; ++i)
        j[static_cast<size_t>(row * nj + i)] = jac[static_cast<size_t>(o * nin + i)];
      if (mirrored_) {
        v += mout[static_cast<size_t>(o)];
        // d zmp(S c) / d c_i = s(i) d zmp / d q_mirror(i) at S c (a pair shares its sign)
        for (int i = 0; i < nj; ++i)
          j[static_cast<size_t>(row * nj + i)] +=
              sign(i) * mjac[static_cast<size_t>(o * nin + spec_.mirror[static_cast<size_t>(i)])];
      }
      r[static_cast<size_t>(row)] = v;
      ++row;
    }
  }

  /// Gauss-Newton from C; true when it converged (C is then the projection).
  bool project(std::vector<double>& c) {
    const int nj = k_.joints, m = rows();
    if (m == 0) return true;
    std::vector<double> r, j;
    for (int step = 0; step <= kNewtonSteps; ++step) {
      evaluate(c, r, j);
      double worst = 0.0;
      for (double v : r) worst = std::fmax(worst, std::fabs(v));
      if (!std::isfinite(worst)) return false;
      if (worst <= kConverged) return true;
      if (step == kNewtonSteps) break;
      std::vector<double> a(static_cast<size_t>(m * m), 0.0);
      for (int p = 0; p < m; ++p)
        for (int q = 0; q < m; ++q)
          for (int i = 0; i < nj; ++i)
            a[static_cast<size_t>(p * m + q)] +=
                j[static_cast<size_t>(p * nj + i)] * j[static_cast<size_t>(q * nj + i)];
      std::vector<double> y = r;
      if (!solve_small(a, y)) return false;
      std::vector<double> d(static_cast<size_t>(nj), 0.0);
      double big = 0.0;
      for (int i = 0; i < nj; ++i) {
        for (int p = 0; p < m; ++p)
          d[static_cast<size_t>(i)] -=
              j[static_cast<size_t>(p * nj + i)] * y[static_cast<size_t>(p)];
        big = std::fmax(big, std::fabs(d[static_cast<size_t>(i)]));
      }
      const double scale = big > kMaxStep ? kMaxStep / big : 1.0;
      for (int i = 0; i < nj; ++i) c[static_cast<size_t>(i)] += scale * d[static_cast<size_t>(i)];
    }
    return false;
  }

 private:
  const KernelSet& k_;
  const NlpSpec& spec_;
  std::vector<PoseEquality> start_;
  std::vector<std::pair<int, double>> zmp_;  // (axis, centre)
  bool mirrored_ = false;
};

bool within_limits(const Model& model, const std::vector<double>& c) {
  for (size_t i = 0; i < c.size(); ++i) {
    const JointLimits& l = model.joints[i].limits;
    if (l.has_position && !(l.lower <= c[i] && c[i] <= l.upper)) return false;
  }
  return true;
}

}  // namespace

std::vector<double> initial_guess(const PlannerNlp& nlp, const Model& model, const Problem& problem,
                                  std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const CyclicMap& map = nlp.map();
  const int nj = map.num_joints(), n = map.num_control_points();
  std::vector<double> x(static_cast<size_t>(nlp.num_variables()), 0.0);
  const auto [lo, hi] = nlp.spec().duration;
  x[CyclicMap::kDurationIndex] = lo + (hi - lo) * (1.0 + uniform(rng)) / 3.0;

  PostureProjection projection(nlp, problem, 0.0);
  std::vector<double> posture(static_cast<size_t>(nj));
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    for (int i = 0; i < nj; ++i) {
      const JointLimits& l = model.joints[static_cast<size_t>(i)].limits;
      const double mid = l.has_position ? 0.5 * (l.lower + l.upper) : 0.0;
      const double half = l.has_position ? 0.25 * (l.upper - l.lower) : 0.5;
      posture[static_cast<size_t>(i)] = mid + half * (2.0 * uniform(rng) - 1.0);
    }
    std::vector<double> c = posture;
    if (projection.project(c) && within_limits(model, c)) {
      posture = c;
      break;
    }
  }
  // The end posture: the mirror image of the start (a cyclic condition makes it that; without
  // one, it is projected onto the end's own targets, when there are any and it converges).
  std::vector<double> end_posture(posture.size());
  for (size_t i = 0; i < posture.size(); ++i)
    end_posture[i] = map.sign()[i] * posture[static_cast<size_t>(map.mirror()[i])];
  if (map.mode() == CyclicMode::None) {
    PostureProjection end(nlp, problem, 1.0);
    std::vector<double> c = end_posture;
    if (!end.has_pose_targets() || !end.project(c) || !within_limits(model, c)) c = posture;
    end_posture = c;
  }
  for (int k = 1; k < nlp.num_variables(); ++k) {
    const auto [i, j] = map.free_point(k);
    const double start = posture[static_cast<size_t>(i)];
    const double end = end_posture[static_cast<size_t>(i)];
    const double blend = start + (end - start) * j / (n - 1);
    const double noise = j == 0 ? 0.0 : kNoise * (2.0 * uniform(rng) - 1.0);
    x[static_cast<size_t>(k)] = blend + noise;
  }
  return x;
}

}  // namespace safemotion::planner
