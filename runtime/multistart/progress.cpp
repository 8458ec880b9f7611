#include "runtime/multistart/progress.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace safemotion::multistart {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

Progress::Progress(std::ostream& out, bool terminal, long total, long already_done,
                   std::string label)
    : out_(out),
      terminal_(terminal),
      label_(std::move(label)),
      total_(total),
      already_(already_done),
      next_report_(already_done),
      start_(Clock::now()),
      last_draw_(start_) {
  draw(true);
}

void Progress::finished(bool failed) {
  ++done_;
  if (failed) ++failed_;
  draw(false);
}

void Progress::tick() { draw(false); }

std::string Progress::line() const {
  const long done = already_ + done_;
  const double elapsed = seconds_between(start_, Clock::now());
  const std::string eta =
      done_ > 0 ? format_duration(elapsed / done_ * (total_ - done)) : std::string("?");
  char buf[160];
  std::snprintf(buf, sizeof buf, "%ld/%ld runs (%.0f%%), %ld failed, %s elapsed, ETA %s", done,
                total_, total_ ? 100.0 * done / total_ : 100.0, failed_,
                format_duration(elapsed).c_str(), eta.c_str());
  if (!terminal_) return buf;
  constexpr int kWidth = 30;
  const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
  return "[" + std::string(filled, '#') + std::string(kWidth - filled, ' ') + "] " + buf;
}

void Progress::draw(bool force) {
  const Clock::time_point now = Clock::now();
  if (terminal_) {
    if (!force && seconds_between(last_draw_, now) < 0.2 && already_ + done_ < total_) return;
    out_ << "\r\033[K" << line() << std::flush;
  } else {
    const bool due = already_ + done_ >= next_report_ || seconds_between(last_draw_, now) >= 30.0;
    if (!force && !due) return;
    out_ << label_ << ": " << line() << "\n" << std::flush;
    while (next_report_ <= already_ + done_) next_report_ += std::max(1L, total_ / 10);
    printed_ = done_;
  }
  last_draw_ = now;
}

void Progress::done(const std::string& note) {
  out_.clear();  // a signal that interrupted a write to a terminal may have set badbit
  if (terminal_)
    out_ << "\r\033[K" << line() << "\n";
  else if (printed_ != done_)
    out_ << label_ << ": " << line() << "\n";
  out_ << label_ << ": " << note << "\n" << std::flush;
}

}  // namespace safemotion::multistart
