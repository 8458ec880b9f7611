#include "runtime/multistart/sweep.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>

#include "frontend/errors.hpp"
#include "runtime/multistart/progress.hpp"
#include "runtime/multistart/results_file.hpp"
#include "runtime/multistart/sweep_library.hpp"
#include "runtime/multistart/worker_pool.hpp"
#include "runtime/planner/plan.hpp"

namespace safemotion::multistart {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kRunBits = 32;

std::uint64_t run_key(std::size_t point, long run) {
  return (static_cast<std::uint64_t>(point) << kRunBits) | static_cast<std::uint64_t>(run);
}
std::size_t point_of(std::uint64_t key) { return static_cast<std::size_t>(key >> kRunBits); }
long run_of(std::uint64_t key) {
  return static_cast<long>(key & ((std::uint64_t(1) << kRunBits) - 1));
}

std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

std::string library_runs_path(const std::string& library) {
  return (std::filesystem::path(library) / "runs.csv").string();
}

std::string library_index_path(const std::string& library) {
  return (std::filesystem::path(library) / "index.csv").string();
}

std::string point_file_name(std::size_t point) {
  char name[40];
  std::snprintf(name, sizeof name, "point-%04zu.json", point);
  return name;
}

Json sweep_settings(const std::vector<SweepPoint>& points, const SweepOptions& options) {
  if (points.empty()) throw InternalError("sweep: a grid of no point");
  MultistartOptions first;
  first.problem_file = options.problem_file;
  first.dense_samples = options.dense_samples;
  Json settings = multistart_settings(points[0].problem, *points[0].mk, first);
  Json axes = Json::array();
  for (const SweepAxis& a : options.axes) {
    axes.push_back({{"key", a.key}, {"values", a.values}});
    if (a.with_previous) axes.back()["with_previous"] = true;  // zipped: another grid
  }
  settings["sweep"] = axes;
  return settings;
}

Job sweep_job(const std::vector<SweepPoint>& points, const SweepOptions& options,
              const PlanRunner& plan) {
  return [&points, library = options.library, samples = options.dense_samples,
          plan](std::uint64_t key) {
    const std::size_t point = point_of(key);
    const SweepPoint& sp = points.at(point);
    Problem p = sp.problem;
    p.seed = sp.problem.seed + static_cast<std::uint64_t>(run_of(key));
    planner::PlanOptions options;
    options.dense_samples = samples;
    const auto start = std::chrono::steady_clock::now();
    const planner::PlanResult result = plan(p, *sp.mk, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RunRecord r = record_from_plan(p, result, seconds);
    r.point = point;
    std::string reply = results_row(r, kSweepResults);
    if (library_candidate(r) && result.document) {
      const std::string path = (std::filesystem::path(library) / point_file_name(point)).string();
      reply += "\n" + exact(result.document->trajectory.duration()) + "\n" +
               planner::plan_file_text(path, result);
    }
    return reply;
  };
}

int run_sweep(const std::vector<SweepPoint>& points, const SweepOptions& options, std::ostream& out,
              std::ostream& err, bool err_terminal, const PlanRunner& plan) {
  const Json settings = sweep_settings(points, options);
  LibraryDirectory directory(options.library);
  const std::string runs_path = library_runs_path(options.library);
  std::optional<ResultsWriter> writer;
  try {
    writer.emplace(runs_path, settings, kSweepResults);
  } catch (...) {
    directory.remove_if_new_and_empty();
    throw;
  }
  if (writer->existing().discarded_partial_line)
    err << "sweep: " << runs_path
        << ": discarded its last line, cut short by an interrupted write\n";

  Library library(options.library, points.size());
  const long runs = options.runs_per_point;
  std::set<std::uint64_t> done;
  for (const RunRecord& r : writer->existing().records) {
    if (r.point >= points.size() || r.crashed()) continue;
    const std::uint64_t first = points[r.point].problem.seed;
    if (r.seed < first || r.seed - first >= static_cast<std::uint64_t>(runs)) continue;
    done.insert(run_key(r.point, static_cast<long>(r.seed - first)));
    library.count(r);
    library.remember(r);
  }
  library.check_best_files();
  std::vector<std::uint64_t> keys;
  for (std::size_t p = 0; p < points.size(); ++p)
    for (long i = 0; i < runs; ++i)
      if (!done.count(run_key(p, i))) keys.push_back(run_key(p, i));
  const long total = static_cast<long>(points.size()) * runs;
  const long already = static_cast<long>(done.size());
  if (already > 0)
    err << "sweep: " << already << " of the " << total << " runs are in " << runs_path
        << " already; running the other " << keys.size() << "\n";

  Progress progress(err, err_terminal, total, already, "sweep");
  long finished = already;
  auto keep = [&](const RunRecord& r) {
    writer->append(r);
    library.count(r);
    ++finished;
    progress.finished(!r.succeeded());
  };
  auto keep_without_result = [&](std::uint64_t key, const std::string& status) {
    const Problem& p = points.at(point_of(key)).problem;
    RunRecord r;
    r.point = point_of(key);
    r.seed = p.seed + static_cast<std::uint64_t>(run_of(key));
    r.method = p.discretisation.method == MethodKind::Safe ? "safe" : "classical";
    r.cost_function = p.cost == CostKind::Time ? "time" : "energy";
    r.status = status;
    keep(r);
  };
  PoolCallbacks callbacks;
  callbacks.job = sweep_job(points, options, plan);
  callbacks.on_reply = [&](std::uint64_t, const std::string& reply) {
    const std::size_t row_end = reply.find('\n');
    const RunRecord r =
        parse_results_row(reply.substr(0, row_end), kSweepResults, "(a worker's reply)", 0);
    if (row_end != std::string::npos) {
      const std::size_t duration_end = reply.find('\n', row_end + 1);
      const double duration = std::stod(reply.substr(row_end + 1, duration_end - row_end - 1));
      library.offer(r, duration, reply.substr(duration_end + 1));
    }
    keep(r);
  };
  callbacks.on_error = [&](std::uint64_t key, const std::string& what) {
    keep_without_result(key, error_status(what));
  };
  callbacks.on_crash = [&](std::uint64_t key, const std::string& what) {
    keep_without_result(key, "crashed: " + what);
  };
  callbacks.on_tick = [&] { progress.tick(); };
  callbacks.parent_only_fds = {writer->fd()};

  out.flush();
  err.flush();
  int signal = 0;
  try {
    signal = run_worker_pool(keys, options.jobs, callbacks, options.remote);
  } catch (...) {
    writer->remove_if_new_and_empty();
    directory.remove_if_new_and_empty();
    throw;
  }
  if (signal != 0) {
    progress.done("interrupted (" + std::string(strsignal(signal)) +
                  "): " + std::to_string(finished) + " of " + std::to_string(total) +
                  " runs are in " + runs_path + "; run the same command to resume");
    return 128 + signal;
  }
  library.write_index(options.axes, points);
  progress.done("all " + std::to_string(total) + " runs are in " + runs_path + "; " +
                std::to_string(library.points_with_plan()) + " of " +
                std::to_string(points.size()) + " points have a certified plan; index in " +
                library_index_path(options.library) + rank0_overhead_note(options.remote));
  out << library.table(options.axes, points, runs) << std::flush;
  return 0;
}

}  // namespace safemotion::multistart
