#include "runtime/planner/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "frontend/mirror_pairs.hpp"

namespace safemotion::planner {
namespace {

std::string format(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

std::string method_line(const Problem& p) {
  const Discretisation& d = p.discretisation;
  std::string line = p.cost == CostKind::Time ? "time-minimum, " : "energy-minimum, ";
  if (d.method == MethodKind::Classical)
    return line + "classical grid of " + std::to_string(d.grid);
  line += "safe, " + std::to_string(d.intervals) + " intervals, " + d.form;
  if (d.form == "taylor") line += " order " + std::to_string(d.order);
  if (d.tol > 0.0) return line + ", adaptive to " + format("%g", d.tol);
  return line + ", N_b = " + std::to_string(d.splits);
}

// Margins in different units (rad, N m, m, N) compared on one scale: relative to the limit
// where it is larger than 1, absolute below (limits of 0, such as the ratio-free ZMP rows).
// NaN (an empty or undefined bound) counts as the worst margin of all.
double relative(double margin, double limit) {
  const double r = margin / std::max(1.0, std::abs(limit));
  return std::isnan(r) ? -std::numeric_limits<double>::infinity() : r;
}

std::string dense_line(const PlanResult& r, double duration) {
  const DenseCheck& d = *r.dense;
  std::string line = std::to_string(d.samples) + " samples, ";
  if (!d.violated) return line + "no violation";
  size_t worst = 0;
  for (size_t i = 0; i < d.items.size(); ++i) {
    const double lim = r.constraints[i].limit, wl = r.constraints[worst].limit;
    if (relative(lim - d.items[i].worst, lim) < relative(wl - d.items[worst].worst, wl)) worst = i;
  }
  const Constraint& c = r.constraints[worst];
  const DenseCheck::Item& it = d.items[worst];
  return line + "VIOLATED: worst " + c.name + " = " + format("%.6g", it.worst) + " > " +
         format("%.6g", c.limit) + " at s = " + format("%.4f", it.at) +
         " (t = " + format("%.4g", it.at * duration) + " s)";
}

/// The joint pairs of a mirrored or periodic step, on one line; "(-)" marks a pair whose values
/// change sign in the mirror image (roll and yaw joints).
std::string mirror_line(const TrajectoryDocument& doc, const MirrorPairing& p) {
  const std::vector<std::string>& joints = doc.model.joints;
  if (p.partner.size() != joints.size() || p.sign.size() != joints.size()) return "";
  std::string line, itself;
  for (size_t i = 0; i < joints.size(); ++i) {
    const size_t j = static_cast<size_t>(p.partner[i]);
    if (j == i) itself += (itself.empty() ? "" : ", ") + joints[i] + (p.sign[i] < 0 ? " (-)" : "");
    if (j <= i) continue;
    line += (line.empty() ? "" : ", ") + joints[i] + " <-> " + joints[j] +
            (p.sign[i] < 0 ? " (-)" : "") + (p.how[i] == "map" ? " (map)" : "");
  }
  if (!itself.empty()) line += (line.empty() ? "" : "; ") + std::string("itself: ") + itself;
  return line;
}

/// "compiled in 2.91 s (kernels 2.80 s, taylor 1.80 s, side by side)" or "loaded from the
/// cache in 0.012 s": the kernels' own time, which the solver's does not include.
std::string kernels_line(const KernelOrigin& o) {
  bool compiled = false;
  std::string parts;
  for (const KernelOrigin::Part& p : o.parts) {
    compiled = compiled || !p.from_cache;
    parts += (parts.empty() ? "" : ", ") + p.name + " " +
             (p.from_cache ? "from the cache" : format("%.2f", p.compile_seconds) + " s");
  }
  if (o.parts.empty()) return "just in time, already loaded by this process";
  return "just in time, " +
         std::string(compiled ? "compiled in " + format("%.2f", o.seconds) + " s (" + parts +
                                    (o.parts.size() > 1 ? ", side by side)" : ")")
                              : "loaded from the cache in " + format("%.3f", o.seconds) + " s") +
         "; not in the solver's time";
}

}  // namespace

std::string plan_summary(const Problem& problem, const PlanResult& r) {
  std::ostringstream out;
  out << "  problem     " << problem.source << " (" << method_line(problem) << ")\n";
  if (!r.kernels.linked) out << "  kernels     " << kernels_line(r.kernels) << "\n";
  // A restart (solver.restarts) adds its iterations: say so, or "2000 iterations" of a
  // 1000-iteration limit reads as a bug.
  out << "  solver      " << r.solve.status << ", " << r.solve.iterations << " iterations"
      << (r.solve.restarts > 0
              ? " in " + std::to_string(r.solve.restarts + 1) + " starts (solver.restarts)"
              : std::string())
      << ", " << format("%.3f", r.solve.seconds) << " s\n";
  if (r.classical_start)
    out << "  start       classical grid of " << problem.discretisation.grid << ": "
        << r.classical_start->status << ", " << r.classical_start->iterations << " iterations, "
        << format("%.3f", r.classical_start->seconds) << " s"
        << (r.classical_start->converged ? "" : " (not used: the safe solve starts from the guess)")
        << "\n";
  if (!r.document) {
    if (!r.failed_violations.empty())
      out << "  violated    at the solver's last point (dense check, boundary equalities):\n";
    for (const PlanResult::Violation& v : r.failed_violations)
      out << "              " << v.constraint << " by " << format("%.4g", v.excess)
          << " at s = " << format("%.4f", v.s) << " (t = " << format("%.4g", v.t) << " s)\n";
    return out.str();
  }
  if (problem.cyclic != CyclicMode::None)
    out << "  mirror      " << mirror_line(*r.document, r.boundary.mirror) << "\n";
  const Trajectory& t = r.document->trajectory;
  out << "  duration    " << format("%.6f", t.duration()) << " s\n";
  out << "  cost        " << format("%.6g", r.solve.cost)
      << (problem.cost == CostKind::Time ? " s" : " (N m)^2 s") << "\n";
  if (r.certificate) {
    const Certificate& c = *r.certificate;
    const CertificateEntry* worst = nullptr;
    for (const CertificateEntry& e : c.entries)
      if (!worst || relative(e.margin(), e.limit) < relative(worst->margin(), worst->limit))
        worst = &e;
    out << "  certified   " << (r.certified ? "yes" : "no");
    if (!r.certified && !c.failure.empty()) out << " (" << c.failure << ")";
    out << "\n";
    if (worst)
      out << "  worst margin " << format("%.3g", worst->margin()) << " ("
          << r.constraints[worst->constraint].name << ", "
          << (worst->interval < 0 ? "at s = " + format("%.3g", worst->s0)
                                  : "interval " + std::to_string(worst->interval + 1) + " of " +
                                        std::to_string(c.settings.intervals))
          << ")\n";
  }
  if (r.dense) out << "  dense check " << dense_line(r, t.duration()) << "\n";
  if (r.figures) out << step_figures_lines(*r.figures, t.duration());
  return out.str();
}

}  // namespace safemotion::planner
