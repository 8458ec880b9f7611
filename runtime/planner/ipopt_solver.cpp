#include "runtime/planner/ipopt_solver.hpp"

#include <coin/IpoptConfig.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpRegOptions.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

#include "frontend/errors.hpp"
#include "runtime/planner/dense_bfgs.hpp"
#include "runtime/planner/ma27_interface.hpp"

namespace safemotion::planner {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt's "no bound" (its nlp_lower_bound_inf / nlp_upper_bound_inf default to -+1e19).
constexpr double kIpoptInf = 2e19;

double to_ipopt(double bound) {
  if (bound == std::numeric_limits<double>::infinity()) return kIpoptInf;
  if (bound == -std::numeric_limits<double>::infinity()) return -kIpoptInf;
  return bound;
}

class PlannerTnlp : public Ipopt::TNLP {
 public:
  PlannerTnlp(SolverNlp& nlp, const std::vector<double>& x0, const IpoptSettings& settings,
              const DenseBfgs* initial_hessian, SolveOutcome& out)
      : nlp_(nlp), x0_(x0), settings_(settings), initial_hessian_(initial_hessian), out_(out) {
    nlp_.constraint_bounds(g_lo_, g_hi_);
    nlp_.variable_bounds(x_lo_, x_hi_);
    map_rows();
  }

  /// Whether the solve stopped on the stall rule (IpoptSettings::stall_iterations); the best
  /// feasible point is then in out.x.
  bool stalled() const { return stalled_; }
  bool stuck() const { return stuck_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.num_variables();
    m = static_cast<Index>(rows_.size());
    nnz_jac_g = static_cast<Index>(structure_.size());
    nnz_h_lag = settings_.dense_hessian ? n * (n + 1) / 2 : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::vector<double> lo, hi;
    nlp_.variable_bounds(lo, hi);
    for (Index i = 0; i < n; ++i) {
      x_l[i] = to_ipopt(lo[static_cast<size_t>(i)]);
      x_u[i] = to_ipopt(hi[static_cast<size_t>(i)]);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = to_ipopt(rows_[static_cast<size_t>(i)].lo);
      g_u[i] = to_ipopt(rows_[static_cast<size_t>(i)].hi);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = x0_[static_cast<size_t>(i)];
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    return guarded([&] { return nlp_.cost(x, obj_value, nullptr); });
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    double v = 0.0;
    return guarded([&] {
      if (!nlp_.cost(x, v, grad_f)) return false;
      if (settings_.dense_hessian) {
        grad_at_.assign(x, x + n);
        grad_.assign(grad_f, grad_f + n);
      }
      return true;
    });
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return guarded([&] {
      all_g_.resize(g_lo_.size());
      if (!nlp_.constraints(x, all_g_.data())) return false;
      for (Index i = 0; i < m; ++i)
        g[i] = all_g_[static_cast<size_t>(rows_[static_cast<size_t>(i)].row)];
      if (settings_.stall_iterations > 0)
        remember_if_feasible(n, x, static_cast<Index>(all_g_.size()), all_g_.data());
      return true;
    });
  }

  // Stop once the best feasible cost has not improved by stall_change (relative) for
  // stall_iterations iterations: on the safe rows, which are not differentiable where the
  // maximum moves between sub-intervals, Ipopt's dual infeasibility never settles and the
  // iterates wander around the optimum.
  // Iterations count only while the iterates hover at the best point's cost (stall_hover above,
  // stall_hover_below below, relative) with the barrier parameter down to stall_mu: before that the
  // central path holds them away from the active limits, and an iterate far from the best one is
  // still travelling.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number, Number,
                             Number mu, Number d_norm, Number regularization_size, Number, Number,
                             Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    const bool no_step =
        d_norm <= settings_.stuck_step && regularization_size >= settings_.stuck_regularization;
    stuck_run_ = no_step ? stuck_run_ + 1 : 0;
    // The stall rule first: a stalled solve returns its best candidate, a stuck one gives up.
    if (stall_rule_stops(iter, obj_value, mu)) {
      stalled_ = true;
      return false;
    }
    if (settings_.stuck_iterations > 0 && stuck_run_ >= settings_.stuck_iterations) {
      stuck_ = true;
      return false;
    }
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {  // the structural pattern
      for (size_t e = 0; e < structure_.size(); ++e) {
        iRow[e] = structure_[e].first;
        jCol[e] = structure_[e].second;
      }
      return true;
    }
    return guarded([&] {
      if (!jacobian(x, values)) return false;
      if (settings_.dense_hessian) {
        jac_at_.assign(x, x + n);
        jac_.assign(values, values + nele);
      }
      return true;
    });
  }

