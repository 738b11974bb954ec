#pragma once
// Runs registrations on a worker thread, one at a time, so the odometry never waits for
// the global map (Algorithm 1's asynchronous correction). A job carries the scan, the
// odometry pose it was taken at and the T_GM it was predicted with; its result says how
// long the registration took, so the caller can apply it when that time has passed.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "engine/core/stamp.hpp"
#include "engine/correct/registration.hpp"

namespace adit::correct {

struct CorrectionJob {
  std::size_t scan = 0;                         ///< index of the scan among the odometry poses
  core::Stamp stamp;                            ///< the scan's time: the correction is valid from here on
  std::vector<Eigen::Vector3d> points;          ///< deskewed scan in the odometry body frame
  core::Pose3 T_lio = core::Pose3::Identity();  ///< odometry world <- body at the scan
  core::Pose3 T_GM = core::Pose3::Identity();   ///< map <- odometry world used for the prediction
};

struct CorrectionDone {
  CorrectionJob job;
  RegistrationResult result;
  double compute_s = 0;  ///< wall time of the registration
};

class CorrectionWorker {
 public:
  CorrectionWorker(const MapIndex& map, const RegistrationParams& params);
  ~CorrectionWorker();
  CorrectionWorker(const CorrectionWorker&) = delete;
  CorrectionWorker& operator=(const CorrectionWorker&) = delete;

  /// Starts a job; only when idle() (throws std::logic_error otherwise).
  void submit(CorrectionJob job);
  /// No job queued, running or waiting to be collected.
  bool idle() const;
  /// The finished job, if it has finished (does not wait).
  std::optional<CorrectionDone> poll();
  /// Waits until the running job finishes or `seconds` of wall time pass since it started;
  /// returns it if it finished by then.
  std::optional<CorrectionDone> waitUntilStartedPlus(double seconds);

 private:
  void loop();

  const MapIndex& map_;
  RegistrationParams params_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::optional<CorrectionJob> queued_;
  std::optional<CorrectionDone> done_;
  bool running_ = false, stop_ = false;
  std::chrono::steady_clock::time_point started_;
  std::thread thread_;
};

}  // namespace adit::correct
