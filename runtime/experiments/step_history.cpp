#include "runtime/experiments/step_history.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "frontend/errors.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/experiments/experiment_files.hpp"
#include "runtime/experiments/step_history_plan.hpp"

namespace safemotion::experiments {
namespace step_history {

double beyond(const Range& r, double lo, double hi) {
  if (std::isnan(lo) || std::isnan(hi)) return kInf;
  double b = -kInf;
  if (std::isfinite(r.lo)) b = std::max(b, r.lo - lo);
  if (std::isfinite(r.hi)) b = std::max(b, hi - r.hi);
  return b;
}

const Sample& worst_sample(const std::vector<Sample>& samples, const Plan& plan, Quantity q) {
  const Sample* w = &samples.front();
  for (const Sample& x : samples)
    if (beyond(plan.limits[q], x.v[q], x.v[q]) > beyond(plan.limits[q], w->v[q], w->v[q])) w = &x;
  return *w;
}

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

/// What the panels are made of, as affine functions of the signals: the file's swing_clearance
/// rows (g = -height of each corner), then f_z, f_x and the ZMP x; and the signal numbers of the
/// ground wrench's f_z, f_x and n_y.
struct Functions {
  std::vector<Affine> gs;
  size_t corners = 0;
  int fz = 0, fx = 0, ny = 0;
};
enum : size_t { kFz, kFx, kZmpX };  // after the corners

// The friction ratio: with f_z <= 0 the ground does not push and there is no ratio (+inf, or an
// unbounded enclosure: nothing is proved).
double ratio(double fx, double fz) { return fz > 0.0 ? std::fabs(fx) / fz : kInf; }
Interval ratio(Interval fx, Interval fz) { return fz.lo > 0.0 ? abs(fx) / fz : Interval::entire(); }

/// The quantities at a point from the values G of the functions.
Sample point_quantities(const std::vector<double>& g, size_t corners, double s, double duration) {
  Sample x;
  x.s = s;
  x.t = s * duration;
  x.v[kCorner] = kInf;
  for (size_t c = 0; c < corners; ++c)
    if (-g[c] < x.v[kCorner]) x.v[kCorner] = -g[c], x.corner = static_cast<int>(c);
  x.v[kNormal] = g[corners + kFz];
  x.fx = g[corners + kFx];
  x.v[kFriction] = ratio(x.fx, x.v[kNormal]);
  x.v[kZmp] = g[corners + kZmpX];
  return x;
}

/// The lowest corner's enclosure from the functions' enclosures E: every corner's height lies in
/// -E_c, so their minimum lies in the interval minimum of those.
Interval lowest_corner(const std::vector<Bound>& e, size_t corners) {
  Interval lowest = -e[0].enclosure;
  for (size_t c = 1; c < corners; ++c) lowest = min(lowest, -e[c].enclosure);
  return lowest;
}

std::vector<Sample> sample(const ExperimentTrajectory& t, const Functions& f,
                           const std::vector<double>& ss) {
  std::vector<Sample> out;
  std::vector<double> g(f.gs.size());
  for (double s : ss) {
    const std::vector<double> v = signals_at(t, s);
    for (size_t i = 0; i < g.size(); ++i) g[i] = evaluate_affine(f.gs[i], v);
    out.push_back(point_quantities(g, f.corners, s, t.doc.trajectory.duration()));
  }
  return out;
}

std::string unit(Quantity q) { return *kText[q].unit ? std::string(" ") + kText[q].unit : ""; }
std::string value(Quantity q, double v) { return fixed(v, kText[q].digits) + unit(q); }
/// "10.5 N beyond" or "4.3e-06 N inside" for a distance B beyond a limit (beyond()).
std::string margin(Quantity q, double b) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", std::fabs(b));
  return buf + unit(q) + (b > 0.0 ? " beyond" : " inside");
}

/// The file's functions and limits; UserError unless it is a physical step on a sagittal chain.
Functions functions_and_limits(const ExperimentTrajectory& t, Plan& p) {
  const auto refuse = [&](const std::string& key, const std::string& expected) {
    throw UserError(describe(t.file, key, expected, "none",
                             "step-history draws a physical step, e.g. a plan of "
                             "models/hoap3/step5cm_physical.yaml"));
  };
  const KernelSet& k = *t.mk.kernels;
  if (k.layout.zmp_count >= 2) refuse("model.plane", "a sagittal chain (plane: sagittal)");
  Functions f;
  Range& corner = p.limits[kCorner];
  for (const Constraint& c : t.constraints) {
    if (starts_with(c.name, "swing_clearance[")) {
      f.gs.push_back(c.g);
      p.corner_rows.push_back(c.name);
      corner.lo = std::isfinite(corner.lo) ? std::max(corner.lo, -c.limit) : -c.limit;
    }
    if (starts_with(c.name, "swing_lift[")) p.lift = -c.limit, p.lift_at = *c.at;
    if (c.name == "normal_force_min") p.limits[kNormal].lo = -c.limit;
  }
  f.corners = f.gs.size();
  if (f.corners == 0) refuse("problem.swing.sole", "a swing sole (its swing_clearance rows)");
  if (!std::isfinite(p.limits[kNormal].lo))
    refuse("problem.contact", "a normal-force minimum (the normal_force_min row)");
  if (!t.options.friction) refuse("problem.contact.friction", "a friction coefficient");
  if (!t.zmp_x) refuse("problem.contact.sole", "a stance sole (or problem.zmp.x)");
  const int n = t.mk.model.nq();
  f.fx = signal_output(n, k.layout.base_wrench);
  f.fz = f.fx + 2;
  f.ny = f.fx + 4;
  f.gs.push_back({{{f.fz, 1.0}}, 0.0});
  f.gs.push_back({{{f.fx, 1.0}}, 0.0});
  f.gs.push_back({{{zmp_signal(t), 1.0}}, 0.0});

  const double weight = t.mk.model.total_mass() * t.mk.model.gravity;
  corner.lo_text = corner.lo == 0.0 ? "ground: z = 0" : "clearance z = " + num(corner.lo) + " m";
  Range& normal = p.limits[kNormal];
  normal.lo_text = "minimum " + fixed(normal.lo, 2) +
                   " N = " + fixed(100.0 * normal.lo / weight, 1) + " % of the weight";
  p.limits[kFriction].hi = *t.options.friction;
  p.limits[kFriction].hi_text = "mu = " + num(*t.options.friction);
  p.limits[kZmp] = {t.zmp_x->first, t.zmp_x->second, "heel " + num(t.zmp_x->first) + " m",
                    "toe " + num(t.zmp_x->second) + " m"};
  return f;
}

/// A guaranteed upper bound of max_i N_i(s) / f_z(s) over [s0, s1], where f_z > 0 there (signal
/// FZ): the least a for which the bounder proves every N_i - a f_z <= 0, found by bisection
/// between START (a value it cannot be below, e.g. a sampled one) and the sound upper bound
/// UPPER (+inf: unknown). This is how the ratio-free rows bound a ratio (zmp_x_max is
/// -n_y - x_max f_z <= 0, friction_x_max f_x - mu f_z <= 0), keeping the correlation between N
/// and f_z that the quotient of their separate enclosures loses. Every a returned is proved (or
/// is UPPER); the bisection only tightens it, to 1e-6 of its size.
double ratio_upper(IntervalBounder& bounder, const std::vector<Affine>& numerators, int fz,
                   double s0, double s1, const BoundSettings& settings, double start,
                   double upper) {
  const auto proved = [&](double a) {
    std::vector<Affine> gs = numerators;
    for (Affine& g : gs) g.terms.push_back({fz, -a});  // exactly N - a f_z: no rounding
    for (const Bound& b : bounder.uniform(gs, s0, s1, settings))
      if (!(b.enclosure.hi <= 0.0)) return false;
    return true;
  };
  double lo = std::min(start, upper), hi = upper;
  if (!std::isfinite(lo)) return upper;
  // Without a finite upper bound, step away from START until one is proved.
  for (double step = 1e-3 * (1.0 + std::fabs(lo)); !std::isfinite(hi) && step < 1e9; step *= 8)
    if (proved(lo + step)) hi = lo + step;
  if (!std::isfinite(hi)) return upper;
  for (int i = 0; i < 60 && hi - lo > 1e-6 * (1e-3 + std::fabs(hi)); ++i) {
    const double mid = lo + 0.5 * (hi - lo);
    (proved(mid) ? hi : lo) = mid;
  }
  return hi;
}

/// The sampled range of Q over [s0, s1] (empty when no sample lies there).
Interval sampled(const std::vector<Sample>& dense, Quantity q, double s0, double s1) {
  Interval r = Interval::empty();
  for (const Sample& x : dense)
    if (x.s >= s0 && x.s <= s1 && std::isfinite(x.v[q])) r = hull(r, Interval(x.v[q]));
  return r;
}

/// The guaranteed box of each quantity over [x.s0, x.s1]. The friction ratio and the ZMP are
/// bounded twice, from separate enclosures (|[f_x]| / [f_z], the kernel's ZMP output) and as the
/// rows bound them (ratio_upper); both are sound, so the box is their intersection.
void enclose(Box& x, IntervalBounder& bounder, const Functions& f, const BoundSettings& settings,
             const std::vector<Sample>& dense) {
  const std::vector<Bound> e = bounder.uniform(f.gs, x.s0, x.s1, settings);
  x.v[kCorner] = lowest_corner(e, f.corners);
  x.v[kNormal] = e[f.corners + kFz].enclosure;
  x.v[kFriction] = ratio(e[f.corners + kFx].enclosure, x.v[kNormal]);
  x.v[kZmp] = e[f.corners + kZmpX].enclosure;
  if (!(x.v[kNormal].lo > 0.0)) return;  // no ratio is defined, nothing more is proved
  const auto tighten = [&](Interval& box, double lo, double hi) {
    box = intersect(box, Interval(lo, hi));
    if (is_empty(box)) throw InternalError("step-history: disjoint sound enclosures of a ratio");
  };
  const Affine fx{{{f.fx, 1.0}}, 0.0}, minus_fx{{{f.fx, -1.0}}, 0.0};
  const Affine ny{{{f.ny, 1.0}}, 0.0}, minus_ny{{{f.ny, -1.0}}, 0.0};
  const Interval r = sampled(dense, kFriction, x.s0, x.s1), z = sampled(dense, kZmp, x.s0, x.s1);
  Interval& friction = x.v[kFriction];
  tighten(friction, friction.lo,
          ratio_upper(bounder, {fx, minus_fx}, f.fz, x.s0, x.s1, settings,
                      is_empty(r) ? friction.lo : r.hi, friction.hi));
  // ZMP x = -n_y / f_z: its upper bound bounds -n_y / f_z, its lower bound minus that of n_y / f_z.
  Interval& zmp = x.v[kZmp];
  const double zmp_hi = ratio_upper(bounder, {minus_ny}, f.fz, x.s0, x.s1, settings,
                                    is_empty(z) ? zmp.lo : z.hi, zmp.hi);
  const double zmp_lo = -ratio_upper(bounder, {ny}, f.fz, x.s0, x.s1, settings,
                                     is_empty(z) ? -zmp.hi : -z.lo, -zmp.lo);
  tighten(zmp, zmp_lo, zmp_hi);
}

Plan load_plan(const std::string& file, bool safe, const StepHistoryOptions& o) {
  const ExperimentTrajectory t = load_experiment_trajectory(file);
  Plan p;
  p.safe = safe;
  p.file = file;
  p.duration = t.doc.trajectory.duration();
  const Functions f = functions_and_limits(t, p);
  p.dense = sample(t, f, dense_points(o.samples));
  p.at_lift = sample(t, f, {p.lift_at})[0];
  if (!safe) {
    const int n = o.grid > 0 ? o.grid : method_int(t, "grid", 0);
    p.nodes = sample(t, f, classical_grid(n));
    p.setting = "N = " + std::to_string(n) + " grid points";
    return p;
  }
  const IntervalSetting b = interval_setting(t, o.intervals, o.splits, o.form, o.order);
  p.setting = b.label;
  const InputEnclosures inputs(t.doc.trajectory);
  IntervalBounder bounder(*t.mk.kernels, inputs);
  for (int i = 0; i < b.intervals; ++i) {
    Box x;
    x.s0 = split_point(0.0, 1.0, i, b.intervals);
    x.s1 = split_point(0.0, 1.0, i + 1, b.intervals);
    x.t0 = x.s0 * p.duration;
    x.t1 = x.s1 * p.duration;
    enclose(x, bounder, f, b.settings, p.dense);
    p.boxes.push_back(x);
  }
  // The lift instant as the certificate bounds it (certify.cpp): the natural form over [at, at].
  BoundSettings point;
  const std::vector<Affine> corners(f.gs.begin(), f.gs.begin() + f.corners);
  p.lift_enclosure =
      lowest_corner(bounder.uniform(corners, p.lift_at, p.lift_at, point), f.corners);
  return p;
}

/// The row a worst sample X of quantity Q is nearest to breaking (or breaks).
std::string row_of(const Plan& p, Quantity q, const Sample& x) {
  switch (q) {
    case kCorner:
      return p.corner_rows[x.corner];
    case kNormal:
      return "normal_force_min";
    case kFriction:
      return x.fx >= 0.0 ? "friction_x_max" : "friction_x_min";
    default:
      return x.v[q] - p.limits[q].hi > p.limits[q].lo - x.v[q] ? "zmp_x_max" : "zmp_x_min";
  }
}

std::string where(const Sample& x) {
  return "s = " + fixed(x.s, 4) + ", t = " + fixed(x.t, 4) + " s";
}

std::string limit_text(const Range& r, Quantity q) {
  if (std::isfinite(r.lo) && std::isfinite(r.hi))
    return "[" + fixed(r.lo, kText[q].digits) + ", " + fixed(r.hi, kText[q].digits) + "]" + unit(q);
  return std::isfinite(r.lo) ? ">= " + value(q, r.lo) : "<= " + value(q, r.hi);
}

/// One table row per quantity, and one for the lift instant.
void plan_rows(std::ostream& m, const Plan& p) {
  const std::string plan = p.safe ? "safe" : "classical";
  for (int qi = 0; qi < kQuantities; ++qi) {
    const auto q = static_cast<Quantity>(qi);
    const Range& r = p.limits[q];
    const Sample& w = worst_sample(p.dense, p, q);
    const double dense = beyond(r, w.v[q], w.v[q]);
    std::string at, verdict;
    if (!p.safe) {
      const Sample& n = worst_sample(p.nodes, p, q);
      const double node = beyond(r, n.v[q], n.v[q]);
      at = "worst node " + value(q, n.v[q]) + " at " + where(n) + ", " + margin(q, node);
      verdict = dense <= 0.0 ? "holds"
                : node <= 0.0
                    ? "**broken between the nodes**, holds at all " + std::to_string(p.nodes.size())
                    : "broken, at a node too";
    } else {
      Interval hull = Interval::empty();
      double worst = -kInf;
      size_t box = 0;
      for (size_t i = 0; i < p.boxes.size(); ++i) {
        hull = safemotion::hull(hull, p.boxes[i].v[q]);
        const double b = beyond(r, p.boxes[i].v[q].lo, p.boxes[i].v[q].hi);
        if (b > worst) worst = b, box = i;
      }
      at = "boxes' hull [" + fixed(hull.lo, kText[q].digits) + ", " +
           fixed(hull.hi, kText[q].digits) + "]" + unit(q) + ", interval " +
           std::to_string(box + 1) + " of " + std::to_string(p.boxes.size()) + ": " +
           margin(q, worst);
      verdict = worst <= 0.0 ? "certified by the boxes" : "not proved by these boxes";
      if (dense > 0.0) verdict += "; broken (dense)";
    }
    std::string name = kText[q].name;  // its |f_x| would end a table cell
    for (size_t i = name.find('|'); i != std::string::npos; i = name.find('|', i + 2))
      name.insert(i, "\\");
    m << "| " << plan << " | " << name << " | " << limit_text(r, q) << " | " << value(q, w.v[q])
      << " at " << where(w) << ": " << row_of(p, q, w) << ", " << margin(q, dense) << " | " << at
      << " | " << verdict << " |\n";
  }
  if (!p.lift) return;
  const double lifted = p.at_lift.v[kCorner];
  m << "| " << plan << " | lowest corner at the lift instant | >= " << value(kCorner, *p.lift)
    << " at s = " << num(p.lift_at) << " | " << value(kCorner, lifted) << " at " << where(p.at_lift)
    << ": swing_lift[" << p.at_lift.corner << "] | "
    << (p.safe ? "guaranteed [" + fixed(p.lift_enclosure.lo, 6) + ", " +
                     fixed(p.lift_enclosure.hi, 6) + "] m"
               : std::string("imposed at that instant"))
    << " | "
    << (p.safe ? (p.lift_enclosure.lo >= *p.lift ? "certified" : "not proved")
               : (lifted >= *p.lift ? "holds" : "broken"))
    << " |\n";
}

std::string notes(const std::vector<Plan>& plans, const StepHistoryOptions& o) {
  std::ostringstream m;
  m << "<!-- written by `safeplan experiment step-history`; do not edit -->\n\n"
    << "Each quantity against its file's limit, over " << o.samples
    << " dense samples (worst: the sample furthest beyond the limit, or nearest to it; the row "
       "it is nearest to breaking), at the classical grid nodes, and over the safe plan's "
       "guaranteed boxes.\n\n"
    << "Plans: ";
  for (const Plan& p : plans)
    m << (p.safe ? "safe" : "classical") << " `" << p.file << "` (" << p.setting
      << ", T = " << fixed(p.duration, 4) << " s)" << (&p == &plans.back() ? ".\n\n" : "; ");
  m << "| plan | quantity | limit | worst, dense | grid nodes / boxes | verdict |\n"
    << "|---|---|---|---|---|---|\n";
  for (const Plan& p : plans) plan_rows(m, p);
  return m.str();
}

std::string data_file(const std::vector<Plan>& plans) {
  std::ostringstream d;
  d << "# safemotion: the physical step's conditions over time (safeplan experiment "
       "step-history)\n"
    << "# blocks per plan, in order: the dense samples, then the classical grid nodes (both: t s "
       "corner_z f_z f_x ratio zmp_x corner) or the safe interval enclosures (t0 t1 s0 s1, then "
       "lo hi of corner_z f_z ratio zmp_x)\n"
    << "# t in seconds, s normalised time; corner_z: the lowest swing-sole corner's height (m), "
       "corner its index; f_z, f_x: the ground's force on the stance sole (N); ratio = |f_x| / "
       "f_z; zmp_x (m); unbounded enclosure ends are written as +-1e6, a ratio without contact "
       "as NaN\n";
  const auto samples = [&](const std::vector<Sample>& xs) {
    d << "# columns: t s corner_z f_z f_x ratio zmp_x corner\n";
    for (const Sample& x : xs)
      d << exact(x.t) << " " << exact(x.s) << " " << exact(x.v[kCorner]) << " "
        << exact(x.v[kNormal]) << " " << exact(x.fx) << " " << exact(x.v[kFriction]) << " "
        << exact(x.v[kZmp]) << " " << x.corner << "\n";
    d << "\n\n";
  };
  for (const Plan& p : plans) {
    d << "# " << (p.safe ? "safe" : "classical") << " plan " << p.file
      << ", T = " << num(p.duration) << " s, " << p.setting << "\n";
    samples(p.dense);
    if (!p.safe) {
      samples(p.nodes);
      continue;
    }
    d << "# columns: t0 t1 s0 s1 corner_z_lo corner_z_hi f_z_lo f_z_hi ratio_lo ratio_hi "
         "zmp_x_lo zmp_x_hi\n";
    for (const Box& b : p.boxes) {
      d << exact(b.t0) << " " << exact(b.t1) << " " << exact(b.s0) << " " << exact(b.s1);
      for (const Interval& e : b.v)
        d << " " << exact(clamp_for_plot(e.lo)) << " " << exact(clamp_for_plot(e.hi));
      d << "\n";
    }
    d << "\n\n";
  }
  return d.str();
}

}  // namespace
}  // namespace step_history

int run_step_history(const StepHistoryOptions& o, std::ostream& out) {
  using namespace step_history;
  check_output_name(o.name);
  if (o.classical.empty() && o.safe.empty())
    throw UserError("step-history: expected --classical TRAJ and/or --safe TRAJ, got neither");
  if (o.samples < 2)
    throw UserError("--samples: expected at least 2, got " + std::to_string(o.samples));
  std::vector<Plan> plans;
  if (!o.classical.empty()) plans.push_back(load_plan(o.classical, false, o));
  if (!o.safe.empty()) plans.push_back(load_plan(o.safe, true, o));
  const std::string md = notes(plans, o);
  out << md;
  if (!o.output_dir.empty()) {
    write_outputs(o.output_dir, {{o.name + ".dat", data_file(plans)}, {o.name + ".md", md}},
                  {{o.name, plot_script(plans, o.name, o.samples)}});
    out << "wrote " << o.output_dir << "/" << o.name << ".{dat,md,gp,png,svg}\n";
  }
  return 0;
}

}  // namespace safemotion::experiments