  // The dense BFGS model (IpoptSettings::dense_hessian): updated with the secant pair of the
  // Lagrangian, with this call's multipliers, between the last point and this one. Ipopt's
  // restoration phase asks for the Hessian of another Lagrangian (obj_factor 0, its own
  // multipliers): it gets a model of its own, so neither phase's curvature pollutes the other's.
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      DenseBfgs::structure(n, iRow, jCol);
      return true;
    }
    return guarded([&] {
      const std::vector<double> at(x, x + n);
      if (grad_at_ != at) {
        double v = 0.0;
        std::vector<double> grad(static_cast<size_t>(n));
        if (!nlp_.cost(x, v, grad.data())) return false;
        grad_ = std::move(grad);
        grad_at_ = at;
      }
      if (jac_at_ != at) {
        std::vector<double> jac(structure_.size());
        if (!jacobian(x, jac.data())) return false;
        jac_ = std::move(jac);
        jac_at_ = at;
      }
      const bool restoration = obj_factor == 0.0;
      HessianModel& h = hessians_[restoration ? 1 : 0];
      if (!h.bfgs) {
        if (!restoration && initial_hessian_ && initial_hessian_->size() == n)
          h.bfgs = *initial_hessian_;
        else
          h.bfgs.emplace(n);
      }
      if (!h.at.empty() && h.at != at) {
        const std::vector<double> now = lagrangian_gradient(obj_factor, grad_, jac_, lambda),
                                  before = lagrangian_gradient(obj_factor, h.grad, h.jac, lambda);
        std::vector<double> step(at.size()), change(at.size());
        for (size_t i = 0; i < at.size(); ++i) {
          step[i] = at[i] - h.at[i];
          change[i] = now[i] - before[i];
        }
        h.bfgs->update(step, change);
      }
      h.at = at;
      h.grad = grad_;
      h.jac = jac_;
      h.bfgs->lower_triangle(values);
      return true;
    });
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (x) out_.x.assign(x, x + n);
    out_.cost = obj_value;
    out_.restart_x = best_x_.empty() ? out_.x : best_x_;
    out_.restart_feasible = !best_x_.empty();
    out_.hessian = hessians_[0].bfgs;
    if (stalled_) {
      out_.x = best_x_;
      out_.cost = best_cost_;
      out_.x_slowed = best_slowed_;
    }
  }

 private:
  // The stall rule (the comment above intermediate_callback) at iteration ITER.
  bool stall_rule_stops(Index iter, Number obj_value, Number mu) {
    if (settings_.stall_iterations <= 0) return false;
    const double scale = std::abs(best_cost_);
    const bool hovering = !best_x_.empty() && mu <= settings_.stall_mu &&
                          obj_value - best_cost_ <= settings_.stall_hover * scale &&
                          best_cost_ - obj_value <= settings_.stall_hover_below * scale;
    const bool improved =
        std::isfinite(window_cost_)
            ? best_cost_ < window_cost_ - settings_.stall_change * std::abs(window_cost_)
            : !best_x_.empty();
    if (!hovering || improved) {
      window_cost_ = best_cost_;
      window_start_ = iter;
      return false;
    }
    return iter - window_start_ >= settings_.stall_iterations;
  }

  // Evaluation errors become a failed evaluation (Ipopt then shortens the step) with the
  // message kept; exceptions never cross Ipopt.
  template <class F>
  bool guarded(const F& f) {
    try {
      return f();
    } catch (const std::exception& e) {
      if (out_.error.empty()) out_.error = e.what();
      return false;
    }
  }

  std::vector<double> lagrangian_gradient(double obj_factor, const std::vector<double>& grad,
                                          const std::vector<double>& jac,
                                          const Number* lambda) const {
    std::vector<double> out(grad.size());
    for (size_t i = 0; i < grad.size(); ++i) out[i] = obj_factor * grad[i];
    for (size_t e = 0; e < structure_.size(); ++e)
      out[static_cast<size_t>(structure_[e].second)] += jac[e] * lambda[structure_[e].first];
    return out;
  }

  // Ipopt's rows: the program's, with each row of a negated pair (SolverNlp::negated_rows) left
  // out and its bounds moved onto its partner. Ipopt gives a two-sided row one multiplier and one
  // slack row in its KKT system instead of two; the program, the stall rule's checks and the
  // certificate still see every row.
  // A pair whose bounds would cross (a margin wider than a small range, limits that contradict)
  // stays two rows: Ipopt refuses a row with lower > upper, and the program is then infeasible
  // in the usual way. A pair whose bounds would meet stays two rows too (it is no equality).
  void map_rows() {
    const std::vector<int> negated = nlp_.negated_rows();
    const size_t m = g_lo_.size();
    if (!negated.empty() && negated.size() != m)
      throw InternalError("negated_rows: " + std::to_string(negated.size()) + " entries for " +
                          std::to_string(m) + " rows");
    std::vector<int> ipopt_row(m, -1);
    std::vector<double> lo = g_lo_, hi = g_hi_;  // per row kept: its bounds for Ipopt
    std::vector<bool> paired(m, false), merged(m, false);
    for (size_t r = 0; r < negated.size(); ++r) {
      const int q = negated[r];
      if (q < 0) continue;
      const size_t u = static_cast<size_t>(q);
      if (u >= r || negated[u] >= 0 || paired[u])
        throw InternalError("negated_rows: row " + std::to_string(r) + " pairs with row " +
                            std::to_string(q) + ", not an earlier unpaired row");
      paired[u] = true;
      // -g in [lo_r, hi_r]: g in [-hi_r, -lo_r].
      const double l = std::max(g_lo_[u], -g_hi_[r]), h = std::min(g_hi_[u], -g_lo_[r]);
      if (!(l < h)) continue;
      merged[r] = true;
      lo[u] = l;
      hi[u] = h;
    }
    for (size_t r = 0; r < m; ++r) {
      if (merged[r]) continue;
      ipopt_row[r] = static_cast<int>(rows_.size());
      rows_.push_back({static_cast<int>(r), lo[r], hi[r]});
    }
    const std::vector<std::pair<int, int>>& st = nlp_.jacobian_structure();
    for (size_t e = 0; e < st.size(); ++e) {
      const int row = ipopt_row[static_cast<size_t>(st[e].first)];
      if (row < 0) continue;
      entries_.push_back(e);
      structure_.emplace_back(row, st[e].second);
    }
  }

  // The Jacobian's values on Ipopt's rows.
  bool jacobian(const Number* x, Number* values) {
    all_jac_.resize(nlp_.jacobian_structure().size());
    if (!nlp_.jacobian_values(x, all_jac_.data())) return false;
    for (size_t e = 0; e < entries_.size(); ++e) values[e] = all_jac_[entries_[e]];
    return true;
  }

  enum class Rows { Met, InequalitiesBroken, Unusable };

  // Met when G meets every equality to constr_viol_tol and every inequality to its limit (to
  // stall_constr_viol relative to the limit's scale: the planning limits carry the margin);
  // InequalitiesBroken when only inequalities are broken, by at most WORST relative to their
  // scale; Unusable when an equality is missed or a row is not finite.
  Rows check_rows(Index m, const Number* g, double& worst) const {
    worst = 0.0;
    for (Index i = 0; i < m; ++i) {
      const double lo = g_lo_[static_cast<size_t>(i)], hi = g_hi_[static_cast<size_t>(i)];
      const double scale = std::max(1.0, std::abs(hi));
      if (lo == hi) {
        if (!(std::abs(g[i] - hi) <= settings_.constr_viol_tol)) return Rows::Unusable;
      } else if (!(g[i] <= hi + settings_.stall_constr_viol * scale)) {
        if (!std::isfinite(g[i])) return Rows::Unusable;
        worst = std::max(worst, (g[i] - hi) / scale);
      }
    }
    return worst > 0.0 ? Rows::InequalitiesBroken : Rows::Met;
  }

  // Keeps X when it meets every row with a lower cost than the best so far; else, when it breaks
  // inequalities only and by little, the first of its slowed motions
  // (IpoptSettings::slowed_factors) that meets every row and costs less.
  void remember_if_feasible(Index n, const Number* x, Index m, const Number* g) {
    double worst = 0.0;
    const Rows rows = check_rows(m, g, worst);
    if (rows == Rows::Met) {
      double cost = 0.0;
      if (nlp_.cost(x, cost, nullptr) && cost < best_cost_) keep(x, n, cost, false);
      return;
    }
    if (rows == Rows::Unusable || worst > settings_.slowed_violation) return;
    try {
      try_slowed(n, x, m);
    } catch (const std::exception&) {
      // A slowed point that cannot be evaluated is no candidate; X's own evaluation stands.
    }
  }

  void try_slowed(Index n, const Number* x, Index m) {
    std::vector<double> slow, g_slow(static_cast<size_t>(m));
    double worst = 0.0;
    for (const double factor : settings_.slowed_factors) {
      if (!nlp_.slowed(x, factor, slow) || !within_bounds(slow)) return;
      double cost = 0.0;
      if (!nlp_.cost(slow.data(), cost, nullptr) || !(cost < best_cost_)) return;
      if (!nlp_.constraints(slow.data(), g_slow.data())) return;
      if (check_rows(m, g_slow.data(), worst) == Rows::Met) {
        keep(slow.data(), n, cost, true);
        ++out_.slowed_candidates;
        return;
      }
    }
  }

  bool within_bounds(const std::vector<double>& x) const {
    for (size_t i = 0; i < x.size(); ++i)
      if (!(x[i] >= x_lo_[i] && x[i] <= x_hi_[i])) return false;
    return true;
  }

  void keep(const Number* x, Index n, double cost, bool slowed) {
    best_cost_ = cost;
    best_x_.assign(x, x + n);
    best_slowed_ = slowed;
  }

  SolverNlp& nlp_;
  const std::vector<double>& x0_;
  const IpoptSettings& settings_;
  const DenseBfgs* initial_hessian_;
  SolveOutcome& out_;
  std::vector<double> g_lo_, g_hi_, x_lo_, x_hi_;
  struct IpoptRow {
    int row;        // the program's row
    double lo, hi;  // its bounds, with those of a negated row merged into it
  };
  std::vector<IpoptRow> rows_;
  std::vector<std::pair<int, int>> structure_;  // on Ipopt's rows
  std::vector<size_t> entries_;                 // per entry of structure_: the program's entry
  std::vector<double> all_g_, all_jac_;         // every row's values, and the Jacobian's
  std::vector<double> best_x_;
  bool best_slowed_ = false;  // best_x_ is a slowed point
  double best_cost_ = std::numeric_limits<double>::infinity();
  double window_cost_ = std::numeric_limits<double>::infinity();
  Index window_start_ = 0;
  bool stalled_ = false;
  int stuck_run_ = 0;  // iterations in a row without a step (the stuck rule)
  bool stuck_ = false;
  struct HessianModel {
    std::optional<DenseBfgs> bfgs;
    std::vector<double> at, grad, jac;  // the point of the last update, and its derivatives
  };
  HessianModel hessians_[2];  // [0] the optimisation, [1] Ipopt's restoration phase
  std::vector<double> grad_at_, grad_, jac_at_, jac_;  // the last gradient and Jacobian, and where
};

