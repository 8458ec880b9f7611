#include "runtime/problem/problem_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "frontend/errors.hpp"
#include "frontend/input_file.hpp"
#include "frontend/name_suggestions.hpp"
#include "runtime/bound/constraints.hpp"
#include "runtime/problem/yaml_documents.hpp"

namespace safemotion {
namespace {

namespace fs = std::filesystem;

// Degrees above this are refused (as when reading a trajectory file, so every plan can be read
// back).
constexpr int kMaxDegree = 20;
// The largest discretisations a problem file may ask for (docs/LIMITS.md).
constexpr int kMaxGrid = 10000;
constexpr int kMaxIntervals = 10000;
constexpr int kMaxSplits = 1 << 20;  // as safeplan bound --splits
// Values quoted in messages are cut to this many characters.
constexpr std::size_t kMaxQuote = 60;
// The key path of the whole document (its keys' paths are their names).
constexpr const char* kDocument = "(document)";

std::string clip(std::string s) {
  if (s.size() > kMaxQuote) s = s.substr(0, kMaxQuote - 3) + "...";
  return s;
}

// A plain (unquoted, untagged) scalar, or one tagged !!int or !!float: may be read as a number.
bool numeric_tag(const YAML::Node& n) {
  const std::string& tag = n.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float";
}

// YAML 1.2 core schema decimal notation: [-+]? ( \.[0-9]+ | [0-9]+ ( \.[0-9]* )? )
// ( [eE] [-+]? [0-9]+ )?  (no .inf, .nan, hexadecimal or octal).
bool number_syntax(const std::string& s) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - start;
  };
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  std::size_t mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

// .inf, -.inf, .nan and the like (lower case).
bool non_finite_spelling(std::string s) {
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.erase(0, 1);
  if (!s.empty() && s[0] == '.') s.erase(0, 1);
  return s == "inf" || s == "infinity" || s == "nan";
}

// Compact flow-style text of a node: [2, 1], {lower: 1}, 'quoted', appended to OUT until it
// holds more than kMaxQuote characters (a message quotes no more, and aliases can make a small
// file's node astronomically large: [*a, *a] with a: [*b, *b] and so on).
void render_into(const YAML::Node& n, std::string& out) {
  if (out.size() > kMaxQuote) return;
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out += "null";
      return;
    case YAML::NodeType::Scalar:
      out += n.Tag() == "?" ? n.Scalar() : "'" + n.Scalar() + "'";
      return;
    case YAML::NodeType::Sequence:
      out += "[";
      for (std::size_t i = 0; i < n.size() && out.size() <= kMaxQuote; ++i) {
        if (i > 0) out += ", ";
        render_into(n[i], out);
      }
      out += "]";
      return;
    case YAML::NodeType::Map: {
      out += "{";
      bool first = true;
      for (auto it = n.begin(); it != n.end() && out.size() <= kMaxQuote; ++it) {
        if (!first) out += ", ";
        render_into(it->first, out);
        out += ": ";
        render_into(it->second, out);
        first = false;
      }
      out += "}";
      return;
    }
  }
  out += "?";
}

std::string render(const YAML::Node& n) {
  std::string out;
  render_into(n, out);
  return out;
}

// What a value is, for "got ...".
std::string got_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing (an empty value)";
  if (n.IsScalar()) return "'" + clip(n.Scalar()) + "'";
  return clip(render(n));
}

std::string number_text(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::string lower_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string join(const std::vector<std::string>& words, const std::string& last_separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? last_separator : ", ";
    out += words[i];
  }
  return out;
}

