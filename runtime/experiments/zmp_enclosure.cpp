#include "runtime/experiments/zmp_enclosure.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>
#include <sstream>

#include "frontend/errors.hpp"
#include "runtime/experiments/experiment_files.hpp"
#include "runtime/experiments/table1.hpp"

namespace safemotion::experiments {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Box colours, from the coarsest N_b to the finest: distinct hues, each box outlined in its own.
constexpr const char* kColours[] = {"#9467bd", "#2ca02c", "#1f77b4", "#d62728",
                                    "#ff7f0e", "#8c564b", "#17becf"};

std::vector<FormSpec> chosen_forms(const std::vector<std::string>& labels) {
  const std::vector<FormSpec> all = table1_forms();
  if (labels.empty()) return all;
  std::vector<FormSpec> out;
  for (const std::string& l : labels) {
    const auto f =
        std::find_if(all.begin(), all.end(), [&](const FormSpec& x) { return form_label(x) == l; });
    if (f == all.end())
      throw UserError(describe("--forms", "form \"" + l + "\"",
                               "natural, centered, taylor2, taylor3 or taylor4", l));
    out.push_back(*f);
  }
  return out;
}

std::string pct(double eps) {
  if (!std::isfinite(eps)) return "unbounded";
  char buf[32];
  std::snprintf(buf, sizeof buf, std::fabs(100 * eps) >= 10 ? "%.0f" : "%.2g", 100 * eps);
  return buf;
}

}  // namespace

