// `safeplan sweep`: a motion library. Every point of a grid of problems (each --set varies one
// key of the problem file) planned from K seeded random initial guesses, on worker processes or
// the ranks of an MPI job, the best certified plan of each point kept
// (runtime/multistart/sweep.hpp).
#include <unistd.h>

#include <iostream>
#include <memory>

#include "frontend/errors.hpp"
#include "runtime/cli/batch_flags.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/model_warnings.hpp"
#include "runtime/cli/problem_flags.hpp"
#include "runtime/multistart/sweep.hpp"
#include "runtime/problem/key_override.hpp"
#include "runtime/problem/problem_file.hpp"

namespace safemotion {
namespace {

struct SweepFlags {
  ProblemFlags problem;
  BatchFlags batch;
  std::vector<std::string> sets, withs;
  multistart::SweepOptions options;
};

// The points and the models they use; a sweep that varies no model key loads one.
struct Grid {
  std::vector<multistart::SweepPoint> points;
  std::vector<std::unique_ptr<const ModelWithKernels>> models;
  std::vector<ModelReference> model_references;  // what each of models was loaded from
};

bool same_model(const ModelReference& a, const ModelReference& b) {
  return a.urdf == b.urdf && a.root == b.root && a.tip == b.tip && a.plane == b.plane &&
         a.locks == b.locks && a.joints == b.joints && a.accept_inertia == b.accept_inertia &&
         a.frames == b.frames && a.allow_out_of_range_locks == b.allow_out_of_range_locks;
}

const ModelWithKernels* model_for(Grid& grid, const Problem& p, bool warn) {
  for (std::size_t i = 0; i < grid.models.size(); ++i)
    if (same_model(grid.model_references[i], p.model)) return grid.models[i].get();
  grid.models.push_back(std::make_unique<const ModelWithKernels>(
      load_model_with_kernels(p.model, ".", p.source, shipped_kernels(), kernel_needs(p))));
  grid.model_references.push_back(p.model);
  if (warn) print_model_warnings(grid.models.back()->model, "safeplan");
  return grid.models.back().get();
}

// DOC with the axes' VALUES set (only those of WHICH, when given). A path that cannot be followed
// throws here, naming its flag.
YAML::Node with_values(const SweepFlags& f, const YAML::Node& doc,
                       const std::vector<std::string>& values,
                       const std::vector<bool>& which = {}) {
  YAML::Node d = YAML::Clone(doc);
  const std::vector<multistart::SweepAxis>& axes = f.options.axes;
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (which.empty() || which[a]) apply_key_override(d, {axes[a].key, values[a], axes[a].flag});
  return d;
}

Problem parsed(const SweepFlags& f, const YAML::Node& doc) {
  const std::string& path = f.problem.problem_file;
  return single_step(f.problem.apply(parse_problem(doc, path, problem_base_dir(path))),
                     "safeplan sweep");
}

// Point VALUES' problem. The file itself parses, so a UserError here is the values': it names
// the --set (or --with) whose value alone makes it fail, or else all of them.
Problem point_problem(const SweepFlags& f, const YAML::Node& doc,
                      const std::vector<std::string>& values) {
  const YAML::Node d = with_values(f, doc, values);
  try {
    return parsed(f, d);
  } catch (const UserError& e) {
    const std::vector<multistart::SweepAxis>& axes = f.options.axes;
    std::string culprit;
    for (std::size_t a = 0; a < axes.size() && culprit.empty(); ++a) {
      std::vector<bool> only(axes.size(), false);
      only[a] = true;
      try {
        parsed(f, with_values(f, doc, values, only));
      } catch (const UserError&) {
        culprit = axes[a].flag + " (" + axes[a].key + " = " + values[a] + ")";
      }
    }
    if (culprit.empty())
      for (std::size_t a = 0; a < axes.size(); ++a)
        culprit += (a ? " with " : "") + axes[a].flag + " (" + values[a] + ")";
    throw UserError(culprit + ": " + e.what());
  }
}

std::shared_ptr<Grid> build_grid(const SweepFlags& f, bool warn) {
  auto grid = std::make_shared<Grid>();
  const YAML::Node doc = read_problem_document(f.problem.problem_file);
  parsed(f, doc);  // the file's own errors, as the file's
  const std::size_t size = multistart::grid_size(f.options.axes);
  grid->points.reserve(size);
  for (std::size_t i = 0; i < size; ++i) {
    multistart::SweepPoint point;
    point.values = multistart::grid_point(f.options.axes, i);
    point.problem = point_problem(f, doc, point.values);
    point.mk = model_for(*grid, point.problem, warn);
    grid->points.push_back(std::move(point));
  }
  return grid;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto f = std::make_shared<SweepFlags>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "plan every point of a grid of problems and keep the best certified plan of each (a "
      "motion library)");
  f->problem.add_to(*cmd);
  cmd->add_option("--set", f->sets,
                  "a problem-file key (a dotted path, e.g. boundary.end.x) and its values, "
                  "FROM:TO:STEP or A,B,...; one grid axis each, repeatable")
      ->type_name("KEY=VALUES")
      ->required();
  cmd->add_option("--with", f->withs,
                  "another key varied along with the --set before it, value for value (e.g. "
                  "boundary.start.x with boundary.end.x); repeatable")
      ->type_name("KEY=VALUES");
  cmd->add_option("--runs-per-point", f->options.runs_per_point,
                  "runs K of every point (seeds: the problem's seed + 0 .. K-1)")
      ->check(CLI::Range(1L, multistart::kMaxRunsPerPoint))
      ->required();
  f->batch.add_to(*cmd);
  cmd->add_option("-o,--output", f->options.library,
                  "the library directory (created, or resumed when it holds runs.csv)")
      ->required();
  return {cmd, [f, cmd] {
            multistart::SweepOptions& o = f->options;
            o.problem_file = f->problem.problem_file;
            o.dense_samples = f->batch.dense_samples;
            o.jobs = f->batch.worker_processes();
            // In the order given: a --with belongs to the --set before it.
            o.axes.clear();
            std::size_t next_set = 0, next_with = 0;
            for (const CLI::Option* option : cmd->parse_order()) {
              if (option->get_name() == "--set" && next_set < f->sets.size())
                o.axes.push_back(multistart::parse_sweep_axis(f->sets[next_set++]));
              else if (option->get_name() == "--with" && next_with < f->withs.size())
                o.axes.push_back(multistart::parse_sweep_axis(f->withs[next_with++], true));
            }
            // Another MPI rank: the same grid, quietly (rank 0 warns), and the job.
            auto setup = [f] {
              const std::shared_ptr<Grid> grid = build_grid(*f, false);
              const multistart::Job job = multistart::sweep_job(grid->points, f->options);
              return multistart::Job([grid, job](std::uint64_t key) { return job(key); });
            };
            return f->batch.run(setup, [f](multistart::RemoteWorkers* remote) {
              const std::shared_ptr<Grid> grid = build_grid(*f, true);
              f->options.remote = remote;
              return multistart::run_sweep(grid->points, f->options, std::cout, std::cerr,
                                           ::isatty(STDERR_FILENO) == 1);
            });
          }};
}

}  // namespace safemotion
