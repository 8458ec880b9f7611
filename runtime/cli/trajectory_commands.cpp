// The commands that read a trajectory file: `safeplan eval`, `bound` and `verify` (docs/DESIGN.md,
// section 8). All three check the constraints the file states, none looser than the URDF's
// (planner::document_constraints); verify can take them from a trusted problem file instead.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "codegen/model_hash.hpp"
#include "frontend/errors.hpp"
#include "runtime/bound/trajectory_report.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/model_warnings.hpp"
#include "runtime/cli/problem_flags.hpp"
#include "runtime/kernels/kernel_set.hpp"
#include "runtime/planner/certify.hpp"
#include "runtime/planner/integrity.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/problem/problem_file.hpp"

namespace safemotion {
namespace {

struct LoadedTrajectory {
  TrajectoryDocument doc;
  ModelWithKernels mk;
  std::vector<Constraint> constraints;
};

LoadedTrajectory load(const std::string& file, bool allow_out_of_range_locks) {
  TrajectoryDocument doc = read_trajectory_file(file);
  doc.model.allow_out_of_range_locks = allow_out_of_range_locks;
  const std::string dir = std::filesystem::path(file).parent_path().string();
  ModelWithKernels mk =
      load_model_with_kernels(doc.model, dir.empty() ? "." : dir, file, shipped_kernels());
  print_model_warnings(mk.model, "safeplan");
  std::vector<Constraint> constraints = planner::document_constraints(doc, mk, file).checked;
  return {std::move(doc), std::move(mk), std::move(constraints)};
}

}  // namespace

Command add_eval_command(CLI::App& app) {
  struct Flags {
    std::string file;
    double s = 0.0;
    bool allow_out_of_range_locks = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "every signal and constraint of a trajectory at normalised time S");
  cmd->add_option("TRAJ", f->file, "trajectory file (JSON)")->required();
  cmd->add_option("--s", f->s, "normalised time in [0, 1]")
      ->required()
      ->check(CLI::Range(0.0, 1.0));
  add_allow_out_of_range_locks(*cmd, f->allow_out_of_range_locks);
  return {cmd, [f] {
            const LoadedTrajectory t = load(f->file, f->allow_out_of_range_locks);
            std::cout << evaluate_report(t.mk, t.doc.trajectory, t.constraints, f->s).dump(2)
                      << "\n";
            return 0;
          }};
}

Command add_bound_command(CLI::App& app) {
  struct Flags {
    std::string file, form = "natural";
    double from = 0.0, to = 1.0, tol = -1.0;
    int splits = 1, order = 2;
    bool allow_out_of_range_locks = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand(
      "bound", "guaranteed enclosures of every signal and constraint over [S0, S1]");
  cmd->add_option("TRAJ", f->file, "trajectory file (JSON)")->required();
  cmd->add_option("--from", f->from, "start of the interval (normalised time)")
      ->required()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--to", f->to, "end of the interval (normalised time)")
      ->required()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--form", f->form, "inclusion form")
      ->check(CLI::IsMember({"natural", "centered", "taylor"}));
  cmd->add_option("--order", f->order, "Taylor order for --form taylor")
      ->check(CLI::Range(1, kMaxTaylorOrder));
  cmd->add_option("--splits", f->splits, "uniform sub-intervals (N_b)")
      ->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--tol", f->tol,
                  "adaptive bisection: stop when each constraint's bound is within TOL of its max");
  add_allow_out_of_range_locks(*cmd, f->allow_out_of_range_locks);
  return {cmd, [f] {
            if (f->to < f->from)
              throw UserError("--to " + std::to_string(f->to) + ": expected >= --from " +
                              std::to_string(f->from));
            const LoadedTrajectory t = load(f->file, f->allow_out_of_range_locks);
            BoundSettings settings;
            settings.form = parse_form(f->form);
            settings.order = f->order;
            settings.splits = f->splits;
            std::cout << bound_report(t.mk, t.doc.trajectory, t.constraints, f->from, f->to,
                                      settings, f->tol)
                             .dump(2)
                      << "\n";
            return 0;
          }};
}

Command add_verify_command(CLI::App& app) {
  struct Flags {
    std::string file, problem, urdf;
    int samples = 100000;
    bool allow_out_of_range_locks = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cmd =
      app.add_subcommand("verify", "dense sampling and guaranteed bounds (exit 0 iff safe)");
  cmd->add_option("TRAJ", f->file, "trajectory file (JSON)")->required();
  cmd->add_option("--samples", f->samples, "dense samples")->check(CLI::Range(2, 1 << 28));
  cmd->add_option("--problem", f->problem,
                  "check the constraints of this problem file (one you trust) instead of those "
                  "the trajectory states");
  cmd->add_option("--urdf", f->urdf,
                  "check against this URDF (the robot you mean) instead of the one the "
                  "trajectory names");
  add_allow_out_of_range_locks(*cmd, f->allow_out_of_range_locks);
  return {cmd, [f] {
            TrajectoryDocument doc = read_trajectory_file(f->file);
            doc.model.allow_out_of_range_locks = f->allow_out_of_range_locks;
            if (!f->urdf.empty())
              doc.model.urdf = std::filesystem::absolute(f->urdf).lexically_normal().string();
            const std::string dir = std::filesystem::path(f->file).parent_path().string();
            Model model = load_chain_model(doc.model, dir.empty() ? "." : dir, f->file);
            // Which robot the verdict is about: the file names it unless --urdf does.
            std::cerr << "verify: against " << model.urdf_path << " (chain model hash "
                      << codegen::model_hash(model)
                      << (f->urdf.empty() ? ", named by the file" : "") << ")\n";
            print_model_warnings(model, "verify");
            // A certificate made for another model is void: say so before any kernel is
            // looked up or compiled for this one.
            if (const std::string stale = planner::stale_model_hash(doc, model); !stale.empty()) {
              const std::string now = codegen::model_hash(model);
              const nlohmann::ordered_json report = {
                  {"file", f->file},
                  {"certified", false},
                  {"integrity",
                   {{"model_hash", {{"file", stale}, {"current", now}, {"match", false}}}}}};
              std::cout << report.dump(2) << "\n";
              std::cerr << "verify: the model changed since the certificate was made (model hash "
                        << stale << " in the file, " << now
                        << " from the URDF now): plan the motion again for this model\n";
              return 1;
            }
            const ModelWithKernels mk = with_kernels(std::move(model), f->file, shipped_kernels(),
                                                     planner::verify_kernel_needs(doc));
            std::optional<Problem> trusted;
            if (!f->problem.empty()) trusted = read_problem_file(f->problem);
            const planner::Verification v = planner::verify_trajectory(
                doc, mk, f->file, f->samples, {}, trusted ? &*trusted : nullptr);
            std::cout << v.report.dump(2) << "\n";
            for (const std::string& p : v.problems) std::cerr << "verify: " << p << "\n";
            for (const auto& line : v.report["coverage"]["not_checked"])
              std::cerr << "verify: " << line.get<std::string>() << "\n";
            return v.certified ? 0 : 1;
          }};
}

}  // namespace safemotion
