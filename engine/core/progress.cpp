#include "engine/core/progress.hpp"

#include <algorithm>

#include "engine/core/error.hpp"

namespace adit::core {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

Progress::Stage::Stage(Progress& progress, double weight, const std::string& message) : progress_(progress) {
  progress_.pushStage(weight, message);
}

Progress::Stage::~Stage() { progress_.popStage(); }

Progress::Progress() : ranges_{Range{}}, job_start_(std::chrono::steady_clock::now()), stage_start_(job_start_) {}

void Progress::pushStage(double weight, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  Range& parent = ranges_.back();
  const double span = parent.hi - parent.lo;
  Range r;
  r.lo = std::min(parent.cursor, parent.hi);
  r.hi = std::min(parent.hi, r.lo + std::clamp(weight, 0.0, 1.0) * span);
  r.cursor = r.lo;
  ranges_.push_back(r);
  message_ = message;
  unit_.clear();
  done_.store(0);
  total_.store(0);
  fraction_.store(0);
  stage_start_ = std::chrono::steady_clock::now();
}

void Progress::popStage() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (ranges_.size() < 2) return;
  const double end = ranges_.back().hi;
  ranges_.pop_back();
  ranges_.back().cursor = end;
  high_water_ = std::max(high_water_, end);
  done_.store(0);
  total_.store(0);
  fraction_.store(0);
}

void Progress::begin(const std::string& message, std::int64_t total, const std::string& unit) {
  std::lock_guard<std::mutex> lock(mutex_);
  // What the stage showed so far stays shown: a second begin() in one stage does not
  // send the bar back.
  high_water_ = std::max(high_water_, overallLocked(fraction_.load()));
  message_ = message;
  unit_ = unit;
  stage_start_ = std::chrono::steady_clock::now();
  done_.store(0);
  total_.store(total);
  fraction_.store(0);
  finished_.store(false);
}

void Progress::setMessage(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  message_ = message;
}

void Progress::setTotal(std::int64_t total) { total_.store(total); }
void Progress::advance(std::int64_t n) { done_.fetch_add(n); }
void Progress::setDone(std::int64_t done) { done_.store(done); }
void Progress::setFraction(double f) { fraction_.store(std::clamp(f, 0.0, 1.0)); }

void Progress::finish() {
  if (total_.load() > 0) done_.store(total_.load());
  fraction_.store(1.0);
  std::lock_guard<std::mutex> lock(mutex_);
  // Inside a stage this ends the stage's items; at the top it ends the job.
  if (ranges_.size() == 1) {
    finished_.store(true);
    high_water_ = 1.0;
  }
}

void Progress::throwIfCancelled() const {
  if (isCancelRequested()) throw Cancelled();
}

double Progress::overallLocked(double stageFraction) const {
  const Range& r = ranges_.back();
  // Sub-stages that already ended inside this range count as done.
  const double from = std::max(r.lo, r.cursor);
  return from + (r.hi - from) * std::clamp(stageFraction, 0.0, 1.0);
}

Progress::Snapshot Progress::snapshot() const {
  Snapshot s;
  s.done = done_.load();
  s.total = total_.load();
  s.stage_fraction =
      s.total > 0 ? std::clamp(static_cast<double>(s.done) / static_cast<double>(s.total), 0.0, 1.0) : fraction_.load();
  s.cancel_requested = cancel_.load();
  s.finished = finished_.load();
  std::lock_guard<std::mutex> lock(mutex_);
  if (s.finished) s.stage_fraction = 1.0;
  high_water_ = std::max(high_water_, overallLocked(s.stage_fraction));
  s.fraction = s.finished ? 1.0 : high_water_;
  s.message = message_;
  s.unit = unit_;
  s.elapsed_s = secondsSince(job_start_);
  s.stage_elapsed_s = secondsSince(stage_start_);
  // Remaining time from the overall rate, once there is something to go on.
  if (s.fraction >= 1.0)
    s.eta_s = 0;
  else if (s.fraction > 0.005 && s.elapsed_s > 0.5)
    s.eta_s = s.elapsed_s * (1 - s.fraction) / s.fraction;
  return s;
}

}  // namespace adit::core