// One value in the file: the node, where to point at it, and its full key path.
struct Value {
  YAML::Node node;
  YAML::Mark mark;
  std::string path;
};

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  std::string where(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.line < 0) return source_;
    return source_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }

  [[noreturn]] void fail(const Value& v, const std::string& expected, const std::string& got,
                         const std::string& hint = "") const {
    throw UserError(describe(where(v.mark), v.path, expected, got, hint));
  }

  [[noreturn]] void fail(const Value& v, const std::string& expected) const {
    std::string hint;
    if (v.node.IsScalar() && expected.find("number") != std::string::npos) {
      const std::string s = lower_case(v.node.Scalar());
      if (!numeric_tag(v.node)) {
        hint = "quoted values are strings: remove the quotes";
      } else if (number_syntax(s) || non_finite_spelling(s)) {
        hint = "numbers must be finite and within the range of a double";
      }
    }
    fail(v, expected, got_text(v.node), hint);
  }

  [[noreturn]] void fail_text(const YAML::Mark& mark, const std::string& path,
                              const std::string& text) const {
    throw UserError(where(mark) + ": " + path + ": " + text);
  }

  // A non-empty scalar (names and paths).
  std::string text(const Value& v, const std::string& expected) const {
    if (!v.node.IsScalar() || v.node.Scalar().empty()) fail(v, expected);
    return v.node.Scalar();
  }

  // The index of the option the value names exactly.
  std::size_t choice(const Value& v, const std::vector<std::string>& options) const {
    const std::string expected = "one of " + join(options, " or ");
    if (!v.node.IsScalar()) fail(v, expected);
    const std::string& s = v.node.Scalar();
    const auto it = std::find(options.begin(), options.end(), s);
    if (it == options.end()) {
      const std::string near = suggestion(s, options);
      fail(v, expected, got_text(v.node), near.empty() ? "" : "did you mean " + near + "?");
    }
    return static_cast<std::size_t>(it - options.begin());
  }

  // A finite number (YAML 1.2 core schema decimal notation; no .inf or .nan).
  double number(const Value& v, const std::string& expected = "a number") const {
    const std::optional<double> x = parse_number(v.node);
    if (!x) fail(v, expected);
    return *x;
  }

  double number_where(const Value& v, const std::string& expected,
                      const std::function<bool(double)>& ok) const {
    const double x = number(v, expected);
    if (!ok(x)) fail(v, expected, number_text(x));
    return x;
  }

  int integer(const Value& v, long long lo, long long hi = INT_MAX) const {
    const std::string expected =
        hi == INT_MAX ? "an integer >= " + std::to_string(lo)
                      : "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    const std::optional<long long> x = parse_integer(v.node);
    if (!x || *x < lo || *x > hi) fail(v, expected);
    return static_cast<int>(*x);
  }

  std::uint64_t unsigned_integer(const Value& v, const std::string& expected) const {
    if (!v.node.IsScalar() || !numeric_tag(v.node)) fail(v, expected);
    std::string s = v.node.Scalar();
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    std::uint64_t x = 0;
    if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      fail(v, expected);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (ec != std::errc() || end != s.data() + s.size()) fail(v, expected);
    return x;
  }

  // [min, max]: a list of two numbers satisfying `ok`.
  std::pair<double, double> range(const Value& v, const std::string& expected,
                                  const std::function<bool(double, double)>& ok) const {
    if (!v.node.IsSequence() || v.node.size() != 2) fail(v, expected);
    const std::optional<double> lo = parse_number(v.node[0]), hi = parse_number(v.node[1]);
    if (!lo || !hi || !ok(*lo, *hi)) fail(v, expected, clip(render(v.node)));
    return {*lo, *hi};
  }

 private:
  static std::optional<double> parse_number(const YAML::Node& n) {
    if (!n.IsScalar() || !numeric_tag(n)) return std::nullopt;
    const std::string& s = n.Scalar();
    if (!number_syntax(s)) return std::nullopt;
    double x = 0.0;
    const char* first = s.data() + (s[0] == '-' || s[0] == '+' ? 1 : 0);
    const auto [end, ec] = std::from_chars(first, s.data() + s.size(), x);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(x)) return std::nullopt;
    return s[0] == '-' ? -x : x;
  }

  static std::optional<long long> parse_integer(const YAML::Node& n) {
    if (!n.IsScalar() || !numeric_tag(n)) return std::nullopt;
    std::string s = n.Scalar();
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    const std::size_t start = !s.empty() && s[0] == '-' ? 1 : 0;
    if (s.size() == start || !std::all_of(s.begin() + static_cast<std::ptrdiff_t>(start), s.end(),
                                          [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    long long x = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return x;
  }

  std::string source_;
};

// A mapping: its entries in file order, each key a non-empty scalar given once and (when
// `allowed` is not empty) one of `allowed`.
class Block {
 public:
  Block(const Reader& reader, const Value& v, std::vector<std::string> allowed,
        const std::string& expected = "a mapping")
      : reader_(reader),
        self_(v),
        prefix_(v.path == kDocument ? "" : v.path + "."),
        allowed_(std::move(allowed)) {
    if (!v.node.IsMap()) reader.fail(v, expected);
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : v.node) {
      const YAML::Node& key = kv.first;
      if (!key.IsScalar() || key.Scalar().empty()) {
        reader.fail(Value{key, key.Mark(), child_path("(key)")}, "a key name");
      }
      const std::string name = key.Scalar();
      const std::string path = child_path(name);
      const auto [it, inserted] = seen.emplace(name, key.Mark());
      if (!inserted) {
        reader.fail_text(
            key.Mark(), path,
            "duplicate key (first given at line " + std::to_string(it->second.line + 1) + ")");
      }
      if (!allowed_.empty() &&
          std::find(allowed_.begin(), allowed_.end(), name) == allowed_.end()) {
        const std::string near = suggestion(name, allowed_);
        const std::string where = prefix_.empty() ? "at the top level" : "in " + self_.path;
        reader.fail_text(key.Mark(), path,
                         "unknown key; hint: " +
                             (near.empty() ? "the keys " + where + " are " + join(allowed_, " and ")
                                           : "did you mean " + near + "?"));
      }
      const YAML::Node& value = kv.second;
      entries_.push_back(Value{value, value.IsNull() ? key.Mark() : value.Mark(), path});
      names_.push_back(name);
    }
  }

  const std::vector<Value>& entries() const { return entries_; }
  const std::string& name(std::size_t i) const { return names_[i]; }
  bool empty() const { return entries_.empty(); }

  const Value* find(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    return it == names_.end() ? nullptr : &entries_[static_cast<std::size_t>(it - names_.begin())];
  }

  const Value& require(const std::string& name, const std::string& expected) const {
    const Value* v = find(name);
    if (v == nullptr) {
      reader_.fail(Value{YAML::Node(), self_.mark, child_path(name)}, expected,
                   "nothing (the key is missing)");
    }
    return *v;
  }

 private:
  std::string child_path(const std::string& name) const { return prefix_ + name; }

  const Reader& reader_;
  Value self_;
  std::string prefix_;
  std::vector<std::string> allowed_;
  std::vector<Value> entries_;
  std::vector<std::string> names_;
};

ModelReference parse_model(const Reader& r, const Value& v, const std::string& base_dir) {
  const Block b(r, v, {"urdf", "root", "tip", "plane", "locks", "accept_inertia"});
  ModelReference model;
  const Value& urdf = b.require("urdf", "a path to the URDF file");
  const std::string given = r.text(urdf, "a path to the URDF file");
  const fs::path resolved = (fs::path(base_dir) / given).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    const char* what = fs::exists(resolved, ec) ? "not a regular file" : "no such file";
    r.fail(urdf, "an existing URDF file (relative to the problem file's directory)",
           "'" + clip(given) + "' (resolved to " + resolved.string() + ": " + what + ")");
  }
  model.urdf = resolved.string();
  model.root = r.text(b.require("root", "a link name"), "a link name");
  const Value& tip = b.require("tip", "a link name");
  model.tip = r.text(tip, "a link name");
  if (model.tip == model.root) {
    r.fail(tip, "a link other than model.root", "'" + clip(model.tip) + "' (the root)");
  }
  if (const Value* plane = b.find("plane")) {
    model.plane = r.choice(*plane, {"sagittal", "none"}) == 0 ? "sagittal" : "none";
  }
  if (const Value* locks = b.find("locks")) {
    const Block l(r, *locks, {}, "a mapping from joint names to values (radians or metres)");
    for (std::size_t i = 0; i < l.entries().size(); ++i) {
      model.locks.emplace_back(l.name(i), r.number(l.entries()[i]));
    }
  }
  if (const Value* links = b.find("accept_inertia")) {
    if (!links->node.IsSequence()) r.fail(*links, "a list of link names");
    std::set<std::string> listed;  // a set: a long list must not take quadratic time
    for (std::size_t i = 0; i < links->node.size(); ++i) {
      const Value link{links->node[i], links->node[i].Mark(),
                       links->path + "[" + std::to_string(i) + "]"};
      std::string name = r.text(link, "a link name");
      if (!listed.insert(name).second)
        r.fail(link, "a link name not listed before", "'" + clip(name) + "' again");
      model.accept_inertia.push_back(std::move(name));
    }
  }
  return model;
}