std::string status_text(Ipopt::ApplicationReturnStatus s) {
  using namespace Ipopt;
  switch (s) {
    case Solve_Succeeded:
      return "solved";
    case Solved_To_Acceptable_Level:
      return "solved_to_acceptable_level";
    case Infeasible_Problem_Detected:
      return "infeasible";
    case Maximum_Iterations_Exceeded:
      return "max_iterations";
    case Maximum_CpuTime_Exceeded:
      return "max_cpu_time";
    case Search_Direction_Becomes_Too_Small:
      return "failed: search direction becomes too small";
    case Diverging_Iterates:
      return "failed: diverging iterates";
    case User_Requested_Stop:
      return "failed: stopped on request";
    case Feasible_Point_Found:
      return "failed: feasible point found (square problem)";
    case Restoration_Failed:
      return "failed: restoration phase failed (locally infeasible?)";
    case Error_In_Step_Computation:
      return "failed: error in step computation";
    case Not_Enough_Degrees_Of_Freedom:
      return "failed: not enough degrees of freedom";
    case Invalid_Problem_Definition:
      return "failed: invalid problem definition";
    case Invalid_Option:
      return "failed: invalid Ipopt option";
    case Invalid_Number_Detected:
      return "failed: invalid number (NaN or Inf) in an evaluation";
    case Unrecoverable_Exception:
      return "failed: unrecoverable exception in Ipopt";
    case NonIpopt_Exception_Thrown:
      return "failed: exception thrown in an evaluation";
    case Insufficient_Memory:
      return "failed: insufficient memory";
    case Internal_Error:
    default:
      return "failed: Ipopt internal error " + std::to_string(static_cast<int>(s));
  }
}

