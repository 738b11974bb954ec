// LiDAR and IMU models on a simple closed room, with a known motion.
#include <gtest/gtest.h>

#include <numeric>

#include "engine/sim/imu_model.hpp"
#include "engine/sim/lidar_model.hpp"
#include "engine/sim/mesh.hpp"
#include "engine/sim/ray_caster.hpp"

using namespace adit::sim;
using adit::core::Duration;
using adit::core::Pose3;
using adit::core::Stamp;

namespace {

TriangleMesh room() {
  TriangleMesh m;
  addBox(m, Eigen::Vector3f(0, 0, 2), Eigen::Vector3f(40, 12, 4), 0.f, Material::Rock);
  return m;
}

// Driving along x at 2 m/s while turning at 0.5 rad/s, for 2 s, sampled at 1 kHz.
MotionTrack movingTrack() {
  std::vector<Pose3> poses;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 1e-3;
    poses.push_back(adit::core::makePose3(-5 + 2 * t, 0, 1.5, 0, 0, 0.5 * t));
  }
  return MotionTrack(Stamp::fromSeconds(100), 1e-3, poses);
}

MotionTrack restingTrack(double seconds) {
  std::vector<Pose3> poses(static_cast<std::size_t>(seconds * 1000) + 1,
                           adit::core::makePose3(0, 0, 1, 0.1, -0.05, 0.7));
  return MotionTrack(Stamp::fromSeconds(0), 1e-3, poses);
}

}  // namespace

TEST(LidarModel, EachPointWasCastFromTheSensorPoseAtItsOwnTime) {
  const RayCaster rc(room());
  Lidar3DSpec spec;
  spec.columns = 256;
  spec.range_noise = 0;
  spec.dropout = 0;
  spec.vfov_max_deg = 10;
  spec.mount = {0.3, 0, 0.5, 0, 3, 0};
  const LidarSimulator sim(spec, rc, 1);
  const MotionTrack track = movingTrack();
  const Stamp start = Stamp::fromSeconds(100.5);
  const auto scan = sim.scan(track, start, 5);
  ASSERT_EQ(scan.points.size(), 32u * 256u);
  EXPECT_EQ(scan.height, 32u);
  EXPECT_EQ(scan.width, 256u);
  EXPECT_NEAR(scan.points.back().time_offset, 0.1 * 255 / 256, 1e-6);
  const Pose3 mount = mountPose(spec.mount);
  std::size_t checked = 0, wouldDiffer = 0;
  for (std::size_t i = 0; i < scan.points.size(); i += 37) {
    const auto& p = scan.points[i];
    ASSERT_GT(p.position.norm(), 0.f);
    const Pose3 T = track.poseAt(start + Duration::fromSeconds(p.time_offset)) * mount;
    const Eigen::Vector3d d = T.linear() * p.position.cast<double>().normalized();
    const RayHit h = rc.cast(T.translation().cast<float>(), d.cast<float>(), 0.1f, 200.f);
    ASSERT_TRUE(h.hit);
    EXPECT_NEAR(h.range, p.position.norm(), 2e-3);
    // The same direction cast from the scan-start pose lands elsewhere: the motion is visible.
    const Pose3 T0 = track.poseAt(start) * mount;
    const RayHit h0 = rc.cast(T0.translation().cast<float>(),
                              (T0.linear() * p.position.cast<double>().normalized()).cast<float>(), 0.1f, 200.f);
    wouldDiffer += std::abs(h0.range - p.position.norm()) > 0.02f;
    ++checked;
  }
  EXPECT_GT(wouldDiffer, checked / 2);
}

TEST(LidarModel, RosetteCoversItsConeAndNeverRepeats) {
  const RayCaster rc(room());
  Lidar3DSpec spec;
  spec.pattern = "rosette";
  spec.layout = "timestamp";
  const LidarSimulator sim(spec, rc, 1);
  const MotionTrack track = movingTrack();
  const auto a = sim.scan(track, Stamp::fromSeconds(100.2), 0);
  const auto b = sim.scan(track, Stamp::fromSeconds(100.2), 1);
  EXPECT_GT(a.points.size(), 9000u);
  double maxAngle = 0;
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.points.size() && i < b.points.size(); ++i) {
    const Eigen::Vector3f d = a.points[i].position.normalized();
    maxAngle = std::max(maxAngle, std::acos(std::clamp<double>(d.x(), -1, 1)));
    same += (d - b.points[i].position.normalized()).norm() < 1e-4f;
  }
  EXPECT_NEAR(maxAngle * 180 / M_PI, 70.4 / 2, 1.0);
  EXPECT_LT(same, a.points.size() / 100);
}

