#include "runtime/experiments/table1.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "frontend/errors.hpp"
#include "runtime/bound/trajectory_report.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The paper's Table I (natural inclusion, K = 5 intervals of the HOAP-3 step).
constexpr int kPaperSplits[] = {1, 2, 4, 8, 16, 32, 64, 128, 256};
constexpr double kPaperEps[] = {73, 49, 19, 8.2, 3.7, 1.7, 0.8, 0.34, 0.17};  // %
constexpr double kPaperMs[] = {0.7, 1.4, 2.5, 5.4, 11, 20, 42, 80, 160};
constexpr int kPaperChosen = 128;

volatile double g_sink = 0.0;  // keeps the timed work from being optimised away

/// One cell of the tables: a form at one N_b, for every function set.
struct Row {
  FormSpec form;
  int splits = 1;
  long evaluations = 0;           // piece evaluations for the K intervals
  Accuracy eps[3];                // zmp, ratio_free, all
  double seconds[3] = {0, 0, 0};  // wall, median
  double cpu[3] = {0, 0, 0};
  bool measured[3] = {true, true, true};
};

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

/// eps as a fraction, printed in % with two significant digits.
std::string pct(double eps) {
  if (!std::isfinite(eps)) return "unbounded";
  const double p = 100.0 * eps;
  if (std::fabs(p) >= 10.0) return fmt("%.0f", p);
  return fmt("%.2g", p);
}

std::string ms(double seconds) { return fmt("%.3g", 1e3 * seconds); }

FunctionSet constraint_set(const std::string& name, const std::vector<Constraint>& cs) {
  FunctionSet set{name, {}, {}};
  for (const Constraint& c : cs) {
    set.names.push_back(c.name);
    set.gs.push_back(c.g);
  }
  return set;
}

const FunctionSet& set_of(const Table1Problem& p, int i) {
  return i == 0 ? p.zmp : (i == 1 ? p.ratio_free : p.all);
}

double width_of(Interval x) { return is_empty(x) ? 0.0 : width(x); }

/// The largest relative excess of the widths of OUTER over those of INNER.
double largest_excess(const Enclosures& outer, const Enclosures& inner) {
  double r = 0.0;
  for (size_t f = 0; f < outer.size(); ++f)
    for (size_t k = 0; k < outer[f].size(); ++k) {
      const double a = width_of(inner[f][k]);
      if (a > 0.0) r = std::max(r, (width_of(outer[f][k]) - a) / a);
    }
  return r;
}

ActualRanges slice(const ActualRanges& r, size_t begin, size_t end) {
  auto part = [&](const Enclosures& e) {
    return Enclosures(e.begin() + static_cast<long>(begin), e.begin() + static_cast<long>(end));
  };
  return {part(r.natural), part(r.best), part(r.actual), part(r.inner)};
}

/// One markdown table: N_b across, for each form the mean eps, max eps and time of set SET.
std::string markdown_table(const std::vector<Row>& rows, const std::vector<FormSpec>& forms,
                           const std::vector<int>& splits, int set, bool paper) {
  std::ostringstream o;
  o << "| N_b |";
  for (int nb : splits) o << " " << nb << " |";
  o << "\n|---|";
  for (size_t i = 0; i < splits.size(); ++i) o << "---:|";
  o << "\n";
  if (paper) {
    o << "| **paper** (natural) eps % |";
    for (int nb : splits) {
      const int* p = std::find(std::begin(kPaperSplits), std::end(kPaperSplits), nb);
      o << " " << (p == std::end(kPaperSplits) ? "" : fmt("%g", kPaperEps[p - kPaperSplits]))
        << " |";
    }
    o << "\n| **paper** T_c ms |";
    for (int nb : splits) {
      const int* p = std::find(std::begin(kPaperSplits), std::end(kPaperSplits), nb);
      o << " " << (p == std::end(kPaperSplits) ? "" : fmt("%g", kPaperMs[p - kPaperSplits]))
        << " |";
    }
    o << "\n";
  }
  for (const FormSpec& f : forms) {
    const std::string label = form_label(f);
    std::string mean = "| " + label + " eps % (mean) |", max = "| " + label + " eps % (max) |",
                time = "| " + label + " T ms (wall) |", cpu = "| " + label + " T ms (CPU) |";
    for (const Row& r : rows) {
      if (r.form.form != f.form || r.form.order != f.order) continue;
      mean += " " + pct(r.eps[set].mean) + " |";
      max += " " + pct(r.eps[set].max) + " |";
      time += " " + ms(r.seconds[set]) + " |";
      cpu += " " + ms(r.cpu[set]) + " |";
    }
    o << mean << "\n" << max << "\n" << time << "\n" << cpu << "\n";
  }
  return o.str();
}