// [a, b, c]: three finite numbers.
std::array<double, 3> parse_triple(const Reader& r, const Value& v, const std::string& expected) {
  if (!v.node.IsSequence() || v.node.size() != 3) r.fail(v, expected);
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i)
    out[i] = r.number(Value{v.node[i], v.node[i].Mark(), v.path + "[" + std::to_string(i) + "]"});
  return out;
}

// frames: { NAME: { parent: LINK, xyz: [x, y, z], rpy: [r, p, y] } }. Parents, name clashes and
// cycles need the URDF: the chain builder checks them (frontend/added_frames.hpp).
std::vector<FrameSpec> parse_frames(const Reader& r, const Value& v) {
  const Block b(r, v, {}, "a mapping from frame names to {parent, xyz, rpy}");
  std::vector<FrameSpec> out;
  for (std::size_t i = 0; i < b.entries().size(); ++i) {
    const Block f(r, b.entries()[i], {"parent", "xyz", "rpy"},
                  "a mapping with parent (a link or frame), xyz (metres) and rpy (radians)");
    FrameSpec spec;
    spec.name = b.name(i);
    spec.parent = r.text(f.require("parent", "a link or frame name"), "a link or frame name");
    if (const Value* x = f.find("xyz")) spec.xyz = parse_triple(r, *x, "[x, y, z] (metres)");
    if (const Value* x = f.find("rpy"))
      spec.rpy = parse_triple(r, *x, "[roll, pitch, yaw] (radians)");
    out.push_back(std::move(spec));
  }
  return out;
}

