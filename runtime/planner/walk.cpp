#include "runtime/planner/walk.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "frontend/chain_pose.hpp"
#include "frontend/errors.hpp"
#include "runtime/planner/continuity.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/planner/step_pair.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

/// The pose seen from the other side: y, roll and yaw negated (the reflection y -> -y).
PoseTarget mirrored(const PoseTarget& t) {
  PoseTarget m = t;
  for (std::optional<double>* v : {&m.y, &m.roll, &m.yaw})
    if (*v) **v = -**v;
  return m;
}

/// Joint name -> q or q-dot at the start (AT_END false) or the end of STEP.
std::map<std::string, double> end_state(const TrajectoryDocument& step, int order, bool at_end) {
  const Trajectory& t = step.trajectory;
  const int n = t.basis().num_control_points();
  std::map<std::string, double> out;
  for (int i = 0; i < t.num_joints(); ++i)
    out[step.model.joints[static_cast<size_t>(i)]] =
        order == 0 ? t.control_points(i)[static_cast<size_t>(at_end ? n - 1 : 0)]
                   : end_derivative(t, i, 1, at_end) / t.duration();
  return out;
}

/// max over the joints of |A - B|, infinity when they name different joints.
double jump(const std::map<std::string, double>& a, const std::map<std::string, double>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (const auto& [name, value] : a) {
    const auto it = b.find(name);
    if (it == b.end()) return std::numeric_limits<double>::infinity();
    const double d = std::fabs(value - it->second);
    if (!(d <= worst)) worst = d;  // NaN stays: it fails the tolerance
  }
  return worst;
}

Json placement_json(const std::string& stance, const Transform<double>& t) {
  const Mat3<double>& r = t.rot;
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {{"stance", stance}, {"xyz", {t.pos[0], t.pos[1], t.pos[2]}}, {"rpy", {roll, pitch, yaw}}};
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::vector<double> last_posture(const Trajectory& t) {
  const int n = t.basis().num_control_points();
  std::vector<double> q;
  for (int i = 0; i < t.num_joints(); ++i)
    q.push_back(t.control_points(i)[static_cast<size_t>(n - 1)]);
  return q;
}

/// POLYGON (convex, either orientation) with every edge moved inwards by D: each corner where its
/// two edges' offset lines meet.
std::vector<std::pair<double, double>> shrunk(const std::vector<std::pair<double, double>>& poly,
                                              double d) {
  const size_t n = poly.size();
  double area = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const auto [x0, y0] = poly[i];
    const auto [x1, y1] = poly[(i + 1) % n];
    area += x0 * y1 - x1 * y0;
  }
  const double inward = area > 0.0 ? 1.0 : -1.0;  // counter-clockwise: the left normal
  struct Line {
    double nx, ny, c;  // nx x + ny y = c, (nx, ny) the unit inward normal
  };
  std::vector<Line> lines;
  for (size_t i = 0; i < n; ++i) {
    const auto [x0, y0] = poly[i];
    const auto [x1, y1] = poly[(i + 1) % n];
    const double len = std::hypot(x1 - x0, y1 - y0);
    if (!(len > 1e-9)) return poly;  // a repeated corner: no headroom rather than NaN
    const double nx = -inward * (y1 - y0) / len, ny = inward * (x1 - x0) / len;
    lines.push_back({nx, ny, nx * x0 + ny * y0 + d});
  }
  std::vector<std::pair<double, double>> out;
  double shrunk_area = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Line& a = lines[(i + n - 1) % n];
    const Line& b = lines[i];
    const double det = a.nx * b.ny - a.ny * b.nx;
    if (!(std::fabs(det) > 1e-12)) return poly;  // collinear corners, likewise
    out.emplace_back((a.c * b.ny - a.ny * b.c) / det, (a.nx * b.c - a.c * b.nx) / det);
  }
  for (size_t i = 0; i < n; ++i)
    shrunk_area += out[i].first * out[(i + 1) % n].second - out[(i + 1) % n].first * out[i].second;
  return shrunk_area * area > 0.0 ? out : poly;  // a sole too small to shrink keeps its size
}

