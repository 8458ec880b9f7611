// The step-history figure's gnuplot script: one row of panels per quantity (one y range per
// row, so the plans compare), one column per plan, each panel with its limits shaded beyond.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "runtime/experiments/experiment_files.hpp"
#include "runtime/experiments/step_history_plan.hpp"

namespace safemotion::experiments::step_history {
namespace {

// The gnuplot column of each quantity in a sample block (t s corner_z f_z f_x ratio zmp_x ...),
// and of its lower bound in a box block (t0 t1 s0 s1, then lo hi per quantity).
constexpr int kSampleColumn[kQuantities] = {3, 4, 6, 7};
int box_column(Quantity q) { return 5 + 2 * q; }

constexpr const char* kPanel[kQuantities] = {"(a)", "(b)", "(c)", "(d)"};

/// The y range of Q over every plan: the curves, the bounded box ends, the limits and the lift,
/// padded by 8 %.
std::pair<double, double> y_range(const std::vector<Plan>& plans, Quantity q) {
  double lo = kInf, hi = -kInf;
  const auto add = [&](double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  };
  for (const Plan& p : plans) {
    for (const Sample& x : p.dense) add(x.v[q]);
    for (const Box& b : p.boxes) add(b.v[q].lo), add(b.v[q].hi);
    add(p.limits[q].lo);
    add(p.limits[q].hi);
    if (q == kCorner && p.lift) add(*p.lift);
  }
  const double pad = hi > lo ? 0.08 * (hi - lo) : 1e-3;
  return {lo - pad, hi + pad};
}

/// The gnuplot condition "column COL lies beyond R".
std::string outside(const Range& r, int col) {
  const std::string c = "$" + std::to_string(col);
  std::string e;
  if (std::isfinite(r.lo)) e = c + " < " + num(r.lo);
  if (std::isfinite(r.hi)) e += (e.empty() ? "" : " || ") + c + " > " + num(r.hi);
  return e;
}

std::string quantity_label(Quantity q) {
  return std::string(kText[q].name) +
         (*kText[q].unit ? " (" + std::string(kText[q].unit) + ")" : "");
}

/// One panel: Q of plan P, whose blocks start at BLOCK.
std::string panel(const Plan& p, Quantity q, int block, std::pair<double, double> y) {
  const Range& r = p.limits[q];
  const int col = kSampleColumn[q];
  const std::string file = gnuplot_literal(std::filesystem::path(p.file).filename().string());
  std::ostringstream g;
  g << "  set title \"" << kPanel[q] << " " << quantity_label(q) << ", "
    << (p.safe ? "safe: " : "classical: ") << p.setting << "\\n"
    << file << ", T = " << fixed(p.duration, 4) << " s\" noenhanced\n"
    << "  set ylabel \"" << quantity_label(q) << "\" noenhanced\n"
    << "  set xrange [0:" << num(p.duration) << "]\n  set yrange [" << num(y.first) << ":"
    << num(y.second) << "]\n  unset object\n";
  if (std::isfinite(r.lo))
    g << "  set object 1 rect from graph 0, graph 0 to graph 1, first " << num(r.lo)
      << " fc rgb \"#fde3e1\" fs solid 1.0 noborder behind\n";
  if (std::isfinite(r.hi))
    g << "  set object 2 rect from graph 0, first " << num(r.hi)
      << " to graph 1, graph 1 fc rgb \"#fde3e1\" fs solid 1.0 noborder behind\n";
  g << "  plot ";
  if (p.safe)
    g << "data index " << block + 1 << " using (($1+$2)/2):(($" << box_column(q) << "+$"
      << box_column(q) + 1 << ")/2):1:2:" << box_column(q) << ":" << box_column(q) + 1
      << " with boxxyerror lc rgb \"#e6550d\" lw 1.2 fs transparent solid 0.25 border title "
         "\"guaranteed box over each interval (K = "
      << p.boxes.size() << ")\", ";
  g << "data index " << block << " using 1:" << col << " with lines ls 1 title \"dense ("
    << p.dense.size() << " samples)\"";
  const Sample& w = worst_sample(p.dense, p, q);
  const double b = beyond(r, w.v[q], w.v[q]);
  if (b > 0.0)
    g << ", data index " << block << " using 1:((" << outside(r, col) << ") ? $" << col
      << " : NaN) with lines ls 5 title \"beyond the limit\"";
  if (!p.safe)
    g << ", data index " << block + 1 << " using 1:" << col
      << " with points ls 2 title \"grid nodes (" << p.nodes.size() << "): rows imposed here\"";
  g << ", '+' using (" << num(w.t) << "):(" << num(w.v[q]) << ") every ::0::0 with points ls 6 "
    << "title \"worst: t = " << fixed(w.t, 4) << " s, " << fixed(w.v[q], kText[q].digits)
    << (b > 0.0 ? " (beyond)" : "") << "\"";
  if (std::isfinite(r.lo)) g << ", " << num(r.lo) << " ls 4 title \"" << r.lo_text << "\"";
  if (std::isfinite(r.hi)) g << ", " << num(r.hi) << " ls 4 title \"" << r.hi_text << "\"";
  if (q == kCorner && p.lift)
    g << ", '+' using (" << num(p.lift_at * p.duration) << "):(" << num(*p.lift)
      << ") every ::0::0 with points ls 7 title \"lift required: >= " << num(*p.lift)
      << " m at s = " << num(p.lift_at) << "\"";
  return g.str() + "\n";
}

}  // namespace

std::string plot_script(const std::vector<Plan>& plans, const std::string& name, int samples) {
  std::ostringstream g;
  g << gnuplot_preamble(name, "The physical step's conditions over time",
                        "safeplan experiment step-history")
    << "set grid lc rgb \"#e0e0e0\"\nset xlabel \"time t (s)\"\n"
    << "set style line 1 lc rgb \"#1f4e9c\" lw 2\n"
    << "set style line 2 lc rgb \"#d62728\" pt 7 ps 1.0\n"
    << "set style line 4 lc rgb \"#333333\" lw 1.5 dt 2\n"
    << "set style line 5 lc rgb \"#d62728\" lw 4\n"
    << "set style line 6 lc rgb \"black\" pt 6 ps 2 lw 1.5\n"
    << "set style line 7 lc rgb \"#2ca02c\" pt 9 ps 2\n"
    << "set bmargin 8\nset key at graph 0.5, graph -0.22 center top horizontal maxcols 2 box "
       "font \",8\"\n"
    << "do for [term = 1:2] {\n"
    << gnuplot_terminals(
           name, std::to_string(640 * plans.size()) + "," + std::to_string(470 * kQuantities))
    << "  set multiplot layout " << kQuantities << "," << plans.size()
    << " title \"The physical step: the rows at the grid nodes (classical) against guaranteed "
       "interval enclosures (safe); "
    << samples << " dense samples\" font \",12\"\n";
  for (int qi = 0; qi < kQuantities; ++qi) {
    const auto q = static_cast<Quantity>(qi);
    const std::pair<double, double> y = y_range(plans, q);
    for (size_t p = 0; p < plans.size(); ++p) g << panel(plans[p], q, static_cast<int>(2 * p), y);
  }
  g << "  unset multiplot\n  set output\n}\n";
  return g.str();
}

}  // namespace safemotion::experiments::step_history
