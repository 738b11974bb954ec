#pragma once
// Renders a core::Progress on the terminal while an engine step runs: a one-line bar
// with rate and ETA, redrawn in place, when stderr is a TTY; otherwise (logs, CI) a
// plain line every few seconds and at each 10 % step, so that logs stay readable.

#include <atomic>
#include <iosfwd>
#include <string>
#include <thread>

#include "engine/core/progress.hpp"

namespace adit::cli {

/// One rendered line for a snapshot; `width` is the bar width in characters.
std::string formatProgressLine(const core::Progress::Snapshot& s, int width = 30);
/// "1:05" or "1:02:03".
std::string formatDuration(double seconds);

class ProgressPrinter {
 public:
  /// Starts a thread that polls `progress`; `tty` decides the style (default: isatty(stderr)).
  explicit ProgressPrinter(const core::Progress& progress, std::ostream& out, bool tty);
  explicit ProgressPrinter(const core::Progress& progress);
  /// Stops the thread and prints the final state once.
  ~ProgressPrinter();
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

 private:
  void run();
  void draw(bool final);

  const core::Progress& progress_;
  std::ostream& out_;
  bool tty_;
  std::atomic<bool> stop_{false};
  double last_line_time_ = -1e9;
  int last_decile_ = -1;
  std::string last_message_;
  std::thread thread_;
};

}  // namespace adit::cli
