#include "runtime/experiments/zmp_history.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>
#include <sstream>

#include "frontend/errors.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/experiments/experiment_files.hpp"

namespace safemotion::experiments {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Sample {
  double t, s, zmp;
};
struct Box {
  double t0, t1, s0, s1;
  Interval zmp;
};

/// One panel: a plan's dense ZMP and its grid nodes (classical) or interval boxes (safe).
struct Panel {
  bool safe = false;
  std::string file, setting;  // setting: "N = 10 grid points" / "K = 10, N_b = 128, natural"
  double duration = 0.0;
  std::optional<std::pair<double, double>> sole;
  std::vector<Sample> dense, nodes;
  std::vector<Box> boxes;
};

std::vector<Sample> sample_zmp(const ExperimentTrajectory& t, const std::vector<double>& ss) {
  std::vector<Sample> out;
  const int z = zmp_signal(t);
  for (double s : ss) out.push_back({s * t.doc.trajectory.duration(), s, signals_at(t, s)[z]});
  return out;
}

Panel classical_panel(const ZmpHistoryOptions& o) {
  const ExperimentTrajectory t = load_experiment_trajectory(o.classical);
  Panel p;
  p.file = o.classical;
  p.duration = t.doc.trajectory.duration();
  p.sole = t.zmp_x;
  const int n = o.grid > 0 ? o.grid : method_int(t, "grid", 0);
  p.dense = sample_zmp(t, dense_points(o.samples));
  p.nodes = sample_zmp(t, classical_grid(n));
  p.setting = "N = " + std::to_string(n) + " grid points";
  return p;
}

Panel safe_panel(const ZmpHistoryOptions& o) {
  const ExperimentTrajectory t = load_experiment_trajectory(o.safe);
  Panel p;
  p.safe = true;
  p.file = o.safe;
  p.duration = t.doc.trajectory.duration();
  p.sole = t.zmp_x;
  const IntervalSetting b = interval_setting(t, o.intervals, o.splits, o.form, o.order);
  p.dense = sample_zmp(t, dense_points(o.samples));

  const InputEnclosures inputs(t.doc.trajectory);
  IntervalBounder bounder(*t.mk.kernels, inputs);
  const std::vector<Affine> zmp = {Affine{{{zmp_signal(t), 1.0}}, 0.0}};
  for (int i = 0; i < b.intervals; ++i) {
    const double s0 = split_point(0.0, 1.0, i, b.intervals),
                 s1 = split_point(0.0, 1.0, i + 1, b.intervals);
    const Interval e = bounder.uniform(zmp, s0, s1, b.settings)[0].enclosure;
    p.boxes.push_back({s0 * p.duration, s1 * p.duration, s0, s1, e});
  }
  p.setting = b.label;
  return p;
}

/// The ZMP constraint of the sole [heel, toe] at X: max(heel - x, x - toe), <= 0 inside (minus the
/// distance to the nearer edge), > 0 outside (the distance to the sole).
double zmp_constraint(const std::pair<double, double>& sole, double x) {
  return std::max(sole.first - x, x - sole.second);
}

/// The worst ZMP constraint value over SAMPLES, and where.
struct Worst {
  double value = -kInf;
  Sample at{};
};
Worst worst_of(const std::vector<Sample>& samples, const std::pair<double, double>& sole) {
  Worst w;
  for (const Sample& x : samples)
    if (const double g = zmp_constraint(sole, x.zmp); g > w.value) w = {g, x};
  return w;
}

/// The worst guaranteed bound of the ZMP constraint over the boxes (an upper bound of it over
/// [0, 1]), and the box that gives it.
struct WorstBox {
  double value = -kInf;
  int box = -1;
};
WorstBox worst_box(const std::vector<Box>& boxes, const std::pair<double, double>& sole) {
  WorstBox w;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const Interval& e = boxes[i].zmp;
    const double g = std::isnan(e.lo) ? kInf : std::max(sole.first - e.lo, e.hi - sole.second);
    if (g > w.value) w = {g, static_cast<int>(i)};
  }
  return w;
}

