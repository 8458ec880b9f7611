// The flags that override a problem file's fields (docs/DESIGN.md, section 8): shared by every
// command that solves problems, so `plan` and `multistart` accept the same ones.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/problem/problem.hpp"

namespace safemotion {

struct ProblemFlags {
  std::string problem_file;  // PROBLEM (positional)
  std::string method, cost, form;
  int grid = 0, intervals = 0, splits = 0, order = 0, max_iterations = 0, restarts = -1;
  double tol = -1, margin = -1;
  std::optional<std::uint64_t> seed;
  std::vector<double> duration;  // --duration MIN,MAX
  bool allow_out_of_range_locks = false;
  std::vector<std::string> accept_inertia;  // added to the file's model.accept_inertia

  /// Registers PROBLEM and the override flags on COMMAND.
  void add_to(CLI::App& command);
  /// Reads the problem file and applies the flags given on the command line.
  Problem read() const;
  /// Applies the flags given on the command line to P (read from the problem file).
  Problem apply(Problem p) const;
};

/// P unless it has a walk block: COMMAND (multistart, sweep) solves one step per run, and would
/// otherwise report single steps for a file that asks for a walk. Throws UserError naming the
/// file's walk key.
const Problem& single_step(const Problem& p, const std::string& command);

/// --allow-out-of-range-locks on COMMAND (also on the commands that read a trajectory file): a
/// model.locks value outside the joint's URDF <limit> is otherwise a user error.
void add_allow_out_of_range_locks(CLI::App& command, bool& allow);

}  // namespace safemotion
