#include "runtime/multistart/run_record.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <vector>

#include "frontend/errors.hpp"

namespace safemotion::multistart {
namespace {

const char* const kColumns[] = {"seed",        "method",    "cost_function",   "status",
                                "converged",   "cost",      "iterations",      "solve_seconds",
                                "run_seconds", "certified", "worst_violation", "worst_constraint"};
constexpr std::size_t kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);

std::string number(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// TEXT with every byte that is not part of valid UTF-8 replaced by U+FFFD (nlohmann's replace
// handler): a status quoting a user's file may hold any bytes, and the summary is JSON.
std::string as_utf8(const std::string& text) {
  using Json = nlohmann::json;
  return Json::parse(Json(text).dump(-1, ' ', false, Json::error_handler_t::replace))
      .get<std::string>();
}

}  // namespace

// RFC 4180: a field with a comma or quote is quoted, its quotes doubled. Line breaks and other
// control characters (a solver message may hold some) become spaces: one run, one line.
std::string csv_field(const std::string& field) {
  std::string text = as_utf8(field);
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

namespace {

// The fields of LINE, or nullopt when a quoted field is not closed properly.
std::optional<std::vector<std::string>> split_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c != '"') {
        fields.back() += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        in_quotes = false;
        if (i + 1 < line.size() && line[i + 1] != ',') return std::nullopt;
      }
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '"' && fields.back().empty()) {
      in_quotes = true;
    } else {
      fields.back() += c;
    }
  }
  if (in_quotes) return std::nullopt;
  return fields;
}

struct RowReader {
  const std::string& file;
  long line;

  [[noreturn]] void fail(const std::string& column, const std::string& expected,
                         const std::string& got) const {
    throw UserError(describe(file, "line " + std::to_string(line) + ", column " + column, expected,
                             "'" + got + "'",
                             "results files are written by safeplan multistart and sweep; remove "
                             "the line to have its run done again"));
  }
  double real(const std::string& column, const std::string& text) const {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE) fail(column, "a number", text);
    return v;
  }
  std::optional<double> optional_real(const std::string& column, const std::string& text) const {
    if (text.empty()) return std::nullopt;
    return real(column, text);
  }
  bool flag(const std::string& column, const std::string& text) const {
    if (text != "0" && text != "1") fail(column, "0 or 1", text);
    return text == "1";
  }
  std::uint64_t unsigned_integer(const std::string& column, const std::string& text) const {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE)
      fail(column, "an unsigned integer", text);
    return v;
  }
};

}  // namespace

bool RunRecord::succeeded() const { return converged() && (method != "safe" || certified); }

RunRecord record_from_plan(const Problem& problem, const planner::PlanResult& result,
                           double run_seconds) {
  RunRecord r;
  r.seed = problem.seed;
  r.method = problem.discretisation.method == MethodKind::Safe ? "safe" : "classical";
  r.cost_function = problem.cost == CostKind::Time ? "time" : "energy";
  r.status = result.status;
  r.solver_converged = result.solve.converged;
  if (!result.solve.x.empty()) r.cost = result.solve.cost;
  r.iterations = result.solve.iterations;
  // A classical start is part of the solve (solver.start: classical).
  r.solve_seconds = result.solve.seconds;
  if (result.classical_start) {
    r.iterations += result.classical_start->iterations;
    r.solve_seconds += result.classical_start->seconds;
  }
  r.run_seconds = run_seconds;
  r.certified = result.certified;
  if (result.dense && result.solve.converged) {  // a failed solve's last point has one too
    const std::vector<planner::DenseCheck::Item>& items = result.dense->items;
    for (std::size_t i = 0; i < items.size() && i < result.constraints.size(); ++i) {
      const double excess = items[i].worst - result.constraints[i].limit;
      if (!r.worst_violation || excess > *r.worst_violation) {
        r.worst_violation = excess;
        r.worst_constraint = result.constraints[i].name;
      }
    }
  }
  return r;
}

std::string csv_header() {
  std::string line;
  for (std::size_t i = 0; i < kColumnCount; ++i) line += (i ? "," : "") + std::string(kColumns[i]);
  return line;
}

std::string csv_row(const RunRecord& r) {
  const std::vector<std::string> fields = {
      std::to_string(r.seed),
      r.method,
      r.cost_function,
      r.status,
      r.solver_converged ? "1" : "0",
      r.cost ? number(*r.cost, 17) : "",
      std::to_string(r.iterations),
      number(r.solve_seconds, 6),
      number(r.run_seconds, 6),
      r.certified ? "1" : "0",
      r.worst_violation ? number(*r.worst_violation, 17) : "",
      r.worst_constraint,
  };
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csv_field(fields[i]);
  return line;
}

RunRecord parse_csv_row(const std::string& line, const std::string& file, long line_number) {
  const RowReader in{file, line_number};
  const std::optional<std::vector<std::string>> fields = split_fields(line);
  if (!fields || fields->size() != kColumnCount)
    in.fail("(all)",
            std::to_string(kColumnCount) + " comma-separated fields (" + csv_header() + ")", line);
  const std::vector<std::string>& f = *fields;
  RunRecord r;
  r.seed = in.unsigned_integer("seed", f[0]);
  r.method = f[1];
  if (r.method != "classical" && r.method != "safe") in.fail("method", "classical or safe", f[1]);
  r.cost_function = f[2];
  if (r.cost_function != "time" && r.cost_function != "energy")
    in.fail("cost_function", "time or energy", f[2]);
  r.status = f[3];
  if (r.status.empty()) in.fail("status", "a solver status", f[3]);
  if (as_utf8(r.status) != r.status) in.fail("status", "text in UTF-8", as_utf8(f[3]));
  r.solver_converged = in.flag("converged", f[4]);
  r.cost = in.optional_real("cost", f[5]);
  const std::uint64_t iterations = in.unsigned_integer("iterations", f[6]);
  if (iterations > (1u << 30)) in.fail("iterations", "an iteration count", f[6]);
  r.iterations = static_cast<int>(iterations);
  r.solve_seconds = in.real("solve_seconds", f[7]);
  r.run_seconds = in.real("run_seconds", f[8]);
  r.certified = in.flag("certified", f[9]);
  r.worst_violation = in.optional_real("worst_violation", f[10]);
  r.worst_constraint = f[11];
  if (as_utf8(r.worst_constraint) != r.worst_constraint)
    in.fail("worst_constraint", "text in UTF-8", as_utf8(f[11]));
  return r;
}

}  // namespace safemotion::multistart
