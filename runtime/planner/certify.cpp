#include "runtime/planner/certify.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "runtime/bound/trajectory_report.hpp"
#include "runtime/numeric/fp_environment.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/continuity.hpp"
#include "runtime/planner/integrity.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/trajectory/input_ranges.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::vector<Affine> functions(const std::vector<Constraint>& constraints,
                              const std::vector<size_t>& which) {
  std::vector<Affine> gs;
  for (size_t c : which) gs.push_back(constraints[c].g);
  return gs;
}

/// Guaranteed upper bounds of the instant constraints' g at their instants (constraint index ->
/// bound): the natural interval extension over each one-point interval [at, at] (its width is
/// the rounding only), one evaluation per distinct instant.
std::map<size_t, double> instant_bounds(IntervalBounder& bounder,
                                        const std::vector<Constraint>& constraints) {
  std::map<double, std::vector<size_t>> by_instant;
  for (size_t c : instant_rows(constraints)) by_instant[*constraints[c].at].push_back(c);
  BoundSettings point;
  point.form = Form::Natural;
  point.splits = 1;
  std::map<size_t, double> out;
  for (const auto& [at, rows] : by_instant) {
    const std::vector<Bound> b = bounder.uniform(functions(constraints, rows), at, at, point);
    for (size_t i = 0; i < rows.size(); ++i) out[rows[i]] = b[i].enclosure.hi;
  }
  return out;
}

std::string where(const CertificateEntry& e, int intervals) {
  if (e.interval < 0) return "at s = " + number(e.s0);
  return "on interval " + std::to_string(e.interval + 1) + " of " + std::to_string(intervals);
}

}  // namespace

Certificate certify(const KernelSet& kernels, const Trajectory& trajectory,
                    const std::vector<Constraint>& constraints, const Discretisation& settings) {
  const auto start = Clock::now();
  Certificate c;
  c.settings = settings;
  c.worst_margin = std::numeric_limits<double>::infinity();
  try {
    require_sound_fp_environment("certify");
    if (settings.intervals < 1 || settings.splits < 1)
      throw std::invalid_argument("intervals and splits must be >= 1");
    BoundSettings b;
    b.form = parse_form(settings.form);
    b.order = settings.order;
    b.splits = settings.splits;
    const InputEnclosures inputs(trajectory);
    IntervalBounder bounder(kernels, inputs);
    const std::vector<size_t> whole = whole_motion_rows(constraints);
    const std::vector<Affine> gs = functions(constraints, whole);
    for (int k = 0; k < settings.intervals; ++k) {
      const double s0 = split_point(0.0, 1.0, k, settings.intervals),
                   s1 = split_point(0.0, 1.0, k + 1, settings.intervals);
      std::vector<double> upper(gs.size());
      if (settings.tol > 0.0) {
        for (size_t g = 0; g < gs.size(); ++g)
          upper[g] = bounder
                         .adaptive(gs[g], s0, s1, b, settings.tol,
                                   -std::numeric_limits<double>::infinity())
                         .upper;
      } else {
        const std::vector<Bound> bounds = bounder.uniform(gs, s0, s1, b);
        for (size_t g = 0; g < gs.size(); ++g) upper[g] = bounds[g].enclosure.hi;
      }
      for (size_t g = 0; g < gs.size(); ++g)
        c.entries.push_back(
            {static_cast<int>(whole[g]), k, s0, s1, upper[g], constraints[whole[g]].limit});
    }
    for (const auto& [i, bound] : instant_bounds(bounder, constraints))
      c.entries.push_back({static_cast<int>(i), -1, *constraints[i].at, *constraints[i].at, bound,
                           constraints[i].limit});
    c.evaluations = bounder.evaluations();
    int failed = 0;
    const CertificateEntry* worst = nullptr;
    for (const CertificateEntry& e : c.entries) {
      // NaN compares false: an empty or NaN bound never certifies.
      const bool ok = e.bound <= e.limit;
      if (!ok) ++failed;
      const double m = e.margin();
      if (!worst || std::isnan(m) || m < c.worst_margin) {
        c.worst_margin = m;
        worst = &e;
      }
    }
    c.certified = failed == 0 && !c.entries.empty();
    if (c.entries.empty()) c.failure = "no constraints to certify";
    if (failed > 0 && worst)
      c.failure = std::to_string(failed) + " of " + std::to_string(c.entries.size()) +
                  " bounds exceed their limits (worst: " +
                  constraints[static_cast<size_t>(worst->constraint)].name + " " +
                  where(*worst, settings.intervals) + ", bound " + number(worst->bound) +
                  " > limit " + number(worst->limit) + ")";
  } catch (const std::exception& e) {
    c.certified = false;
    c.failure = std::string("bounding failed: ") + e.what();
  }
  c.seconds = seconds_since(start);
  return c;
}

