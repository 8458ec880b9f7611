#include "runtime/planner/joined_nlp.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "frontend/errors.hpp"

namespace safemotion::planner {

JoinedNlp::JoinedNlp(int num_variables, std::vector<JoinedPart> parts)
    : n_(num_variables), parts_(std::move(parts)) {
  std::vector<bool> used(static_cast<size_t>(n_), false);
  int rows = 0;
  for (size_t p = 0; p < parts_.size(); ++p) {
    const JoinedPart& part = parts_[p];
    const size_t nv = static_cast<size_t>(part.nlp ? part.nlp->num_variables() : -1);
    if (!part.nlp || part.index.size() != nv || part.sign.size() != nv)
      throw InternalError("JoinedNlp: part " + std::to_string(p) + "'s map does not fit it");
    std::vector<bool> mine(static_cast<size_t>(n_), false);
    for (size_t k = 0; k < nv; ++k) {
      const int j = part.index[k];
      if (j < 0 || j >= n_ || (part.sign[k] != 1.0 && part.sign[k] != -1.0) ||
          mine[static_cast<size_t>(j)])
        throw InternalError("JoinedNlp: part " + std::to_string(p) + ", variable " +
                            std::to_string(k) + ": not a signed selection of the joined ones");
      mine[static_cast<size_t>(j)] = used[static_cast<size_t>(j)] = true;
    }
    offsets_.push_back(rows);
    std::vector<double> lo, hi;
    part.nlp->constraint_bounds(lo, hi);
    const size_t first = static_cast<size_t>(first_row(p));
    lo_.insert(lo_.end(), lo.begin() + static_cast<long>(first), lo.end());
    hi_.insert(hi_.end(), hi.begin() + static_cast<long>(first), hi.end());
    entries_.push_back(structure_.size());
    kept_.emplace_back();
    const std::vector<std::pair<int, int>>& st = part.nlp->jacobian_structure();
    for (size_t e = 0; e < st.size(); ++e) {
      if (st[e].first < static_cast<int>(first)) continue;
      kept_.back().push_back(e);
      structure_.emplace_back(rows + st[e].first - static_cast<int>(first),
                              part.index[static_cast<size_t>(st[e].second)]);
    }
    rows += part.nlp->num_constraints() - static_cast<int>(first);
  }
  if (std::find(used.begin(), used.end(), false) != used.end())
    throw InternalError("JoinedNlp: a joined variable belongs to no part");
}

int JoinedNlp::first_row(size_t p) const {
  return parts_[p].equalities ? 0 : parts_[p].nlp->num_equalities();
}

int JoinedNlp::rows_of(size_t p) const { return parts_[p].nlp->num_constraints() - first_row(p); }

bool JoinedNlp::slowed(const double* y, double factor, std::vector<double>& out) const {
  out.assign(y, y + n_);
  std::vector<bool> set(static_cast<size_t>(n_), false);
  std::vector<double> slowed_part;
  for (size_t p = 0; p < parts_.size(); ++p) {
    const JoinedPart& part = parts_[p];
    const std::vector<double> x = part_variables(p, y);
    if (!part.nlp->slowed(x.data(), factor, slowed_part)) return false;
    for (size_t k = 0; k < x.size(); ++k) {
      const size_t j = static_cast<size_t>(part.index[k]);
      const double v = part.sign[k] * slowed_part[k];
      if (set[j] && out[j] != v) return false;  // a duration of one part, not of another
      out[j] = v;
      set[j] = true;
    }
  }
  return true;
}

std::vector<int> JoinedNlp::negated_rows() const {
  std::vector<int> out(lo_.size(), -1);
  bool any = false;
  for (size_t p = 0; p < parts_.size(); ++p) {
    const std::vector<int> part = parts_[p].nlp->negated_rows();
    const int first = first_row(p);
    for (size_t r = 0; r < part.size(); ++r) {
      if (part[r] < first || static_cast<int>(r) < first) continue;  // not a kept row
      out[static_cast<size_t>(offsets_[p] + static_cast<int>(r) - first)] =
          offsets_[p] + part[r] - first;
      any = true;
    }
  }
  return any ? out : std::vector<int>{};
}

std::vector<double> JoinedNlp::part_variables(size_t p, const double* y) const {
  const JoinedPart& part = parts_[p];
  std::vector<double> x(part.index.size());
  for (size_t k = 0; k < x.size(); ++k) x[k] = part.sign[k] * y[part.index[k]];
  return x;
}

void JoinedNlp::variable_bounds(std::vector<double>& lo, std::vector<double>& hi) const {
  const double inf = std::numeric_limits<double>::infinity();
  lo.assign(static_cast<size_t>(n_), -inf);
  hi.assign(static_cast<size_t>(n_), inf);
  for (const JoinedPart& part : parts_) {
    std::vector<double> plo, phi;
    part.nlp->variable_bounds(plo, phi);
    for (size_t k = 0; k < plo.size(); ++k) {
      const size_t j = static_cast<size_t>(part.index[k]);
      const bool up = part.sign[k] > 0.0;
      lo[j] = std::max(lo[j], up ? plo[k] : -phi[k]);
      hi[j] = std::min(hi[j], up ? phi[k] : -plo[k]);
    }
  }
}

void JoinedNlp::constraint_bounds(std::vector<double>& lo, std::vector<double>& hi) const {
  lo = lo_;
  hi = hi_;
}

bool JoinedNlp::cost(const double* y, double& value, double* gradient) {
  value = 0.0;
  if (gradient) std::fill(gradient, gradient + n_, 0.0);
  for (size_t p = 0; p < parts_.size(); ++p) {
    const JoinedPart& part = parts_[p];
    if (part.cost_weight == 0.0) continue;
    scratch_x_ = part_variables(p, y);
    scratch_g_.assign(scratch_x_.size(), 0.0);
    double v = 0.0;
    if (!part.nlp->cost(scratch_x_.data(), v, gradient ? scratch_g_.data() : nullptr)) return false;
    value += part.cost_weight * v;
    if (gradient)
      for (size_t k = 0; k < scratch_x_.size(); ++k)
        gradient[part.index[k]] += part.cost_weight * part.sign[k] * scratch_g_[k];
  }
  return true;
}

bool JoinedNlp::constraints(const double* y, double* g) {
  for (size_t p = 0; p < parts_.size(); ++p) {
    PlannerNlp& nlp = *parts_[p].nlp;
    scratch_x_ = part_variables(p, y);
    scratch_g_.resize(static_cast<size_t>(nlp.num_constraints()));
    if (!nlp.constraints(scratch_x_.data(), scratch_g_.data())) return false;
    std::copy(scratch_g_.begin() + first_row(p), scratch_g_.end(), g + offsets_[p]);
  }
  return true;
}

bool JoinedNlp::jacobian_values(const double* y, double* values) {
  for (size_t p = 0; p < parts_.size(); ++p) {
    const JoinedPart& part = parts_[p];
    scratch_x_ = part_variables(p, y);
    scratch_v_.resize(part.nlp->jacobian_structure().size());
    if (!part.nlp->jacobian_values(scratch_x_.data(), scratch_v_.data())) return false;
    const std::vector<std::pair<int, int>>& st = part.nlp->jacobian_structure();
    double* out = values + entries_[p];
    for (size_t e : kept_[p]) *out++ = part.sign[static_cast<size_t>(st[e].second)] * scratch_v_[e];
  }
  return true;
}

}  // namespace safemotion::planner
