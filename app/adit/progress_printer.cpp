#include "app/adit/progress_printer.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace adit::cli {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

std::string formatProgressLine(const core::Progress::Snapshot& s, int width) {
  const int filled = static_cast<int>(std::floor(s.fraction * width + 1e-9));
  std::string line = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(width - filled), '.') + "]";
  char buf[160];
  std::snprintf(buf, sizeof buf, " %3d%%", static_cast<int>(std::floor(s.fraction * 100 + 1e-9)));
  line += buf;
  if (!s.message.empty()) line += " " + s.message;
  if (s.total > 0) {
    std::snprintf(buf, sizeof buf, " %lld/%lld", static_cast<long long>(s.done), static_cast<long long>(s.total));
    line += buf;
    if (!s.unit.empty()) line += " " + s.unit;
    if (s.elapsed_s > 0 && s.done > 0) {
      std::snprintf(buf, sizeof buf, " %.1f/s", static_cast<double>(s.done) / s.elapsed_s);
      line += buf;
    }
  }
  line += " elapsed " + formatDuration(s.elapsed_s);
  if (s.finished) return line;
  if (s.fraction > 0.0 && s.elapsed_s > 0.5)
    line += " ETA " + formatDuration(s.elapsed_s * (1.0 - s.fraction) / s.fraction);
  if (s.cancel_requested) line += " (cancelling)";
  return line;
}

ProgressPrinter::ProgressPrinter(const core::Progress& progress, std::ostream& out, bool tty)
    : progress_(progress), out_(out), tty_(tty), thread_([this] { run(); }) {}

ProgressPrinter::ProgressPrinter(const core::Progress& progress)
    : ProgressPrinter(progress, std::cerr, ::isatty(STDERR_FILENO) != 0) {}

ProgressPrinter::~ProgressPrinter() {
  stop_.store(true);
  thread_.join();
  draw(true);
}

void ProgressPrinter::run() {
  const auto period = std::chrono::milliseconds(tty_ ? 100 : 250);
  while (!stop_.load()) {
    std::this_thread::sleep_for(period);
    if (!stop_.load()) draw(false);
  }
}

void ProgressPrinter::draw(bool final) {
  const core::Progress::Snapshot s = progress_.snapshot();
  if (tty_) {
    out_ << "\r\033[K" << formatProgressLine(s) << (final ? "\n" : "") << std::flush;
    return;
  }
  // Plain output: a line when the stage changes, at each 10 % step, every 5 s, and at the end.
  const int decile = static_cast<int>(std::floor(s.fraction * 10 + 1e-9));
  const bool due =
      final || decile != last_decile_ || s.message != last_message_ || s.elapsed_s - last_line_time_ >= 5.0;
  if (!due) return;
  last_decile_ = decile;
  last_message_ = s.message;
  last_line_time_ = s.elapsed_s;
  out_ << formatProgressLine(s) << "\n" << std::flush;
}

}  // namespace adit::cli
