#include "runtime/cli/problem_flags.hpp"

#include <algorithm>
#include <cstdio>

#include "frontend/errors.hpp"
#include "runtime/kernels/kernel_set.hpp"
#include "runtime/problem/problem_file.hpp"

namespace safemotion {

void ProblemFlags::add_to(CLI::App& command) {
  command.add_option("PROBLEM", problem_file, "problem file (YAML)")->required();
  command.add_option("--method", method, "discretisation")
      ->check(CLI::IsMember({"classical", "safe"}));
  command.add_option("--cost", cost, "cost")->check(CLI::IsMember({"time", "energy"}));
  command.add_option("--grid", grid, "classical: grid points N")->check(CLI::Range(2, 1 << 16));
  command.add_option("--intervals", intervals, "safe: intervals K")->check(CLI::Range(1, 1 << 16));
  command.add_option("--splits", splits, "safe: N_b")->check(CLI::Range(1, 1 << 20));
  command.add_option("--form", form, "safe: inclusion form")
      ->check(CLI::IsMember({"natural", "centered", "taylor"}));
  command.add_option("--order", order, "Taylor order")->check(CLI::Range(1, kMaxTaylorOrder));
  command.add_option("--tol", tol, "safe: adaptive bisection tolerance")
      ->check(CLI::NonNegativeNumber);
  command.add_option("--margin", margin, "planning margin")->check(CLI::NonNegativeNumber);
  command.add_option("--max-iter", max_iterations, "Ipopt max_iter")->check(CLI::Range(1, 1 << 20));
  command
      .add_option("--restarts", restarts, "new Ipopt starts after it gives up (solver.restarts)")
      ->check(CLI::Range(0, 1 << 20));
  command.add_option("--duration", duration, "bounds on the duration T: MIN,MAX seconds")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::PositiveNumber);
  command.add_option_function<std::uint64_t>(
      "--seed", [this](const std::uint64_t& v) { seed = v; }, "random initial guess");
  add_allow_out_of_range_locks(command, allow_out_of_range_locks);
  command
      .add_option("--accept-inertia", accept_inertia,
                  "use LINK's inertia as given although no rigid body has it, as if listed in "
                  "model.accept_inertia (recorded in the trajectory file); repeatable")
      ->type_name("LINK");
}

void add_allow_out_of_range_locks(CLI::App& command, bool& allow) {
  command.add_flag("--allow-out-of-range-locks", allow,
                   "hold joints of model.locks outside their URDF <limit> range (a posture the "
                   "robot cannot take); refused otherwise");
}

Problem ProblemFlags::read() const { return apply(read_problem_file(problem_file)); }

Problem ProblemFlags::apply(Problem p) const {
  Discretisation& d = p.discretisation;
  if (!method.empty()) d.method = method == "safe" ? MethodKind::Safe : MethodKind::Classical;
  if (!cost.empty()) p.cost = cost == "time" ? CostKind::Time : CostKind::Energy;
  if (grid > 0) d.grid = grid;
  if (intervals > 0) d.intervals = intervals;
  if (splits > 0) d.splits = splits;
  if (!form.empty()) d.form = form;
  if (order > 0) d.order = order;
  if (tol >= 0) d.tol = tol;
  if (margin >= 0) p.solver.margin = margin;
  if (max_iterations > 0) p.solver.max_iterations = max_iterations;
  if (restarts >= 0) p.solver.restarts = restarts;
  if (seed) p.seed = *seed;
  p.model.allow_out_of_range_locks = allow_out_of_range_locks;
  std::vector<std::string>& accepted = p.model.accept_inertia;
  for (const std::string& link : accept_inertia)
    if (std::find(accepted.begin(), accepted.end(), link) == accepted.end())
      accepted.push_back(link);
  if (!duration.empty()) {
    if (!(duration[0] < duration[1])) {
      char got[64];
      std::snprintf(got, sizeof got, "%g,%g", duration[0], duration[1]);
      throw UserError(std::string("--duration: expected MIN,MAX seconds with MIN < MAX, got ") +
                      got + "; hint: for example --duration 1,3");
    }
    p.duration = {duration[0], duration[1]};
  }
  return p;
}

const Problem& single_step(const Problem& p, const std::string& command) {
  if (p.walk)
    throw UserError(
        describe(p.source, "walk",
                 "a problem of one step (" + command + " solves one step per run)", "a walk block",
                 "plan the walk with safeplan plan " + p.source + " --seed N, one seed at a time"));
  return p;
}

}  // namespace safemotion
