#include "runtime/multistart/sweep_library.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "frontend/errors.hpp"
#include "frontend/input_file.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion::multistart {
namespace {

namespace fs = std::filesystem;

std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string short_number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// Lower cost first; of equal costs the lower seed, whatever order the runs finished in.
bool beats(const RunRecord& a, const std::optional<RunRecord>& b) {
  if (!b) return true;
  if (*a.cost != *b->cost) return *a.cost < *b->cost;
  return a.seed < b->seed;
}

}  // namespace

bool library_candidate(const RunRecord& r) { return r.converged() && r.certified && r.cost; }

LibraryDirectory::LibraryDirectory(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const fs::file_status status = fs::status(path_, ec);
  if (!fs::exists(status)) {
    if (!fs::create_directory(path_, ec))
      throw UserError(describe(path_, "(directory)", "a directory this can create", ec.message(),
                               "create its parent first"));
    created_ = true;
    return;
  }
  if (!fs::is_directory(status))
    throw UserError(describe(path_, "(directory)", "a directory for the library", "a file"));
  if (!fs::exists(library_runs_path(path_)) && !fs::is_empty(path_, ec))
    throw UserError(describe(path_, "(directory)",
                             "an empty directory or a library made by safeplan sweep (with "
                             "runs.csv)",
                             "a directory with other files", "choose another -o"));
}

void LibraryDirectory::remove_if_new_and_empty() {
  std::error_code ec;
  if (created_ && fs::is_empty(path_, ec)) fs::remove(path_, ec);
}

Library::Library(std::string directory, std::size_t points)
    : directory_(std::move(directory)), points_(points) {}

std::string Library::file_path(std::size_t point) const {
  return (fs::path(directory_) / point_file_name(point)).string();
}

void Library::count(const RunRecord& r) {
  Point& p = points_.at(r.point);
  ++p.runs;
  if (library_candidate(r)) ++p.certified;
}

void Library::remember(const RunRecord& r) {
  Point& p = points_.at(r.point);
  if (library_candidate(r) && beats(r, p.best)) p.best = r;
}

void Library::check_best_files() {
  for (std::size_t i = 0; i < points_.size(); ++i) {
    Point& p = points_[i];
    if (!p.best) continue;
    const std::string path = file_path(i);
    // Read as every input file is (docs/LIMITS.md): a pipe or a device planted in the library
    // is refused, not read without end, and a document nested beyond the limit is not parsed.
    nlohmann::json doc;
    if (fs::exists(path)) {
      const std::string text = read_input_file(path, "trajectory file", kMaxTrajectoryBytes);
      check_json_depth(text, path, "(file)");
      doc = nlohmann::json::parse(text, nullptr, false);
    }
    const nlohmann::json* cost = nullptr;
    if (doc.is_object() && doc.contains("solver") && doc["solver"].is_object() &&
        doc["solver"].contains("cost"))
      cost = &doc["solver"]["cost"];
    const std::string expected = "the plan of point " + std::to_string(i) + "'s best run (seed " +
                                 std::to_string(p.best->seed) + ", cost " + exact(*p.best->cost) +
                                 "), as runs.csv records";
    const std::string hint =
        "remove point " + std::to_string(i) + "'s rows from runs.csv to plan it again";
    if (!cost || !cost->is_number() || !doc.contains("duration") || !doc["duration"].is_number())
      throw UserError(
          describe(path, "(file)", expected, fs::exists(path) ? "another file" : "no file", hint));
    if (cost->get<double>() != *p.best->cost)
      throw UserError(describe(path, "solver.cost", expected, exact(cost->get<double>()), hint));
    p.duration = doc["duration"].get<double>();
  }
}

void Library::offer(const RunRecord& r, double duration, const std::string& file_text) {
  Point& p = points_.at(r.point);
  if (!library_candidate(r) || !beats(r, p.best)) return;
  write_file_atomically(file_path(r.point), file_text);
  p.best = r;
  p.duration = duration;
}

std::size_t Library::points_with_plan() const {
  std::size_t n = 0;
  for (const Point& p : points_) n += p.best ? 1 : 0;
  return n;
}

void Library::write_index(const std::vector<SweepAxis>& axes,
                          const std::vector<SweepPoint>& points) const {
  std::string text = "point";
  for (const SweepAxis& a : axes) text += "," + csv_field(a.key);
  text += ",runs,certified_runs,certified,seed,cost,duration,file\n";
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Point& p = points_[i];
    text += std::to_string(i);
    for (const std::string& v : points.at(i).values) text += "," + csv_field(v);
    text += "," + std::to_string(p.runs) + "," + std::to_string(p.certified);
    if (p.best)
      text += ",1," + std::to_string(p.best->seed) + "," + exact(*p.best->cost) + "," +
              exact(p.duration) + "," + point_file_name(i) + "\n";
    else
      text += ",0,,,,\n";
  }
  write_file_atomically(library_index_path(directory_), text);
}

std::string Library::table(const std::vector<SweepAxis>& axes,
                           const std::vector<SweepPoint>& points, long runs_per_point) const {
  constexpr std::size_t kRows = 100;
  std::string md = "## Sweep: " + std::to_string(points_.size()) +
                   (points_.size() == 1 ? " point, " : " points, ") +
                   std::to_string(runs_per_point) + (runs_per_point == 1 ? " run" : " runs") +
                   " each\n\n| point |";
  std::string rule = "|---:|";
  for (const SweepAxis& a : axes) {
    md += " " + a.key + " |";
    rule += "---:|";
  }
  md += " certified runs | cost | duration (s) | file |\n" + rule + "---:|---:|---:|---|\n";
  for (std::size_t i = 0; i < points_.size() && i < kRows; ++i) {
    const Point& p = points_[i];
    md += "| " + std::to_string(i) + " |";
    for (const std::string& v : points.at(i).values) md += " " + v + " |";
    md += " " + std::to_string(p.certified) + " of " + std::to_string(p.runs) + " |";
    if (p.best)
      md += " " + short_number(*p.best->cost) + " | " + short_number(p.duration) + " | " +
            point_file_name(i) + " |\n";
    else
      md += " | | (none certified) |\n";
  }
  if (points_.size() > kRows)
    md += "\nThe first " + std::to_string(kRows) + " points; every one is in index.csv.\n";
  return md;
}

}  // namespace safemotion::multistart