/// The stretches of time during which the dense samples lie outside the sole, as "[a, b] s".
struct Outside {
  double seconds = 0.0;
  std::vector<std::pair<double, double>> runs;
};
Outside outside(const Panel& p) {
  Outside r;
  if (!p.sole) return r;
  const double dt = p.duration / std::max<size_t>(1, p.dense.size() - 1);
  bool in_run = false;
  for (const Sample& x : p.dense) {
    const bool out = x.zmp < p.sole->first || x.zmp > p.sole->second;
    if (out) {
      r.seconds += dt;
      if (!in_run) r.runs.push_back({x.t, x.t});
      r.runs.back().second = x.t;
    }
    in_run = out;
  }
  return r;
}

std::string data_file(const std::vector<Panel>& panels) {
  std::ostringstream d;
  d << "# safemotion: ZMP time history (safeplan experiment zmp-history), the paper's figures 2 "
       "and 5\n"
    << "# blocks per plan, in order: the dense samples (t s zmp_x), then the classical grid nodes "
       "(t s zmp_x) or the safe interval enclosures (t0 t1 zmp_lo zmp_hi s0 s1)\n"
    << "# t in seconds, s normalised time, zmp_x in metres (stance-sole frame); unbounded "
       "enclosure ends are written as +-1e6\n";
  for (const Panel& p : panels) {
    d << "# " << (p.safe ? "safe" : "classical") << " plan " << p.file
      << ", T = " << num(p.duration) << " s, " << p.setting << "\n# columns: t s zmp_x\n";
    for (const Sample& x : p.dense)
      d << exact(x.t) << " " << exact(x.s) << " " << exact(x.zmp) << "\n";
    d << "\n\n";
    if (p.safe) {
      d << "# columns: t0 t1 zmp_lo zmp_hi s0 s1\n";
      for (const Box& b : p.boxes)
        d << exact(b.t0) << " " << exact(b.t1) << " " << exact(clamp_for_plot(b.zmp.lo)) << " "
          << exact(clamp_for_plot(b.zmp.hi)) << " " << exact(b.s0) << " " << exact(b.s1) << "\n";
    } else {
      d << "# columns: t s zmp_x\n";
      for (const Sample& x : p.nodes)
        d << exact(x.t) << " " << exact(x.s) << " " << exact(x.zmp) << "\n";
    }
    d << "\n\n";
  }
  return d.str();
}

/// The y range [lo, hi] of the curves and the bounded box ends (and the sole, when WITH_SOLE),
/// padded by 8 %.
std::pair<double, double> y_range(const std::vector<Panel>& panels, bool with_sole) {
  double lo = kInf, hi = -kInf;
  for (const Panel& p : panels) {
    for (const Sample& x : p.dense) lo = std::min(lo, x.zmp), hi = std::max(hi, x.zmp);
    for (const Box& b : p.boxes) {
      if (std::isfinite(b.zmp.lo)) lo = std::min(lo, b.zmp.lo);
      if (std::isfinite(b.zmp.hi)) hi = std::max(hi, b.zmp.hi);
    }
    if (with_sole && p.sole) lo = std::min(lo, p.sole->first), hi = std::max(hi, p.sole->second);
  }
  const double pad = hi > lo ? 0.08 * (hi - lo) : 1e-3;
  return {lo - pad, hi + pad};
}

