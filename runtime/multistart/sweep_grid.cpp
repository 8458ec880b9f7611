#include "runtime/multistart/sweep_grid.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "frontend/errors.hpp"

namespace safemotion::multistart {
namespace {

const char* const kForm = "KEY=FROM:TO:STEP (e.g. boundary.end.x=0.02:0.1:0.01) or KEY=A,B,...";

[[noreturn]] void fail(const std::string& flag, const std::string& expected, const std::string& got,
                       const std::string& hint = "") {
  throw UserError(describe("command line", flag, expected, got, hint));
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == separator)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  return parts;
}

// A finite number written in full (no trailing text), for a range's bounds and step.
double number(const std::string& flag, const std::string& what, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    fail(flag, what + " as a number", "'" + text + "'", kForm);
  return v;
}

// How many digits TEXT has after its decimal point; -1 when it has an exponent.
int decimals(const std::string& text) {
  if (text.find_first_of("eE") != std::string::npos) return -1;
  const std::size_t point = text.find('.');
  return point == std::string::npos ? 0 : static_cast<int>(text.size() - point - 1);
}

std::vector<std::string> range_values(const std::string& flag, const std::string& range) {
  const std::vector<std::string> parts = split(range, ':');
  if (parts.size() != 3) fail(flag, kForm, "'" + range + "'");
  const double from = number(flag, "FROM", parts[0]), to = number(flag, "TO", parts[1]),
               step = number(flag, "STEP", parts[2]);
  if (step == 0) fail(flag, "STEP other than 0", "'" + parts[2] + "'");
  if (step > 0 ? from > to : from < to)
    fail(flag, step > 0 ? "FROM <= TO for STEP > 0" : "FROM >= TO for STEP < 0", "'" + range + "'",
         "the sign of STEP says which way FROM:TO:STEP counts");
  const double steps = std::floor((to - from) / step + 1e-6);
  if (steps + 1 > static_cast<double>(kMaxSweepPoints))
    fail(flag, "at most " + std::to_string(kMaxSweepPoints) + " values",
         "about " + std::to_string(static_cast<long long>(steps + 1)));
  int digits = 0;
  for (const std::string& part : parts)
    digits = decimals(part) < 0 ? -1 : std::max(digits, decimals(part));
  std::vector<std::string> values;
  for (long i = 0; i <= static_cast<long>(steps); ++i) {
    const double v = from + static_cast<double>(i) * step;
    char text[64];
    if (digits >= 0)
      std::snprintf(text, sizeof text, "%.*f", digits, v);
    else
      std::snprintf(text, sizeof text, "%.15g", v);
    values.push_back(text);
  }
  return values;
}

}  // namespace

SweepAxis parse_sweep_axis(const std::string& text, bool with) {
  SweepAxis axis;
  axis.flag = (with ? "--with " : "--set ") + text;
  axis.with_previous = with;
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) fail(axis.flag, kForm, "'" + text + "'");
  axis.key = text.substr(0, equals);
  const std::string values = text.substr(equals + 1);
  if (axis.key == "seed")
    fail(axis.flag, "a key other than seed", "seed",
         "the runs of every point take the seeds seed .. seed + K - 1: give --seed");
  if (values.find(':') != std::string::npos) {
    axis.values = range_values(axis.flag, values);
  } else {
    axis.values = split(values, ',');
    for (const std::string& v : axis.values)
      if (v.empty()) fail(axis.flag, kForm, "an empty value in '" + values + "'");
  }
  return axis;
}

std::size_t grid_size(const std::vector<SweepAxis>& axes) {
  std::set<std::string> keys;
  std::size_t size = 1;
  const SweepAxis* dimension = nullptr;  // the --set a --with goes with
  for (const SweepAxis& a : axes) {
    if (!keys.insert(a.key).second)
      fail(a.flag, "each key in one --set or --with", a.key + " again",
           "list its values in one of them");
    if (a.with_previous) {
      if (!dimension) fail(a.flag, "a --set before it, to vary with", "none");
      if (a.values.size() != dimension->values.size())
        fail(a.flag, std::to_string(dimension->values.size()) + " values, as " + dimension->flag,
             std::to_string(a.values.size()));
      continue;
    }
    dimension = &a;
    size *= a.values.size();
    if (size > kMaxSweepPoints)
      fail(a.flag, "a grid of at most " + std::to_string(kMaxSweepPoints) + " points",
           "more with this --set");
  }
  return size;
}

std::vector<std::string> grid_point(const std::vector<SweepAxis>& axes, std::size_t index) {
  std::vector<std::string> values(axes.size());
  // The last dimension varies fastest; a --with takes the index of its --set.
  std::size_t end = axes.size();
  for (std::size_t a = axes.size(); a-- > 0;) {
    if (axes[a].with_previous) continue;
    const std::size_t n = axes[a].values.size();
    for (std::size_t b = a; b < end; ++b) values[b] = axes[b].values[index % n];
    index /= n;
    end = a;
  }
  return values;
}

}  // namespace safemotion::multistart
