#pragma once
// Where each 2D LiDAR's beams go when the vehicle tilts: the IMU's body's roll and pitch
// over the log (TiltFilter, sampled every 20 ms), carried to the odometry's body through
// /tf_static and, on an articulated LHD whose IMU sits on the other body, through the
// joint angle (the grid step's PoseChain, the same composition `adit grid --method
// projected` maps with). Built only when the tilt mode asks for it and the log allows it.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/amcl/amcl_params.hpp"
#include "engine/core/pose.hpp"
#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"

namespace adit::io {
class LogReader;
}
namespace adit::grid {
class PoseChain;
}

namespace adit::amcl {

class BeamTilt {
 public:
  /// nullptr when mode is none, or auto and the log has no IMU on a body the lasers connect
  /// to (`whyNot` then says why); mode imu without one is a core::Error naming the log.
  /// `odometry`: the odometry body's planar track (its forward speed gives the vehicle's own
  /// acceleration, which the accelerometer must not take for gravity).
  static std::unique_ptr<BeamTilt> make(const io::LogReader& log, const TiltParams& p, const std::string& odomBody,
                                        const core::Trajectory& odometry, const std::vector<std::string>& lasers,
                                        std::string& whyNot, core::Progress& progress);
  ~BeamTilt();

  const std::string& imuTopic() const { return imu_topic_; }
  const std::string& imuBody() const { return imu_body_; }

  /// The laser's full mount on the odometry body (body <- laser).
  const core::Pose3& mount(const std::string& topic) const { return mounts_.at(topic); }
  /// The odometry body's tilt at t (its attitude without yaw); nullopt outside the IMU's time.
  std::optional<Eigen::Matrix3d> bodyTilt(core::Stamp t) const;

 private:
  BeamTilt() = default;
  std::string imu_topic_, imu_body_;
  std::map<std::string, core::Pose3> mounts_;
  std::string laser_frame_;          ///< a laser on the odometry body, to reach it through the chain
  core::Pose3 laser_mount_inverse_;  ///< laser <- odometry body
  std::unique_ptr<grid::PoseChain> chain_;
};

}  // namespace adit::amcl
