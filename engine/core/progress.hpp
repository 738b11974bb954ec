#pragma once
// Progress and cancellation of a long engine step, shared between the worker thread
// that runs the step and the thread that shows it (CLI progress bar, GUI job panel).
// The worker calls setTotal/advance/setMessage and checks isCancelRequested (or calls
// throwIfCancelled); the observer polls snapshot() at its own pace and may call
// requestCancel(). All members are thread-safe.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace adit::core {

class Progress {
 public:
  struct Snapshot {
    double fraction = 0;     ///< 0..1
    std::int64_t done = 0;   ///< items done (0 when the step reports a fraction only)
    std::int64_t total = 0;  ///< items in all, 0 if unknown
    std::string message;     ///< what the step is doing now
    std::string unit;        ///< what an item is ("scans", "rays"), for rates
    double elapsed_s = 0;    ///< since the last begin()
    bool cancel_requested = false;
    bool finished = false;
  };

  Progress();

  /// Starts (or restarts) a stage: resets the counters and the clock.
  void begin(const std::string& message, std::int64_t total = 0, const std::string& unit = "");
  void setMessage(const std::string& message);
  void setTotal(std::int64_t total);
  void advance(std::int64_t n = 1);
  void setDone(std::int64_t done);
  /// For steps that do not count items: the fraction directly (clamped to 0..1).
  void setFraction(double f);
  void finish();

  void requestCancel() { cancel_.store(true); }
  bool isCancelRequested() const { return cancel_.load(); }
  /// Throws core::Cancelled when a cancel was requested.
  void throwIfCancelled() const;

  Snapshot snapshot() const;

 private:
  std::atomic<std::int64_t> done_{0};
  std::atomic<std::int64_t> total_{0};
  std::atomic<double> fraction_{0};
  std::atomic<bool> cancel_{false};
  std::atomic<bool> finished_{false};
  mutable std::mutex mutex_;  // guards the strings and the clock
  std::string message_;
  std::string unit_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace adit::core
