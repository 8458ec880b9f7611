#include "runtime/planner/nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/trajectory/input_ranges.hpp"

namespace safemotion::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// A + B == 0 term by term, so that A's value is exactly -B's (negation is exact in every
// rounding step of evaluate_affine) and so is its gradient.
bool negated(const Affine& a, const Affine& b) {
  if (a.terms.size() != b.terms.size() || a.offset != -b.offset) return false;
  for (size_t t = 0; t < a.terms.size(); ++t)
    if (a.terms[t].first != b.terms[t].first || a.terms[t].second != -b.terms[t].second)
      return false;
  return true;
}

}  // namespace

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  if (n < 1) throw std::invalid_argument("gauss_legendre: needs at least one node");
  nodes.assign(static_cast<size_t>(n), 0.0);
  weights.assign(static_cast<size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the Chebyshev-like guess; roots in decreasing order of z.
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p1 = 1.0, p2 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
      }
      dp = n * (z * p1 - p2) / (z * z - 1.0);
      const double step = p1 / dp;
      z -= step;
      if (std::fabs(step) <= 1e-16) break;
    }
    nodes[static_cast<size_t>(i)] = 0.5 * (1.0 - z);  // increasing in s
    weights[static_cast<size_t>(i)] = 1.0 / ((1.0 - z * z) * dp * dp);
  }
}

PlannerNlp::PlannerNlp(const KernelSet& kernels, NlpSpec spec)
    : kernels_(kernels),
      spec_(std::move(spec)),
      basis_(spec_.degree, spec_.control_points),
      map_(spec_.cyclic, spec_.mirror, spec_.control_points, spec_.rest_order, spec_.mirror_sign) {
  if (map_.num_joints() != kernels_.joints)
    throw std::invalid_argument("planner: the mirror map has " + std::to_string(map_.num_joints()) +
                                " joints, the kernels " + std::to_string(kernels_.joints));
  if (!spec_.control_point_bounds.empty() &&
      static_cast<int>(spec_.control_point_bounds.size()) != kernels_.joints)
    throw std::invalid_argument("planner: control point bounds for every joint expected");
  if (!(spec_.duration.first > 0.0 && spec_.duration.first <= spec_.duration.second))
    throw std::invalid_argument("planner: duration bounds must satisfy 0 < min <= max");
  const Discretisation& d = spec_.discretisation;
  whole_ = whole_motion_rows(spec_.constraints);
  for (size_t c : whole_) gs_.push_back(spec_.constraints[c].g);
  const int nc = static_cast<int>(gs_.size());
  if (d.method == MethodKind::Classical) {
    if (d.grid < 1) throw std::invalid_argument("planner: the grid needs at least one point");
    for (int k = 0; k < d.grid; ++k) {
      const double s = d.grid == 1 ? 0.5 : split_point(0.0, 1.0, k, d.grid - 1);
      for (int c = 0; c < nc; ++c) rows_.push_back({static_cast<int>(whole_[c]), k, s, s});
    }
  } else {
    if (d.intervals < 1 || d.splits < 1)
      throw std::invalid_argument("planner: intervals and splits must be >= 1");
    bound_settings_.form = parse_form(d.form);
    bound_settings_.order = d.order;
    bound_settings_.splits = d.splits;
    const int order = bound_settings_.form == Form::Taylor
                          ? d.order
                          : (bound_settings_.form == Form::Centered ? 1 : 0);
    if (order > 0 && (order > kMaxTaylorOrder || !kernels_.taylor[order]))
      throw std::invalid_argument("planner: no Taylor kernel of order " + std::to_string(order));
    for (int k = 0; k < d.intervals; ++k) {
      const double s0 = split_point(0.0, 1.0, k, d.intervals),
                   s1 = split_point(0.0, 1.0, k + 1, d.intervals);
      for (int c = 0; c < nc; ++c) rows_.push_back({static_cast<int>(whole_[c]), k, s0, s1});
    }
  }
  grouped_rows_ = rows_.size();
  for (size_t c : instant_rows(spec_.constraints)) {
    const double at = *spec_.constraints[c].at;
    rows_.push_back({static_cast<int>(c), -1, at, at});
  }
  if (spec_.cost == CostKind::Energy)
    gauss_legendre(spec_.quadrature_points, gl_nodes_, gl_weights_);
  build_structure();
  find_negated_rows();
  set_threads(nullptr);
}