/// The joint a row of kind torque or velocity is named after ("torque_max[l_knee]" -> l_knee),
/// empty for any other row.
std::string row_joint(const Constraint& c) {
  if (c.kind != "torque" && c.kind != "velocity") return {};
  const size_t open = c.name.find('['), close = c.name.rfind(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return {};
  return c.name.substr(open + 1, close - open - 1);
}

WalkResult finish_walk(const Problem& walk, const StepKernels& kernels, WalkResult w);

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

Problem walk_step_problem(const Problem& walk, int k) {
  Problem p = walk;
  const double turn = walk.walk ? walk.walk->turn : 0.0;
  if (turn != 0.0) {
    // Step A turns the swing sole from -turn to +turn about the stance sole and lands it as far
    // ahead as it started behind; step B's ends are A's postures (step_pair.hpp).
    p.cyclic = CyclicMode::None;
    p.exchange_ends = true;
    if (k % 2 == 0) {
      p.end = p.start;
      if (p.start.x) p.end.x = -*p.start.x;
      p.start.yaw = p.start.yaw.value_or(0.0) - turn;
      p.end.yaw = p.end.yaw.value_or(0.0) + turn;
      return p;
    }
    p.start = p.end = PoseTarget{};
  } else if (k % 2 == 0) {
    return p;
  }
  std::swap(p.model.root, p.model.tip);
  std::swap(p.sole, p.swing_sole);
  p.start = mirrored(p.start);
  p.end = mirrored(p.end);
  if (p.zmp_y) p.zmp_y = std::make_pair(-p.zmp_y->second, -p.zmp_y->first);
  return p;
}

Trajectory mirrored_step(const Trajectory& step, const Model& from, const MirrorPairing& pairing,
                         const Model& to, const std::string& source) {
  std::map<std::string, int> index;
  for (int i = 0; i < from.nq(); ++i) index[from.joints[static_cast<size_t>(i)].name] = i;
  std::vector<std::vector<double>> points;
  for (const ChainJoint& j : to.joints) {
    const auto it = index.find(j.name);
    if (it == index.end())
      throw UserError(describe(source, "model", "the same joints on both soles' chains",
                               "joint " + j.name + " only on the chain from " + to.options.root));
    const size_t i = static_cast<size_t>(it->second);
    std::vector<double> p = step.control_points(pairing.partner[i]);
    for (double& v : p) v *= pairing.sign[i];
    points.push_back(std::move(p));
  }
  return Trajectory(step.basis(), step.duration(), std::move(points));
}

void check_walk_structure(const std::vector<TrajectoryDocument>& steps,
                          std::vector<std::string>& problems) {
  const auto problem = [&](size_t k) -> const Json& {
    static const Json empty = Json::object();
    const Json& e = steps[k].extra;
    return e.contains("problem") && e["problem"].is_object() ? e["problem"] : empty;
  };
  const auto sole = [&](size_t k, const char* block) {
    const Json& p = problem(k);
    return p.contains(block) && p[block].is_object() && p[block].contains("sole") ? p[block]["sole"]
                                                                                  : Json();
  };
  for (size_t k = 0; k < steps.size(); ++k) {
    const std::string step = "step " + std::to_string(k + 1) + ": ";
    const Json& p = problem(k);
    const auto flat = [&](const char* end) {
      return p.contains("swing") && p["swing"].is_object() && p["swing"].contains("flat") &&
             p["swing"]["flat"].is_object() && p["swing"]["flat"].contains(end) &&
             p["swing"]["flat"][end] == true;
    };
    // A straight walk's step is mirrored; a turning walk's has exchanges of feet at both ends.
    // (Compared, not read with value(): a hostile file's wrong type is a problem, not a throw.)
    const auto is = [&](const char* key, const Json& v) { return p.contains(key) && p[key] == v; };
    const bool mirrored = is("cyclic", "mirror") && flat("start");
    const bool exchanges =
        is("cyclic", "none") && is("exchange_ends", true) && flat("start") && flat("end");
    if (!(mirrored || exchanges) || !is("rest", true) || sole(k, "contact").is_null() ||
        sole(k, "swing").is_null())
      problems.push_back(step +
                         "not a walk's step: its problem block must state rest, a contact sole, "
                         "and cyclic mirror with a swing sole flat on the ground at the start, "
                         "or exchanges of feet at both ends (cyclic none, flat at both)");
    if (k == 0) continue;
    const ModelReference &a = steps[k - 1].model, &b = steps[k].model;
    if (b.root != a.tip || b.tip != a.root)
      problems.push_back(step + "its chain runs from " + b.root + " to " + b.tip + ", not from " +
                         a.tip + " to " + a.root + " (the previous step's tip and root)");
    if (b.urdf != a.urdf || b.plane != a.plane || b.locks != a.locks ||
        b.accept_inertia != a.accept_inertia || b.frames != a.frames)
      problems.push_back(step +
                         "another robot than the previous step's (model urdf, plane, locks, "
                         "accept_inertia or frames differ)");
    if (sole(k, "contact") != sole(k - 1, "swing") || sole(k, "swing") != sole(k - 1, "contact"))
      problems.push_back(step +
                         "its stance sole is not the outline the previous step swung (or its "
                         "swing sole not the previous stance sole)");
  }
}

Problem image_headroom(const Problem& solve, const Model& model, const MirrorPairing& pairing,
                       const PlanResult& image, bool spread, Json& headroom, std::string& broke) {
  Problem p = solve;
  const Model limited = apply_limit_overrides(model, solve.limits, solve.source);
  const auto shrink_sole = [&] {
    if (!p.sole.empty()) p.sole = shrunk(p.sole, kHeadroomSole);
    headroom["sole"] = headroom.value("sole", 0.0) + kHeadroomSole;
    return p;
  };
  // Never looser than what this call has already lowered (p's limits, or SOLVE's).
  const auto effort_now = [&](const ChainJoint& j) {
    const auto it = p.limits.find(j.name);
    return it != p.limits.end() && it->second.effort ? std::min(*it->second.effort, j.limits.effort)
                                                     : j.limits.effort;
  };
  const auto uniform = [&] {
    for (const ChainJoint& j : limited.joints)
      if (j.limits.effort > 0.0) {
        p.limits[j.name].effort =
            std::min(effort_now(j), j.limits.effort * (1.0 - kHeadroomEffort));
        headroom["limits"][j.name]["effort"] = *p.limits[j.name].effort;
      }
    headroom["uniform"] = kHeadroomEffort;
    return shrink_sole();
  };
  std::map<int, double> excess;  // constraint -> the most the image broke it by
  if (image.certificate)
    for (const CertificateEntry& e : image.certificate->entries)
      if (e.margin() < 0.0) excess[e.constraint] = std::max(excess[e.constraint], -e.margin());
  if (excess.empty()) {  // not certified for another reason
    broke = image.certificate ? image.certificate->failure : image.message;
    return uniform();
  }
  for (const auto& [c, by] : excess)
    broke += (broke.empty() ? "" : ", ") + image.constraints.at(static_cast<size_t>(c)).name +
             " by " + number(by);
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < limited.joints.size(); ++i) index[limited.joints[i].name] = i;
  bool zmp = false;
  std::set<std::string> tightened;
  for (const auto& [c, by] : excess) {
    const Constraint& row = image.constraints.at(static_cast<size_t>(c));
    if (row.kind == "zmp") {
      // The sole's edges (zmp_sole[e]) move with the sole; a range row (zmp_x_max, ...) with
      // its range.
      zmp = true;
      for (auto [axis, range] : {std::pair{'x', &p.zmp_x}, std::pair{'y', &p.zmp_y}})
        if (row.name.rfind(std::string("zmp_") + axis + "_", 0) == 0 && *range) {
          (*range)->first += kHeadroomSole;
          (*range)->second -= kHeadroomSole;
          if (!((*range)->first < (*range)->second)) return uniform();
          headroom["zmp_" + std::string(1, axis)] = {(*range)->first, (*range)->second};
        }
      continue;
    }
    const auto it = index.find(row_joint(row));
    if (it == index.end()) return uniform();
    const ChainJoint& partner = limited.joints[static_cast<size_t>(pairing.partner[it->second])];
    const bool torque = row.kind == "torque";
    const double now = torque ? partner.limits.effort : partner.limits.velocity;
    const double lower = now - kHeadroomFactor * by;
    if (!(now > 0.0) || !(lower > 0.5 * now)) return uniform();
    (torque ? p.limits[partner.name].effort : p.limits[partner.name].velocity) = lower;
    headroom["limits"][partner.name][torque ? "effort" : "velocity"] = lower;
    tightened.insert(partner.name);
  }
  if (spread) {
    for (const ChainJoint& j : limited.joints)
      if (j.limits.effort > 0.0 && !tightened.count(j.name)) {
        p.limits[j.name].effort = j.limits.effort * (1.0 - kHeadroomSpread);
        headroom["limits"][j.name]["effort"] = *p.limits[j.name].effort;
      }
    headroom["spread"] = kHeadroomSpread;
  }
  return zmp ? shrink_sole() : p;
}

