#pragma once
// What the studio's localization replay needs that covariance.csv does not hold: the
// particle cloud and the scan the filter saw, at a decimated rate (ReplayParams). Written
// into a localize run as replay.bin:
//   "ADITRPL1", u32 frame count, then per frame (little endian)
//     i64 stamp [ns], f64 x, y, yaw [m, rad] (the estimate), u32 particles, u32 scan points,
//     particles as f32 x, y, yaw (map frame), scan points as f32 x, y (body frame).
// About 6.5 kB per frame at the defaults (300 particles, 360 points): 2 Hz costs 47 MB an hour.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/amcl/amcl_params.hpp"
#include "engine/core/pose.hpp"
#include "engine/core/stamp.hpp"

namespace adit::amcl {

struct Particle;

struct ReplayFrame {
  core::Stamp stamp;
  core::Pose2 pose;                        ///< the estimate, map frame
  std::vector<Eigen::Vector3f> particles;  ///< x, y, yaw in the map frame
  std::vector<Eigen::Vector2f> scan;       ///< the lasers' points in the body frame
};

/// Decides when a frame is due and thins the particles and points to the limits.
class ReplayRecorder {
 public:
  explicit ReplayRecorder(const ReplayParams& p) : p_(p) {}
  /// A frame is due at the rate (on a grid of times from the first frame), and always when
  /// `force` (an event happened at this step).
  bool due(core::Stamp t, bool force) const;
  void add(core::Stamp t, const core::Pose2& estimate, const std::vector<Particle>& particles,
           const std::vector<Eigen::Vector2d>& scanInBody);
  const std::vector<ReplayFrame>& frames() const { return frames_; }

 private:
  ReplayParams p_;
  std::vector<ReplayFrame> frames_;
  core::Stamp next_;  ///< the next frame on the rate's grid
};

/// Atomic. Throws core::Error naming the file.
void writeReplay(const std::string& path, const std::vector<ReplayFrame>& frames);
/// Throws core::Error naming the file and the frame for a damaged or cut-off file (sizes are
/// checked against the bytes left before anything is allocated).
std::vector<ReplayFrame> readReplay(const std::string& path);

}  // namespace adit::amcl
