#include "runtime/multistart/multistart.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

#include "frontend/errors.hpp"
#include "runtime/multistart/progress.hpp"
#include "runtime/multistart/results_file.hpp"
#include "runtime/multistart/summary.hpp"
#include "runtime/multistart/worker_pool.hpp"
#include "runtime/planner/plan.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion::multistart {
namespace {

using Json = nlohmann::ordered_json;

Summary write_summary(const std::vector<RunRecord>& records, double resolution,
                      const Json& settings, const std::string& results, std::ostream& out) {
  const Summary s = summarise(records, resolution);
  const std::string md = summary_markdown(s, settings);
  const std::string base = summary_base(results);
  write_file_atomically(base + ".summary.md", md);
  write_file_atomically(base + ".summary.json", summary_json(s, settings, results).dump(2) + "\n");
  out << md << std::flush;
  return s;
}

}  // namespace

// One line of at most kLength bytes, cut at a character.
std::string error_status(const std::string& what) {
  constexpr std::size_t kLength = 120;
  std::string text;
  for (char c : what) {
    const bool blank = static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == ' ';
    if (!blank)
      text += c;
    else if (!text.empty() && text.back() != ' ')
      text += ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.size() > kLength) {
    std::size_t cut = kLength;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80) --cut;
    text = text.substr(0, cut) + "...";
  }
  return "error: " + (text.empty() ? std::string("(no message)") : text);
}

// Rank 0's time per row from the other ranks, for the batch's last line (docs/MPI.md's scaling
// estimate rests on it).
std::string rank0_overhead_note(const RemoteWorkers* remote) {
  if (!remote || remote->stats.replies == 0) return "";
  char note[160];
  std::snprintf(note, sizeof note,
                "; rank 0 spent %.0f us of CPU a row from the %d other ranks (receive, parse, "
                "append, progress)",
                1e6 * remote->stats.seconds / static_cast<double>(remote->stats.replies),
                remote->count());
  return note;
}