void PlannerNlp::set_threads(EvaluationThreads* threads) {
  threads_ = threads;
  scratch_.resize(static_cast<size_t>(threads ? threads->size() : 1));
  for (Scratch& w : scratch_) {
    w.in.resize(static_cast<size_t>(kernels_.inputs()));
    w.jac_kernel.resize(static_cast<size_t>(kernels_.inputs() * kernels_.outputs()));
  }
}

void PlannerNlp::for_each(int count, const std::function<void(int, Scratch&)>& task) {
  if (threads_)
    threads_->run(count,
                  [&](int i, int thread) { task(i, scratch_[static_cast<size_t>(thread)]); });
  else
    for (int i = 0; i < count; ++i) task(i, scratch_[0]);
}

void PlannerNlp::collect_points() {
  for (Scratch& w : scratch_) {
    counters_.point_evaluations += w.points;
    w.points = 0;
  }
}

void PlannerNlp::build_structure() {
  const int n = kernels_.joints, nv = num_variables(), p = basis_.degree();
  const OutputLayout& l = kernels_.layout;
  // Columns of joint i's control points on the spans of the points of [s0, s1] (span_of is
  // monotone, so those are the spans from span_of(s0) to span_of(s1)).
  auto add_joint = [&](std::vector<bool>& cols, int i, double s0, double s1) {
    for (int j = basis_.span_of(s0); j <= basis_.span_of(s1) + p; ++j)
      for (const CyclicMap::Term& t : map_.terms(i, j))
        cols[static_cast<size_t>(t.parameter)] = true;
  };
  auto row_columns = [&](const std::vector<int>& signals, double s0, double s1) {
    std::vector<bool> cols(static_cast<size_t>(nv), false);
    for (int k : signals) {
      if (k < 3 * n) {  // q, q-dot, q-ddot of joint k % n
        add_joint(cols, k % n, s0, s1);
        if (k >= n) cols[CyclicMap::kDurationIndex] = true;
        continue;
      }
      const int o = k - 3 * n;
      const bool kinematic = o >= l.tip_position && o < l.tip_rotation + 9;
      for (int i = 0; i < n; ++i) add_joint(cols, i, s0, s1);
      if (!kinematic) cols[CyclicMap::kDurationIndex] = true;
    }
    return cols;
  };
  structure_.clear();
  int row = 0;
  auto emit = [&](const std::vector<bool>& cols) {
    for (int v = 0; v < nv; ++v)
      if (cols[static_cast<size_t>(v)]) structure_.emplace_back(row, v);
    ++row;
  };
  std::vector<int> pose_signals;
  for (int o = l.tip_position; o < l.tip_rotation + 9; ++o) pose_signals.push_back(3 * n + o);
  for (const PoseEquality& e : spec_.equalities)
    emit(e.joint >= 0 ? row_columns({e.joint}, e.s, e.s) : row_columns(pose_signals, e.s, e.s));
  for (const InequalityRow& r : rows_) {
    std::vector<int> signals;
    for (const auto& [k, w] : spec_.constraints[static_cast<size_t>(r.constraint)].g.terms)
      signals.push_back(k);
    emit(row_columns(signals, r.s0, r.s1));
  }
}

void PlannerNlp::find_negated_rows() {
  std::vector<int> out(static_cast<size_t>(num_constraints()), -1);
  bool any = false;
  // Rows FIRST .. FIRST + COUNT - 1 at one instant: each pairs with the first earlier row of
  // them that negates it and is not paired yet.
  auto pair_within = [&](size_t first, size_t count) {
    std::vector<bool> taken(count, false);
    for (size_t r = 1; r < count; ++r)
      for (size_t q = 0; q < r; ++q) {
        const Constraint &a = spec_.constraints[static_cast<size_t>(rows_[first + r].constraint)],
                         &b = spec_.constraints[static_cast<size_t>(rows_[first + q].constraint)];
        if (taken[q] || taken[r] || !negated(a.g, b.g)) continue;
        taken[q] = taken[r] = true;
        out[static_cast<size_t>(num_equalities()) + first + r] =
            num_equalities() + static_cast<int>(first + q);
        any = true;
      }
  };
  if (spec_.discretisation.method == MethodKind::Classical)
    for (size_t r = 0; r < grouped_rows_; r += gs_.size()) pair_within(r, gs_.size());
  // Instant rows at the same s are consecutive when their constraints are; pair each run.
  for (size_t r = grouped_rows_; r < rows_.size();) {
    size_t end = r + 1;
    while (end < rows_.size() && rows_[end].s0 == rows_[r].s0) ++end;
    pair_within(r, end - r);
    r = end;
  }
  if (any) negated_ = std::move(out);
}

