// The multi-start results CSV (docs/MULTISTART.md): streamed one complete line per finished run,
// so that an interrupted batch keeps what it finished and the same command resumes it.
//
//   # safemotion-multistart/1 {"method":"safe","cost":"time",...}   <- the settings, JSON
//   seed,method,cost_function,status,...                           <- run_record.hpp's columns
//   1,safe,time,solved,...                                          <- one line per run
//
// A seed has one line, or more when its earlier runs crashed (a resume runs a crashed seed
// again): the latest line is the seed's run. Lines starting with '#' are comments for CSV readers
// (pandas: comment='#'). A last line without its newline is what an interrupted write leaves: it is
// discarded (and cut off before the file is appended to). Anything else malformed is a user error
// naming the line.
//
// `safeplan sweep` writes the same file for a grid of problems (sweep.hpp): its tag is
// safemotion-sweep/1 and every row starts with a `point` column, the grid point's index, so a
// run is a point and a seed.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/multistart/run_record.hpp"

namespace safemotion::multistart {

inline constexpr const char* kResultsFormat = "safemotion-multistart/1";

/// Whose runs a results file holds.
struct ResultsLayout {
  const char* format;   // the tag on line 1
  const char* command;  // the command that writes it, for hints
  bool point_column;    // every row starts with its grid point
};
inline constexpr ResultsLayout kMultistartResults{kResultsFormat, "safeplan multistart", false};
inline constexpr ResultsLayout kSweepResults{"safemotion-sweep/1", "safeplan sweep", true};

/// The column header of LAYOUT's rows (no newline).
std::string results_header(const ResultsLayout& layout);
/// RECORD as one row of LAYOUT (no newline): csv_row, after its point for a sweep.
std::string results_row(const RunRecord& record, const ResultsLayout& layout);
/// Parses one row of LAYOUT; throws UserError naming FILE and the line on malformed content.
RunRecord parse_results_row(const std::string& line, const ResultsLayout& layout,
                            const std::string& file, long line_number);

struct ResultsContent {
  nlohmann::ordered_json settings;  // from the first line
  std::vector<RunRecord> records;   // one per seed (per point and seed in a sweep), its latest
                                    // line; in order of first lines
  long superseded = 0;              // crashed lines a later line of the same seed replaces
  std::size_t complete_bytes = 0;   // up to the end of the last complete line
  bool discarded_partial_line = false;
};

/// Reads a results file; throws UserError naming PATH when it is not one or is malformed.
ResultsContent read_results(const std::string& path,
                            const ResultsLayout& layout = kMultistartResults);

/// The same from the file's TEXT (PATH names it in messages).
ResultsContent parse_results(const std::string& text, const std::string& path,
                             const ResultsLayout& layout = kMultistartResults);

/// Throws UserError (exit 2) naming PATH and every setting that differs between the file's
/// settings FOUND and the command's WANTED; "problem_file" is not compared (the same problem may
/// be named by another path: its content is).
void check_settings(const nlohmann::ordered_json& found, const nlohmann::ordered_json& wanted,
                    const std::string& path);

/// A results file open for appending, locked against a second multistart on the same file.
class ResultsWriter {
 public:
  /// Creates PATH with the header for SETTINGS when it does not exist; otherwise reads it,
  /// checks its settings against SETTINGS and cuts off a partial last line.
  ResultsWriter(const std::string& path, const nlohmann::ordered_json& settings,
                const ResultsLayout& layout = kMultistartResults);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  /// What the file held when it was opened (empty for a new file).
  const ResultsContent& existing() const { return existing_; }
  /// The open (and locked) file, for the worker processes to close (worker_pool.hpp).
  int fd() const { return fd_; }
  /// Appends RECORD as one complete line, written with one write() (no user-space buffer).
  void append(const RunRecord& record);
  /// Removes the file again when this writer created it and nothing was appended (an input
  /// error found by the first run leaves no results file behind).
  void remove_if_new_and_empty();

 private:
  std::string path_;
  ResultsLayout layout_;
  int fd_ = -1;
  bool created_ = false;
  long appended_ = 0;
  ResultsContent existing_;
};

}  // namespace safemotion::multistart