void parse_trajectory(const Reader& r, const Value& v, Problem& p) {
  const Block b(r, v, {"degree", "control_points", "cyclic"});
  if (const Value* degree = b.find("degree")) p.degree = r.integer(*degree, 1, kMaxDegree);
  const Value* count = b.find("control_points");
  if (count != nullptr) p.control_points = r.integer(*count, 1, kMaxControlPoints);
  if (p.control_points < p.degree + 1) {
    const std::string expected = "at least degree + 1 = " + std::to_string(p.degree + 1);
    if (count != nullptr) r.fail(*count, expected);
    r.fail(Value{YAML::Node(), v.mark, v.path + ".control_points"}, expected,
           std::to_string(p.control_points) + " (the default)");
  }
  if (const Value* cyclic = b.find("cyclic")) {
    const CyclicMode modes[] = {CyclicMode::Mirror, CyclicMode::Periodic, CyclicMode::None};
    p.cyclic = modes[r.choice(*cyclic, {"mirror", "periodic", "none"})];
  }
}

PoseTarget parse_pose(const Reader& r, const Value& v) {
  const Block b(r, v, {"x", "y", "z", "roll", "pitch", "yaw", "joints"},
                "a mapping of tip pose components (x, y, z, roll, pitch, yaw) and joints");
  PoseTarget pose;
  if (const Value* j = b.find("joints")) {
    const Block joints(r, *j, {}, "a mapping from joint names to positions (rad, or m)");
    for (std::size_t i = 0; i < joints.entries().size(); ++i)
      pose.joints[joints.name(i)] = r.number(joints.entries()[i]);
  }
  const std::pair<const char*, std::optional<double> PoseTarget::*> fields[] = {
      {"x", &PoseTarget::x},       {"y", &PoseTarget::y},         {"z", &PoseTarget::z},
      {"roll", &PoseTarget::roll}, {"pitch", &PoseTarget::pitch}, {"yaw", &PoseTarget::yaw}};
  for (const auto& [name, field] : fields) {
    if (const Value* c = b.find(name)) pose.*field = r.number(*c);
  }
  return pose;
}

void parse_boundary(const Reader& r, const Value& v, Problem& p) {
  const Block b(r, v, {"start", "end", "rest", "rest_acceleration"});
  if (const Value* s = b.find("start")) p.start = parse_pose(r, *s);
  if (const Value* e = b.find("end")) p.end = parse_pose(r, *e);
  const Value* rest = b.find("rest");
  const std::vector<std::string> flag = {"false", "true"};
  if (rest != nullptr && r.choice(*rest, flag) == 1) p.rest_order = 1;
  if (const Value* acc = b.find("rest_acceleration"); acc != nullptr && r.choice(*acc, flag) == 1) {
    if (p.rest_order == 0)
      r.fail(*acc, "rest_acceleration together with boundary.rest: true", "true without it",
             "q'' = 0 at the ends is imposed on a motion that starts and ends at rest");
    p.rest_order = 2;
  }
}

