// The progress of a batch on stderr: on a terminal a bar redrawn in place with the share done,
// the failures so far and the time left (extrapolated from this session's runs, so a resumed
// batch is not fooled by the runs it skipped); elsewhere (a log, CI) a plain line at every
// tenth of the batch and at least every 30 s.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace safemotion::multistart {

class Progress {
 public:
  /// TOTAL runs in the batch, of which ALREADY_DONE were done before this session; LABEL starts
  /// every line that is not a bar (the command's name).
  Progress(std::ostream& out, bool terminal, long total, long already_done,
           std::string label = "multistart");
  /// One more run finished (FAILED: it is a failure).
  void finished(bool failed);
  /// Redraws the bar when it is due (call it often).
  void tick();
  /// The last line.
  void done(const std::string& note);

 private:
  std::string line() const;
  void draw(bool force);

  std::ostream& out_;
  bool terminal_;
  std::string label_;
  long total_, already_, done_ = 0, failed_ = 0;
  long next_report_, printed_ = -1;  // non-terminal: the next line's count, the last shown
  std::chrono::steady_clock::time_point start_, last_draw_;
};

/// "1h02m", "4m05s", "12s".
std::string format_duration(double seconds);

}  // namespace safemotion::multistart
