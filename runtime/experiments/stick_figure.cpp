#include "runtime/experiments/stick_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include "frontend/errors.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/experiments/experiment_files.hpp"

namespace safemotion::experiments {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Without a ZMP range in the file the soles are drawn 10 cm long, centred on the ankle.
constexpr std::pair<double, double> kDefaultSole{-0.05, 0.05};

StickMotion sample_motion(const ExperimentTrajectory& t, const std::string& label, int count) {
  const auto sole = t.zmp_x.value_or(kDefaultSole);
  StickMotion m{label, t.doc.trajectory.duration(), {}};
  const int z = zmp_signal(t);
  for (int i = 0; i < count; ++i) {
    const double s = split_point(0.0, 1.0, i, count - 1);
    const TrajectorySample x = t.doc.trajectory.sample(s);
    StickFrame f = stick_frame(t.mk.model, posture(t.mk.model, x.q), sole.first, sole.second);
    f.s = s;
    f.t = s * m.duration;
    f.zmp = signals_at(t, s)[z];
    m.frames.push_back(std::move(f));
  }
  return m;
}

std::string default_label(const ExperimentTrajectory& t) {
  const auto& m = t.doc.extra.contains("method") ? t.doc.extra["method"] : nlohmann::ordered_json();
  if (!m.is_object() || !m.contains("name")) return t.file;
  std::string l = m["name"].is_string() ? m["name"].get<std::string>() : "";
  if (m.contains("cost") && m["cost"].is_string())
    l += ", " + m["cost"].get<std::string>() + "-minimum";
  if (l.rfind("classical", 0) == 0 && m.contains("grid"))
    l += ", " + m["grid"].dump() + "-point grid";
  if (l.rfind("safe", 0) == 0 && m.contains("intervals"))
    l += ", " + m["intervals"].dump() + " intervals";
  return l;
}

}  // namespace

