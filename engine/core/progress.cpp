#include "engine/core/progress.hpp"

#include <algorithm>

#include "engine/core/error.hpp"

namespace adit::core {

Progress::Progress() : start_(std::chrono::steady_clock::now()) {}

void Progress::begin(const std::string& message, std::int64_t total, const std::string& unit) {
  std::lock_guard<std::mutex> lock(mutex_);
  message_ = message;
  unit_ = unit;
  start_ = std::chrono::steady_clock::now();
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
  finished_.store(true);
}

void Progress::throwIfCancelled() const {
  if (isCancelRequested()) throw Cancelled();
}

Progress::Snapshot Progress::snapshot() const {
  Snapshot s;
  s.done = done_.load();
  s.total = total_.load();
  s.fraction =
      s.total > 0 ? std::clamp(static_cast<double>(s.done) / static_cast<double>(s.total), 0.0, 1.0) : fraction_.load();
  if (finished_.load()) s.fraction = 1.0;
  s.cancel_requested = cancel_.load();
  s.finished = finished_.load();
  std::lock_guard<std::mutex> lock(mutex_);
  s.message = message_;
  s.unit = unit_;
  s.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return s;
}

}  // namespace adit::core