// The worker's side of a run: one plan() (the only place Ipopt is touched), as a CSV line.
Job multistart_job(const Problem& problem, const ModelWithKernels& mk, int dense_samples,
                   const PlanRunner& plan) {
  return [problem, &mk, dense_samples, plan](std::uint64_t seed) {
    Problem p = problem;
    p.seed = seed;
    planner::PlanOptions options;
    options.dense_samples = dense_samples;
    const auto start = std::chrono::steady_clock::now();
    const planner::PlanResult result = plan(p, mk, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return csv_row(record_from_plan(p, result, seconds));
  };
}

std::string summary_base(const std::string& results) {
  const std::string suffix = ".csv";
  if (results.size() > suffix.size() &&
      results.compare(results.size() - suffix.size(), suffix.size(), suffix) == 0)
    return results.substr(0, results.size() - suffix.size());
  return results;
}

Json multistart_settings(const Problem& p, const ModelWithKernels& mk,
                         const MultistartOptions& options) {
  if (!mk.kernels) throw InternalError("multistart: no kernels for the model");
  Json problem = planner::problem_json(p, mk.model);
  problem.erase("source");
  const Discretisation& d = p.discretisation;
  // What the runs use: --grid does not change a safe batch; the safe discretisation changes
  // every batch, since it also makes the certificate of a classical plan.
  Json discretisation = Json::object();
  if (d.method == MethodKind::Classical) discretisation["grid"] = d.grid;
  discretisation.update(planner::safe_discretisation_json(d));
  Json solver = {{"tol", p.solver.tol},
                 {"max_iterations", p.solver.max_iterations},
                 {"restarts", p.solver.restarts},
                 {"margin", p.solver.margin}};
  // Recorded only when set, so that a batch written before these keys existed still resumes.
  const SolverSettings defaults;
  if (p.solver.classical_start) solver["start"] = "classical";
  if (p.solver.stall_change != defaults.stall_change)
    solver["stall_change"] = p.solver.stall_change;
  if (p.solver.stall_hover != defaults.stall_hover) solver["stall_hover"] = p.solver.stall_hover;
  if (p.solver.stall_hover_below) solver["stall_hover_below"] = *p.solver.stall_hover_below;
  return {{"problem_file", options.problem_file},
          {"method", d.method == MethodKind::Safe ? "safe" : "classical"},
          {"cost", p.cost == CostKind::Time ? "time" : "energy"},
          {"model",
           {{"hash", mk.kernels->model_hash},
            {"root", p.model.root},
            {"tip", p.model.tip},
            {"plane", p.model.plane}}},
          {"problem", problem},
          {"discretisation", discretisation},
          {"solver", solver},
          {"dense_samples", options.dense_samples}};
}

int run_multistart(const Problem& problem, const ModelWithKernels& mk,
                   const MultistartOptions& options, std::ostream& out, std::ostream& err,
                   bool err_terminal, const PlanRunner& plan) {
  const Json settings = multistart_settings(problem, mk, options);
  ResultsWriter writer(options.results, settings);
  if (writer.existing().discarded_partial_line)
    err << "multistart: " << options.results
        << ": discarded its last line, cut short by an interrupted write\n";

  std::set<std::uint64_t> wanted;
  for (long i = 0; i < options.runs; ++i)
    wanted.insert(problem.seed + static_cast<std::uint64_t>(i));
  // The batch's runs: those found in the file, then the new ones. A seed whose latest run
  // crashed is run again (its new line supersedes the crashed one).
  std::vector<RunRecord> records;
  long crashed_again = 0;
  for (const RunRecord& r : writer.existing().records) {
    if (!wanted.count(r.seed)) continue;
    if (r.crashed()) {
      ++crashed_again;
      continue;
    }
    wanted.erase(r.seed);
    records.push_back(r);
  }
  const std::vector<std::uint64_t> seeds(wanted.begin(), wanted.end());
  const long already = static_cast<long>(records.size());
  if (already > 0 || crashed_again > 0)
    err << "multistart: " << already << " of the " << options.runs << " runs are in "
        << options.results << " already; running the other " << seeds.size()
        << (crashed_again > 0 ? " (" + std::to_string(crashed_again) + " of them again: crashed)"
                              : std::string())
        << "\n";

  const std::string method = settings["method"];
  const std::string cost = settings["cost"];
  Progress progress(err, err_terminal, options.runs, already);
  auto keep = [&](const RunRecord& r) {
    writer.append(r);
    records.push_back(r);
    progress.finished(!r.succeeded());
  };
  auto keep_without_result = [&](std::uint64_t seed, const std::string& status) {
    RunRecord r;
    r.seed = seed;
    r.method = method;
    r.cost_function = cost;
    r.status = status;
    keep(r);
  };
  PoolCallbacks callbacks;
  callbacks.job = multistart_job(problem, mk, options.dense_samples, plan);
  callbacks.on_reply = [&](std::uint64_t, const std::string& line) {
    keep(parse_csv_row(line, "(a worker's reply)", 0));
  };
  callbacks.on_error = [&](std::uint64_t seed, const std::string& what) {
    keep_without_result(seed, error_status(what));
  };
  callbacks.on_crash = [&](std::uint64_t seed, const std::string& what) {
    keep_without_result(seed, "crashed: " + what);
  };
  callbacks.on_tick = [&] { progress.tick(); };
  callbacks.parent_only_fds = {writer.fd()};

  out.flush();
  err.flush();
  int signal = 0;
  try {
    signal = run_worker_pool(seeds, options.jobs, callbacks, options.remote);
  } catch (...) {
    writer.remove_if_new_and_empty();
    throw;
  }
  if (signal != 0) {
    progress.done("interrupted (" + std::string(strsignal(signal)) +
                  "): " + std::to_string(records.size()) + " of " + std::to_string(options.runs) +
                  " runs are in " + options.results + "; run the same command to resume");
    return 128 + signal;
  }
  progress.done("all " + std::to_string(options.runs) + " runs are in " + options.results +
                "; summary in " + summary_base(options.results) + ".summary.md and .json" +
                rank0_overhead_note(options.remote));
  write_summary(records, options.resolution, settings, options.results, out);
  return 0;
}

int summarise_results_file(const std::string& results, double resolution,
                           const std::optional<Json>& expected, std::ostream& out) {
  const ResultsContent content = read_results(results);
  if (expected) check_settings(content.settings, *expected, results);
  write_summary(content.records, resolution, content.settings, results, out);
  return 0;
}

}  // namespace safemotion::multistart