DenseCheck dense_check(const KernelSet& kernels, const Trajectory& trajectory,
                       const std::vector<Constraint>& constraints, int samples,
                       const SampleObserver& observe) {
  const auto start = Clock::now();
  DenseCheck d;
  d.samples = std::max(samples, 2);
  d.items.assign(constraints.size(), {-std::numeric_limits<double>::infinity(), 0.0});
  TrajectorySample x;
  std::vector<double> v;
  const std::vector<size_t> whole = whole_motion_rows(constraints);
  for (int i = 0; i < d.samples; ++i) {
    const double s = split_point(0.0, 1.0, i, d.samples - 1);
    point_signals(kernels, trajectory, s, x, v);
    if (observe) observe(s, v);
    for (size_t c : whole) {
      const double g = evaluate_affine(constraints[c].g, v);
      if (g > d.items[c].worst || std::isnan(g)) {
        d.items[c] = {g, s};
      }
    }
  }
  for (size_t c : instant_rows(constraints)) {
    point_signals(kernels, trajectory, *constraints[c].at, x, v);
    d.items[c] = {evaluate_affine(constraints[c].g, v), *constraints[c].at};
  }
  for (size_t c = 0; c < constraints.size(); ++c)
    if (!(d.items[c].worst <= constraints[c].limit)) d.violated = true;
  d.seconds = seconds_since(start);
  return d;
}

FineBounds fine_bounds(const KernelSet& kernels, const Trajectory& trajectory,
                       const std::vector<Constraint>& constraints, const FineSettings& settings,
                       const DenseCheck* dense) {
  const auto start = Clock::now();
  FineBounds f;
  f.settings.form = settings.taylor && kernels.taylor[2] ? Form::Taylor : Form::Natural;
  f.settings.order = 2;
  f.settings.splits = std::max(settings.splits, 1);
  const InputEnclosures inputs(trajectory);
  IntervalBounder bounder(kernels, inputs);
  const std::vector<size_t> whole = whole_motion_rows(constraints);
  const std::vector<Affine> gs = functions(constraints, whole);
  const std::vector<Bound> b = bounder.uniform(gs, 0.0, 1.0, f.settings);
  std::vector<double> upper(constraints.size());
  for (size_t w = 0; w < whole.size(); ++w) upper[whole[w]] = b[w].enclosure.hi;
  for (const auto& [c, bound] : instant_bounds(bounder, constraints)) upper[c] = bound;
  f.certified = true;
  for (size_t c = 0; c < constraints.size(); ++c) {
    FineBounds::Item item;
    item.bound = upper[c];
    item.lower = -std::numeric_limits<double>::infinity();
    const double limit = constraints[c].limit;
    const bool seen_violated = dense && !(dense->items[c].worst <= limit);
    if (!(item.bound <= limit) && !seen_violated && !constraints[c].at) {
      const IntervalBounder::Adaptive a = bounder.adaptive(constraints[c].g, 0.0, 1.0, f.settings,
                                                           0.0, limit, settings.max_refinement);
      item.refined = true;
      item.lower = a.lower;
      if (a.upper < item.bound || std::isnan(item.bound)) item.bound = a.upper;
    }
    if (!(item.bound <= limit)) f.certified = false;
    f.items.push_back(item);
  }
  f.evaluations = bounder.evaluations();
  f.seconds = seconds_since(start);
  return f;
}

Json certificate_json(const Certificate& c, const std::vector<Constraint>& constraints) {
  Json j = Json::object();
  j["certified"] = c.certified;
  if (!c.failure.empty()) j["failure"] = c.failure;
  j["intervals"] = c.settings.intervals;
  j["form"] = c.settings.form;
  if (c.settings.form == "taylor") j["order"] = c.settings.order;
  if (c.settings.tol > 0.0)
    j["tol"] = c.settings.tol;
  else
    j["splits"] = c.settings.splits;
  j["tolerance"] = 0.0;
  if (std::isfinite(c.worst_margin)) j["worst_margin"] = c.worst_margin;
  j["evaluations"] = c.evaluations;
  Json entries = Json::array();
  for (const CertificateEntry& e : c.entries) {
    Json entry = {{"constraint", constraints[static_cast<size_t>(e.constraint)].name}};
    if (e.interval < 0) {
      entry["at"] = e.s0;
    } else {
      entry["interval"] = e.interval;
      entry["from"] = e.s0;
      entry["to"] = e.s1;
    }
    entry.update({{"bound", e.bound}, {"limit", e.limit}, {"margin", e.margin()}});
    entries.push_back(entry);
  }
  j["entries"] = entries;
  return j;
}

