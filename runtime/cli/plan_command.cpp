// `safeplan plan`: one solve of a problem file, the trajectory written with its certificate, and
// a human summary on stdout (docs/DESIGN.md, section 8).
#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "frontend/errors.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/model_warnings.hpp"
#include "runtime/cli/problem_flags.hpp"
#include "runtime/planner/ipopt_solver.hpp"
#include "runtime/planner/plan.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/planner/summary.hpp"
#include "runtime/planner/walk.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion {
namespace {

/// The chain of P's model block with its kernels, after the checks that come before any compile.
ModelWithKernels checked_kernels(const Problem& p) {
  Model chain = load_chain_model(p.model, ".", p.source);
  print_model_warnings(chain, "safeplan");
  // Refused before kernels are compiled: a pairing that is not one, a limit not given.
  planner::problem_mirror_pairing(p, chain);
  {
    const Model limited = planner::apply_limit_overrides(chain, p.limits, p.source);
    planner::check_stated_limits(limited, planner::problem_constraint_options(p, limited));
  }
  return with_kernels(std::move(chain), p.source, shipped_kernels(), kernel_needs(p));
}

/// A walk (runtime/planner/walk.hpp): the steps' summaries, then the walk's line.
int plan_walk_command(const Problem& p, const std::string& output,
                      const planner::PlanOptions& options) {
  std::map<std::string, ModelWithKernels> chains;  // by stance sole: two chains for a walk
  const auto kernels = [&](const Problem& step) -> const ModelWithKernels& {
    auto it = chains.find(step.model.root);
    if (it == chains.end()) it = chains.emplace(step.model.root, checked_kernels(step)).first;
    return it->second;
  };
  // Both chains' checks and kernels before any solve, so that an error in the second is not
  // found minutes later.
  for (int k = 0; k < std::min(2, p.walk->steps); ++k) kernels(planner::walk_step_problem(p, k));
  const planner::WalkResult w = planner::plan_walk(p, kernels, options);
  if (!w.document.is_null()) planner::write_walk(output, w);
  std::ostream& out = w.exit_code == 0 ? std::cout : std::cerr;
  for (size_t k = 0; k < w.results.size(); ++k)
    out << (k == 0 ? "step 1 (and every odd step), stance "
                   : "step 2 (and every even step), stance ")
        << w.problems[k].model.root << ":\n"
        << planner::plan_summary(w.problems[k], w.results[k]);
  if (p.walk->turn != 0.0 && p.walk->steps > 1) {
    out << "safeplan: walk: steps 1 and 2 solved together in " << w.solve_seconds
        << " s (a turn of " << p.walk->turn << " rad per step";
    if (w.continued_from_turn != 0.0)
      out << "; that solve failed, so they were solved again from the pair of a "
          << w.continued_from_turn << " rad turn";
    out << ")" << (w.results.size() == 2 ? ", then each certified on its own sole" : "") << "\n";
  } else {
    out << "safeplan: walk: step 1 solved in " << w.solve_seconds << " s ("
        << (w.passes > 1 ? std::to_string(w.passes) +
                               " times: its image failed, solved again with headroom for it"
                         : std::string("once"))
        << "), its mirror image certified in " << w.certify_seconds << " s\n";
  }
  for (const std::string& f : w.image_failures) out << "safeplan: walk: " << f << "\n";
  out << "safeplan: walk: " << w.message
      << (w.document.is_null() ? "; nothing written" : "; wrote " + output) << "\n";
  return w.exit_code;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  struct Flags {
    ProblemFlags problem;
    std::string output;
    bool verbose = false;
    std::vector<std::string> ipopt;
    int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 256);
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand("plan", "solve a planning problem (Ipopt) and certify it");
  f->problem.add_to(*cmd);
  cmd->add_option("-o,--output", f->output, "trajectory file to write (JSON)")->required();
  cmd->add_flag("--verbose", f->verbose, "Ipopt's iteration log");
  cmd->add_option("--threads", f->threads,
                  "threads sharing each evaluation of a solve (the plan is the same to the bit "
                  "with any number)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--ipopt", f->ipopt,
                  "an Ipopt option NAME=VALUE for the solves (repeatable; applied last; the "
                  "certificate and the checks do not depend on it)");
  return {
      cmd, [f] {
        for (const std::string& option : f->ipopt)
          if (!planner::valid_ipopt_option(option))
            throw UserError(describe("command line", "--ipopt " + option,
                                     "NAME=VALUE, an Ipopt option and a value it accepts", option,
                                     "Ipopt's options: coin-or.github.io/Ipopt/OPTIONS"));
        check_output_location(f->output);  // before the solve, not after it
        const Problem p = f->problem.read();
        planner::PlanOptions options;
        options.verbose = f->verbose;
        options.ipopt_options = f->ipopt;
        options.threads = f->threads;
        if (p.walk) return plan_walk_command(p, f->output, options);
        const ModelWithKernels mk = checked_kernels(p);
        const planner::PlanResult r = planner::plan(p, mk, options);
        if (r.document) planner::write_plan(f->output, r);
        if (!r.document && r.failed_document) planner::write_failed_plan(f->output, r);
        std::ostream& out = r.exit_code == 0 ? std::cout : std::cerr;
        out << planner::plan_summary(p, r);
        const std::string wrote = r.document ? "; wrote " + f->output
                                  : r.failed_document
                                      ? "; no plan written: the solver's last point is in " +
                                            planner::failed_plan_path(f->output) +
                                            " (not a plan, for inspection)"
                                      : "; nothing written";
        out << "safeplan: " << r.message << wrote << "\n";
        return r.exit_code;
      }};
}

}  // namespace safemotion
