// Solving a SolverNlp (one PlannerNlp, or a JoinedNlp of several) with Ipopt through a TNLP
// (Debian's Ipopt 3.11.9 with MUMPS).
//
// Options: the Hessian of the Lagrangian from a dense damped BFGS model of ours
// (hessian_approximation exact, dense_bfgs.hpp) or Ipopt's limited-memory one (history from the
// settings), tol and max_iter from the settings, mu_strategy adaptive, nlp_scaling_method
// gradient-based, bound_relax_factor 0 (the duration and control-point bounds and the constraint
// limits are not relaxed, so a converged point meets the limits the solver was given up to its
// constraint residual), and constr_viol_tol equal to the equality tolerance; print_level 0 and no
// banner unless verbose. No ipopt.opt file is read. Ipopt's result maps to a status string:
//   solved, solved_to_acceptable_level, solved_stalled (IpoptSettings::stall_iterations),
//   infeasible, max_iterations, max_cpu_time, stuck (IpoptSettings::stuck_iterations),
//   failed: <reason>
//
// Debian's MUMPS is not thread-safe: solves are serialised by a process-wide mutex (run
// concurrent solves in separate processes).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/planner/dense_bfgs.hpp"
#include "runtime/planner/solver_nlp.hpp"

namespace safemotion::planner {

struct IpoptSettings {
  double tol = 1e-8;
  double constr_viol_tol = 1e-9;  // unscaled constraint violation at termination
  int max_iterations = 500;
  int memory = 6;  // limited_memory_max_history, for dense_hessian = false (2 n serves the
                   // planner: with Ipopt's default 6 its L-BFGS model of 19 parameters wanders)
  /// > 0: two more ways to stop, whatever the dual infeasibility, for the safe discretisation,
  /// whose rows are not differentiable where the maximum moves between sub-intervals or is
  /// attained on a whole interval:
  ///  - Ipopt's acceptable level ("solved_to_acceptable_level"): for this many consecutive
  ///    iterations the constraint violation is <= stall_constr_viol, complementarity <=
  ///    stall_complementarity and the objective changes by less than stall_change (relative);
  ///  - the stall rule ("solved_stalled"): every evaluated point that meets the equalities to
  ///    constr_viol_tol and the inequalities to stall_constr_viol (relative to each limit's
  ///    scale) is a candidate; when the best candidate's cost has not improved by stall_change
  ///    (relative) for this many iterations that hover at its cost (within stall_hover above
  ///    it and stall_hover_below below it, relative) with the barrier parameter down to
  ///    stall_mu, the solve stops and returns the best candidate. Below: near the optimum the
  ///    iterates of the safe rows hover a little under the best candidate's cost, just outside
  ///    some rows, and may do so for hundreds of iterations before one of them meets every row.
  /// Ipopt's Hessian: a dense damped BFGS matrix of the Lagrangian (dense_bfgs.hpp), handed
  /// to Ipopt as exact; false: Ipopt's limited-memory model with `memory` pairs. The dense
  /// matrix solves the 5 cm step 1.2-2.5x faster (docs/PERFORMANCE.md).
  bool dense_hessian = true;
  int stall_iterations = 0;
  double stall_change = 1e-8;
  double stall_constr_viol = 1e-9;
  double stall_complementarity = 1e-7;
  double stall_mu = 1e-6;     // the stall rule counts iterations at mu <= stall_mu
  double stall_hover = 1e-6;  // whose cost is within this (relative) above the best candidate's
  double stall_hover_below = 1e-6;  // or within this below it
  /// A solve that stops on the iteration limit, local infeasibility, a failed restoration or a
  /// step it cannot compute starts again, at most this many times, from the best stall-rule
  /// candidate met so far (else its last iterate), with a fresh Ipopt and Hessian model;
  /// iterations and times add up over the starts. On the safe rows Ipopt's filter and BFGS
  /// model can stall far from a point it could still improve.
  int restarts = 0;
  /// The stall rule's slowed candidates: at an evaluated point that meets the equalities and
  /// breaks inequalities by at most slowed_violation (relative to each limit's scale), the same
  /// motion slowed by each factor in turn (SolverNlp::slowed), while it stays within the
  /// variable bounds and costs less than the best candidate, until one meets every row: that
  /// one is a candidate. On the safe rows the iterates hover at the optimum's cost just outside
  /// a few dynamic rows (torque, ZMP, friction), which a motion 0.01-0.3 % slower keeps, and
  /// otherwise meet every row to the tolerance only now and then. Empty: none tried.
  std::vector<double> slowed_factors;
  /// The stuck rule, > 0: a solve whose steps have all been shorter than stuck_step (Ipopt's
  /// scaled max-norm) with the Hessian regularised by at least stuck_regularization, for this
  /// many iterations in a row, stops as "stuck" and counts as giving up (restarts). Such an
  /// Ipopt cannot move again: the regularisation swamps the step, and before this rule a
  /// walk's classical start spent 1,100 iterations and 32 s like that (docs/PERFORMANCE.md).
  int stuck_iterations = 25;
  double stuck_step = 1e-9;
  double stuck_regularization = 1e6;
  double slowed_violation = 1e-2;
  int mumps_pivot_order = 6;  // QAMD: 2-3x faster than the automatic choice on these KKT systems
  bool verbose = false;       // Ipopt's iteration log on stdout (print_level 5)
  /// Further Ipopt options, NAME=VALUE, applied last (integer, number or string by the value's
  /// form). An option Ipopt rejects gives the status "failed: invalid Ipopt option".
  std::vector<std::string> extra_options;
};

struct SolveOutcome {
  std::string status;      // see the header comment
  bool converged = false;  // solved, solved_to_acceptable_level or solved_stalled
  int ipopt_status = 0;    // Ipopt's ApplicationReturnStatus
  int iterations = 0;      // over all starts (restarts)
  double cost = 0.0;
  double seconds = 0.0;           // wall time of the solve
  double cpu_seconds = 0.0;       // its CPU time (this process)
  std::vector<double> x;          // the final iterate (empty when Ipopt returned none)
  std::vector<double> restart_x;  // where a restart begins: the best candidate, else x
  bool restart_feasible = false;  // restart_x is a stall-rule candidate (meets the limits)
  int restarts = 0;               // restarts made (IpoptSettings::restarts)
  int slowed_candidates = 0;      // candidates that were slowed points (IpoptSettings)
  bool x_slowed = false;          // x is one of them (a stalled solve's best candidate)
  bool stuck = false;             // the last start stopped on the stuck rule
  /// The dense BFGS model of the last start's optimisation phase (dense_hessian), for a solve
  /// of the same variables to begin with.
  std::optional<DenseBfgs> hessian;
  std::string error;  // a message from an evaluation that threw, if any
};

/// "Ipopt 3.11.9" (the version linked).
/// True when OPTION is NAME=VALUE for an option Ipopt has and a value it accepts.
bool valid_ipopt_option(const std::string& option);

std::string ipopt_version();

/// The Ipopt options the settings stand for, NAME -> VALUE in the order they are applied (later
/// ones win); print_level and the banner are set apart.
std::vector<std::pair<std::string, std::string>> ipopt_options(const IpoptSettings& settings);
/// The same as a JSON object (numbers where the value is one), for the solver block.
nlohmann::ordered_json ipopt_options_json(const IpoptSettings& settings);
/// What factorises the KKT systems under SETTINGS: kkt_factor.hpp (Ipopt's option says "ma27",
/// whose interface it serves) or the solver an --ipopt option chose instead.
std::string kkt_solver_name(const IpoptSettings& settings);

/// Solves NLP from X0. Never throws for solver failures (they are in the status).
/// INITIAL_HESSIAN (dense_hessian; its size must be the number of variables): the first start's
/// model of the Lagrangian's Hessian begins there instead of at the identity. A safe solve from
/// the classical start's optimum takes that start's final model, which has learnt the curvature
/// of the same cost and constraint functions: on the physical step the median safe solve took
/// 0.88 s instead of 1.05 s and its durations came closer to the optimum (docs/PERFORMANCE.md).
/// Restarts begin at the identity.
SolveOutcome solve_with_ipopt(SolverNlp& nlp, const std::vector<double>& x0,
                              const IpoptSettings& settings,
                              const DenseBfgs* initial_hessian = nullptr);

/// The Hessian model for a solve from START's point (solve_with_ipopt's INITIAL_HESSIAN):
/// START's final model when it converged and has one, else null (the identity).
const DenseBfgs* learnt_hessian(const std::optional<SolveOutcome>& start);

}  // namespace safemotion::planner