int run_stick(const StickOptions& o, std::ostream& out) {
  check_output_name(o.name);
  if (o.trajectories.empty()) throw UserError("stick: expected at least one --trajectory");
  if (!o.labels.empty() && o.labels.size() != o.trajectories.size())
    throw UserError("--label: expected one per --trajectory (" +
                    std::to_string(o.trajectories.size()) + "), got " +
                    std::to_string(o.labels.size()));
  if (o.frames < 2 || o.keyframes < 2)
    throw UserError("--frames, --keyframes: expected at least 2");
  if (!(o.slowdown > 0.0) || !std::isfinite(o.slowdown))
    throw UserError("--slowdown: expected a positive factor");

  std::vector<StickMotion> strips, animated;
  std::ostringstream m;
  m << "<!-- written by `safeplan experiment stick`; do not edit -->\n\n"
    << "| motion | file | T (s) | swing sole highest (m) | ZMP x range (m) | sole (m) |\n"
    << "|---|---|---:|---:|---|---|\n";
  for (size_t i = 0; i < o.trajectories.size(); ++i) {
    const ExperimentTrajectory t = load_experiment_trajectory(o.trajectories[i]);
    std::string label = o.labels.empty() ? default_label(t) : o.labels[i];
    std::replace_if(
        label.begin(), label.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    strips.push_back(sample_motion(t, label, o.frames));
    animated.push_back(sample_motion(t, label, o.keyframes));
    double top = -kInf, lo = kInf, hi = -kInf;
    for (const StickFrame& f : animated.back().frames) {
      top = std::max({top, f.swing_heel.z, f.swing_toe.z});
      lo = std::min(lo, f.zmp);
      hi = std::max(hi, f.zmp);
    }
    const auto sole = t.zmp_x.value_or(kDefaultSole);
    m << "| " << label << " | `" << t.file << "` | " << fixed(t.doc.trajectory.duration(), 3)
      << " | " << fixed(top, 4) << " | [" << fixed(lo, 4) << ", " << fixed(hi, 4) << "] | ["
      << num(sole.first) << ", " << num(sole.second) << "]" << (t.zmp_x ? "" : " (assumed)")
      << " |\n";
  }
  m << "\nSwing-sole height and ZMP range from " << o.keyframes << " samples per motion.\n";
  out << m.str();

  // The filmstrip: frame f of every row shifted right by f * spacing.
  double x0 = kInf, x1 = -kInf, z1 = -kInf;
  for (const StickMotion& s : strips)
    for (const StickFrame& f : s.frames) {
      for (Point2 p : f.chain)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), z1 = std::max(z1, p.z);
      for (Point2 p : {f.stance_heel, f.stance_toe, f.swing_heel, f.swing_toe, f.trunk_com})
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), z1 = std::max(z1, p.z);
    }
  const double spacing = (x1 - x0) + 0.04;
  std::ostringstream d, g;
  d << "# safemotion: stick figures (safeplan experiment stick), the paper's figures 3, 6 and 7\n"
    << "# sagittal x-z plane of the stance sole, metres; x_strip = x + frame * " << num(spacing)
    << " (the filmstrip)\n"
    << "# three blocks per motion: the chain (root, joints, tip), one polyline per frame (frame t "
       "x z x_strip leg, leg 0 for the stance leg, 1 for the swing leg, the middle joint in "
       "both); the soles, stance then swing, two points each (frame t x z x_strip); one row per "
       "frame (frame t trunk_base_x_strip trunk_base_z com_x_strip com_z zmp_x_strip "
       "frame_centre_x_strip)\n";
  auto row = [&](size_t f, const StickFrame& fr, Point2 p) {
    d << f << " " << num(fr.t) << " " << num(p.x) << " " << num(p.z) << " "
      << num(p.x + f * spacing);
  };
  for (const StickMotion& s : strips) {
    d << "# " << s.label << ", T = " << num(s.duration) << " s\n";
    for (size_t f = 0; f < s.frames.size(); ++f) {
      const StickFrame& fr = s.frames[f];
      for (size_t i = 0; i < fr.chain.size(); ++i) {
        if (i <= fr.hip) row(f, fr, fr.chain[i]), d << " 0\n";
        if (i >= fr.hip) row(f, fr, fr.chain[i]), d << " 1\n";
      }
      d << "\n";
    }
    d << "\n";
    for (size_t f = 0; f < s.frames.size(); ++f) {
      const StickFrame& fr = s.frames[f];
      row(f, fr, fr.stance_heel), d << "\n", row(f, fr, fr.stance_toe), d << "\n\n";
      row(f, fr, fr.swing_heel), d << "\n", row(f, fr, fr.swing_toe), d << "\n\n";
    }
    d << "\n";
    for (size_t f = 0; f < s.frames.size(); ++f) {
      const StickFrame& fr = s.frames[f];
      const double shift = f * spacing;
      d << f << " " << num(fr.t) << " " << num(fr.trunk_base.x + shift) << " "
        << num(fr.trunk_base.z) << " " << num(fr.trunk_com.x + shift) << " " << num(fr.trunk_com.z)
        << " " << num(fr.zmp + shift) << " " << num(0.5 * (x0 + x1) + shift) << "\n";
    }
    d << "\n\n";
  }

  const double xl = x0 - 0.02, xr = x0 - 0.02 + o.frames * spacing;
  const double zb = -0.045, zt = z1 + 0.03;
  const int row_px = static_cast<int>(std::lround(1100.0 / (xr - xl) * (zt - zb) * o.frames / 8.0));
  g << gnuplot_preamble(o.name, "The paper's figures 3, 6 and 7 reproduced",
                        "safeplan experiment stick")
    << "set size ratio -1\nunset xtics\nset ytics 0.1 nomirror\nset ylabel \"z (m)\"\n"
    << "set xrange [" << num(xl) << ":" << num(xr) << "]\nset yrange [" << num(zb) << ":" << num(zt)
    << "]\n"
    << "set key below horizontal font \",9\"\n"
    << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb \"#888888\" lw 1\n"
    << "set arrow 2 from first " << num(xl + 0.01) << ", first -0.035 to first " << num(xl + 0.11)
    << ", first -0.035 nohead lc rgb \"black\" lw 2\n"
    << "set label 2 \"10 cm\" at first " << num(xl + 0.115) << ", first -0.035 font \",8\"\n"
    << "do for [term = 1:2] {\n"
    << gnuplot_terminals(o.name, std::to_string(140 * o.frames + 120) + "," +
                                     std::to_string(std::max(260, row_px + 120) *
                                                    static_cast<int>(strips.size())))
    << "  set multiplot layout " << strips.size()
    << ",1 title \"The planned steps as stick figures in the sagittal plane (x forward): "
    << o.frames << " frames evenly spaced in time, left to right\" font \",12\"\n";
  for (size_t k = 0; k < strips.size(); ++k) {
    const size_t b = 3 * k;
    g << "  set title \"" << gnuplot_literal(strips[k].label)
      << ", T = " << fixed(strips[k].duration, 3) << " s\" noenhanced\n  plot data index " << b
      << " using 5:($6 == 0 ? $4 : NaN) with linespoints lw 2.5 pt 7 ps 0.5 lc rgb \"#1f4e9c\" "
         "title \"stance leg (through its joints)\", "
      << "data index " << b
      << " using 5:($6 == 1 ? $4 : NaN) with linespoints lw 2.5 pt 7 ps 0.5 lc rgb \"#2ca02c\" "
         "title \"swing leg\", "
      << "data index " << b + 1
      << " using 5:4 with lines lw 5 lc rgb \"#444444\" title \"soles (stance, swing)\", "
      << "data index " << b + 2
      << " using 3:4:($5-$3):($6-$4) with vectors nohead lw 5 lc rgb \"#8c564b\" title \"trunk "
         "to its centre of mass\", "
      << "data index " << b + 2 << " using 5:6 with points pt 7 ps 1.4 lc rgb \"#8c564b\" notitle, "
      << "data index " << b + 2
      << " using 7:(0) with points pt 9 ps 1.4 lc rgb \"#d62728\" title \"ZMP\", "
      << "data index " << b + 2 << " using 8:(" << num(z1 + 0.015)
      << "):(sprintf(\"t = %.3f s\", $2)) with labels font \",8\" notitle\n";
  }
  g << "  unset multiplot\n  set output\n}\n";

  if (!o.output_dir.empty()) {
    write_outputs(o.output_dir,
                  {{o.name + ".dat", d.str()},
                   {o.name + ".md", m.str()},
                   {o.name + "_animated.svg", animated_svg(animated, o.slowdown)}},
                  {{o.name, g.str()}});
    out << "wrote " << o.output_dir << "/" << o.name << ".{dat,md,gp,png,svg} and " << o.name
        << "_animated.svg\n";
  }
  return 0;
}

}  // namespace safemotion::experiments