bool PlannerNlp::jacobian_values(const double* x, double* values) {
  if (!dense_jacobian(x)) return false;
  const size_t nv = static_cast<size_t>(num_variables());
  for (size_t e = 0; e < structure_.size(); ++e)
    values[e] = eval_.jac[static_cast<size_t>(structure_[e].first) * nv + structure_[e].second];
  return true;
}

bool PlannerNlp::slowed(const double* x, double factor, std::vector<double>& out) const {
  out.assign(x, x + num_variables());
  out[CyclicMap::kDurationIndex] *= factor;
  return true;
}

void PlannerNlp::variable_bounds(std::vector<double>& lo, std::vector<double>& hi) const {
  const int n = num_variables();
  lo.assign(static_cast<size_t>(n), -kInf);
  hi.assign(static_cast<size_t>(n), kInf);
  lo[CyclicMap::kDurationIndex] = spec_.duration.first;
  hi[CyclicMap::kDurationIndex] = spec_.duration.second;
  if (spec_.control_point_bounds.empty()) return;
  for (int k = 1; k < n; ++k) {
    const auto& b = spec_.control_point_bounds[static_cast<size_t>(map_.free_point(k).first)];
    lo[static_cast<size_t>(k)] = b.first;
    hi[static_cast<size_t>(k)] = b.second;
  }
}

void PlannerNlp::constraint_bounds(std::vector<double>& lo, std::vector<double>& hi) const {
  lo.assign(static_cast<size_t>(num_constraints()), 0.0);
  hi.assign(lo.size(), 0.0);
  const size_t ne = static_cast<size_t>(num_equalities());
  for (size_t r = 0; r < rows_.size(); ++r) {
    lo[ne + r] = -kInf;
    hi[ne + r] = spec_.constraints[static_cast<size_t>(rows_[r].constraint)].limit;
  }
}

Trajectory PlannerNlp::trajectory(const double* x) const {
  return map_.to_trajectory(basis_, std::vector<double>(x, x + num_variables()));
}

void PlannerNlp::point(const Trajectory& t, double s, bool gradients, Point& out, Scratch& w) {
  const int n = kernels_.joints, nin = kernels_.inputs(), nout = kernels_.outputs();
  const int nv = num_variables();
  t.sample_with_derivatives(s, w.sample, w.derivs);
  const TrajectorySample& sample = w.sample;
  const TrajectoryDerivatives& derivs = w.derivs;
  for (int i = 0; i < n; ++i) {
    w.in[static_cast<size_t>(i)] = sample.q[static_cast<size_t>(i)];
    w.in[static_cast<size_t>(n + i)] = sample.qd[static_cast<size_t>(i)];
    w.in[static_cast<size_t>(2 * n + i)] = sample.qdd[static_cast<size_t>(i)];
  }
  out.signals.resize(static_cast<size_t>(nin + nout));
  std::copy(w.in.begin(), w.in.end(), out.signals.begin());
  ++w.points;
  if (!gradients) {
    kernels_.values(w.in.data(), out.signals.data() + nin);
    return;
  }
  kernels_.jacobian(w.in.data(), out.signals.data() + nin, w.jac_kernel.data());
  // d(inputs)/dX: input q_i depends on P[i][first + a] (weights dq_dp[a]), q-dot and q-ddot on
  // the same control points and on T.
  out.dsignals.assign(static_cast<size_t>((nin + nout) * nv), 0.0);
  double* din = out.dsignals.data();
  const int m = static_cast<int>(derivs.dq_dp.size());
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < m; ++a) {
      for (const CyclicMap::Term& t : map_.terms(i, derivs.first + a)) {
        const int col = t.parameter;
        din[i * nv + col] += t.weight * derivs.dq_dp[static_cast<size_t>(a)];
        din[(n + i) * nv + col] += t.weight * derivs.dqd_dp[static_cast<size_t>(a)];
        din[(2 * n + i) * nv + col] += t.weight * derivs.dqdd_dp[static_cast<size_t>(a)];
      }
    }
    din[(n + i) * nv + CyclicMap::kDurationIndex] += derivs.dqd_dT[static_cast<size_t>(i)];
    din[(2 * n + i) * nv + CyclicMap::kDurationIndex] += derivs.dqdd_dT[static_cast<size_t>(i)];
  }
  for (int o = 0; o < nout; ++o) {
    double* row = din + (nin + o) * nv;
    for (int k = 0; k < nin; ++k) {
      const double weight = w.jac_kernel[static_cast<size_t>(o * nin + k)];
      if (weight == 0.0) continue;
      const double* src = din + k * nv;
      for (int v = 0; v < nv; ++v) row[v] += weight * src[v];
    }
  }
}