std::mutex& solver_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::string ipopt_version() { return std::string("Ipopt ") + IPOPT_VERSION; }

std::vector<std::pair<std::string, std::string>> ipopt_options(const IpoptSettings& s) {
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  std::vector<std::pair<std::string, std::string>> o = {
      {"hessian_approximation", s.dense_hessian ? "exact" : "limited-memory"},
      {"limited_memory_max_history", std::to_string(s.memory)},
      {"tol", num(s.tol)},
      {"constr_viol_tol", num(s.constr_viol_tol)},
      {"acceptable_constr_viol_tol", num(s.constr_viol_tol)},
      {"max_iter", std::to_string(s.max_iterations)},
      {"mu_strategy", "adaptive"},
      // The KKT systems are factorised by kkt_factor.hpp through Ipopt's MA27 interface
      // (ma27_interface.hpp), not by HSL's MA27 nor by MUMPS: the 12-joint step's classical
      // start in a seventh of MUMPS's time, and the same rounding on every machine
      // (docs/PERFORMANCE.md). "linear_solver=mumps" (an --ipopt option) selects MUMPS again.
      {"linear_solver", "ma27"},
      {"linear_system_scaling", "none"},
      {"nlp_scaling_method", "gradient-based"},
      {"bound_relax_factor", "0"},
      {"mumps_pivot_order", std::to_string(s.mumps_pivot_order)},
      // MUMPS's workspace: 100 % above its estimate instead of Ipopt's 1000 %. The same
      // factorisations and iterates to the bit (docs/PERFORMANCE.md, issue 15 part 2), without
      // touching ten times the memory at every one: the 12-joint step's solve takes 14 % less
      // time. Ipopt enlarges the workspace itself if MUMPS ever reports it too small.
      {"mumps_mem_percent", "100"}};
  if (s.stall_iterations > 0) {
    // Stop on a stalled objective once feasible (safe rows are not differentiable where the
    // maximum moves between sub-intervals or is flat): "solved_to_acceptable_level".
    o.insert(o.end(), {{"acceptable_tol", "1e20"},
                       {"acceptable_dual_inf_tol", "1e20"},
                       {"acceptable_constr_viol_tol", num(s.stall_constr_viol)},
                       {"acceptable_compl_inf_tol", num(s.stall_complementarity)},
                       {"acceptable_obj_change_tol", num(s.stall_change)},
                       {"acceptable_iter", std::to_string(s.stall_iterations)}});
  }
  for (const std::string& option : s.extra_options) {
    const size_t eq = option.find('=');
    o.emplace_back(option.substr(0, eq), eq == std::string::npos ? "" : option.substr(eq + 1));
  }
  return o;
}

