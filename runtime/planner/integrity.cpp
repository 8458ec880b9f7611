#include "runtime/planner/integrity.hpp"

#include <map>
#include <set>

#include "codegen/model_hash.hpp"

namespace safemotion::planner {
namespace {

using Json = nlohmann::ordered_json;

std::string text_of(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

bool is_sha256(const std::string& s) {
  return s.size() == 64 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

Json hash_json(const std::string& recorded, const std::string& current) {
  Json j = {{"file", recorded.empty() ? Json(nullptr) : Json(recorded)}, {"current", current}};
  j["match"] = recorded.empty() ? Json(nullptr) : Json(recorded == current);
  return j;
}

// Why a certificate that claims "certified" does not support the claim ("" when it does).
std::string claim_problem(const Json& cert, const std::vector<Constraint>& stated) {
  if (!cert.is_object() || !cert.contains("entries") || !cert["entries"].is_array())
    return "no certificate entries";
  if (!cert.contains("intervals") || !cert["intervals"].is_number_integer() ||
      cert["intervals"].get<long>() < 1)
    return "no interval count";
  const long intervals = cert["intervals"].get<long>();
  std::map<std::string, const Constraint*> stated_by_name;
  for (const Constraint& c : stated) stated_by_name[c.name] = &c;
  std::map<std::string, std::set<long>> seen;
  std::map<std::string, int> instants;             // instant entries per constraint
  std::map<long, std::pair<double, double>> span;  // interval -> [from, to], the same for all rows
  for (const Json& e : cert["entries"]) {
    const bool instant = e.is_object() && e.contains("at");
    const auto number = [&](const char* key) { return e.contains(key) && e[key].is_number(); };
    if (!e.is_object() || !e.contains("constraint") || !e["constraint"].is_string() ||
        !number("bound") || !number("limit") ||
        (instant ? !number("at") || e.contains("interval")
                 : !e.contains("interval") || !e["interval"].is_number_integer() ||
                       !number("from") || !number("to")))
      return "a malformed entry " + e.dump();
    const std::string name = e["constraint"].get<std::string>();
    const auto it = stated_by_name.find(name);
    if (it == stated_by_name.end())
      return "an entry for " + name + ", which the file does not state";
    const Constraint& c = *it->second;
    if (e["limit"].get<double>() != c.limit)
      return "the entry for " + name + " has limit " + e["limit"].dump() + ", the file states " +
             Json(c.limit).dump();
    const std::string where =
        instant ? "at s = " + e["at"].dump() : "on interval " + e["interval"].dump();
    if (!(e["bound"].get<double>() <= c.limit))
      return "the entry for " + name + " " + where + " has bound " + e["bound"].dump() +
             " > limit " + e["limit"].dump();
    if (instant != c.at.has_value())
      return "an entry for " + name + " " + where + ", which the file states " +
             (c.at ? "at s = " + Json(*c.at).dump() + " only" : "over the whole motion");
    if (instant) {
      if (e["at"].get<double>() != *c.at)
        return "the entry for " + name + " at s = " + e["at"].dump() +
               ", which the file states at " + Json(*c.at).dump();
      ++instants[name];
      continue;
    }
    const std::pair<double, double> ft{e["from"].get<double>(), e["to"].get<double>()};
    const auto [at, fresh] = span.emplace(e["interval"].get<long>(), ft);
    if (!fresh && at->second != ft) return "two spans for interval " + e["interval"].dump();
    seen[name].insert(e["interval"].get<long>());
  }
  for (const Constraint& c : stated) {
    if (c.at) {
      if (instants[c.name] != 1) return "no single entry for " + c.name + " at its instant";
      continue;
    }
    const std::set<long>& k = seen[c.name];
    if (static_cast<long>(k.size()) != intervals || *k.begin() != 0 || *k.rbegin() != intervals - 1)
      return "no entry for " + c.name + " on some of the " + std::to_string(intervals) +
             " intervals";
  }
  // The intervals tile [0, 1]: from 0, each ending where the next begins, to 1.
  double at = 0.0;
  for (const auto& [k, ft] : span) {
    if (ft.first != at || !(ft.second > ft.first))
      return "intervals that do not tile [0, 1] (interval " + std::to_string(k) + " is [" +
             Json(ft.first).dump() + ", " + Json(ft.second).dump() + "])";
    at = ft.second;
  }
  if (at != 1.0) return "intervals that end at " + Json(at).dump() + ", not 1";
  return "";
}

bool claims_certified(const Json& extra) {
  const auto yes = [](const Json& j) { return j.is_boolean() && j.get<bool>(); };
  if (extra.contains("certified") && yes(extra["certified"])) return true;
  return extra.contains("certificate") && extra["certificate"].is_object() &&
         extra["certificate"].contains("certified") && yes(extra["certificate"]["certified"]);
}

}  // namespace

std::string stale_model_hash(const TrajectoryDocument& doc, const Model& model) {
  const Json empty = Json::object();
  const Json& cert = doc.extra.contains("certificate") ? doc.extra["certificate"] : empty;
  const std::string recorded = text_of(cert, "model_hash");
  return recorded.empty() || recorded == codegen::model_hash(model) ? "" : recorded;
}

Integrity check_integrity(const TrajectoryDocument& doc, const ModelWithKernels& mk,
                          const DocumentConstraints& constraints, bool trusted) {
  Integrity out;
  const Json empty = Json::object();
  const Json& cert = doc.extra.contains("certificate") ? doc.extra["certificate"] : empty;
  const std::string model_file = text_of(cert, "model_hash");
  const std::string model_now = codegen::model_hash(mk.model);
  out.report["model"] = {{"urdf", mk.model.urdf_path}, {"hash", model_now}};
  const std::string set_file = text_of(cert, "constraints_hash");
  const std::string set_now = constraint_set_hash(constraints.stated, constraints.problem);
  out.report["model_hash"] = hash_json(model_file, model_now);
  out.report["constraints_hash"] = hash_json(set_file, set_now);
  if (!model_file.empty() && model_file != model_now) {
    out.ok = false;
    out.problems.push_back("the model changed since the certificate was made (model hash " +
                           model_file + " in the file, " + model_now + " from the URDF now)");
  }
  if (!set_file.empty() && set_file != set_now) {
    const std::string line =
        std::string("the constraint set differs from the one the certificate was made for") +
        (trusted ? " (checked against the given problem file)" : " (the file was edited)");
    if (!trusted) out.ok = false;
    out.problems.push_back(line);
  }
  // A hash that is there must be one: a wrong type or form is a tampered file, not an old one.
  for (const char* key : {"model_hash", "constraints_hash"}) {
    if (!cert.is_object() || !cert.contains(key)) continue;
    if (!is_sha256(text_of(cert, key))) {
      out.ok = false;
      out.problems.push_back(std::string("certificate.") + key + " is not a SHA-256 (" +
                             cert[key].dump() + ")");
    }
  }
  if (doc.extra.contains("failed")) {
    out.ok = false;
    out.problems.push_back(
        "the file is the last point of a solve that did not converge (safeplan plan wrote it for "
        "inspection): not a plan");
  }
  if (trusted) {
    out.report["claim"] = "not checked: the given problem file's constraints are checked instead";
  } else if (claims_certified(doc.extra)) {
    std::string why = claim_problem(cert, constraints.stated);
    if (why.empty() && (model_file.empty() || set_file.empty()))
      why = "no model_hash and constraints_hash to say what it was made for";
    out.report["claim"] = why.empty() ? "certified, and the certificate supports it" : why;
    if (!why.empty()) {
      out.ok = false;
      out.problems.push_back("the file claims \"certified\", but its certificate has " + why);
    }
  } else {
    out.report["claim"] = "not certified";
  }
  out.report["loosened"] = constraints.loosened;
  for (const std::string& l : constraints.loosened) {
    out.ok = false;
    out.problems.push_back(l + " (pass --problem FILE to verify against a problem you trust)");
  }
  return out;
}

Json coverage_json(const std::vector<Constraint>& checked, const Model& model,
                   const KernelSet& kernels) {
  const auto rows = [&](const std::string& prefix) {
    int n = 0;
    for (const Constraint& c : checked) n += c.name.rfind(prefix, 0) == 0;
    return n;
  };
  const auto limit_of = [&](const std::string& name) {
    for (const Constraint& c : checked)
      if (c.name == name) return c.limit;
    return 0.0;
  };
  Json yes = Json::array(), no = Json::array();
  const auto family = [&](const std::string& prefix, const std::string& words,
                          const std::string& why_not) {
    const int n = rows(prefix);
    if (n > 0)
      yes.push_back(words + " (" + std::to_string(n) + (n == 1 ? " row)" : " rows)"));
    else
      no.push_back(words + " not checked: " + why_not);
  };
  family("q_", "joint position limits", "no joint has a range");
  std::string continuous;
  for (const ChainJoint& j : model.joints)
    if (!j.limits.has_position) continuous += (continuous.empty() ? "" : ", ") + j.name;
  if (!continuous.empty())
    no.push_back("joint position limits of " + continuous + " not checked: continuous joints");
  family("qd_", "joint velocity limits", "none stated");
  family("torque_", "joint torque limits", "none stated");
  const bool planar = kernels.layout.zmp_count < 2;
  if (rows("zmp_") == 0) {
    no.push_back("balance not checked: the file has no zmp bound and no contact.sole");
  } else {
    // A 3-D chain's sole polygon rows bound the ZMP along x and y at once: x and y ranges are
    // then extra, not missing.
    const bool sole = rows("zmp_sole") > 0;
    if (sole) family("zmp_sole", "balance: the ZMP inside the sole polygon", "");
    if (!sole || rows("zmp_x") > 0)
      family("zmp_x", "balance: the ZMP along x", "the file bounds it along y only");
    if (!planar && (!sole || rows("zmp_y") > 0))
      family("zmp_y", "balance: the ZMP along y",
             "the file has no zmp.y bound and no contact.sole");
  }
  if (rows("normal_force_min") > 0)
    yes.push_back("contact: normal force >= " + Json(-limit_of("normal_force_min")).dump() +
                  " N (1 row)");
  else
    no.push_back("contact not checked: the file has no zmp bound, sole or friction");
  family("friction_", "contact: Coulomb friction", "the file gives no contact.friction");
  family("swing_clearance", "swing sole corners above the ground", "the file gives no swing.sole");
  std::string lift_at;
  for (const Constraint& c : checked)
    if (c.at && c.name.rfind("swing_lift", 0) == 0) lift_at = Json(*c.at).dump();
  family("swing_lift",
         lift_at.empty() ? "swing sole lifted"
                         : "swing sole lifted (every corner, at s = " + lift_at + ")",
         "the file gives no swing.lift");
  const int flat = rows("swing_flat_start") + rows("swing_flat_end");
  if (flat > 0)
    yes.push_back("swing sole flat on the ground at the ends, within " + Json(kFlatBand).dump() +
                  " m (" + std::to_string(flat) + " rows)");
  else if (rows("swing_clearance") > 0)
    no.push_back(
        "swing sole flat on the ground at the ends not checked: the file states neither "
        "end flat (swing.flat)");
  if (rows("clearance") > 0) yes.push_back("swing tip origin clearance (1 row)");
  return {{"checked", yes}, {"not_checked", no}};
}

}  // namespace safemotion::planner
