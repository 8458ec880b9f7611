// Bounding the constraint functions of the reference motion (models/hoap3/reference_step.json)
// over K = 5 equal intervals of [0, 1], the setting of the paper's Table I (docs/TABLE1.md):
//
//   BM_all/natural/128   every constraint function (positions, velocities, torques, ZMP), the
//                        paper's choice: natural inclusion, N_b = 128 sub-intervals
//   BM_all/FORM/NB       the same with each form at the smallest N_b at which every constraint
//                        function has eps <= 0.34 % on every interval
//   BM_all/natural/NB    the natural inclusion at that accuracy (not with --quick)
//   BM_zmp/FORM/NB       the ZMP x = -n_y / f_z alone (Table I), each form at the smallest N_b with
//                        mean eps <= 0.34 %, and natural at N_b = 128
//
// eps is the paper's eq. 19 against actual widths from 2^15 sub-intervals (runtime/
// experiments/table1.hpp). Counters: eps_max_pct (worst function and interval), eps_mean_pct
// (worst function, mean over the intervals), N_b, pieces (enclosures per call). After the runs
// the figures of docs/TABLE1.md are printed, met or missed, from the times just measured (the
// speed-up from CPU times, which do not grow when other processes compete for the cores).
//
//   --quick                 actual widths from 2^10 sub-intervals and no natural run at equal
//                           accuracy (the smoke test); --reference_splits=N sets the former.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runtime/experiments/table1.hpp"

namespace safemotion::bench {
namespace {

constexpr int kIntervals = 5;
constexpr double kTarget = 0.0034;  // the paper's 0.34 %
constexpr int kPaperSplits = 128;
constexpr int kMaxSplits = 256;
constexpr int kMaxNaturalSplits = 1 << 18;

struct Workload {
  Table1Problem problem;
  std::unique_ptr<IntervalBounder> bounder;
  Enclosures actual_all, actual_zmp;
};

/// Records the wall and CPU times (ms) of every benchmark by name, then prints as usual.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median") {
        ms[r.run_name.function_name] = r.GetAdjustedRealTime();
        cpu_ms[r.run_name.function_name] = r.GetAdjustedCPUTime();
      }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> ms, cpu_ms;  // by name without the "/real_time" suffix
};

void register_bound(const std::string& name, Workload& w, const std::vector<Affine>& gs,
                    const Enclosures& actual, const FormSpec& form, int splits) {
  const BoundSettings settings = bound_settings(form, splits);
  const Accuracy eps = accuracy(enclose_intervals(*w.bounder, gs, kIntervals, settings), actual);
  benchmark::RegisterBenchmark(
      name.c_str(),
      [&w, &gs, settings, eps](benchmark::State& state) {
        const long before = w.bounder->evaluations();
        for (auto _ : state) {
          Enclosures e = enclose_intervals(*w.bounder, gs, kIntervals, settings);
          benchmark::DoNotOptimize(e.data());
          benchmark::ClobberMemory();
        }
        state.counters["eps_max_pct"] = 100 * eps.max;
        state.counters["eps_mean_pct"] = 100 * eps.mean;
        state.counters["N_b"] = settings.splits;
        state.counters["pieces"] = static_cast<double>((w.bounder->evaluations() - before) /
                                                       std::max<long>(1, state.iterations()));
      })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

/// The smallest N_b (1, 2, 4, ..., kMaxSplits) with the ZMP's mean eps <= kTarget, or 0.
int smallest_mean_splits(Workload& w, const FormSpec& form) {
  for (int nb = 1; nb <= kMaxSplits; nb *= 2)
    if (accuracy(
            enclose_intervals(*w.bounder, w.problem.zmp.gs, kIntervals, bound_settings(form, nb)),
            w.actual_zmp)
            .mean <= kTarget)
      return nb;
  return 0;
}

std::string key(const char* set, const FormSpec& f, int nb) {
  return std::string(set) + "/" + form_label(f) + "/" + std::to_string(nb);
}

}  // namespace
}  // namespace safemotion::bench