nlohmann::ordered_json ipopt_options_json(const IpoptSettings& settings) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, value] : ipopt_options(settings)) {
    char* end = nullptr;
    const long i = std::strtol(value.c_str(), &end, 10);
    if (!value.empty() && *end == '\0') {
      j[name] = i;
      continue;
    }
    const double v = std::strtod(value.c_str(), &end);
    if (!value.empty() && *end == '\0')
      j[name] = v;
    else
      j[name] = value;
  }
  return j;
}

std::string kkt_solver_name(const IpoptSettings& settings) {
  std::string solver;
  for (const auto& [name, value] : ipopt_options(settings))
    if (name == "linear_solver") solver = value;  // the last one given is Ipopt's
  std::string lower = solver;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "ma27" ? "safemotion kkt_factor, through Ipopt's MA27 interface" : solver;
}

namespace {

/// Sets NAME to VALUE by the option's registered type; false when Ipopt has no such option or
/// refuses the value.
bool set_option(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> reg = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(reg) || value.empty()) return false;
  Ipopt::OptionsList& o = *app.Options();
  char* end = nullptr;
  if (reg->Type() == Ipopt::OT_Integer) {
    const long v = std::strtol(value.c_str(), &end, 10);
    return *end == '\0' && o.SetIntegerValue(name, static_cast<Index>(v));
  }
  if (reg->Type() == Ipopt::OT_Number) {
    const double v = std::strtod(value.c_str(), &end);
    return *end == '\0' && o.SetNumericValue(name, v);
  }
  return o.SetStringValue(name, value);
}