/// gnuplot data: one block per form (index 0..), then the paper's row.
std::string data_file(const std::vector<Row>& rows, const std::vector<Row>& extended,
                      const std::vector<FormSpec>& forms, const Table1Options& o) {
  std::ostringstream d;
  d << "# safemotion: the paper's Table I reproduced (safeplan experiment table1)\n"
    << "# trajectory " << o.trajectory << ", K = " << o.intervals
    << " intervals, actual widths from " << o.reference_splits << " sub-intervals\n"
    << "# eps in % (mean over the intervals of the worst function, max over both), times in "
       "ms (medians of the wall and of the CPU time)\n"
    << "# sets: zmp = ZMP x = -n_y/f_z; rf = ratio-free ZMP constraints and f_z > 0; all = "
       "every constraint\n";
  auto num = [](double x) { return std::isfinite(x) ? fmt("%.6g", x) : std::string("NaN"); };
  auto block = [&](const std::string& label, const std::vector<Row>& rs, const FormSpec& f) {
    d << label
      << " zmp_eps_mean zmp_eps_max zmp_ms rf_eps_mean rf_eps_max rf_ms all_eps_mean all_eps_max"
         " all_ms evaluations zmp_cpu_ms rf_cpu_ms all_cpu_ms\n";
    for (const Row& r : rs) {
      if (r.form.form != f.form || r.form.order != f.order) continue;
      d << r.splits;
      for (int s = 0; s < 3; ++s) {
        const bool m = r.measured[s];
        d << " " << num(m ? 100 * r.eps[s].mean : kInf) << " " << num(m ? 100 * r.eps[s].max : kInf)
          << " " << num(m ? 1e3 * r.seconds[s] : kInf);
      }
      d << " " << r.evaluations;
      for (int s = 0; s < 3; ++s) d << " " << num(r.measured[s] ? 1e3 * r.cpu[s] : kInf);
      d << "\n";
    }
    d << "\n\n";  // gnuplot: the next index
  };
  for (const FormSpec& f : forms) block(form_label(f), rows, f);
  d << "# the natural inclusion beyond N_b = " << o.max_splits << ", to equal accuracy\n";
  block("natural_extended", extended, forms[0]);
  d << "paper eps_pct ms\n";
  for (size_t i = 0; i < std::size(kPaperSplits); ++i)
    d << kPaperSplits[i] << " " << kPaperEps[i] << " " << kPaperMs[i] << "\n";
  return d.str();
}

}  // namespace

std::string form_label(const FormSpec& f) {
  if (f.form == Form::Natural) return "natural";
  if (f.form == Form::Centered) return "centered";
  return "taylor" + std::to_string(f.order);
}

BoundSettings bound_settings(const FormSpec& f, int splits) {
  BoundSettings s;
  s.form = f.form;
  s.order = f.form == Form::Taylor ? f.order : 2;
  s.splits = splits;
  return s;
}

std::vector<FormSpec> table1_forms() {
  std::vector<FormSpec> forms = {{Form::Natural, 0}, {Form::Centered, 1}};
  for (int k = 2; k <= kMaxTaylorOrder; ++k) forms.push_back({Form::Taylor, k});
  return forms;
}

Table1Problem load_table1_problem(const std::string& file,
                                  const std::vector<KernelSet>& available) {
  TrajectoryDocument doc = read_trajectory_file(file);
  const std::string dir = std::filesystem::path(file).parent_path().string();
  ModelWithKernels mk =
      load_model_with_kernels(doc.model, dir.empty() ? "." : dir, file, available);
  auto inputs = std::make_unique<InputEnclosures>(doc.trajectory);

  const planner::DocumentConstraints stated = planner::document_constraints(doc, mk, file);
  const ConstraintOptions& problem = stated.options;
  if (!problem.zmp_x)
    throw UserError(describe(file, "problem.zmp.x", "the sole's ZMP range [min, max]", "nothing",
                             "Table I bounds the ZMP x constraints"));
  const int n = mk.model.nq();
  FunctionSet zmp{
      "zmp", {"zmp_x"}, {Affine{{{signal_output(n, mk.kernels->layout.zmp), 1.0}}, 0.0}}};
  ConstraintOptions rf;
  rf.positions = rf.velocities = rf.torques = false;
  rf.zmp_x = problem.zmp_x;
  rf.zmp_ratio_free = true;
  rf.min_normal_force = problem.min_normal_force;
  FunctionSet ratio_free =
      constraint_set("zmp_ratio_free", build_constraints(mk.model, *mk.kernels, rf));
  FunctionSet all = constraint_set("all", stated.checked);
  return Table1Problem{std::move(doc), std::move(mk),         std::move(inputs),
                       std::move(zmp), std::move(ratio_free), std::move(all)};
}