// Enough control points for the end conditions (CyclicMap::minimum_control_points), checked once
// both trajectory and boundary are read. TRAJECTORY is the trajectory block (null when absent).
void check_end_conditions(const Reader& r, const Value* trajectory, const Value& document,
                          const Problem& p) {
  const int minimum = CyclicMap::minimum_control_points(p.cyclic, p.rest_order);
  if (p.control_points >= minimum) return;
  const char* rest = p.rest_order == 0   ? ""
                     : p.rest_order == 1 ? " and boundary.rest"
                                         : " and boundary.rest with rest_acceleration";
  const std::string expected = "at least " + std::to_string(minimum) + " for cyclic " +
                               cyclic_name(p.cyclic) + rest + " (the end conditions fix " +
                               std::to_string(minimum - 1) + " per joint, one must be free)";
  YAML::Mark mark = trajectory ? trajectory->mark : document.mark;
  bool given = false;
  if (trajectory) {
    const Block b(r, *trajectory, {});
    if (const Value* count = b.find("control_points")) {
      mark = count->mark;
      given = true;
    }
  }
  r.fail(Value{YAML::Node(), mark, "trajectory.control_points"}, expected,
         std::to_string(p.control_points) + (given ? "" : " (the default)"),
         "raise trajectory.control_points to " + std::to_string(minimum));
}

void parse_limits(const Reader& r, const Value& v, Problem& p) {
  const Block b(r, v, {}, "a mapping from joint names (or all) to limit overrides");
  const std::vector<std::string> fields = {"lower", "upper", "velocity", "effort"};
  for (std::size_t i = 0; i < b.entries().size(); ++i) {
    const Value& e = b.entries()[i];
    const std::string& name = b.name(i);
    if (name == "*") r.fail(e, "a joint name or all", "'*'", "write all for every joint");
    const Block o(r, e, fields, "a mapping with any of lower, upper, velocity, effort");
    if (o.empty()) r.fail(e, "at least one of lower, upper, velocity, effort", "an empty mapping");
    LimitOverride limit;
    if (const Value* x = o.find("lower")) limit.lower = r.number(*x);
    if (const Value* x = o.find("upper")) limit.upper = r.number(*x);
    const auto positive = [](double x) { return x > 0.0; };
    if (const Value* x = o.find("velocity")) {
      limit.velocity = r.number_where(*x, "a number > 0 (rad/s or m/s)", positive);
    }
    if (const Value* x = o.find("effort")) {
      limit.effort = r.number_where(*x, "a number > 0 (N m or N)", positive);
    }
    if (limit.lower && limit.upper && !(*limit.lower < *limit.upper)) {
      r.fail(e, "lower < upper",
             "lower " + number_text(*limit.lower) + ", upper " + number_text(*limit.upper));
    }
    p.limits[name == "all" ? "*" : name] = limit;
  }
  // A joint's entry wins over "all": their combination must still be consistent.
  const auto all = p.limits.find("*");
  if (all == p.limits.end()) return;
  for (std::size_t i = 0; i < b.entries().size(); ++i) {
    if (b.name(i) == "all") continue;
    const LimitOverride& own = p.limits.at(b.name(i));
    const std::optional<double> lower = own.lower ? own.lower : all->second.lower;
    const std::optional<double> upper = own.upper ? own.upper : all->second.upper;
    if (lower && upper && !(*lower < *upper)) {
      r.fail(b.entries()[i], "lower < upper (with the values from limits.all)",
             "lower " + number_text(*lower) + ", upper " + number_text(*upper));
    }
  }
}

void parse_zmp(const Reader& r, const Value& v, Problem& p) {
  const Block b(r, v, {"x", "y", "form"});
  const auto ordered = [](double lo, double hi) { return lo < hi; };
  const std::string expected = "[min, max] with min < max (metres, root frame)";
  if (const Value* x = b.find("x")) p.zmp_x = r.range(*x, expected, ordered);
  if (const Value* y = b.find("y")) p.zmp_y = r.range(*y, expected, ordered);
  if (!p.zmp_x && !p.zmp_y) r.fail(v, "bounds x, y or both", "neither");
  if (const Value* form = b.find("form")) {
    p.zmp_ratio_free = r.choice(*form, {"ratio", "ratio_free"}) == 1;
  }
}