Json dense_json(const DenseCheck& d, const std::vector<Constraint>& constraints) {
  Json j = {{"samples", d.samples}, {"violated", d.violated}};
  Json worst = Json::object();
  for (size_t c = 0; c < constraints.size(); ++c)
    worst[constraints[c].name] = {
        {"value", d.items[c].worst}, {"s", d.items[c].at}, {"limit", constraints[c].limit}};
  j["worst"] = worst;
  return j;
}

KernelNeeds verify_kernel_needs(const TrajectoryDocument& doc) {
  const auto c = doc.extra.find("certificate");
  if (c == doc.extra.end() || !c->is_object()) return {true};
  const auto form = c->find("form");
  return {!(form != c->end() && form->is_string() && form->get<std::string>() == "natural")};
}

Verification verify_trajectory(const TrajectoryDocument& doc, const ModelWithKernels& mk,
                               const std::string& source, int samples, const FineSettings& fine,
                               const Problem* trusted, bool walk_step) {
  require_sound_fp_environment("verify");
  Verification v;
  const DocumentConstraints dc = trusted ? problem_document_constraints(*trusted, doc, mk, source)
                                         : document_constraints(doc, mk, source, walk_step);
  v.constraints = dc.checked;
  const Trajectory& t = doc.trajectory;
  v.dense = dense_check(*mk.kernels, t, v.constraints, samples);
  FineSettings settings = fine;
  settings.taylor = fine.taylor && verify_kernel_needs(doc).taylor;
  v.bounds = fine_bounds(*mk.kernels, t, v.constraints, settings, &v.dense);
  const Integrity integrity = check_integrity(doc, mk, dc, trusted != nullptr);
  v.problems = integrity.problems;
  v.certified = !v.dense.violated && v.bounds.certified && integrity.ok;

  Json list = Json::array();
  for (size_t c = 0; c < v.constraints.size(); ++c) {
    const double limit = v.constraints[c].limit;
    const DenseCheck::Item& d = v.dense.items[c];
    const FineBounds::Item& b = v.bounds.items[c];
    const char* status =
        !(d.worst <= limit) ? "violated" : (b.bound <= limit ? "safe" : "unproven");
    Json e = {{"name", v.constraints[c].name},
              {"worst_sample", d.worst},
              {"at", d.at},
              {"bound", b.bound},
              {"limit", limit},
              {"status", status}};
    if (b.refined) e["refined_lower"] = b.lower;
    list.push_back(e);
  }
  Json& r = v.report;
  r["file"] = source;
  r["certified"] = v.certified;
  r["samples"] = v.dense.samples;
  r["bounds"] = {{"form", form_name(v.bounds.settings.form)},
                 {"order", v.bounds.settings.order},
                 {"splits", v.bounds.settings.splits},
                 {"evaluations", v.bounds.evaluations}};
  if (trusted) r["problem_file"] = trusted->source;
  r["coverage"] = coverage_json(v.constraints, mk.model, *mk.kernels);
  r["integrity"] = integrity.report;
  r["constraints"] = list;

  // The boundary pose, for information (not part of the safety verdict).
  const KernelSet& k = *mk.kernels;
  const Json empty = Json::object();
  const Json& problem = doc.extra.contains("problem") ? doc.extra["problem"] : empty;
  Json boundary = Json::object();
  const char* ends[2] = {"start", "end"};
  TrajectorySample x;
  std::vector<double> sig;
  for (int e = 0; e < 2; ++e) {
    const PoseTarget target = pose_target_from_json(problem, ends[e], source);
    point_signals(k, t, e == 0 ? 0.0 : 1.0, x, sig);
    const double* out = sig.data() + k.inputs();
    Json residuals = Json::object();
    const std::pair<PoseComponent, std::optional<double>> parts[] = {
        {PoseComponent::X, target.x},         {PoseComponent::Y, target.y},
        {PoseComponent::Z, target.z},         {PoseComponent::Roll, target.roll},
        {PoseComponent::Pitch, target.pitch}, {PoseComponent::Yaw, target.yaw}};
    for (const auto& [comp, value] : parts)
      if (value)
        residuals[component_name(comp)] = pose_residual(
            comp, pose_component(comp, mk.model.planar, k.layout, out, nullptr), *value);
    boundary[ends[e]] = {{"position",
                          {out[k.layout.tip_position], out[k.layout.tip_position + 1],
                           out[k.layout.tip_position + 2]}},
                         {"residual", residuals}};
  }
  r["boundary"] = boundary;
  if (!check_continuity(doc, mk.model, source, trusted, r["continuity"], v.problems))
    r["certified"] = v.certified = false;
  if (doc.extra.contains("certificate") && doc.extra["certificate"].is_object() &&
      doc.extra["certificate"].contains("certified"))
    r["file_certificate"] = doc.extra["certificate"]["certified"];
  return v;
}

}  // namespace safemotion::planner