Json walk_continuity(const std::vector<TrajectoryDocument>& steps,
                     std::vector<std::string>& problems) {
  Json list = Json::array();
  bool ok = true;
  for (size_t k = 0; k + 1 < steps.size(); ++k) {
    const double dq = jump(end_state(steps[k], 0, true), end_state(steps[k + 1], 0, false));
    const double dv = jump(end_state(steps[k], 1, true), end_state(steps[k + 1], 1, false));
    const bool held = dq <= kContinuityTolerance && dv <= kContinuityTolerance;  // NaN fails
    if (!held) {
      ok = false;
      problems.push_back("continuity between steps " + std::to_string(k + 1) + " and " +
                         std::to_string(k + 2) + ": joint positions jump by " + number(dq) +
                         " rad, velocities by " + number(dv) + " rad/s (tolerance " +
                         number(kContinuityTolerance) + ")");
    }
    list.push_back({{"after_step", k + 1}, {"position", dq}, {"velocity", dv}, {"ok", held}});
  }
  return {{"tolerance", kContinuityTolerance}, {"transitions", list}, {"ok", ok}};
}

WalkResult plan_walk(const Problem& walk, const StepKernels& kernels, const PlanOptions& options) {
  WalkResult w;
  const int steps = walk.walk.value_or(WalkSettings{}).steps;
  w.problems = {walk_step_problem(walk, 0), walk_step_problem(walk, 1)};
  if (steps == 1) w.problems.pop_back();
  // Solve the step on the first sole, holding its image's dynamic rows on the other, and certify
  // the image there. A robot whose legs are not mirror images can still fail there; the step is
  // then solved again from where the last solve ended, with headroom for the rows the image
  // broke (image_headroom; the first time spread to every torque, and without the spread if that
  // solve fails), up to kWalkPasses solves; both steps are certified with the real limits.
  w.results.resize(w.problems.size());
  const ModelWithKernels& first = kernels(w.problems[0]);
  if (walk.walk && walk.walk->turn != 0.0 && w.problems.size() == 2) {
    const auto started = Clock::now();
    const ModelWithKernels& second = kernels(w.problems[1]);
    StepPairResult pair = plan_step_pair(w.problems[0], first, w.problems[1], second, options);
    w.passes = 1;
    if (!pair.solve.converged) {
      // Continuation: the pair of half the turn, from its own guesses, then this turn's pair from
      // that solution. The programs have the same shape; only the feet's yaw targets differ.
      Problem half = walk;
      half.walk->turn = 0.5 * walk.walk->turn;
      const StepPairResult smaller = plan_step_pair(walk_step_problem(half, 0), first,
                                                    walk_step_problem(half, 1), second, options);
      w.passes = 2;
      std::string tried = "; the pair of half the turn (" + number(half.walk->turn) + " rad) ";
      if (smaller.solve.converged && !smaller.solve.x.empty()) {
        pair =
            plan_step_pair(w.problems[0], first, w.problems[1], second, options, &smaller.solve.x);
        w.passes = 3;
        w.continued_from_turn = half.walk->turn;
        tried += "was solved, but this turn's from it was not either";
      } else {
        tried += "was not solved either";
      }
      if (!pair.solve.converged) pair.message += tried;
    }
    w.solve_seconds = seconds_since(started);
    if (!pair.a.document || !pair.b.document) {
      w.results = {pair.a};
      w.results[0].solve = pair.solve;
      w.results[0].classical_start = pair.classical_start;
      w.exit_code = 1;
      w.message = pair.message;
      return w;
    }
    w.results = {std::move(pair.a), std::move(pair.b)};
    w.results[0].solve = pair.solve;  // the summary's solver line: the joined solve
    w.results[0].classical_start = pair.classical_start;
    return finish_walk(walk, kernels, std::move(w));
  }
  const MirrorPairing pairing = problem_mirror_pairing(w.problems[0], first.model);
  PlanOptions attempt = options;
  if (w.problems.size() == 2) {
    // The image's rows are held by the same solve (PlanOptions::image): its certificate then
    // fails only where the robot is not its own mirror image by more than the margin.
    const ModelWithKernels& second = kernels(w.problems[1]);
    attempt.image = PlanOptions::Image{
        &w.problems[1], &second, [&first, &pairing, &second, &walk](const Trajectory& t) {
          return mirrored_step(t, first.model, pairing, second.model, walk.source);
        }};
  }
  Problem solve = w.problems[0], solved = solve;  // solved: the last one that gave a trajectory
  Json headroom = Json::object(), solved_headroom = headroom;
  bool spread = true;           // the first headroom spreads to the rows the image kept
  bool retry_unspread = false;  // the solve just made was that first headroom's
  for (int pass = 0; pass < kWalkPasses; ++pass) {
    const auto started = Clock::now();
    PlanResult r = plan(solve, first, attempt);
    w.passes = pass + 1;
    w.solve_seconds += seconds_since(started);
    if (!r.document && retry_unspread) {  // the spread was too much: the broken rows only
      retry_unspread = false;
      headroom = solved_headroom;
      std::string broke;
      solve = image_headroom(solved, first.model, pairing, w.results[1], false, headroom, broke);
      w.image_failures.push_back("solve " + std::to_string(pass + 1) + " (" + r.status +
                                 ") had headroom on every torque; solved again with it on the "
                                 "broken rows only");
      continue;
    }
    if (!r.document) {
      w.results = {r};
      w.exit_code = r.exit_code;
      w.message =
          "step 1" +
          (pass == 0 ? std::string()
                     : " (solve " + std::to_string(pass + 1) + ", with headroom for its image)") +
          ": " + r.message;
      return w;
    }
    retry_unspread = false;
    solved = solve;
    solved_headroom = headroom;
    attempt.initial = r.document->trajectory;
    if (pass > 0) {  // certified with the real limits; the solve's account kept
      Json solver = r.document->extra["solver"];
      solver["headroom"] = headroom;
      PlanResult real =
          certify_given(w.problems[0], first, r.document->trajectory, solver, options);
      real.solve = r.solve;
      real.classical_start = r.classical_start;
      real.counters = r.counters;
      real.x0 = r.x0;
      r = std::move(real);
    }
    w.results[0] = std::move(r);
    if (w.problems.size() == 1) break;
    const ModelWithKernels& second = kernels(w.problems[1]);
    const Trajectory image = mirrored_step(w.results[0].document->trajectory, first.model, pairing,
                                           second.model, walk.source);
    const Json given = {{"status", "given"},
                        {"given", "the mirror image of step 1 (runtime/planner/walk.hpp)"}};
    const auto certifying = Clock::now();
    w.results[1] = certify_given(w.problems[1], second, image, given, options);
    w.certify_seconds += seconds_since(certifying);
    if (w.results[0].certified && w.results[1].certified) break;
    // Headroom is for the image: a step 1 that is not certified itself (a classical plan, or a
    // safe solve that stalled outside its rows) is reported as it is, not solved again.
    if (!w.results[0].certified) break;
    std::string broke;
    solve = image_headroom(solve, first.model, pairing, w.results[1], spread, headroom, broke);
    retry_unspread = spread && headroom.contains("spread");  // not when it fell back to uniform
    spread = false;
    w.image_failures.push_back("solve " + std::to_string(pass + 1) + "'s image broke " + broke);
  }
  return finish_walk(walk, kernels, std::move(w));
}

