// The files of a sweep's LIBRARY directory besides runs.csv (sweep.hpp): the best certified plan
// of every point, point-NNNN.json, and index.csv, which lists the points.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/multistart/run_record.hpp"
#include "runtime/multistart/sweep.hpp"

namespace safemotion::multistart {

/// A run whose plan may be a point's best: converged, certified, with a cost.
bool library_candidate(const RunRecord& r);

/// LIBRARY as a directory: created when missing; an existing one must be a library already (it
/// holds runs.csv) or be empty, so that no one's files are overwritten. Throws UserError.
class LibraryDirectory {
 public:
  explicit LibraryDirectory(std::string path);
  /// Removes the directory again when this created it and it is still empty.
  void remove_if_new_and_empty();

 private:
  std::string path_;
  bool created_ = false;
};

class Library {
 public:
  Library(std::string directory, std::size_t points);

  /// A run of the sweep's seeds, from runs.csv or new: counted for its point.
  void count(const RunRecord& r);
  /// A run read from runs.csv: its point's best plan when it beats the others read.
  void remember(const RunRecord& r);
  /// After the runs read from runs.csv: each point's best plan file holds that run's plan (same
  /// cost); its duration is read from it. Throws UserError naming a file that does not.
  void check_best_files();
  /// A new certified run R, its plan's DURATION and trajectory FILE_TEXT: written as its
  /// point's file when it beats the point's best so far.
  void offer(const RunRecord& r, double duration, const std::string& file_text);

  std::size_t points_with_plan() const;
  /// Writes index.csv (atomically): one row per point.
  void write_index(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points) const;
  /// The index as a markdown table (its first 100 points), for stdout.
  std::string table(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                    long runs_per_point) const;

 private:
  struct Point {
    long runs = 0, certified = 0;
    std::optional<RunRecord> best;
    double duration = 0.0;  // of the best plan
  };
  std::string file_path(std::size_t point) const;

  std::string directory_;
  std::vector<Point> points_;
};

}  // namespace safemotion::multistart