double PlannerNlp::equality_value(const PoseEquality& eq, const Point& p, double* grad_out) const {
  const int nin = kernels_.inputs(), nv = num_variables();
  if (eq.joint >= 0) {
    if (grad_out) std::copy_n(p.dsignals.data() + static_cast<size_t>(eq.joint * nv), nv, grad_out);
    return p.signals[static_cast<size_t>(eq.joint)] - eq.target;
  }
  std::vector<double> dout(grad_out ? static_cast<size_t>(kernels_.outputs()) : 0);
  const double value = pose_component(eq.component, spec_.planar_pitch, kernels_.layout,
                                      p.signals.data() + nin, grad_out ? dout.data() : nullptr);
  if (grad_out) {
    for (int v = 0; v < nv; ++v) grad_out[v] = 0.0;
    for (int o = 0; o < kernels_.outputs(); ++o) {
      const double w = dout[static_cast<size_t>(o)];
      if (w == 0.0) continue;
      const double* src = p.dsignals.data() + static_cast<size_t>((nin + o) * nv);
      for (int v = 0; v < nv; ++v) grad_out[v] += w * src[v];
    }
  }
  return pose_residual(eq.component, value, eq.target);
}

bool PlannerNlp::evaluate(const double* x) {
  const int nv = num_variables();
  if (eval_.valid && std::equal(eval_.x.begin(), eval_.x.end(), x)) return eval_.ok;
  eval_.x.assign(x, x + nv);
  eval_.valid = true;
  eval_.ok = eval_.jacobian_ok = false;
  ++counters_.constraint_evaluations;
  const int ne = num_equalities();
  eval_.g.assign(static_cast<size_t>(num_constraints()), 0.0);
  eval_.points.assign(rows_.size(), 0.0);
  struct CollectPoints {  // on every way out, an exception's included
    PlannerNlp& nlp;
    ~CollectPoints() { nlp.collect_points(); }
  } collect{*this};
  try {
    const Trajectory t = trajectory(x);
    Scratch& w = scratch_[0];
    for (int e = 0; e < ne; ++e) {
      const PoseEquality& eq = spec_.equalities[static_cast<size_t>(e)];
      point(t, eq.s, false, w.p, w);
      eval_.g[static_cast<size_t>(e)] = equality_value(eq, w.p, nullptr);
    }
    const Discretisation& d = spec_.discretisation;
    const size_t nc = gs_.size();
    const int groups = nc == 0 ? 0 : static_cast<int>(grouped_rows_ / nc);
    if (d.method == MethodKind::Classical) {
      for (size_t r = 0; r < grouped_rows_; r += nc) {
        point(t, rows_[r].s0, false, w.p, w);
        for (size_t c = 0; c < nc; ++c) {
          eval_.g[ne + r + c] = evaluate_affine(gs_[c], w.p.signals);
          eval_.points[r + c] = rows_[r].s0;
        }
      }
    } else if (d.tol > 0.0) {
      // Adaptive bisection: interval by interval, each on any thread, every row of a group
      // written by its task.
      const InputEnclosures inputs(t);
      std::vector<long> enclosures(static_cast<size_t>(groups), 0);
      for_each(groups, [&](int k, Scratch&) {
        const size_t r = static_cast<size_t>(k) * nc;
        IntervalBounder bounder(kernels_, inputs);
        for (size_t c = 0; c < nc; ++c) {
          const IntervalBounder::Adaptive a =
              bounder.adaptive(gs_[c], rows_[r].s0, rows_[r].s1, bound_settings_, d.tol, -kInf);
          eval_.g[ne + r + c] = a.upper;
          eval_.points[r + c] = 0.5 * a.worst_lo + 0.5 * a.worst_hi;
        }
        enclosures[static_cast<size_t>(k)] = bounder.evaluations();
      });
      for (long e : enclosures) counters_.interval_evaluations += e;
    } else {
      // Sub-interval by sub-interval, each on any thread, then merged in order: the same bounds
      // and sampled maxima as one pass over the interval.
      const InputEnclosures inputs(t);
      const int splits = d.splits;
      struct Part {
        std::vector<Bound> bounds;
        SampledMaxima maxima;
        long enclosures = 0;
      };
      std::vector<Part> parts(static_cast<size_t>(groups * splits));
      for_each(groups * splits, [&](int task, Scratch& ws) {
        const int k = task / splits, i = task % splits;
        const InequalityRow& row = rows_[static_cast<size_t>(k) * nc];
        Part& part = parts[static_cast<size_t>(task)];
        IntervalBounder bounder(kernels_, inputs);
        part.bounds = bounder.uniform(gs_, row.s0, row.s1, bound_settings_, i, 1);
        part.enclosures = bounder.evaluations();
        // Sub-interval i's samples: its start and middle, and after the last one its end.
        sampled_maxima(t, row.s0, row.s1, 2 * splits, 2 * i,
                       i + 1 == splits ? 2 * i + 2 : 2 * i + 1, ws, part.maxima);
      });
      for (int k = 0; k < groups; ++k) {
        const size_t r = static_cast<size_t>(k) * nc;
        Part& first = parts[static_cast<size_t>(k * splits)];
        for (int i = 1; i < splits; ++i) {
          const Part& next = parts[static_cast<size_t>(k * splits + i)];
          merge_bounds(first.bounds, next.bounds);
          merge_maxima(first.maxima, next.maxima);
        }
        for (size_t c = 0; c < nc; ++c) {
          eval_.g[ne + r + c] = first.bounds[c].enclosure.hi;
          eval_.points[r + c] = first.maxima.at[c];
        }
      }
      for (const Part& part : parts) counters_.interval_evaluations += part.enclosures;
    }
    // Instant rows: the value at their instant, for either method (certify bounds it there).
    for (size_t r = grouped_rows_; r < rows_.size(); ++r) {
      point(t, rows_[r].s0, false, w.p, w);
      const Constraint& c = spec_.constraints[static_cast<size_t>(rows_[r].constraint)];
      eval_.g[ne + r] = evaluate_affine(c.g, w.p.signals);
      eval_.points[r] = rows_[r].s0;
    }
  } catch (const std::invalid_argument&) {
    return false;  // no trajectory for this X (T <= 0 or not finite)
  }
  eval_.ok = all_finite(eval_.g);
  return eval_.ok;
}

