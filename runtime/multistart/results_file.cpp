#include "runtime/multistart/results_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

#include "frontend/errors.hpp"
#include "frontend/input_file.hpp"
#include "runtime/trajectory/atomic_write.hpp"

namespace safemotion::multistart {
namespace {

using Json = nlohmann::ordered_json;

std::string choose_another(const ResultsLayout& layout) {
  return std::string("results files are written by ") + layout.command + "; choose another -o";
}

[[noreturn]] void fail_io(const std::string& path, const std::string& what) {
  throw UserError(describe(path, "(file)", "a readable and writable results file",
                           what + ": " + std::strerror(errno)));
}

std::string read_all(int fd, const std::string& path) {
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail_io(path, "cannot read it");
    if (got == 0) return text;
    if (text.size() + static_cast<std::size_t>(got) > kMaxResultsBytes)
      throw UserError(describe(path, "(file)", "a readable results file",
                               "a file of more than " + size_text(kMaxResultsBytes),
                               "a results file may hold at most " + size_text(kMaxResultsBytes) +
                                   " (docs/LIMITS.md); choose another -o"));
    text.append(buf, static_cast<std::size_t>(got));
  }
}

// Settings as "a.b.c" -> compact JSON, for naming what differs.
void flatten(const Json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else {
    out[prefix] = j.dump();
  }
}

// The settings keys the summary reads (summary.cpp) must have the types multistart_settings
// writes: a settings line edited by hand to hold, say, "cost": 4 is refused here, not when the
// summary is written.
void check_settings_types(const Json& settings, const std::string& path, const std::string& hint) {
  const auto expect = [&](const Json& within, const std::string& where, const char* key,
                          bool (Json::*is)() const noexcept, const char* what) {
    const auto it = within.find(key);
    if (it == within.end() || ((*it).*is)()) return;
    throw UserError(
        describe(path, "line 1, settings " + where + key, what, it->dump().substr(0, 40), hint));
  };
  expect(settings, "", "problem_file", &Json::is_string, "a string");
  expect(settings, "", "method", &Json::is_string, "a string");
  expect(settings, "", "cost", &Json::is_string, "a string");
  expect(settings, "", "dense_samples", &Json::is_number_integer, "an integer");
  for (const char* block : {"model", "problem", "discretisation", "solver"})
    expect(settings, "", block, &Json::is_object, "an object");
  const auto d = settings.find("discretisation");
  if (d == settings.end()) return;
  for (const char* key : {"grid", "intervals", "splits"})
    expect(*d, "discretisation.", key, &Json::is_number_integer, "an integer");
  expect(*d, "discretisation.", "tol", &Json::is_number, "a number");
  expect(*d, "discretisation.", "form", &Json::is_string, "a string");
}

}  // namespace

ResultsContent parse_results(const std::string& text, const std::string& path,
                             const ResultsLayout& layout) {
  ResultsContent c;
  const std::string prefix = std::string("# ") + layout.format + " ";
  const std::string hint = choose_another(layout);
  const std::string header = results_header(layout);
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::size_t> row_of_run;  // in c.records
  std::size_t at = 0;
  for (long line_number = 1;; ++line_number) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) {
      c.discarded_partial_line = at < text.size();
      if (line_number <= 2)
        throw UserError(describe(path, "line " + std::to_string(line_number),
                                 "the settings line and the column header of a results file",
                                 "the end of the file", hint));
      return c;
    }
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    c.complete_bytes = at;
    if (line_number == 1) {
      if (line.compare(0, prefix.size(), prefix) != 0)
        throw UserError(describe(path, "line 1", "'" + prefix + "{settings}'",
                                 "'" + line.substr(0, 60) + "'", hint));
      check_json_depth(line.substr(prefix.size()), path, "line 1");
      c.settings = Json::parse(line.substr(prefix.size()), nullptr, false);
      if (!c.settings.is_object())
        throw UserError(describe(path, "line 1",
                                 "the settings as a JSON object after '" + prefix + "'",
                                 "'" + line.substr(prefix.size(), 60) + "'", hint));
      check_settings_types(c.settings, path, hint);
    } else if (line_number == 2) {
      if (line != header)
        throw UserError(
            describe(path, "line 2", "the column header '" + header + "'", "'" + line + "'",
                     "the file was written by another version of safeplan; choose another -o"));
    } else if (!line.empty() && line[0] != '#') {
      RunRecord r = parse_results_row(line, layout, path, line_number);
      const auto [it, first] = row_of_run.emplace(std::pair(r.point, r.seed), c.records.size());
      if (first) {
        c.records.push_back(std::move(r));
      } else if (c.records[it->second].crashed()) {
        c.records[it->second] = std::move(r);  // a resume ran the crashed seed again
        ++c.superseded;
      } else {
        throw UserError(describe(
            path, "line " + std::to_string(line_number),
            std::string(layout.point_column ? "each point and seed" : "each seed") +
                " once (again only after a crashed run)",
            (layout.point_column ? "point " + std::to_string(r.point) + ", " : std::string()) +
                "seed " + std::to_string(r.seed) + " again",
            "remove one of its lines"));
      }
    }
  }
}

