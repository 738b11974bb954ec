#pragma once
// The LiDAR-inertial odometry run over a log: picks the LiDAR and IMU topics, looks up the
// extrinsics in /tf_static (or takes them from the parameters), and feeds scans and IMU
// samples in time order, each scan once the IMU has passed its end. Shared by `adit slam`
// and `adit correct`.

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/lio/odometry.hpp"

namespace adit::io {
class LogReader;
}

namespace adit::lio {

struct Extrinsics {
  core::Pose3 imu_lidar = core::Pose3::Identity(), imu_base = core::Pose3::Identity();
  std::string lidar_frame, imu_frame, base_frame;
};

class LogOdometry {
 public:
  /// Throws core::Error for logs it cannot use (no LiDAR, IMU requested but absent, clocks
  /// that do not overlap, missing extrinsics), naming the file and what is missing.
  LogOdometry(const std::string& logPath, const OdometryParams& params);
  ~LogOdometry();

  /// The deskewed, downsampled points of a scan in the IMU frame at its end time.
  using ScanPoints = std::vector<Eigen::Vector3d>;
  /// Runs over the whole log; onScan sees every scan pose, in strictly increasing time, with
  /// its deskewed scan. Checks progress for cancel.
  ///
  /// The start's scans are held until odometry.start_settle after the vehicle began to move;
  /// then the poses before odometry.start_anchor after it are revised (startRevision()): the
  /// moving ones carried back from the anchor through the gyro (less the bias learnt by then),
  /// the standing ones turned with them, and all of them registered as one cloud against the
  /// map of the poses from the anchor on. The filter's first moving updates, against a map of
  /// the standing or the first few scans and with the velocity still uncertain, turn it by a
  /// tenth of a degree or more, and every later pose is measured from the first (issue 21).
  void run(core::Progress& progress, const std::function<void(const ScanResult&, const ScanPoints&)>& onScan);

  /// What run() did to the start's poses.
  struct StartRevision {
    std::size_t poses = 0;  ///< revised (0: turned off, no IMU, a log that never moved or ended first)
    std::size_t still = 0;  ///< of them, standing before the motion began
    int matched = 0;        ///< the start's points that found a plane of the later map
    double turn_deg = 0;    ///< the registration's rotation of the start (its positions stay)
  };
  const StartRevision& startRevision() const { return revision_; }

  const io::LogReader& log() const { return *log_; }
  /// Messages on the LiDAR topic (for progress).
  std::size_t scanCount() const;
  const std::string& lidarTopic() const { return lidar_topic_; }
  const std::string& imuTopic() const { return imu_topic_; }
  const Extrinsics& extrinsics() const { return extrinsics_; }
  const Odometry& odometry() const { return *odometry_; }

 private:
  OdometryParams params_;
  std::unique_ptr<io::LogReader> log_;
  std::string lidar_topic_, imu_topic_;
  Extrinsics extrinsics_;
  std::unique_ptr<Odometry> odometry_;
  StartRevision revision_;

  using HeldScan = std::pair<ScanResult, ScanPoints>;
  void reviseStart(std::vector<HeldScan>& held, std::size_t lastStill);
};

}  // namespace adit::lio