TEST(LaserModel, BeamsSpanTheFieldOfViewAndRangesMatchTheRoom) {
  const RayCaster rc(room());
  Lidar2DSpec spec;
  spec.range_noise = 0;
  spec.dropout = 0;
  const Laser2DSimulator sim(spec, rc, 1);
  const MotionTrack still = restingTrack(1);
  std::vector<Pose3> level(1001, adit::core::makePose3(0, 0, 1, 0, 0, 0));
  const MotionTrack track(Stamp::fromSeconds(0), 1e-3, level);
  const auto s = sim.scan(track, Stamp::fromSeconds(0.2), 0);
  ASSERT_EQ(s.ranges.size(), 761u);
  EXPECT_NEAR(s.angle_max - s.angle_min, 190 * M_PI / 180, 1e-5);
  EXPECT_NEAR(s.ranges[380], 20.0f, 1e-3f);                          // straight ahead: the far wall
  EXPECT_NEAR(s.ranges[20], 6.0f, 1e-3f);                            // straight to the right
  EXPECT_NEAR(s.ranges[0], 6.0f / std::cos(5 * M_PI / 180), 1e-3f);  // 5 deg further back
  (void)still;
}

TEST(ImuModel, AtRestMeasuresGravityPlusItsConfiguredBias) {
  ImuSpec spec;
  spec.gyro_bias_walk = 0;
  spec.accel_bias_walk = 0;
  const MotionTrack track = restingTrack(20);
  const auto samples = simulateImu(spec, track, track.startTime(), track.endTime(), 3);
  ASSERT_NEAR(static_cast<double>(samples.size()), 20 * 200 + 1, 1);
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero(), acc = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    gyro += s.angular_velocity;
    acc += s.linear_acceleration;
  }
  gyro /= static_cast<double>(samples.size());
  acc /= static_cast<double>(samples.size());
  const Eigen::Vector3d expectedAcc =
      track.samples().front().linear().transpose() * Eigen::Vector3d(0, 0, 9.81) + Eigen::Vector3d(0.04, -0.03, 0.05);
  // White noise averages down: sigma / sqrt(4000).
  EXPECT_LT((gyro - Eigen::Vector3d(0.002, -0.0015, 0.001)).norm(), 3e-4);
  EXPECT_LT((acc - expectedAcc).norm(), 3e-3);
}

TEST(ImuModel, MovingIntegratesBackToTheTrueYawRate) {
  ImuSpec spec;
  spec.gyro_bias = {0, 0, 0};
  spec.gyro_noise_density = 0;
  spec.gyro_bias_walk = 0;
  const MotionTrack track = movingTrack();
  const auto samples = simulateImu(spec, track, track.startTime(), track.endTime(), 3);
  for (std::size_t i = 10; i + 10 < samples.size(); i += 50) EXPECT_NEAR(samples[i].angular_velocity.z(), 0.5, 1e-6);
}

TEST(MotionTrack, AJumpIsNeitherInterpolatedNorDifferenced) {
  // At rest at x = 0 for 1 s, then at rest 30 m away, turned by 90 degrees.
  std::vector<Pose3> poses(1001, adit::core::makePose3(0, 0, 1, 0, 0, 0));
  poses.resize(2001, adit::core::makePose3(30, 0, 1.5, 0, 0, M_PI / 2));
  const MotionTrack t(Stamp::fromSeconds(0), 1e-3, poses, {1001});
  EXPECT_TRUE(t.jumpsAt(1001));
  EXPECT_FALSE(t.jumpsAt(1000));
  for (double s : {0.9995, 1.0000, 1.0004, 1.0007, 1.0010, 1.0013}) {
    const Stamp at = Stamp::fromSeconds(s);
    const double x = t.poseAt(at).translation().x();
    EXPECT_TRUE(x == 0.0 || x == 30.0) << s << ": " << x;
    EXPECT_LT(t.velocityAt(at).norm(), 1e-9) << s;
    EXPECT_LT(t.accelerationAt(at).norm(), 1e-9) << s;
    EXPECT_LT(t.angularVelocityAt(at).norm(), 1e-9) << s;
  }
  EXPECT_EQ(t.poseAt(Stamp::fromSeconds(1.0005)).translation().x(), 0.0);  // until the first sample after it
  EXPECT_EQ(t.poseAt(Stamp::fromSeconds(1.0010)).translation().x(), 30.0);
  EXPECT_EQ(t.attached(adit::core::makePose3(1, 0, 0, 0, 0, 0)).jumps(), t.jumps());
}