int run_zmp_enclosure(const ZmpEnclosureOptions& o, std::ostream& out) {
  check_output_name(o.name);
  if (o.intervals < 1 || o.intervals > 1000)
    throw UserError("--intervals: expected 1 to 1000, got " + std::to_string(o.intervals));
  if (o.samples < 2)
    throw UserError("--samples: expected at least 2, got " + std::to_string(o.samples));
  if (o.splits.empty()) throw UserError("--splits: expected at least one N_b");
  for (int nb : o.splits)
    if (nb < 1 || nb > (1 << 20))
      throw UserError("--splits: expected N_b from 1 to 2^20, got " + std::to_string(nb));
  const std::vector<FormSpec> forms = chosen_forms(o.forms);

  Table1Problem p = load_table1_problem(o.trajectory, shipped_kernels());
  const double T = p.doc.trajectory.duration();
  const std::vector<Affine>& zmp = p.zmp.gs;
  IntervalBounder bounder(*p.mk.kernels, *p.inputs);
  const ActualRanges actual = actual_ranges(bounder, zmp, o.intervals, o.reference_splits);
  const ExperimentTrajectory t = load_experiment_trajectory(o.trajectory);

  std::ostringstream d, g, m;
  d << "# safemotion: the ZMP enclosure over K = " << o.intervals
    << " intervals (safeplan experiment zmp-enclosure), the paper's figure 4\n"
    << "# trajectory " << o.trajectory << ", T = " << num(T) << " s\n"
    << "# block 0: the dense samples (t s zmp_x); then one block per form and N_b, forms in the "
       "order below, N_b within: (t0 t1 zmp_lo zmp_hi s0 s1) per interval\n"
    << "# t in seconds, s normalised time, zmp_x in metres; unbounded ends are written as +-1e6\n"
    << "# columns: t s zmp_x\n";
  double lo = kInf, hi = -kInf;
  for (int i = 0; i < o.samples; ++i) {
    const double s = split_point(0.0, 1.0, i, o.samples - 1);
    const double z = signals_at(t, s)[zmp_signal(t)];
    lo = std::min(lo, z);
    hi = std::max(hi, z);
    d << exact(s * T) << " " << exact(s) << " " << exact(z) << "\n";
  }
  d << "\n\n";

  m << "<!-- written by `safeplan experiment zmp-enclosure`; do not edit -->\n\n"
    << "Trajectory `" << o.trajectory << "`, K = " << o.intervals
    << " equal intervals; eps (paper eq. 19, %) of the ZMP x enclosure, the mean over the "
       "intervals (the worst interval in brackets), against actual widths from "
    << o.reference_splits << " sub-intervals.\n\n| form |";
  for (int nb : o.splits) m << " N_b = " << nb << " |";
  m << "\n|---|";
  for (size_t i = 0; i < o.splits.size(); ++i) m << "---:|";
  m << "\n";
  for (const FormSpec& f : forms) {
    m << "| " << form_label(f) << " |";
    for (int nb : o.splits) {
      const Enclosures e = enclose_intervals(bounder, zmp, o.intervals, bound_settings(f, nb));
      const Accuracy a = accuracy(e, actual.actual);
      m << " " << pct(a.mean) << " (" << pct(a.max) << ") |";
      d << "# " << form_label(f) << ", N_b = " << nb << "\n# columns: t0 t1 zmp_lo zmp_hi s0 s1\n";
      for (int k = 0; k < o.intervals; ++k) {
        const double s0 = split_point(0.0, 1.0, k, o.intervals),
                     s1 = split_point(0.0, 1.0, k + 1, o.intervals);
        d << exact(s0 * T) << " " << exact(s1 * T) << " " << exact(clamp_for_plot(e[0][k].lo))
          << " " << exact(clamp_for_plot(e[0][k].hi)) << " " << exact(s0) << " " << exact(s1)
          << "\n";
      }
      d << "\n\n";
    }
    m << "\n";
  }
  out << m.str();

  // One y range for every panel: the sampled range and the sole, padded; coarse boxes clip.
  if (t.zmp_x) lo = std::min(lo, t.zmp_x->first), hi = std::max(hi, t.zmp_x->second);
  const double pad = 0.1 * (hi - lo);
  const int columns = forms.size() > 1 ? 3 : 1;
  const int rows = static_cast<int>((forms.size() + columns - 1) / columns);
  g << gnuplot_preamble(o.name, "The paper's figure 4 reproduced",
                        "safeplan experiment zmp-enclosure")
    << "set grid lc rgb \"#e0e0e0\"\n"
    << "set xlabel \"time t (s)\"\nset ylabel \"ZMP x (m)\"\n"
    << "set xrange [0:" << num(T) << "]\nset yrange [" << num(lo - pad) << ":" << num(hi + pad)
    << "]\n"
    << "do for [term = 1:2] {\n"
    << gnuplot_terminals(o.name, std::to_string(500 * columns) + "," + std::to_string(420 * rows))
    << "  set multiplot layout " << rows << "," << columns
    << " title \"ZMP x enclosures over K = " << o.intervals << " intervals of "
    << gnuplot_literal(std::filesystem::path(o.trajectory).filename().string())
    << " (paper fig. 4): N_b sub-intervals and the inclusion forms; boxes beyond the axes are "
       "clipped\" font \",12\" noenhanced\n";
  for (size_t f = 0; f < forms.size(); ++f) {
    g << "  set title \"" << form_label(forms[f]) << "\"\n  unset object\n"
      << (f == 0 ? "  set key top left box opaque font \",8\"\n" : "  unset key\n");
    if (t.zmp_x)
      g << "  set object 1 rect from graph 0, first " << num(t.zmp_x->second)
        << " to graph 1, graph 1 fc rgb \"#fde3e1\" fs solid 1.0 noborder behind\n"
        << "  set object 2 rect from graph 0, graph 0 to graph 1, first " << num(t.zmp_x->first)
        << " fc rgb \"#fde3e1\" fs solid 1.0 noborder behind\n";
    g << "  plot ";
    for (size_t j = 0; j < o.splits.size(); ++j) {
      const char* c = kColours[std::min(j, std::size(kColours) - 1)];
      g << "data index " << 1 + f * o.splits.size() + j
        << " using (($1+$2)/2):(($3+$4)/2):1:2:3:4 with boxxyerror lc rgb \"" << c
        << "\" lw 1.5 fs transparent solid 0.12 border title \"N_b = " << o.splits[j] << "\", ";
    }
    g << "data index 0 using 1:3 with lines lc rgb \"black\" lw 2 title \"sampled ZMP x(t)\"";
    if (t.zmp_x)
      g << ", " << num(t.zmp_x->first) << " lc rgb \"#333333\" dt 2 title \"sole bounds\", "
        << num(t.zmp_x->second) << " lc rgb \"#333333\" dt 2 notitle";
    g << "\n";
  }
  g << "  unset multiplot\n  set output\n}\n";

  if (!o.output_dir.empty()) {
    write_outputs(o.output_dir, {{o.name + ".dat", d.str()}, {o.name + ".md", m.str()}},
                  {{o.name, g.str()}});
    out << "wrote " << o.output_dir << "/" << o.name << ".{dat,md,gp,png,svg}\n";
  }
  return 0;
}

}  // namespace safemotion::experiments
