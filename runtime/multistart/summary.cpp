#include "runtime/multistart/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "frontend/errors.hpp"

namespace safemotion::multistart {
namespace {

using Json = nlohmann::ordered_json;

const char* const kFailureDefinition =
    "the solver did not converge (converged 0: infeasible, max_iterations, failed: ..., error: "
    "..., crashed: ...), or a safe plan converged but is not certified (status not_certified); "
    "the runs `safeplan plan` would exit 1 for";
const char* const kClustering =
    "costs of the runs that did not fail, sorted; a cluster starts at its lowest cost c0 and holds "
    "every cost c <= c0 + resolution * |c0|; shares are of all runs";

// Linear interpolation between order statistics (SORTED non-empty).
double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(at);
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

double percent(long part, long whole) { return whole > 0 ? 100.0 * part / whole : 0.0; }

std::string format(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Enough significant digits to tell clusters RESOLUTION apart, and two more.
std::string cost_text(double cost, double resolution) {
  const int digits = std::clamp(static_cast<int>(std::ceil(-std::log10(resolution))) + 2, 3, 17);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, cost);
  return buf;
}

std::string share_text(long part, long whole) {
  return std::to_string(part) + " (" + format("%.3g", percent(part, whole)) + " %)";
}

std::string method_text(const Json& settings) {
  const Json& d = settings.value("discretisation", Json::object());
  if (settings.value("method", "") == "classical")
    return "classical, a grid of " + std::to_string(d.value("grid", 0)) + " points";
  std::string text = "safe, " + std::to_string(d.value("intervals", 0)) + " intervals";
  if (d.value("tol", 0.0) > 0.0)
    text += " bisected adaptively to " + format("%g", d.value("tol", 0.0));
  else
    text += " x " + std::to_string(d.value("splits", 0)) + " sub-intervals";
  return text + ", " + d.value("form", std::string("natural")) + " form";
}

}  // namespace

Summary summarise(const std::vector<RunRecord>& records, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw UserError(
        describe("--resolution", "(value)", "a relative resolution > 0", format("%g", resolution)));
  Summary s;
  s.resolution = resolution;
  s.runs = static_cast<long>(records.size());
  std::vector<const RunRecord*> good;
  std::vector<double> solve;
  for (const RunRecord& r : records) {
    if (!r.crashed()) solve.push_back(r.solve_seconds);  // a worker that died has no solve time
    s.run_seconds_total += r.run_seconds;
    if (r.converged()) {
      ++s.converged;
      if (r.dense_violation()) ++s.dense_violations;
      if (r.certified) ++s.certified;
    }
    if (r.succeeded() && r.cost) {
      good.push_back(&r);
    } else {
      ++s.failures;
      ++s.failures_by_status[r.succeeded() ? "no cost recorded" : r.status];
    }
  }
  std::sort(good.begin(), good.end(),
            [](const RunRecord* a, const RunRecord* b) { return *a->cost < *b->cost; });
  for (std::size_t i = 0; i < good.size();) {
    const double c0 = *good[i]->cost;
    std::size_t j = i;
    CostCluster c;
    c.low = c0;
    while (j < good.size() && *good[j]->cost <= c0 + resolution * std::fabs(c0)) {
      c.high = *good[j]->cost;
      if (good[j]->dense_violation()) ++c.dense_violations;
      ++j;
    }
    c.runs = static_cast<long>(j - i);
    const std::size_t mid = i + (j - i) / 2;
    c.value = (j - i) % 2 ? *good[mid]->cost : 0.5 * (*good[mid - 1]->cost + *good[mid]->cost);
    s.clusters.push_back(c);
    i = j;
  }
  if (!solve.empty()) {
    std::sort(solve.begin(), solve.end());
    s.solve_median = quantile(solve, 0.5);
    s.solve_q1 = quantile(solve, 0.25);
    s.solve_q3 = quantile(solve, 0.75);
  }
  return s;
}

std::string summary_markdown(const Summary& s, const Json& settings) {
  const std::string cost = settings.value("cost", std::string("?"));
  std::string md = "## Multi-start: " + method_text(settings) + ", " + cost + "-minimum, " +
                   std::to_string(s.runs) + " runs\n\n";
  md += "Problem `" + settings.value("problem_file", std::string("?")) +
        "`; costs clustered at the relative resolution " + format("%g", s.resolution) +
        " (a cluster spans at most that much above its lowest cost).\n\n";
  md += "| cost value | range | runs | repeatability (%) | dense-check violations |\n";
  md += "|---:|---|---:|---:|---:|\n";
  for (const CostCluster& c : s.clusters)
    md += "| " + cost_text(c.value, s.resolution) + " | " + cost_text(c.low, s.resolution) +
          " to " + cost_text(c.high, s.resolution) + " | " + std::to_string(c.runs) + " | " +
          format("%.3g", percent(c.runs, s.runs)) + " | " + std::to_string(c.dense_violations) +
          " |\n";
  md += "| failure | | " + std::to_string(s.failures) + " | " +
        format("%.3g", percent(s.failures, s.runs)) + " | |\n\n";
  std::string by_status;
  for (const auto& [status, n] : s.failures_by_status)
    by_status += (by_status.empty() ? ": " : ", ") + status + " " + std::to_string(n);
  md += std::string("- Failure: ") + kFailureDefinition + ". " + share_text(s.failures, s.runs) +
        " of " + std::to_string(s.runs) + " runs" + by_status + ".\n";
  md += "- Converged runs (solver converged, certified or not): " + std::to_string(s.converged) +
        ". Violating a constraint by the dense check (" +
        std::to_string(settings.value("dense_samples", 0)) +
        " samples, real limits; for a classical plan, between its grid nodes): " +
        share_text(s.dense_violations, s.converged) +
        ". Certified over the safe discretisation: " + share_text(s.certified, s.converged) + ".\n";
  md += "- Solve time (runs whose worker did not crash): median " + format("%.3g", s.solve_median) +
        " s (quartiles " + format("%.3g", s.solve_q1) + " to " + format("%.3g", s.solve_q3) +
        " s); " + format("%.4g", s.run_seconds_total) +
        " s of worker time in all (solve, certificate, " + "dense check).\n";
  return md;
}

Json summary_json(const Summary& s, const Json& settings, const std::string& results) {
  Json clusters = Json::array();
  for (const CostCluster& c : s.clusters)
    clusters.push_back({{"cost", c.value},
                        {"low", c.low},
                        {"high", c.high},
                        {"runs", c.runs},
                        {"percent", percent(c.runs, s.runs)},
                        {"dense_violations", c.dense_violations}});
  Json by_status = Json::object();
  for (const auto& [status, n] : s.failures_by_status) by_status[status] = n;
  return {
      {"format", "safemotion-multistart-summary/1"},
      {"results", results},
      {"settings", settings},
      {"runs", s.runs},
      {"resolution", s.resolution},
      {"clustering", kClustering},
      {"clusters", clusters},
      {"failure_definition", kFailureDefinition},
      {"failures",
       {{"runs", s.failures}, {"percent", percent(s.failures, s.runs)}, {"by_status", by_status}}},
      {"converged",
       {{"runs", s.converged},
        {"dense_violations", s.dense_violations},
        {"dense_violation_percent", percent(s.dense_violations, s.converged)},
        {"certified", s.certified},
        {"certified_percent", percent(s.certified, s.converged)}}},
      {"solve_seconds", {{"median", s.solve_median}, {"q1", s.solve_q1}, {"q3", s.solve_q3}}},
      {"run_seconds_total", s.run_seconds_total}};
}

}  // namespace safemotion::multistart