/// One panel's plot command; BLOCK is its first data block, KEY whether it carries the key.
std::string panel_plot(const Panel& p, int block, bool key) {
  std::ostringstream g;
  const std::string notitle = key ? "" : " notitle";
  auto title = [&](const std::string& t) { return key ? " title \"" + t + "\"" : notitle; };
  g << "  plot ";
  if (p.safe)
    g << "data index " << block + 1
      << " using (($1+$2)/2):(($3+$4)/2):1:2:3:4 with boxxyerror lc rgb \"#e6550d\" lw 1.2 fs "
         "transparent solid 0.25 border"
      << title("guaranteed enclosure [ZMP]([t]_k), one box per interval") << ", ";
  g << "data index " << block << " using 1:3 with lines ls 1"
    << title("ZMP x(t), " + std::to_string(p.dense.size()) + " samples");
  if (p.sole && outside(p).seconds > 0.0)
    g << ", data index " << block << " using 1:(($3 < " << num(p.sole->first) << " || $3 > "
      << num(p.sole->second) << ") ? $3 : NaN) with lines ls 5" << title("outside the sole");
  if (!p.safe)
    g << ", data index " << block + 1 << " using 1:3 with points ls 2"
      << title("grid nodes (" + std::to_string(p.nodes.size()) + "): the constraint holds here");
  if (p.sole) {
    const Worst w = worst_of(p.dense, *p.sole);
    g << ", '+' using (" << num(w.at.t) << "):(" << num(w.at.zmp)
      << ") every ::0::0 with points ls 6"
      << title("closest to the sole edge" + std::string(w.value > 0 ? " (outside)" : "") +
               ": t = " + fixed(w.at.t, 3) + " s, x = " + fixed(w.at.zmp, 4) + " m")
      << ", " << num(p.sole->first) << " ls 4"
      << title("sole [" + num(p.sole->first) + ", " + num(p.sole->second) + "] m (outside: shaded)")
      << ", " << num(p.sole->second) << " ls 4 notitle";
  }
  return g.str() + "\n";
}

std::string plot_script(const std::vector<Panel>& panels, const ZmpHistoryOptions& o) {
  // One y range for every panel: the curves, the boxes (where bounded) and the sole, padded; a
  // second row zooms on the curves and boxes when the sole makes them small.
  const auto [lo, hi] = y_range(panels, true);
  const auto [zlo, zhi] = y_range(panels, false);
  const bool zoom = (zhi - zlo) < 0.35 * (hi - lo);
  const int rows = zoom ? 2 : 1;
  std::ostringstream g;
  g << gnuplot_preamble(o.name, "The paper's figures 2 and 5 reproduced",
                        "safeplan experiment zmp-history")
    << "set grid lc rgb \"#e0e0e0\"\n"
    << "set xlabel \"time t (s)\"\nset ylabel \"ZMP x in the stance-sole frame (m)\"\n"
    << "set style line 1 lc rgb \"#1f4e9c\" lw 2\n"
    << "set style line 2 lc rgb \"#d62728\" pt 7 ps 1.1\n"
    << "set style line 4 lc rgb \"#333333\" lw 1.5 dt 2\n"
    << "set style line 5 lc rgb \"#d62728\" lw 4\n"
    << "set style line 6 lc rgb \"black\" pt 6 ps 2 lw 1.5\n"
    << "do for [term = 1:2] {\n"
    << gnuplot_terminals(
           o.name, std::to_string(640 * panels.size()) + "," + std::to_string(zoom ? 980 : 560))
    << "  set multiplot layout " << rows << "," << panels.size()
    << " title \"ZMP time history: the constraint at grid nodes (classical) against guaranteed "
       "interval enclosures (safe)\" font \",12\"\n";
  for (int row = 0; row < rows; ++row) {
    int block = 0;
    for (const Panel& p : panels) {
      const std::string file = gnuplot_literal(std::filesystem::path(p.file).filename().string());
      g << "  set yrange [" << num(row == 0 ? lo : zlo) << ":" << num(row == 0 ? hi : zhi)
        << "]\n  set title \""
        << (row == 1 ? "detail (y zoomed), "
                     : (p.safe ? "safe (paper fig. 5): " : "classical (paper fig. 2): "))
        << p.setting << "\\n"
        << file << ", T = " << fixed(p.duration, 3) << " s\" noenhanced\n"
        << "  set xrange [0:" << num(p.duration) << "]\n  unset object\n  unset label\n"
        << (row == 0 ? "  set bmargin 9\n  set key at graph 0.5, graph -0.2 center top horizontal "
                       "maxcols 2 box font \",9\"\n"
                     : "  set bmargin\n  unset key\n");
      if (p.sole) {
        g << "  set object 1 rect from graph 0, first " << num(p.sole->second)
          << " to graph 1, graph 1 fc rgb \"#fde3e1\" fs solid 1.0 noborder behind\n"
          << "  set object 2 rect from graph 0, graph 0 to graph 1, first " << num(p.sole->first)
          << " fc rgb \"#fde3e1\" fs solid 1.0 noborder behind\n";
        if (row == 0)
          g << "  set label 1 \"toe " << num(p.sole->second) << " m\" at graph 0.01, first "
            << num(p.sole->second) << " offset 0,0.6 font \",8\"\n"
            << "  set label 2 \"heel " << num(p.sole->first) << " m\" at graph 0.01, first "
            << num(p.sole->first) << " offset 0,-0.7 font \",8\"\n";
      }
      g << panel_plot(p, block, row == 0);
      block += 2;
    }
  }
  g << "  unset multiplot\n  set output\n}\n";
  return g.str();
}

