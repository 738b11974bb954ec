#include "engine/correct/correction_worker.hpp"

#include <stdexcept>

namespace adit::correct {

CorrectionWorker::CorrectionWorker(const MapIndex& map, const RegistrationParams& params)
    : map_(map), params_(params), thread_([this] { loop(); }) {}

CorrectionWorker::~CorrectionWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void CorrectionWorker::submit(CorrectionJob job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queued_ || running_ || done_) throw std::logic_error("CorrectionWorker::submit while a job is in flight");
    queued_ = std::move(job);
    running_ = true;
    started_ = std::chrono::steady_clock::now();
  }
  wake_.notify_all();
}

bool CorrectionWorker::idle() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !queued_ && !running_ && !done_;
}

std::optional<CorrectionDone> CorrectionWorker::poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<CorrectionDone> out = std::move(done_);
  done_.reset();
  return out;
}

std::optional<CorrectionDone> CorrectionWorker::waitUntilStartedPlus(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto deadline = started_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>(seconds));
  finished_.wait_until(lock, deadline, [this] { return done_.has_value() || !running_; });
  std::optional<CorrectionDone> out = std::move(done_);
  done_.reset();
  return out;
}

void CorrectionWorker::loop() {
  for (;;) {
    CorrectionJob job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || queued_.has_value(); });
      if (stop_) return;
      job = std::move(*queued_);
      queued_.reset();
    }
    const auto t0 = std::chrono::steady_clock::now();
    CorrectionDone done;
    try {
      done.result = registerScan(map_, job.points, job.T_GM * job.T_lio, params_);
    } catch (const std::exception& e) {  // never let a thread die: the correction is rejected
      done.result.pose = job.T_GM * job.T_lio;
      done.result.reason = std::string("registration failed: ") + e.what();
    }
    done.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    done.job = std::move(job);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = std::move(done);
      running_ = false;
    }
    finished_.notify_all();
  }
}

}  // namespace adit::correct
