#include "runtime/experiments/walk_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>
#include <vector>

#include "frontend/errors.hpp"
#include "runtime/experiments/experiment_files.hpp"
#include "runtime/experiments/view_input.hpp"
#include "runtime/experiments/view_scene.hpp"
#include "runtime/planner/certify.hpp"

namespace safemotion::experiments {
namespace {

using Json = nlohmann::ordered_json;

/// A family of rows, drawn as one panel of the margins figure, in its own units.
struct Family {
  const char* label;
  const char* unit;
};
// In drawing order. The ZMP rows come in two forms with different units: the ratio -n / f_z
// against the sole's range (metres), or free of the ratio, the ZMP's distance to a sole edge
// times f_z and times the edge's length (its normal is the edge turned inwards, not a unit
// vector: runtime/bound/constraints.cpp), N m^2.
const Family kFamilies[] = {
    {"joint position", "rad"},        {"joint velocity", "rad/s"},   {"joint torque", "N m"},
    {"ZMP in the sole", "N m^2"},     {"ZMP in its range", "m"},     {"normal force", "N"},
    {"friction pyramid", "N"},        {"swing-sole clearance", "m"}, {"lift", "m"},
    {"other rows", "the rows' units"}};
constexpr int kFamilyCount = sizeof(kFamilies) / sizeof(kFamilies[0]);

int family_of(const Constraint& c) {
  const auto starts = [&](const char* prefix) { return c.name.rfind(prefix, 0) == 0; };
  if (c.kind == "position") return 0;
  if (c.kind == "velocity") return 1;
  if (c.kind == "torque") return 2;
  if (c.kind == "zmp") return c.g.terms.size() > 1 ? 3 : 4;
  if (c.kind == "contact") return starts("friction") ? 6 : 5;
  if (c.kind == "clearance") return starts("swing_lift") ? 8 : 7;
  return 9;
}

struct Tightest {
  double margin = std::numeric_limits<double>::infinity();
  std::string row;
  bool present = false;
};

/// Per step and family, the smallest margin limit - guaranteed bound over the whole step.
std::vector<std::vector<Tightest>> margins(const ViewInput& input, int splits) {
  std::vector<std::vector<Tightest>> out;
  for (const ViewStep& step : input.steps) {
    const ExperimentTrajectory& t = step.t;
    planner::FineSettings settings;
    settings.splits = splits;
    const planner::FineBounds fine =
        planner::fine_bounds(*t.mk.kernels, t.doc.trajectory, t.constraints, settings);
    std::vector<Tightest> row(kFamilyCount);
    for (size_t c = 0; c < t.constraints.size(); ++c) {
      Tightest& f = row[static_cast<size_t>(family_of(t.constraints[c]))];
      const double m = t.constraints[c].limit - fine.items[c].bound;
      f.present = true;
      if (!(m >= f.margin)) f = {m, t.constraints[c].name, true};  // NaN: kept, it is a failure
    }
    out.push_back(std::move(row));
  }
  return out;
}

/// The closed polygon of CORNERS ([[x, y, z], ...]) as x y lines, then a blank line.
void polygon(std::ostream& d, const Json& corners) {
  for (const auto& c : corners)
    d << exact(c[0].get<double>()) << " " << exact(c[1].get<double>()) << "\n";
  if (!corners.empty())
    d << exact(corners[0][0].get<double>()) << " " << exact(corners[0][1].get<double>()) << "\n";
  d << "\n";
}

/// The swing sole's corners in one frame of the view ([x, y, z, x, y, z, ...]) as points.
Json corner_points(const Json& flat) {
  Json points = Json::array();
  for (size_t i = 0; i + 2 < flat.size(); i += 3)
    points.push_back({flat[i], flat[i + 1], flat[i + 2]});
  return points;
}

/// Gnuplot needs every block to hold a point: a block with none gets an undrawn one.
void end_block(std::ostream& d, bool empty) { d << (empty ? "NaN NaN\n" : "") << "\n\n"; }

std::string map_data(const Json& scene) {
  std::ostringstream d;
  d << "# The walk seen from above (safeplan experiment walk-map), world frame, metres.\n"
    << "# index 0: the stance sole of each step (closed polygons x y)\n"
    << "# index 1: the step numbers, at their stance soles' centres (x y k)\n"
    << "# index 2: the swing sole at the first lift-off and the last touch-down (polygons)\n"
    << "# index 3: the ZMP path of each step (x y, one block per step)\n"
    << "# index 4: the guaranteed ZMP box of each certificate interval (polygons; unbounded "
       "boxes left out)\n";
  const Json& steps = scene["steps"];
  for (const auto& s : steps) polygon(d, s["stance_sole"]);
  end_block(d, steps.empty());
  int k = 1;
  for (const auto& s : steps) {
    double x = 0.0, y = 0.0;
    for (const auto& c : s["stance_sole"]) x += c[0].get<double>(), y += c[1].get<double>();
    const double n = std::max<double>(1.0, static_cast<double>(s["stance_sole"].size()));
    d << exact(x / n) << " " << exact(y / n) << " " << k++ << "\n";
  }
  end_block(d, steps.empty());
  if (!steps.empty()) {
    polygon(d, corner_points(steps.front()["frames"]["swing"].front()));
    polygon(d, corner_points(steps.back()["frames"]["swing"].back()));
  }
  end_block(d, steps.empty());
  for (const auto& s : steps) {
    for (const auto& z : s["frames"]["zmp"])
      d << exact(z[0].get<double>()) << " " << exact(z[1].get<double>()) << "\n";
    d << "\n";
  }
  end_block(d, steps.empty());
  bool any = false;
  for (const auto& s : steps)
    if (s.contains("boxes"))
      for (const auto& b : s["boxes"]["items"])
        if (!b["corners"].is_null()) polygon(d, b["corners"]), any = true;
  end_block(d, !any);
  return d.str();
}

/// A margin as drawn: one that is not a number (a row that could not be bounded) is broken, and
/// drawn as the most negative there is; infinities are clamped (clamp_for_plot).
double plotted(double margin) {
  return clamp_for_plot(std::isnan(margin) ? -std::numeric_limits<double>::infinity() : margin);
}

std::string margins_data(const std::vector<std::vector<Tightest>>& m) {
  std::ostringstream d;
  d << "# The smallest margin (limit - guaranteed bound over the whole step) of each family of "
       "rows, per step (safeplan experiment walk-map).\n";
  for (int f = 0; f < kFamilyCount; ++f)
    d << "# index " << f << ": " << kFamilies[f].label << " (" << kFamilies[f].unit
      << "): step margin\n";
  for (int f = 0; f < kFamilyCount; ++f) {
    bool any = false;
    for (size_t k = 0; k < m.size(); ++k)
      if (m[k][static_cast<size_t>(f)].present)
        d << k + 1 << " " << exact(plotted(m[k][static_cast<size_t>(f)].margin)) << "\n",
            any = true;
    end_block(d, !any);
  }
  return d.str();
}

std::string map_script(const std::string& name, const Json& scene) {
  std::ostringstream g;
  g << gnuplot_preamble(name, "The walk seen from above", "safeplan experiment walk-map")
    << "set size ratio -1\nset grid lc rgb \"#e0e0e0\"\n"
    << "set xlabel \"x (m), forward\"\nset ylabel \"y (m), to the left\"\n"
    << "set key outside bottom center horizontal maxcols 2 font \",9\"\n"
    << "set offsets 0.03, 0.03, 0.03, 0.03\n"
    << "do for [term = 1:2] {\n"
    << gnuplot_terminals(name, "900,700") << "  set title \""
    << gnuplot_literal(std::to_string(scene["steps"].size()) + " steps, " +
                       fixed(scene["duration"].get<double>(), 3) +
                       " s: stance soles, ZMP and "
                       "its guaranteed boxes")
    << "\" noenhanced\n"
    << "  plot data index 0 with filledcurves closed fs transparent solid 0.2 lc rgb "
       "\"#7f7f7f\" title \"stance sole of each step\", \\\n"
    << "       data index 0 with lines lc rgb \"#555555\" notitle, \\\n"
    << "       data index 2 with lines dt 2 lw 1.5 lc rgb \"#2ca02c\" title \"swing sole at the "
       "first lift-off and the last touch-down\", \\\n"
    << "       data index 4 with lines lc rgb \"#d62728\" title \"guaranteed ZMP box per "
       "certificate interval\", \\\n"
    << "       data index 3 with lines lw 2 lc rgb \"#1f4e9c\" title \"ZMP path\", \\\n"
    << "       data index 1 using 1:2:3 with labels font \",11\" notitle\n"
    << "  set output\n}\n";
  return g.str();
}

std::string margins_script(const std::string& name, const std::vector<std::vector<Tightest>>& m) {
  std::vector<int> drawn;
  for (int f = 0; f < kFamilyCount; ++f)
    for (const auto& step : m)
      if (step[static_cast<size_t>(f)].present) {
        drawn.push_back(f);
        break;
      }
  const int cols = std::min<int>(4, std::max<int>(1, static_cast<int>(drawn.size())));
  const int rows = (static_cast<int>(drawn.size()) + cols - 1) / cols;
  std::ostringstream g;
  g << gnuplot_preamble(name, "The smallest margin of each family of rows, per step",
                        "safeplan experiment walk-map")
    << "set style fill solid 0.7 border lc rgb \"#333333\"\nset boxwidth 0.6\n"
    << "set grid ytics lc rgb \"#e0e0e0\"\nset xtics 1\nset xlabel \"step\"\n"
    << "set format y \"%.2g\"\n"
    << "set xrange [0.4:" << m.size() << ".6]\n"
    << "do for [term = 1:2] {\n"
    << gnuplot_terminals(name, std::to_string(300 * cols) + "," + std::to_string(260 * rows + 40))
    << "  set multiplot layout " << rows << "," << cols
    << " title \"Smallest margin per step (limit - guaranteed bound over the whole step; "
       "red: broken)\" font \",11\"\n";
  for (const int f : drawn) {
    // The bars start at zero, whichever side their ends are on; equal bars get a range too.
    double lo = 0.0, hi = 0.0;
    bool unbounded = false;  // a bar beyond the range: clipped, so the range shows its sign
    for (const auto& step : m)
      if (const Tightest& t = step[static_cast<size_t>(f)]; t.present) {
        if (std::isfinite(t.margin))
          lo = std::min(lo, t.margin), hi = std::max(hi, t.margin);
        else
          unbounded = unbounded || !(t.margin > 0.0);
      }
    if (!(hi > lo)) hi = lo + 1.0;
    if (unbounded) lo = std::min(lo, -hi);
    g << "  set yrange [" << num(lo * 1.1) << ":" << num(hi * 1.1) << "]\n";
    g << "  set title \"" << gnuplot_literal(kFamilies[f].label) << " (" << kFamilies[f].unit
      << ")\" noenhanced\n"
      << "  plot data index " << f << " using 1:($2 >= 0 ? $2 : NaN) with boxes lc rgb "
      << "\"#1f4e9c\" notitle, data index " << f
      << " using 1:($2 < 0 ? $2 : NaN) with boxes lc rgb \"#d62728\" notitle\n";
  }
  g << "  unset multiplot\n  set output\n}\n";
  return g.str();
}

std::string notes(const ViewInput& input, const Json& scene,
                  const std::vector<std::vector<Tightest>>& m, int splits) {
  std::ostringstream md;
  md << "# " << input.file << ": " << (input.walk ? "a walk of " : "") << m.size()
     << (m.size() == 1 ? " step, " : " steps, ") << fixed(input.duration(), 3) << " s\n\n"
     << "Smallest margin of each family of rows over each whole step (limit - guaranteed "
        "bound, "
     << splits
     << " sub-intervals, recomputed from the file's rows), and the row that sets it:\n\n| rows |";
  for (size_t k = 0; k < m.size(); ++k)
    md << " step " << k + 1 << " (" << scene["steps"][k]["root"].get<std::string>() << ") |";
  md << "\n|---|";
  for (size_t k = 0; k < m.size(); ++k) md << "---|";
  md << "\n";
  bool kept = true;
  for (int f = 0; f < kFamilyCount; ++f) {
    bool any = false;
    for (const auto& step : m) any = any || step[static_cast<size_t>(f)].present;
    if (!any) continue;
    md << "| " << kFamilies[f].label << " (" << kFamilies[f].unit << ") |";
    for (const auto& step : m) {
      const Tightest& t = step[static_cast<size_t>(f)];
      if (!t.present) {
        md << " - |";
        continue;
      }
      kept = kept && t.margin >= 0.0;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3g", t.margin);
      md << " " << buf << " (" << t.row << ") |";
    }
    md << "\n";
  }
  md << "\n"
     << (kept ? "Every row is kept over every step."
              : "**A row is broken** (a negative margin): this motion is not safe.")
     << "\n";
  return md.str();
}

}  // namespace

int run_walk_map(const WalkMapOptions& o, std::ostream& out) {
  check_output_name(o.name);
  if (o.output_dir.empty()) throw UserError("walk-map: expected the output directory (-o DIR)");
  if (o.settings.samples < 2) throw UserError("--samples: expected at least 2 per step");
  if (o.settings.box_splits < 1) throw UserError("--box-splits: expected at least 1");
  if (o.splits < 1) throw UserError("--splits: expected at least 1");
  const ViewInput input = read_view_input(o.input, KernelNeeds{true});
  const Json scene = view_scene(input, o.settings);
  const auto m = margins(input, o.splits);
  const std::string md = notes(input, scene, m, o.splits);
  out << md;
  const std::string margins_name = o.name + "_margins";
  write_outputs(
      o.output_dir,
      {{o.name + ".dat", map_data(scene)},
       {margins_name + ".dat", margins_data(m)},
       {o.name + ".md", md}},
      {{o.name, map_script(o.name, scene)}, {margins_name, margins_script(margins_name, m)}});
  out << "wrote " << o.output_dir << "/" << o.name << ".{dat,md,gp,png,svg} and " << margins_name
      << ".{dat,gp,png,svg}\n";
  return 0;
}

}  // namespace safemotion::experiments
