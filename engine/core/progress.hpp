#pragma once
// Progress and cancellation of a long engine step, shared between the worker thread
// that runs the step and the thread that shows it (CLI progress bar, GUI job panel).
//
// A job goes from 0 to 1 once. It is split into weighted stages, and stages nest: a
// step opens `Progress::Stage odo(progress, 0.85, "odometry")`, and inside it the
// items it counts (begin / advance) fill that stage's share of the bar; a function
// called inside may open stages of its own, which split the enclosing stage's share.
// When a Stage ends (goes out of scope), the bar stands at its end. The overall
// fraction never goes back, even when code inside one stage calls begin() twice; the
// ETA is computed here, once, from the overall fraction and the time since the job
// started.
//
// The worker calls the counting members and checks isCancelRequested (or calls
// throwIfCancelled); the observer polls snapshot() at its own pace and may call
// requestCancel(). All members are thread-safe.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace adit::core {

class Progress {
 public:
  struct Snapshot {
    double fraction = 0;         ///< 0..1 over the whole job (every stage, by weight)
    double stage_fraction = 0;   ///< 0..1 of the items of the current stage
    std::int64_t done = 0;       ///< items done in the current stage (0 when it reports a fraction only)
    std::int64_t total = 0;      ///< items in the current stage, 0 if unknown
    std::string message;         ///< what the step is doing now
    std::string unit;            ///< what an item is ("scans", "rays"), for rates
    double elapsed_s = 0;        ///< since the job started (construction or reset)
    double stage_elapsed_s = 0;  ///< since the last begin()
    double eta_s = -1;           ///< remaining time of the whole job, -1 while unknown
    bool cancel_requested = false;
    bool finished = false;
  };

  /// A share of the enclosing range of the bar, for as long as it lives.
  class Stage {
   public:
    /// weight: this stage's share (0..1) of the enclosing range. Stages opened one after
    /// another in one range take consecutive parts of it (their weights should sum to 1;
    /// a stage past the end of its range is clamped to it).
    Stage(Progress& progress, double weight, const std::string& message);
    ~Stage();
    Stage(const Stage&) = delete;
    Stage& operator=(const Stage&) = delete;

   private:
    Progress& progress_;
  };

  Progress();

  /// Starts (or restarts) counting items in the current stage: resets the counters and the
  /// stage clock. The overall bar does not go back.
  void begin(const std::string& message, std::int64_t total = 0, const std::string& unit = "");
  void setMessage(const std::string& message);
  void setTotal(std::int64_t total);
  void advance(std::int64_t n = 1);
  void setDone(std::int64_t done);
  /// For stages that do not count items: the stage's fraction directly (clamped to 0..1).
  void setFraction(double f);
  /// The whole job is done: the bar stands at 1.
  void finish();

  void requestCancel() { cancel_.store(true); }
  bool isCancelRequested() const { return cancel_.load(); }
  /// Throws core::Cancelled when a cancel was requested.
  void throwIfCancelled() const;

  Snapshot snapshot() const;

 private:
  struct Range {
    double lo = 0, hi = 1;  // of the whole bar
    double cursor = 0;      // where the next sub-stage starts
  };
  void pushStage(double weight, const std::string& message);
  void popStage();
  double overallLocked(double stageFraction) const;  // mutex_ held

  std::atomic<std::int64_t> done_{0};
  std::atomic<std::int64_t> total_{0};
  std::atomic<double> fraction_{0};
  std::atomic<bool> cancel_{false};
  std::atomic<bool> finished_{false};
  mutable std::mutex mutex_;  // guards everything below
  std::string message_;
  std::string unit_;
  std::vector<Range> ranges_;      // innermost last; never empty
  mutable double high_water_ = 0;  // the overall fraction never goes below this
  std::chrono::steady_clock::time_point job_start_, stage_start_;
};

}  // namespace adit::core