namespace {

/// The walk document of W's two solved steps, repeated to walk.steps, with its checks.
WalkResult finish_walk(const Problem& walk, const StepKernels& kernels, WalkResult w) {
  const int steps = walk.walk.value_or(WalkSettings{}).steps;
  std::vector<TrajectoryDocument> docs;
  Json placements = Json::array(), step_docs = Json::array();
  Transform<double> stance;  // the world pose of the stance sole
  double duration = 0.0;
  bool certified = true;
  for (int k = 0; k < steps; ++k) {
    const PlanResult& r = w.results[static_cast<size_t>(k % 2)];
    const ModelWithKernels& mk = kernels(w.problems[static_cast<size_t>(k % 2)]);
    certified = certified && r.certified;
    docs.push_back(*r.document);
    placements.push_back(placement_json(mk.model.options.root, stance));
    step_docs.push_back(to_json(*r.document));
    duration += r.document->trajectory.duration();
    stance = stance * chain_tip_pose(mk.model, last_posture(r.document->trajectory));
  }
  std::vector<std::string> problems;
  check_walk_structure(docs, problems);
  const Json continuity = walk_continuity(docs, problems);
  certified = certified && continuity["ok"].get<bool>();
  w.certified = certified;
  w.exit_code = certified ? 0 : 1;
  std::string why;
  for (size_t k = 0; k < w.results.size(); ++k)  // step 1's reason first: step 2 is its image
    if (!w.results[k].certified && why.empty())
      why = "step " + std::to_string(k + 1) + ": " + w.results[k].message;
  if (why.empty() && !problems.empty()) why = problems.front();
  w.message = std::to_string(steps) + " steps in " + number(duration) + " s, " +
              (certified ? "every step certified, continuous" : "NOT certified: " + why);
  w.document = {{"format", kWalkFormat},
                {"certified", certified},
                {"duration", duration},
                {"planning",
                 {{"passes", w.passes},
                  {"continued_from_turn", w.continued_from_turn},
                  {"solve_seconds", w.solve_seconds},
                  {"certify_seconds", w.certify_seconds}}},
                {"problem",
                 {{"source", walk.source},
                  {"walk", {{"steps", steps}, {"turn", walk.walk.value_or(WalkSettings{}).turn}}}}},
                {"continuity", continuity},
                {"placements", placements},
                {"steps", step_docs}};
  return w;
}

}  // namespace

void write_walk(const std::string& path, const WalkResult& walk) {
  Json doc = walk.document;
  for (size_t k = 0; k < doc["steps"].size(); ++k)
    doc["steps"][k] = to_json(with_urdf_relative_to(path, *walk.results[k % 2].document));
  write_file_atomically(path, doc.dump(2) + "\n");
}

}  // namespace safemotion::planner
