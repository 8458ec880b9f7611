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

const std::string kHint = "results files are written by safeplan multistart; choose another -o";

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
void check_settings_types(const Json& settings, const std::string& path) {
  const auto expect = [&](const Json& within, const std::string& where, const char* key,
                          bool (Json::*is)() const noexcept, const char* what) {
    const auto it = within.find(key);
    if (it == within.end() || ((*it).*is)()) return;
    throw UserError(
        describe(path, "line 1, settings " + where + key, what, it->dump().substr(0, 40), kHint));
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

ResultsContent parse_results(const std::string& text, const std::string& path) {
  ResultsContent c;
  const std::string prefix = std::string("# ") + kResultsFormat + " ";
  std::map<std::uint64_t, std::size_t> row_of_seed;  // index in c.records
  std::size_t at = 0;
  for (long line_number = 1;; ++line_number) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) {
      c.discarded_partial_line = at < text.size();
      if (line_number <= 2)
        throw UserError(describe(path, "line " + std::to_string(line_number),
                                 "the settings line and the column header of a results file",
                                 "the end of the file", kHint));
      return c;
    }
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    c.complete_bytes = at;
    if (line_number == 1) {
      if (line.compare(0, prefix.size(), prefix) != 0)
        throw UserError(describe(path, "line 1", "'" + prefix + "{settings}'",
                                 "'" + line.substr(0, 60) + "'", kHint));
      check_json_depth(line.substr(prefix.size()), path, "line 1");
      c.settings = Json::parse(line.substr(prefix.size()), nullptr, false);
      if (!c.settings.is_object())
        throw UserError(describe(path, "line 1",
                                 "the settings as a JSON object after '" + prefix + "'",
                                 "'" + line.substr(prefix.size(), 60) + "'", kHint));
      check_settings_types(c.settings, path);
    } else if (line_number == 2) {
      if (line != csv_header())
        throw UserError(
            describe(path, "line 2", "the column header '" + csv_header() + "'", "'" + line + "'",
                     "the file was written by another version of safeplan; choose another -o"));
    } else if (!line.empty() && line[0] != '#') {
      RunRecord r = parse_csv_row(line, path, line_number);
      const auto [it, first] = row_of_seed.emplace(r.seed, c.records.size());
      if (first) {
        c.records.push_back(std::move(r));
      } else if (c.records[it->second].crashed()) {
        c.records[it->second] = std::move(r);  // a resume ran the crashed seed again
        ++c.superseded;
      } else {
        throw UserError(describe(path, "line " + std::to_string(line_number),
                                 "each seed once (again only after a crashed run)",
                                 "seed " + std::to_string(r.seed) + " again",
                                 "remove one of its lines"));
      }
    }
  }
}

ResultsContent read_results(const std::string& path) {
  return parse_results(read_input_file(path, "results file", kMaxResultsBytes), path);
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

ResultsWriter::ResultsWriter(const std::string& path, const Json& settings) : path_(path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
    throw UserError(describe(path, "(file)", "a results file", "a symbolic link",
                             "runs are appended to the file in place, never through a link: "
                             "name the file itself, or choose another -o"));
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) fail_io(path, "cannot inspect it");
    write_file_atomically(path, std::string("# ") + kResultsFormat + " " + settings.dump() + "\n" +
                                    csv_header() + "\n");
    created_ = true;
  }
  // O_NOFOLLOW: a link planted after the check above is refused too, not appended through.
  fd_ = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd_ < 0) fail_io(path, "cannot open it");
  try {
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))
      throw UserError(describe(path, "(file)", "a results file (a regular file)",
                               "a directory or a special file", kHint));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw UserError(describe(path, "(file)", "a results file no other process is writing",
                               "one locked by another safeplan multistart",
                               "wait for it to finish, or choose another -o"));
    existing_ = parse_results(read_all(fd_, path), path);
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
  const std::string line = csv_row(record) + "\n";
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