// A convex polygon of at least three corners [[x, y], ...] with an area, metres.
std::vector<std::pair<double, double>> parse_polygon(const Reader& r, const Value& v) {
  const std::string expected =
      "a convex polygon [[x, y], [x, y], [x, y], ...] of at least 3 corners (metres)";
  if (!v.node.IsSequence() || v.node.size() < 3) r.fail(v, expected);
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < v.node.size(); ++i) {
    const Value corner{v.node[i], v.node[i].Mark(), v.path + "[" + std::to_string(i) + "]"};
    out.push_back(r.range(corner, "a corner [x, y] (metres)", [](double, double) { return true; }));
  }
  if (!is_convex_polygon(out))
    r.fail(v, expected, clip(render(v.node)) + " (not convex, or without an area)");
  return out;
}

void parse_swing(const Reader& r, const Value& v, Problem& p) {
  const Block b(r, v, {"sole", "clearance", "lift", "lift_window"});
  p.swing_sole = parse_polygon(r, b.require("sole", "the swing sole's corners in the tip frame"));
  if (const Value* x = b.find("clearance")) p.swing_clearance = r.number(*x, "a height (metres)");
  if (const Value* x = b.find("lift"))
    p.swing_lift = r.number_where(*x, "a height above the clearance (metres)",
                                  [&](double h) { return h > p.swing_clearance; });
  if (const Value* x = b.find("lift_window"))
    p.swing_lift_window =
        r.range(*x, "[from, to] with 0 <= from <= to <= 1 (normalised time)",
                [](double a, double b) { return 0.0 <= a && a <= b && b <= 1.0; });
}

void parse_contact(const Reader& r, const Value& v, Problem& p) {
  const Block b(r, v, {"friction", "normal_min", "sole"});
  if (const Value* x = b.find("friction"))
    p.friction = r.number_where(*x, "a friction coefficient > 0", [](double m) { return m > 0.0; });
  if (const Value* x = b.find("sole")) p.sole = parse_polygon(r, *x);
  if (const Value* x = b.find("normal_min")) {
    const std::string expected =
        "a force > 0 in newtons, or a percentage of the robot's weight in (0%, 100%]";
    if (!x->node.IsScalar() || !numeric_tag(x->node)) r.fail(*x, expected);
    const std::string text = x->node.Scalar();
    if (!text.empty() && text.back() == '%') {
      Value percent = *x;
      percent.node = YAML::Node(text.substr(0, text.size() - 1));
      percent.node.SetTag("?");
      const double f =
          r.number_where(percent, expected, [](double f) { return f > 0.0 && f <= 100.0; });
      p.normal_min = ForceBound{f / 100.0, true};
    } else {
      p.normal_min =
          ForceBound{r.number_where(*x, expected, [](double f) { return f > 0.0; }), false};
    }
  }
}

void parse_discretisation(const Reader& r, const Value& v, Discretisation& d) {
  const Block b(r, v, {"method", "grid", "intervals", "splits", "form", "order", "tol"});
  if (const Value* x = b.find("method")) {
    d.method = r.choice(*x, {"classical", "safe"}) == 0 ? MethodKind::Classical : MethodKind::Safe;
  }
  // Bounded so that a typo cannot ask for a solve of days (docs/LIMITS.md); plans use tens to
  // hundreds.
  if (const Value* x = b.find("grid")) d.grid = r.integer(*x, 2, kMaxGrid);
  if (const Value* x = b.find("intervals")) d.intervals = r.integer(*x, 1, kMaxIntervals);
  if (const Value* x = b.find("splits")) d.splits = r.integer(*x, 1, kMaxSplits);
  if (const Value* x = b.find("form")) {
    const std::vector<std::string> forms = {"natural", "centered", "taylor"};
    d.form = forms[r.choice(*x, forms)];
  }
  if (const Value* x = b.find("order")) d.order = r.integer(*x, 1, 4);
  if (const Value* x = b.find("tol")) {
    d.tol = r.number_where(*x, "a number >= 0", [](double t) { return t >= 0.0; });
  }
}