SolveOutcome solve_once(SolverNlp& nlp, const std::vector<double>& x0,
                        const IpoptSettings& settings, const DenseBfgs* initial_hessian) {
  std::lock_guard<std::mutex> lock(solver_mutex());
  install_kkt_factor();
  SolveOutcome out;
  Ipopt::SmartPtr<PlannerTnlp> tnlp = new PlannerTnlp(nlp, x0, settings, initial_hessian, out);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetStringValue("sb", "yes");  // no banner
  o.SetIntegerValue("print_level", settings.verbose ? 5 : 0);
  bool options_ok = true;
  for (const auto& [name, value] : ipopt_options(settings))
    options_ok = set_option(*app, name, value) && options_ok;
  std::istringstream no_options_file;
  Ipopt::ApplicationReturnStatus status = app->Initialize(no_options_file);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  if (!options_ok) status = Ipopt::Invalid_Option;
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(tnlp);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  out.ipopt_status = static_cast<int>(status);
  out.stuck = tnlp->stuck();
  out.status = tnlp->stalled() ? "solved_stalled" : out.stuck ? "stuck" : status_text(status);
  out.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level ||
                  tnlp->stalled();
  if (Ipopt::IsValid(app->Statistics())) out.iterations = app->Statistics()->IterationCount();
  if (!out.error.empty() && !out.converged) out.status += " (" + out.error + ")";
  return out;
}

/// Ipopt gave up (iteration limit, local infeasibility, failed restoration, a step it could not
/// compute, the stuck rule) without an evaluation error: worth another start from where it got to.
bool restartable(const SolveOutcome& out) {
  using Ipopt::ApplicationReturnStatus;
  const auto s = static_cast<ApplicationReturnStatus>(out.ipopt_status);
  return !out.converged && out.error.empty() && !out.restart_x.empty() &&
         (out.stuck || s == Ipopt::Maximum_Iterations_Exceeded ||
          s == Ipopt::Infeasible_Problem_Detected || s == Ipopt::Restoration_Failed ||
          s == Ipopt::Error_In_Step_Computation);
}

}  // namespace

SolveOutcome solve_with_ipopt(SolverNlp& nlp, const std::vector<double>& x0,
                              const IpoptSettings& settings, const DenseBfgs* initial_hessian) {
  SolveOutcome out = solve_once(nlp, x0, settings, initial_hessian);
  for (int r = 1; r <= settings.restarts && restartable(out); ++r) {
    SolveOutcome next = solve_once(nlp, out.restart_x, settings, nullptr);
    next.iterations += out.iterations;
    next.slowed_candidates += out.slowed_candidates;
    next.seconds += out.seconds;
    next.cpu_seconds += out.cpu_seconds;
    next.restarts = r;
    // A start that met no feasible point keeps the earlier one to begin the next start from.
    if (!next.restart_feasible && out.restart_feasible) {
      next.restart_x = std::move(out.restart_x);
      next.restart_feasible = true;
    }
    out = std::move(next);
  }
  return out;
}

const DenseBfgs* learnt_hessian(const std::optional<SolveOutcome>& start) {
  return start && start->converged && start->hessian ? &*start->hessian : nullptr;
}

bool valid_ipopt_option(const std::string& option) {
  const size_t eq = option.find('=');
  if (eq == std::string::npos) return false;
  std::lock_guard<std::mutex> lock(solver_mutex());
  // No console journal: Ipopt would print its own complaint about a refused value on stdout.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  return set_option(*app, option.substr(0, eq), option.substr(eq + 1));
}

}  // namespace safemotion::planner