Enclosures enclose_intervals(IntervalBounder& bounder, const std::vector<Affine>& gs, int k,
                             const BoundSettings& settings) {
  Enclosures out(gs.size(), std::vector<Interval>(static_cast<size_t>(k)));
  for (int i = 0; i < k; ++i) {
    const std::vector<Bound> b =
        bounder.uniform(gs, split_point(0.0, 1.0, i, k), split_point(0.0, 1.0, i + 1, k), settings);
    for (size_t f = 0; f < gs.size(); ++f) out[f][i] = b[f].enclosure;
  }
  return out;
}

ActualRanges actual_ranges(IntervalBounder& bounder, const std::vector<Affine>& gs, int k,
                           int splits) {
  ActualRanges r;
  r.natural = enclose_intervals(bounder, gs, k, bound_settings({Form::Natural, 0}, splits));
  r.best =
      enclose_intervals(bounder, gs, k, bound_settings({Form::Taylor, kMaxTaylorOrder}, splits));
  r.actual = r.natural;
  r.inner.assign(gs.size(), std::vector<Interval>(static_cast<size_t>(k)));
  PieceEnclosure& piece = bounder.piece();
  for (int i = 0; i < k; ++i) {
    const double s0 = split_point(0.0, 1.0, i, k), s1 = split_point(0.0, 1.0, i + 1, k);
    std::vector<Interval> inner(gs.size(), Interval(kInf, -kInf));
    for (int j = 0; j <= splits; ++j) {
      const double s = split_point(s0, s1, j, splits);
      piece.evaluate(s, s, -1, Form::Natural, 0);
      for (size_t f = 0; f < gs.size(); ++f) {
        // g(s) lies in e, so the range reaches up to e.lo and down to e.hi at least.
        const Interval e = piece.enclose(gs[f]);
        inner[f] = {std::min(inner[f].lo, e.hi), std::max(inner[f].hi, e.lo)};
      }
    }
    for (size_t f = 0; f < gs.size(); ++f) {
      r.inner[f][i] = inner[f];
      r.actual[f][i] = intersect(r.natural[f][i], r.best[f][i]);
      if (is_empty(r.actual[f][i]))
        throw std::logic_error("actual_ranges: natural and Taylor references are disjoint");
    }
  }
  return r;
}

Accuracy accuracy(const Enclosures& computed, const Enclosures& actual) {
  Accuracy a;
  a.mean = a.max = -kInf;
  for (size_t f = 0; f < computed.size(); ++f) {
    double sum = 0.0;
    for (size_t k = 0; k < computed[f].size(); ++k) {
      const double w = width_of(actual[f][k]);
      const double c = width(computed[f][k]);
      const double eps = std::isfinite(c) ? (w > 0.0 ? (c - w) / w : (c > 0.0 ? kInf : 0.0)) : kInf;
      sum += eps;
      if (a.worst_max < 0 || eps > a.max) {
        a.max = eps;
        a.worst_max = static_cast<int>(f);
      }
    }
    const double mean = computed[f].empty() ? 0.0 : sum / static_cast<double>(computed[f].size());
    if (a.worst < 0 || mean > a.mean) {
      a.mean = mean;
      a.worst = static_cast<int>(f);
    }
  }
  return a;
}

int smallest_splits(IntervalBounder& bounder, const std::vector<Affine>& gs,
                    const Enclosures& actual, const FormSpec& form, int max_splits, double target) {
  const int k = actual.empty() ? 0 : static_cast<int>(actual[0].size());
  for (int nb = 1; nb <= max_splits; nb *= 2)
    if (accuracy(enclose_intervals(bounder, gs, k, bound_settings(form, nb)), actual).max <= target)
      return nb;
  return 0;
}

