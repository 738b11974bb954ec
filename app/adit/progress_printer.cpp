#include "app/adit/progress_printer.hpp"

#include <unistd.h>

#include <fmt/format.h>
#include <chrono>
#include <cmath>

#include <iostream>

namespace adit::cli {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

std::string formatProgressLine(const core::Progress::Snapshot& s, int width) {
  const int filled = static_cast<int>(std::floor(s.fraction * width + 1e-9));
  std::string line = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(width - filled), '.') + "]";
  line += fmt::format(" {:3d}%", static_cast<int>(std::floor(s.fraction * 100 + 1e-9)));
  if (!s.message.empty()) line += " " + s.message;
  if (s.total > 0) {
    line += fmt::format(" {}/{}", s.done, s.total);
    if (!s.unit.empty()) line += " " + s.unit;
    // The rate of the current stage's items.
    if (s.stage_elapsed_s > 0 && s.done > 0)
      line += fmt::format(" {:.1f}/s", static_cast<double>(s.done) / s.stage_elapsed_s);
  }
  line += " elapsed " + formatDuration(s.elapsed_s);
  if (s.finished) return line;
  if (s.eta_s >= 0) line += " ETA " + formatDuration(s.eta_s);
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