void parse_solver(const Reader& r, const Value& v, SolverSettings& s) {
  const Block b(r, v,
                {"tol", "max_iterations", "restarts", "margin", "start", "stall_change",
                 "stall_hover", "stall_hover_below"});
  if (const Value* x = b.find("tol")) {
    s.tol = r.number_where(*x, "a number > 0", [](double t) { return t > 0.0; });
  }
  if (const Value* x = b.find("max_iterations")) s.max_iterations = r.integer(*x, 1);
  if (const Value* x = b.find("restarts")) s.restarts = r.integer(*x, 0);
  if (const Value* x = b.find("margin")) {
    s.margin = r.number_where(*x, "a number >= 0", [](double m) { return m >= 0.0; });
  }
  auto fraction = [&](const Value& x) {
    return r.number_where(x, "a number in (0, 0.01]", [](double f) { return f > 0 && f <= 0.01; });
  };
  if (const Value* x = b.find("stall_change")) s.stall_change = fraction(*x);
  if (const Value* x = b.find("stall_hover")) s.stall_hover = fraction(*x);
  if (const Value* x = b.find("stall_hover_below")) s.stall_hover_below = fraction(*x);
  if (const Value* x = b.find("start")) {
    const std::vector<std::string> starts = {"random", "classical"};
    s.classical_start = r.choice(*x, starts) == 1;
  }
}

/// mirror: {JOINT: JOINT, ...}: explicit left/right pairs, each pair given once (either way).
void parse_mirror(const Reader& r, const Value& v, Problem& p) {
  const Block b(r, v, {}, "a mapping from a joint to the joint that mirrors it");
  std::set<std::string> keys, values;  // sets: a long map must not take quadratic time
  for (std::size_t i = 0; i < b.entries().size(); ++i) {
    const std::string& a = b.name(i);
    const std::string other = r.text(b.entries()[i], "a joint name");
    if (other == a) r.fail(b.entries()[i], "a joint other than " + a, "'" + other + "'");
    if (keys.count(other) || values.count(other) || values.count(a))
      r.fail(b.entries()[i], "each joint in one pair only", "'" + other + "' paired again");
    keys.insert(a);
    values.insert(other);
    p.mirror[a] = other;
  }
}

// walk: {steps: N}. The steps alternate a mirrored rest-to-rest step and its mirror image
// (runtime/planner/walk.hpp), so the file must say so: cyclic mirror, boundary.rest, both soles.
void parse_walk(const Reader& r, const Value& v, Problem& p) {
  const Block b(r, v, {"steps", "turn"});
  WalkSettings w;
  if (const Value* n = b.find("steps")) w.steps = r.integer(*n, 1, 64);
  if (const Value* t = b.find("turn"))
    w.turn = r.number_where(*t, "a yaw per step from -0.5 to 0.5 rad",
                            [](double x) { return x >= -0.5 && x <= 0.5; });
  if (p.rest_order == 0)
    r.fail(v, "boundary.rest: true for a walk", "a walk without it",
           "every step of a walk starts and ends at rest, where the stance changes feet");
  if (p.cyclic != CyclicMode::Mirror)
    r.fail(v, "trajectory.cyclic: mirror for a walk", cyclic_name(p.cyclic),
           "each step ends in the mirror image of its start, where the next step, on the other "
           "sole, begins");
  if (p.swing_sole.empty() || p.sole.empty())
    r.fail(v, "contact.sole and swing.sole for a walk", "a walk without them",
           "each foot is the stance sole of every other step");
  // The feet meet the ground at each exchange only when the swing sole starts flat on it.
  const PoseTarget& s = p.start;
  const bool flat = s.z && *s.z == p.swing_clearance && s.pitch && *s.pitch == 0.0 &&
                    s.roll.value_or(0.0) == 0.0 && p.swing_clearance == 0.0;
  if (!flat)
    r.fail(v,
           "a walk whose swing sole starts flat on the ground (boundary.start z 0, pitch 0, "
           "roll 0 or unset; swing.clearance 0)",
           "another start", "each step's start is where the previous one put its foot down");
  const PoseTarget& e = p.end;
  if (e.x || e.y || e.z || e.roll || e.pitch || e.yaw || !e.joints.empty() || !s.joints.empty())
    r.fail(v, "a walk with no boundary.end and no joint targets",
           "boundary.end or boundary.start.joints",
           "the end of each step is the mirror image of its start");
  p.walk = w;
}

}  // namespace