void PlannerNlp::sampled_maxima(const Trajectory& t, double s0, double s1, int samples, int first,
                                int last, Scratch& w, SampledMaxima& out) {
  const size_t nc = gs_.size();
  out.best.assign(nc, -kInf);
  out.at.assign(nc, 0.0);
  out.found.assign(nc, false);
  for (int i = first; i <= last; ++i) {
    const double s = split_point(s0, s1, i, samples);
    point(t, s, false, w.p, w);
    for (size_t c = 0; c < nc; ++c) {
      const double v = evaluate_affine(gs_[c], w.p.signals);
      if (v > out.best[c] || i == 0) {
        out.best[c] = v;
        out.at[c] = s;
        out.found[c] = true;
      }
    }
  }
}

void PlannerNlp::merge_maxima(SampledMaxima& into, const SampledMaxima& next) {
  for (size_t c = 0; c < into.best.size(); ++c)
    if (next.found[c] && (!into.found[c] || next.best[c] > into.best[c])) {
      into.best[c] = next.best[c];
      into.at[c] = next.at[c];
      into.found[c] = true;
    }
}

bool PlannerNlp::constraints(const double* x, double* g) {
  if (!evaluate(x)) return false;
  std::copy(eval_.g.begin(), eval_.g.end(), g);
  return true;
}

bool PlannerNlp::jacobian(const double* x, double* jac) {
  if (!dense_jacobian(x)) return false;
  std::copy(eval_.jac.begin(), eval_.jac.end(), jac);
  return true;
}