std::string notes(const std::vector<Panel>& panels, const ZmpHistoryOptions& o) {
  std::ostringstream m;
  m << "<!-- written by `safeplan experiment zmp-history`; do not edit -->\n\n"
    << "ZMP constraint g = max(heel - x, x - toe): <= 0 inside the sole (minus the distance to "
       "the nearer edge), > 0 outside. Dense: "
    << o.samples << " samples.\n\n"
    << "| plan | setting | T (s) | sampled ZMP x (m) | sole (m) | worst g, dense (m) | worst g "
       "at the grid nodes / guaranteed over the boxes (m) | time outside the sole |\n"
    << "|---|---|---:|---|---|---|---|---|\n";
  for (const Panel& p : panels) {
    double lo = kInf, hi = -kInf;
    for (const Sample& x : p.dense) lo = std::min(lo, x.zmp), hi = std::max(hi, x.zmp);
    std::string dense = "n/a", at = "n/a", when = "n/a";
    if (p.sole) {
      const Worst w = worst_of(p.dense, *p.sole);
      dense = fixed(w.value, 4) + " at t = " + fixed(w.at.t, 4) + " s";
      const Outside out = outside(p);
      when = fixed(1e3 * out.seconds, 1) + " ms";
      for (const auto& [a, b] : out.runs) when += " [" + fixed(a, 4) + ", " + fixed(b, 4) + "] s";
      if (p.safe) {
        const WorstBox b = worst_box(p.boxes, *p.sole);
        Interval h = Interval::empty();
        for (const Box& x : p.boxes) h = hull(h, x.zmp);
        at = "boxes' hull [" + fixed(h.lo, 4) + ", " + fixed(h.hi, 4) + "], worst " +
             fixed(b.value, 4) + " (interval " + std::to_string(b.box + 1) + " of " +
             std::to_string(p.boxes.size()) + ")" +
             (b.value <= 0.0 ? ", certified inside" : ", NOT certified");
      } else {
        const Worst n = worst_of(p.nodes, *p.sole);
        at = fixed(n.value, 4) + " at t = " + fixed(n.at.t, 4) + " s";
      }
    }
    m << "| " << (p.safe ? "safe" : "classical") << " `" << p.file << "` | " << p.setting << " | "
      << fixed(p.duration, 4) << " | [" << fixed(lo, 4) << ", " << fixed(hi, 4) << "] | "
      << (p.sole ? "[" + num(p.sole->first) + ", " + num(p.sole->second) + "]" : "none") << " | "
      << dense << " | " << at << " | " << when << " |\n";
  }
  return m.str();
}

}  // namespace

int run_zmp_history(const ZmpHistoryOptions& o, std::ostream& out) {
  check_output_name(o.name);
  if (o.classical.empty() && o.safe.empty())
    throw UserError("zmp-history: expected --classical TRAJ and/or --safe TRAJ, got neither");
  if (o.samples < 2)
    throw UserError("--samples: expected at least 2, got " + std::to_string(o.samples));
  std::vector<Panel> panels;
  if (!o.classical.empty()) panels.push_back(classical_panel(o));
  if (!o.safe.empty()) panels.push_back(safe_panel(o));
  const std::string md = notes(panels, o);
  out << md;
  if (!o.output_dir.empty()) {
    write_outputs(o.output_dir, {{o.name + ".dat", data_file(panels)}, {o.name + ".md", md}},
                  {{o.name, plot_script(panels, o)}});
    out << "wrote " << o.output_dir << "/" << o.name << ".{dat,md,gp,png,svg}\n";
  }
  return 0;
}

}  // namespace safemotion::experiments