Timing median_time(const std::function<void()>& work, int repetitions, double min_seconds) {
  using Clock = std::chrono::steady_clock;
  auto measure = [&](long loops) {
    const std::clock_t c0 = std::clock();
    const Clock::time_point t0 = Clock::now();
    for (long i = 0; i < loops; ++i) work();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    return Timing{wall, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC};
  };
  const double once = measure(1).wall;  // also warms the caches
  const long loops = std::max(1L, static_cast<long>(std::ceil(min_seconds / std::max(once, 1e-9))));
  std::vector<double> wall, cpu;
  for (int r = 0; r < std::max(1, repetitions); ++r) {
    const Timing t = measure(loops);
    wall.push_back(t.wall / static_cast<double>(loops));
    cpu.push_back(t.cpu / static_cast<double>(loops));
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

int run_table1(const Table1Options& o, const std::vector<KernelSet>& available, std::ostream& out) {
  if (o.intervals < 1 || o.max_splits < 1 || o.reference_splits < o.max_splits || o.target <= 0)
    throw UserError(
        "experiment table1: expected intervals >= 1, max splits >= 1, reference "
        "splits >= max splits and target > 0");
  const Table1Problem p = load_table1_problem(o.trajectory, available);
  IntervalBounder bounder(*p.mk.kernels, *p.inputs);
  const std::vector<FormSpec> forms = table1_forms();
  std::vector<int> splits;
  for (int nb = 1; nb <= o.max_splits; nb *= 2) splits.push_back(nb);

  out << "Table I: " << o.trajectory << ", K = " << o.intervals << " intervals, N_b = 1.."
      << o.max_splits << ", actual widths from " << o.reference_splits << " sub-intervals\n";
  const auto t_ref = std::chrono::steady_clock::now();
  // One reference pass over the functions of the three sets, then each set's share of it.
  std::vector<Affine> every;
  size_t begin[4] = {0, 0, 0, 0};
  for (int s = 0; s < 3; ++s) {
    every.insert(every.end(), set_of(p, s).gs.begin(), set_of(p, s).gs.end());
    begin[s + 1] = every.size();
  }
  const ActualRanges whole = actual_ranges(bounder, every, o.intervals, o.reference_splits);
  ActualRanges ref[3];
  for (int s = 0; s < 3; ++s) ref[s] = slice(whole, begin[s], begin[s + 1]);
  out << "references computed in "
      << fmt("%.1f s",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t_ref).count())
      << "\n";

  std::vector<Row> rows;
  for (const FormSpec& f : forms)
    for (int nb : splits) {
      Row r;
      r.form = f;
      r.splits = nb;
      const BoundSettings settings = bound_settings(f, nb);
      for (int s = 0; s < 3; ++s) {
        const std::vector<Affine>& gs = set_of(p, s).gs;
        const long before = bounder.evaluations();
        r.eps[s] = accuracy(enclose_intervals(bounder, gs, o.intervals, settings), ref[s].actual);
        if (s == 0) r.evaluations = bounder.evaluations() - before;
        const Timing t = median_time(
            [&] {
              const Enclosures e = enclose_intervals(bounder, gs, o.intervals, settings);
              g_sink = g_sink + e[0][0].hi;
            },
            o.repetitions, o.min_repetition_seconds);
        r.seconds[s] = t.wall;
        r.cpu[s] = t.cpu;
      }
      rows.push_back(r);
      out << "  " << form_label(f) << " N_b=" << nb << ": zmp eps " << pct(r.eps[0].mean) << " %, "
          << ms(r.seconds[0]) << " ms; all eps " << pct(r.eps[2].max) << " %, " << ms(r.seconds[2])
          << " ms\n";
    }

  // The natural inclusion beyond max_splits, until the ZMP (mean eps, the paper's figure) and
  // every constraint (every interval) reach the target: the cost at equal accuracy.
  std::vector<Row> extended;
  const Row* equal[3] = {nullptr, nullptr, nullptr};
  for (int nb = 2 * o.max_splits; nb <= o.max_natural_splits; nb *= 2) {
    Row r;
    r.splits = nb;
    r.measured[1] = false;
    const BoundSettings settings = bound_settings(r.form, nb);
    for (int s : {0, 2}) {
      const std::vector<Affine>& gs = set_of(p, s).gs;
      const long before = bounder.evaluations();
      r.eps[s] = accuracy(enclose_intervals(bounder, gs, o.intervals, settings), ref[s].actual);
      if (s == 0) r.evaluations = bounder.evaluations() - before;
      const Timing t = median_time(
          [&] { g_sink = g_sink + enclose_intervals(bounder, gs, o.intervals, settings)[0][0].hi; },
          3, 0.0);
      r.seconds[s] = t.wall;
      r.cpu[s] = t.cpu;
    }
    extended.push_back(r);
    out << "  natural N_b=" << nb << ": zmp eps " << pct(r.eps[0].mean) << " %, "
        << ms(r.seconds[0]) << " ms; all eps " << pct(r.eps[2].max) << " %, " << ms(r.seconds[2])
        << " ms\n";
    if (r.eps[0].mean <= o.target && r.eps[2].max <= o.target) break;
  }
  for (const Row& r : extended) {
    if (!equal[0] && r.eps[0].mean <= o.target) equal[0] = &r;
    if (!equal[2] && r.eps[2].max <= o.target) equal[2] = &r;
  }

  std::ostringstream md;
  md << "<!-- written by `safeplan experiment table1`; do not edit -->\n\n"
     << "Trajectory `" << o.trajectory << "`, K = " << o.intervals
     << " equal intervals of [0, 1]; eps (paper eq. 19) in %, against the actual width of each "
        "interval (2^"
     << static_cast<int>(std::lround(std::log2(o.reference_splits)))
     << " sub-intervals); \"mean\" is the mean over the K intervals (of the worst function of "
        "the set), \"max\" the worst interval; T is the median wall time, and the median CPU time, "
        "to "
        "enclose the set over all K intervals (single-threaded; the two agree on an idle "
        "machine).\n\n";
  const char* titles[3] = {"Table I: ZMP x = -n_y / f_z", "Ratio-free ZMP constraints",
                           "Every constraint function"};
  for (int s = 0; s < 3; ++s) {
    const FunctionSet& set = set_of(p, s);
    md << "### " << titles[s] << " (" << set.gs.size() << " function"
       << (set.gs.size() == 1 ? "" : "s") << ")\n\n";
    if (s > 0) {
      md << "Functions:";
      for (const std::string& n : set.names) md << " `" << n << "`";
      md << ".\n\n";
    }
    md << markdown_table(rows, forms, splits, s, true) << "\n"
       << "Reference quality: the exact widths lie between the inner and the actual widths, "
          "which differ by at most "
       << fmt("%.2g", 100 * largest_excess(ref[s].actual, ref[s].inner))
       << " %; the paper's reference (natural inclusion alone) overestimates the actual width "
          "by up to "
       << fmt("%.2g", 100 * largest_excess(ref[s].natural, ref[s].actual)) << " %.\n\n";
  }

  md << "### The natural inclusion beyond N_b = " << o.max_splits << "\n\n"
     << "| N_b | ZMP eps % (mean) | ZMP T ms wall (CPU) | every constraint eps % (max) | every "
        "constraint T ms wall (CPU) |\n|---:|---:|---:|---:|---:|\n";
  for (const Row& r : extended)
    md << "| " << r.splits << " | " << pct(r.eps[0].mean) << " | " << ms(r.seconds[0]) << " ("
       << ms(r.cpu[0]) << ") | " << pct(r.eps[2].max) << " | " << ms(r.seconds[2]) << " ("
       << ms(r.cpu[2]) << ") |\n";
  md << "\n";

  std::vector<double> load;
  for (const Row& r : rows)
    for (int s = 0; s < 3; ++s)
      if (r.cpu[s] > 0.0) load.push_back(r.seconds[s] / r.cpu[s]);
  std::sort(load.begin(), load.end());
  md << "Load check: wall / CPU time, median over the settings, "
     << (load.empty() ? std::string("n/a") : fmt("%.2f", load[load.size() / 2]))
     << " (1.00 on an idle machine).\n\n";

  // Figure 1: the ZMP at eps <= target with few sub-intervals.
  md << "### Figures\n\n";
  const std::string target = pct(o.target) + " %";
  // Times in the figures: CPU (the wall time in brackets); they agree on an idle machine.
  auto when = [](const Row& r, int s) {
    return ms(r.cpu[s]) + " ms CPU (" + ms(r.seconds[s]) + " ms wall)";
  };
  auto row_at = [&](const FormSpec& f, int nb) -> const Row& {
    for (const Row& r : rows)
      if (r.form.form == f.form && r.form.order == f.order && r.splits == nb) return r;
    throw std::logic_error("run_table1: no such row");
  };
  int best_nb = 0;
  std::string best_label;
  md << "ZMP, smallest N_b reaching eps <= " << target << " (mean; max in brackets):";
  for (const FormSpec& f : forms) {
    int mean_nb = 0, max_nb = 0;
    for (int nb : splits) {
      if (!mean_nb && row_at(f, nb).eps[0].mean <= o.target) mean_nb = nb;
      if (!max_nb && row_at(f, nb).eps[0].max <= o.target) max_nb = nb;
    }
    md << " " << form_label(f) << " " << (mean_nb ? std::to_string(mean_nb) : "none") << " ("
       << (max_nb ? std::to_string(max_nb) : "none") << ");";
    if (mean_nb && (!best_nb || mean_nb < best_nb)) {
      best_nb = mean_nb;
      best_label = form_label(f);
    }
  }
  md << "\n\n- **Figure 1** (ZMP eps <= " << target << " with at most 8 sub-intervals; the paper "
     << "needs " << kPaperChosen << "): " << (best_nb && best_nb <= 8 ? "**met**" : "**missed**")
     << ", " << best_label << " at N_b = " << best_nb << ". The natural inclusion needs N_b = "
     << (equal[0] ? std::to_string(equal[0]->splits) + ", " + when(*equal[0], 0)
                  : "more than " + std::to_string(o.max_natural_splits))
     << " here.\n";

  // Figure 2: every constraint at eps <= target, against natural at N_b = 128.
  const Row& natural = row_at(forms[0], std::min(kPaperChosen, splits.back()));
  const Row* fastest = nullptr;
  md << "\nEvery constraint function on every interval at eps <= " << target
     << ", smallest N_b per form:";
  for (const FormSpec& f : forms) {
    const Row* hit = nullptr;
    for (int nb : splits)
      if (!hit && row_at(f, nb).eps[2].max <= o.target) hit = &row_at(f, nb);
    md << " " << form_label(f) << " "
       << (hit ? std::to_string(hit->splits) + ", " + when(*hit, 2) : "none") << ";";
    if (hit && (!fastest || hit->cpu[2] < fastest->cpu[2])) fastest = hit;
  }
  md << "\n\n";
  if (fastest) {
    const double speedup = natural.cpu[2] / fastest->cpu[2];
    md << "- **Figure 2** (every constraint at eps <= " << target << ", >= 10x faster than the "
       << "natural inclusion at N_b = " << natural.splits
       << "): " << (speedup >= 10.0 ? "**met**" : "**missed**") << ": " << form_label(fastest->form)
       << " at N_b = " << fastest->splits << " takes " << when(*fastest, 2) << " for all "
       << p.all.gs.size() << " functions over the " << o.intervals
       << " intervals, natural at N_b = " << natural.splits << " " << when(natural, 2) << " (eps "
       << pct(natural.eps[2].max) << " % max); the worst function at " << form_label(fastest->form)
       << " is `" << p.all.names[fastest->eps[2].worst_max] << "` (" << pct(fastest->eps[2].max)
       << " %): " << fmt("%.1f", speedup) << "x faster. The paper: " << kPaperMs[7]
       << " ms for the ZMP alone at N_b = " << kPaperChosen << ".\n";
    if (equal[2])
      md << "- At equal accuracy (every constraint at eps <= " << target
         << "), the natural inclusion needs N_b = " << equal[2]->splits << ": "
         << when(*equal[2], 2) << ", " << fmt("%.0f", equal[2]->cpu[2] / fastest->cpu[2])
         << "x the time of " << form_label(fastest->form) << " at N_b = " << fastest->splits
         << ".\n";
  } else {
    md << "- **Figure 2**: **missed**, no form reaches eps <= " << target << " for every "
       << "constraint with N_b <= " << splits.back() << ".\n";
  }
  out << "\n" << md.str();

  if (!o.output_dir.empty()) {
    std::filesystem::create_directories(o.output_dir);
    const std::filesystem::path dir(o.output_dir);
    write_file_atomically((dir / "table1.dat").string(), data_file(rows, extended, forms, o));
    write_file_atomically((dir / "table1_results.md").string(), md.str());
    out << "\nwrote " << (dir / "table1.dat").string() << " and "
        << (dir / "table1_results.md").string() << "; plot with: gnuplot -e \"dir='" << o.output_dir
        << "'\" scripts/plot_table1.gp\n";
  }
  return 0;
}

}  // namespace safemotion
