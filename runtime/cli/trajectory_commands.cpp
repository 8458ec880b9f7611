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
#include "runtime/planner/walk.hpp"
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

namespace {

struct VerifyFlags {
  std::string file, problem, urdf;
  int samples = 100000;
  bool allow_out_of_range_locks = false;
};

/// Verifies DOC (read from SOURCE; its URDF path relative to DIR) against TRUSTED when not null:
/// the report, with what is wrong printed to stderr (each line after LABEL, which names a walk's
/// step: WALK_STEP, planner::document_constraints). CERTIFIED tells the verdict.
nlohmann::ordered_json verify_document(TrajectoryDocument doc, const std::string& dir,
                                       const std::string& source, const std::string& label,
                                       const VerifyFlags& f, const Problem* trusted, bool walk_step,
                                       bool& certified) {
  certified = false;
  const std::string at = "verify: " + label;
  doc.model.allow_out_of_range_locks = f.allow_out_of_range_locks;
  if (!f.urdf.empty())
    doc.model.urdf = std::filesystem::absolute(f.urdf).lexically_normal().string();
  Model model = load_chain_model(doc.model, dir, source);
  // Which robot the verdict is about: the file names it unless --urdf does.
  std::cerr << at << "against " << model.urdf_path << " (chain model hash "
            << codegen::model_hash(model) << (f.urdf.empty() ? ", named by the file" : "") << ")\n";
  print_model_warnings(model, "verify");
  // A certificate made for another model is void: say so before any kernel is looked up or
  // compiled for this one.
  if (const std::string stale = planner::stale_model_hash(doc, model); !stale.empty()) {
    const std::string now = codegen::model_hash(model);
    std::cerr << at << "the model changed since the certificate was made (model hash " << stale
              << " in the file, " << now << " from the URDF now): plan the motion again for this "
              << "model\n";
    return {{"file", source},
            {"certified", false},
            {"integrity", {{"model_hash", {{"file", stale}, {"current", now}, {"match", false}}}}}};
  }
  const ModelWithKernels mk =
      with_kernels(std::move(model), source, shipped_kernels(), planner::verify_kernel_needs(doc));
  const planner::Verification v =
      planner::verify_trajectory(doc, mk, source, f.samples, {}, trusted, walk_step);
  for (const std::string& p : v.problems) std::cerr << at << p << "\n";
  for (const auto& line : v.report["coverage"]["not_checked"])
    std::cerr << at << line.get<std::string>() << "\n";
  certified = v.certified;
  return v.report;
}

/// A walk document (runtime/planner/walk.hpp): every step verified as a trajectory (against the
/// trusted walk's step problem when --problem is given), each step standing on the sole the
/// previous one swung, and the joint positions and velocities continuous across steps.
int verify_walk(const nlohmann::ordered_json& walk, const VerifyFlags& f) {
  const std::string dir = std::filesystem::path(f.file).parent_path().string();
  const auto it = walk.find("steps");
  if (it == walk.end() || !it->is_array() || it->empty())
    throw UserError(describe(f.file, "steps", "a non-empty array of trajectory documents",
                             it == walk.end() ? "nothing" : it->dump().substr(0, 40)));
  std::optional<Problem> trusted;
  if (!f.problem.empty()) {
    trusted = read_problem_file(f.problem);
    if (!trusted->walk)
      throw UserError(describe(f.problem, "walk", "a walk block, for a walk document", "none"));
  }
  std::vector<std::string> problems;
  if (trusted && trusted->walk->steps != static_cast<int>(it->size()))
    problems.push_back(f.problem + " plans " + std::to_string(trusted->walk->steps) +
                       " steps, the walk has " + std::to_string(it->size()));
  std::vector<TrajectoryDocument> docs;
  nlohmann::ordered_json reports = nlohmann::ordered_json::array();
  bool certified = true;
  for (size_t k = 0; k < it->size(); ++k) {
    const std::string source = f.file + ": steps[" + std::to_string(k) + "]";
    docs.push_back(parse_trajectory((*it)[k], source));
    std::optional<Problem> step;
    if (trusted) step = planner::walk_step_problem(*trusted, static_cast<int>(k));
    bool ok = false;
    reports.push_back(verify_document(docs[k], dir.empty() ? "." : dir, source,
                                      "step " + std::to_string(k + 1) + ": ", f,
                                      step ? &*step : nullptr, true, ok));
    certified = certified && ok;
  }
  planner::check_walk_structure(docs, problems);
  const nlohmann::ordered_json continuity = planner::walk_continuity(docs, problems);
  for (const std::string& p : problems) std::cerr << "verify: " << p << "\n";
  certified = certified && problems.empty();
  const nlohmann::ordered_json report = {{"file", f.file},
                                         {"format", planner::kWalkFormat},
                                         {"certified", certified},
                                         {"continuity", continuity},
                                         {"steps", reports}};
  std::cout << report.dump(2) << "\n";
  std::cerr << "verify: walk of " << it->size()
            << " steps: " << (certified ? "every step certified, continuous" : "NOT certified")
            << "\n";
  return certified ? 0 : 1;
}

}  // namespace

Command add_verify_command(CLI::App& app) {
  auto f = std::make_shared<VerifyFlags>();
  CLI::App* cmd =
      app.add_subcommand("verify", "dense sampling and guaranteed bounds (exit 0 iff safe)");
  cmd->add_option("TRAJ", f->file, "trajectory or walk file (JSON)")->required();
  cmd->add_option("--samples", f->samples, "dense samples")->check(CLI::Range(2, 1 << 28));
  cmd->add_option("--problem", f->problem,
                  "check the constraints of this problem file (one you trust) instead of those "
                  "the trajectory states");
  cmd->add_option("--urdf", f->urdf,
                  "check against this URDF (the robot you mean) instead of the one the "
                  "trajectory names");
  add_allow_out_of_range_locks(*cmd, f->allow_out_of_range_locks);
  return {cmd, [f] {
            const nlohmann::ordered_json json = read_json_file(f->file);
            if (planner::is_walk_document(json)) return verify_walk(json, *f);
            std::optional<Problem> trusted;
            if (!f->problem.empty()) trusted = read_problem_file(f->problem);
            const std::string dir = std::filesystem::path(f->file).parent_path().string();
            bool certified = false;
            const nlohmann::ordered_json report =
                verify_document(parse_trajectory(json, f->file), dir.empty() ? "." : dir, f->file,
                                "", *f, trusted ? &*trusted : nullptr, false, certified);
            std::cout << report.dump(2) << "\n";
            return certified ? 0 : 1;
          }};
}

}  // namespace safemotion