bool PlannerNlp::dense_jacobian(const double* x) {
  if (!evaluate(x)) return false;
  const int nv = num_variables(), ne = num_equalities();
  if (!eval_.jacobian_ok) {
    ++counters_.jacobian_evaluations;
    eval_.jac.assign(static_cast<size_t>(num_constraints() * nv), 0.0);
    const Trajectory t = trajectory(x);
    // The gradients at each distinct point, point by point on any thread.
    sites_.assign(eval_.points.begin(), eval_.points.end());
    for (const PoseEquality& eq : spec_.equalities) sites_.push_back(eq.s);
    if (!all_finite(sites_)) return false;  // never: they are instants of [0, 1]
    std::sort(sites_.begin(), sites_.end());
    sites_.erase(std::unique(sites_.begin(), sites_.end()), sites_.end());
    site_points_.resize(sites_.size());
    for_each(static_cast<int>(sites_.size()), [&](int i, Scratch& w) {
      point(t, sites_[static_cast<size_t>(i)], true, site_points_[static_cast<size_t>(i)], w);
    });
    collect_points();
    auto at = [&](double s) -> const Point& {
      const auto it = std::lower_bound(sites_.begin(), sites_.end(), s);
      return site_points_[static_cast<size_t>(it - sites_.begin())];
    };
    for (int e = 0; e < ne; ++e) {
      const PoseEquality& eq = spec_.equalities[static_cast<size_t>(e)];
      equality_value(eq, at(eq.s), eval_.jac.data() + static_cast<size_t>(e * nv));
    }
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Point& p = at(eval_.points[r]);
      double* row = eval_.jac.data() + (ne + r) * static_cast<size_t>(nv);
      for (const auto& [k, w] :
           spec_.constraints[static_cast<size_t>(rows_[r].constraint)].g.terms) {
        const double* src = p.dsignals.data() + static_cast<size_t>(k * nv);
        for (int v = 0; v < nv; ++v) row[v] += w * src[v];
      }
    }
    eval_.jacobian_ok = all_finite(eval_.jac);
  }
  return eval_.jacobian_ok;
}

bool PlannerNlp::cost(const double* x, double& value, double* gradient) {
  const int nv = num_variables();
  if (!(cost_.valid && std::equal(cost_.x.begin(), cost_.x.end(), x))) {
    cost_.x.assign(x, x + nv);
    cost_.valid = true;
    cost_.ok = false;
    ++counters_.cost_evaluations;
    cost_.gradient.assign(static_cast<size_t>(nv), 0.0);
    if (spec_.cost == CostKind::Time) {
      cost_.value = x[CyclicMap::kDurationIndex];
      cost_.gradient[CyclicMap::kDurationIndex] = 1.0;
      cost_.ok = std::isfinite(cost_.value);
    } else {
      try {
        const Trajectory t = trajectory(x);
        const int row = kernels_.inputs() + kernels_.layout.energy;
        const int spans = basis_.num_spans();
        double sum = 0.0;
        Scratch& w0 = scratch_[0];
        Point& p = w0.p;
        for (int r = 0; r < spans; ++r) {
          const double a = split_point(0.0, 1.0, r, spans), b = split_point(0.0, 1.0, r + 1, spans);
          for (size_t q = 0; q < gl_nodes_.size(); ++q) {
            point(t, a + (b - a) * gl_nodes_[q], true, p, w0);
            const double w = (b - a) * gl_weights_[q];
            sum += w * p.signals[static_cast<size_t>(row)];
            const double* src = p.dsignals.data() + static_cast<size_t>(row * nv);
            for (int v = 0; v < nv; ++v) cost_.gradient[static_cast<size_t>(v)] += w * src[v];
          }
        }
        const double T = x[CyclicMap::kDurationIndex];
        for (double& gv : cost_.gradient) gv *= T;
        cost_.gradient[CyclicMap::kDurationIndex] += sum;
        cost_.value = T * sum;
        cost_.ok = std::isfinite(cost_.value) && all_finite(cost_.gradient);
      } catch (const std::invalid_argument&) {
        cost_.ok = false;
      }
      collect_points();
    }
  }
  if (!cost_.ok) return false;
  value = cost_.value;
  if (gradient) std::copy(cost_.gradient.begin(), cost_.gradient.end(), gradient);
  return true;
}

std::vector<double> PlannerNlp::point_values(const double* x, double s) {
  const Trajectory t = trajectory(x);
  Scratch& w = scratch_[0];
  point(t, s, false, w.p, w);
  collect_points();
  std::vector<double> out;
  for (const Constraint& c : spec_.constraints) out.push_back(evaluate_affine(c.g, w.p.signals));
  return out;
}

}  // namespace safemotion::planner