Problem parse_problem(const YAML::Node& doc, const std::string& source,
                      const std::string& base_dir) {
  const Reader r(source);
  const Block top(r, Value{doc, doc.Mark(), kDocument},
                  {"model", "frames", "trajectory", "boundary", "duration", "limits", "zmp",
                   "contact", "swing", "clearance", "cost", "discretisation", "solver", "seed",
                   "mirror", "mirror_tolerance", "walk"},
                  "a mapping (the problem's keys)");
  Problem p;
  p.source = source;
  p.model = parse_model(r, top.require("model", "a mapping with urdf, root and tip"), base_dir);
  p.model.source = source;
  p.model.frames_key = "frames";
  if (const Value* v = top.find("frames")) p.model.frames = parse_frames(r, *v);
  if (const Value* v = top.find("trajectory")) parse_trajectory(r, *v, p);
  if (const Value* v = top.find("boundary")) parse_boundary(r, *v, p);
  check_end_conditions(r, top.find("trajectory"), Value{doc, doc.Mark(), kDocument}, p);
  if (const Value* v = top.find("duration")) {
    p.duration = r.range(*v, "[min, max] with 0 < min < max (seconds)",
                         [](double lo, double hi) { return 0.0 < lo && lo < hi; });
  }
  if (const Value* v = top.find("limits")) parse_limits(r, *v, p);
  if (const Value* v = top.find("zmp")) parse_zmp(r, *v, p);
  if (const Value* v = top.find("contact")) parse_contact(r, *v, p);
  if (const Value* v = top.find("swing")) parse_swing(r, *v, p);
  if (const Value* v = top.find("clearance")) p.clearance = r.number(*v, "a number (metres)");
  if (const Value* v = top.find("cost")) {
    p.cost = r.choice(*v, {"time", "energy"}) == 0 ? CostKind::Time : CostKind::Energy;
  }
  if (const Value* v = top.find("discretisation")) parse_discretisation(r, *v, p.discretisation);
  if (const Value* v = top.find("solver")) parse_solver(r, *v, p.solver);
  if (const Value* v = top.find("seed")) p.seed = r.unsigned_integer(*v, "a non-negative integer");
  if (const Value* v = top.find("mirror")) parse_mirror(r, *v, p);
  if (const Value* v = top.find("mirror_tolerance"))
    p.mirror_tolerance = r.range(*v, "[metres, radians], both >= 0",
                                 [](double m, double a) { return m >= 0.0 && a >= 0.0; });
  if (const Value* v = top.find("walk")) parse_walk(r, *v, p);
  return p;
}

YAML::Node parse_problem_document(const std::string& text, const std::string& path) {
  const Reader r(path);
  try {
    const DocumentStarts starts = document_starts(text);
    if (starts.stuck)
      throw UserError(describe(r.where(starts.marks.back()), "(document)", "valid YAML",
                               "text the YAML parser cannot read past",
                               "a ',' outside any [...] or {...}?"));
    if (starts.marks.empty()) {
      throw UserError(describe(path, "(document)", "a mapping (the problem's keys)",
                               "nothing (the file is empty)"));
    }
    if (starts.marks.size() > 1) {
      throw UserError(describe(r.where(starts.marks[1]), "(document)", "one YAML document",
                               std::to_string(starts.marks.size()) + " documents"));
    }
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw UserError(describe(r.where(e.mark), "(document)", "valid YAML", e.msg));
  } catch (const YAML::Exception& e) {
    throw UserError(describe(path, "(document)", "valid YAML", e.what()));
  }
}

YAML::Node read_problem_document(const std::string& path) {
  return parse_problem_document(read_input_file(path, "problem file", kMaxProblemBytes), path);
}

Problem parse_problem_text(const std::string& text, const std::string& path,
                           const std::string& base_dir) {
  return parse_problem(parse_problem_document(text, path), path, base_dir);
}

Problem read_problem_file(const std::string& path) {
  return parse_problem(read_problem_document(path), path, problem_base_dir(path));
}

std::string problem_base_dir(const std::string& path) {
  return fs::path(path).parent_path().string();
}

}  // namespace safemotion
