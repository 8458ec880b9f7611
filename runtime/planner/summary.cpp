#include "runtime/planner/summary.hpp"

#include <cstdio>
#include <sstream>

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

}  // namespace

std::string plan_summary(const Problem& problem, const PlanResult& r) {
  std::ostringstream out;
  out << "  problem     " << problem.source << " (" << method_line(problem) << ")\n";
  out << "  solver      " << r.solve.status << ", " << r.solve.iterations << " iterations, "
      << format("%.3f", r.solve.seconds) << " s\n";
  if (!r.document) return out.str();
  const Trajectory& t = r.document->trajectory;
  out << "  duration    " << format("%.6f", t.duration()) << " s\n";
  out << "  cost        " << format("%.6g", r.solve.cost)
      << (problem.cost == CostKind::Time ? " s" : " (N m)^2 s") << "\n";
  if (r.certificate) {
    const Certificate& c = *r.certificate;
    const CertificateEntry* worst = nullptr;
    for (const CertificateEntry& e : c.entries)
      if (!worst || !(e.margin() >= worst->margin())) worst = &e;
    out << "  certified   " << (r.certified ? "yes" : "no");
    if (!r.certified && !c.failure.empty()) out << " (" << c.failure << ")";
    out << "\n";
    if (worst)
      out << "  worst margin " << format("%.3g", worst->margin()) << " ("
          << r.constraints[worst->constraint].name << ", interval " << worst->interval + 1 << " of "
          << c.settings.intervals << ")\n";
  }
  if (r.dense)
    out << "  dense check " << r.dense->samples << " samples, "
        << (r.dense->violated ? "VIOLATED" : "no violation") << "\n";
  return out.str();
}

}  // namespace safemotion::planner
