#pragma once
// Test worlds for the correction: a 60 m roadway along x, 5 m wide and 4 m high, sampled
// every 0.1 m with 1 cm noise, optionally moved far from the map origin. With `ribs`, steel
// sets stand 0.15 m off the walls every 4 m (what lets a scan see where along the roadway
// it is) and a cross-cut opens at x = 33.

#include <cmath>
#include <random>
#include <vector>

#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

namespace adit::correct::test {

inline core::PointCloud roadway(bool ribs, unsigned seed, const Eigen::Vector3f& offset = Eigen::Vector3f::Zero()) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.f, 0.01f);
  core::PointCloud c;
  auto add = [&](double x, double y, double z) {
    c.points.push_back(Eigen::Vector3f(x + g(rng), y + g(rng), z + g(rng)) + offset);
  };
  for (double x = 0; x < 60; x += 0.1) {
    const bool rib = ribs && std::fmod(x, 4.0) < 0.3;
    const bool crossCut = ribs && x > 33 && x < 37;
    const double wall = rib ? 2.35 : 2.5;
    for (double t = -2.5; t <= 2.5; t += 0.1) add(x, t, 0), add(x, t, rib ? 3.85 : 4.0);
    for (double z = 0; z <= 4; z += 0.1) {
      if (!crossCut) add(x, -wall, z);
      add(x, wall, z);
    }
  }
  if (ribs)  // the cross-cut's far wall
    for (double y = -8; y < -2.5; y += 0.1)
      for (double z = 0; z <= 4; z += 0.1) add(33, y, z), add(37, y, z);
  return c;
}

/// What a LiDAR at `pose` sees: the world's points within 20 m, in the body frame.
inline std::vector<Eigen::Vector3d> scanAt(const core::PointCloud& world, const core::Pose3& pose) {
  std::vector<Eigen::Vector3d> out;
  const core::Pose3 inv = pose.inverse();
  for (const auto& q : world.points)
    if ((q.cast<double>() - pose.translation()).norm() < 20) out.push_back(inv * q.cast<double>());
  return out;
}

inline core::Pose3 poseOf(double x, double y, double z, double yawDeg) {
  core::Pose3 T = core::Pose3::Identity();
  T.linear() = Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace adit::correct::test