int main(int argc, char** argv) {
  namespace bench = safemotion::bench;
  using safemotion::FormSpec;
  bool quick = false;
  int reference_splits = 1 << 15;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
      reference_splits = 1 << 10;
    } else if (std::strncmp(argv[i], "--reference_splits=", 19) == 0) {
      reference_splits = std::atoi(argv[i] + 19);
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  if (reference_splits < bench::kMaxSplits) {
    std::fprintf(stderr, "bench_bounds: --reference_splits must be >= %d\n", bench::kMaxSplits);
    return 2;
  }

  std::unique_ptr<bench::Workload> w;
  std::vector<std::pair<FormSpec, int>> all_runs, zmp_runs;
  const FormSpec natural{safemotion::Form::Natural, 0};
  try {
    w.reset(new bench::Workload{
        safemotion::load_table1_problem(SAFEMOTION_SOURCE_DIR "/models/hoap3/reference_step.json",
                                        safemotion::shipped_kernels()),
        nullptr,
        {},
        {}});
    w->bounder =
        std::make_unique<safemotion::IntervalBounder>(*w->problem.mk.kernels, *w->problem.inputs);
    w->actual_all = safemotion::actual_ranges(*w->bounder, w->problem.all.gs, bench::kIntervals,
                                              reference_splits)
                        .actual;
    w->actual_zmp = safemotion::actual_ranges(*w->bounder, w->problem.zmp.gs, bench::kIntervals,
                                              reference_splits)
                        .actual;
    all_runs.push_back({natural, bench::kPaperSplits});
    zmp_runs.push_back({natural, bench::kPaperSplits});
    for (const FormSpec& f : safemotion::table1_forms()) {
      const int nb = safemotion::smallest_splits(*w->bounder, w->problem.all.gs, w->actual_all, f,
                                                 bench::kMaxSplits, bench::kTarget);
      if (nb) all_runs.push_back({f, nb});
      const int zmp_nb = bench::smallest_mean_splits(*w, f);
      if (zmp_nb) zmp_runs.push_back({f, zmp_nb});
    }
    if (!quick)  // the natural inclusion at equal accuracy
      for (int nb = 2 * bench::kMaxSplits; nb <= bench::kMaxNaturalSplits; nb *= 2)
        if (safemotion::accuracy(
                safemotion::enclose_intervals(*w->bounder, w->problem.all.gs, bench::kIntervals,
                                              safemotion::bound_settings(natural, nb)),
                w->actual_all)
                .max <= bench::kTarget) {
          all_runs.push_back({natural, nb});
          break;
        }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_bounds: %s\n", e.what());
    return 1;
  }
  for (const auto& [f, nb] : all_runs)
    bench::register_bound("BM_all/" + safemotion::form_label(f) + "/" + std::to_string(nb), *w,
                          w->problem.all.gs, w->actual_all, f, nb);
  for (const auto& [f, nb] : zmp_runs)
    bench::register_bound("BM_zmp/" + safemotion::form_label(f) + "/" + std::to_string(nb), *w,
                          w->problem.zmp.gs, w->actual_zmp, f, nb);
  benchmark::AddCustomContext("trajectory", "models/hoap3/reference_step.json");
  benchmark::AddCustomContext("intervals", std::to_string(bench::kIntervals));
  benchmark::AddCustomContext("constraint_functions", std::to_string(w->problem.all.gs.size()));
  benchmark::AddCustomContext("reference_splits", std::to_string(reference_splits));

  bench::RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  // The figures, from the times just measured.
  auto time_of = [&](const std::map<std::string, double>& m, const std::string& name) {
    const auto it = m.find(name);
    return it == m.end() ? -1.0 : it->second;
  };
  int best_zmp = 0;
  std::string best_zmp_form;
  for (const auto& [f, nb] : zmp_runs)
    if (f.form != natural.form && (!best_zmp || nb < best_zmp)) {
      best_zmp = nb;
      best_zmp_form = safemotion::form_label(f);
    }
  std::printf(
      "\nFigure 1: ZMP mean eps <= 0.34 %% with at most 8 sub-intervals: %s (%s, N_b = %d)\n",
      best_zmp && best_zmp <= 8 ? "met" : "missed", best_zmp_form.c_str(), best_zmp);
  // Figure 2 compares CPU times: they equal the wall times on an idle machine and, unlike them,
  // do not grow when other processes compete for the cores.
  const std::string base_name = bench::key("BM_all", natural, bench::kPaperSplits);
  const double base = time_of(reporter.cpu_ms, base_name);
  std::string best_name, equal_name;
  for (const auto& [f, nb] : all_runs) {
    const std::string name = bench::key("BM_all", f, nb);
    const double t = time_of(reporter.cpu_ms, name);
    if (t < 0 || name == base_name) continue;
    if (f.form == natural.form) equal_name = name;
    if (best_name.empty() || t < time_of(reporter.cpu_ms, best_name)) best_name = name;
  }
  if (base > 0 && !best_name.empty()) {
    const double best = time_of(reporter.cpu_ms, best_name);
    std::printf(
        "Figure 2: every constraint function at eps <= 0.34 %%, >= 10x faster than natural at "
        "N_b = 128: %s, %.2fx (CPU: %s %.3f ms, %s %.3f ms; wall %.3f and %.3f ms; the paper: "
        "80 ms for the ZMP at N_b = 128)\n",
        base / best >= 10.0 ? "met" : "missed", base / best, best_name.c_str(), best,
        base_name.c_str(), base, time_of(reporter.ms, best_name), time_of(reporter.ms, base_name));
    if (!equal_name.empty())
      std::printf("          at equal accuracy %s takes %.1f ms CPU (%.1f wall): %.0fx\n",
                  equal_name.c_str(), time_of(reporter.cpu_ms, equal_name),
                  time_of(reporter.ms, equal_name), time_of(reporter.cpu_ms, equal_name) / best);
  }
  return 0;
}