std::string results_header(const ResultsLayout& layout) {
  return (layout.point_column ? "point," : "") + csv_header();
}

std::string results_row(const RunRecord& record, const ResultsLayout& layout) {
  return (layout.point_column ? std::to_string(record.point) + "," : "") + csv_row(record);
}

RunRecord parse_results_row(const std::string& line, const ResultsLayout& layout,
                            const std::string& file, long line_number) {
  if (!layout.point_column) return parse_csv_row(line, file, line_number);
  // The point is a plain number, never quoted: the row's first comma ends it.
  const std::size_t comma = line.find(',');
  const std::string point = line.substr(0, comma);
  const bool number = !point.empty() && point.size() < 20 &&
                      point.find_first_not_of("0123456789") == std::string::npos;
  if (comma == std::string::npos || !number)
    throw UserError(describe(file, "line " + std::to_string(line_number) + ", column point",
                             "a grid point's index", "'" + point + "'",
                             std::string("results files are written by ") + layout.command +
                                 "; remove the line to have its run done again"));
  RunRecord r = parse_csv_row(line.substr(comma + 1), file, line_number);
  r.point = std::stoull(point);
  return r;
}

ResultsContent read_results(const std::string& path, const ResultsLayout& layout) {
  return parse_results(read_input_file(path, "results file", kMaxResultsBytes), path, layout);
}

void check_settings(const Json& found, const Json& wanted, const std::string& path) {
  std::map<std::string, std::string> a, b;
  flatten(found, "", a);
  flatten(wanted, "", b);
  a.erase("problem_file");  // the same problem may be named by another path
  b.erase("problem_file");
  std::string differences;
  for (const auto& [key, value] : b) {
    const auto it = a.find(key);
    const std::string file_value = it == a.end() ? "(absent)" : it->second;
    if (file_value != value)
      differences += (differences.empty() ? "" : "; ") + key + " " + file_value + " in the file, " +
                     value + " now";
  }
  for (const auto& [key, value] : a)
    if (!b.count(key))
      differences +=
          (differences.empty() ? "" : "; ") + key + " " + value + " in the file, (absent) now";
  if (!differences.empty())
    throw UserError(describe(
        path, "settings (line 1)", "the settings of this command, to resume the runs it holds",
        differences, "give the flags the file was made with, or choose another -o"));
}

ResultsWriter::ResultsWriter(const std::string& path, const Json& settings,
                             const ResultsLayout& layout)
    : path_(path), layout_(layout) {
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
    throw UserError(describe(path, "(file)", "a results file", "a symbolic link",
                             "runs are appended to the file in place, never through a link: "
                             "name the file itself, or choose another -o"));
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) fail_io(path, "cannot inspect it");
    write_file_atomically(path, std::string("# ") + layout.format + " " + settings.dump() + "\n" +
                                    results_header(layout) + "\n");
    created_ = true;
  }
  // O_NOFOLLOW: a link planted after the check above is refused too, not appended through.
  fd_ = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd_ < 0) fail_io(path, "cannot open it");
  try {
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))
      throw UserError(describe(path, "(file)", "a results file (a regular file)",
                               "a directory or a special file", choose_another(layout)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw UserError(describe(path, "(file)", "a results file no other process is writing",
                               std::string("one locked by another ") + layout.command,
                               "wait for it to finish, or choose another -o"));
    existing_ = parse_results(read_all(fd_, path), path, layout);
    check_settings(existing_.settings, settings, path);
    if (existing_.discarded_partial_line &&
        ::ftruncate(fd_, static_cast<off_t>(existing_.complete_bytes)) != 0)
      fail_io(path, "cannot cut off its partial last line");
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::append(const RunRecord& record) {
  const std::string line = results_row(record, layout_) + "\n";
  if (!write_all(fd_, line.data(), line.size())) fail_io(path_, "cannot append a run");
  ++appended_;
}

void ResultsWriter::remove_if_new_and_empty() {
  if (!created_ || appended_ > 0 || fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
  fd_ = -1;
}

}  // namespace safemotion::multistart
