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

/// A 40 m roadway along x (5 m wide, 4 m high) whose roof carries steel sets every metre:
/// flanges 0.12 m wide standing 0.13 m below the lagging, as the arched section's U-steel.
/// Without `seenFrom` the survey: every surface sampled evenly every 0.05 m, 1 cm noise.
/// With it, what a LiDAR at that point of the axis sees of the roof: the sets hide the
/// lagging just beyond them, so far along the roadway the scan sees mostly the sets' faces.
inline core::PointCloud roofWithSteelSets(unsigned seed, const Eigen::Vector3d* seenFrom = nullptr) {
  constexpr double kFlange = 0.12, kProud = 0.13, kRoof = 4.0, kStep = 0.05;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 0.01);
  core::PointCloud c;
  auto add = [&](double x, double y, double z) {
    c.points.push_back(Eigen::Vector3d(x + g(rng), y + g(rng), z + g(rng)).cast<float>());
  };
  auto inSet = [&](double x) { return x - std::floor(x) < kFlange; };
  // The lagging at x, seen along the (x, z) profile from the sensor: the ray meets the sets'
  // level at xl, and a set between xl and x hides the point.
  auto hidden = [&](double x) {
    if (!seenFrom) return false;
    const Eigen::Vector3d& o = *seenFrom;
    const double xl = o.x() + (x - o.x()) * (kRoof - kProud - o.z()) / (kRoof - o.z());
    const double lo = std::min(x, xl), hi = std::max(x, xl);
    for (double k = std::floor(lo) - 1; k <= hi; k += 1.0)
      if (k + kFlange > lo && k < hi) return true;
    return false;
  };
  for (double x = 0; x < 40; x += kStep) {
    for (double y = -2.5; y <= 2.5; y += kStep) {
      add(x, y, 0);
      if (inSet(x))
        add(x, y, kRoof - kProud);
      else if (!hidden(x))
        add(x, y, kRoof);
    }
    for (double z = 0; z <= kRoof; z += kStep) add(x, -2.5, z), add(x, 2.5, z);
  }
  // The sets' sides, between the lagging and their faces.
  for (double k = 0; k < 40; k += 1.0)
    for (double y = -2.5; y <= 2.5; y += kStep)
      for (double z = kRoof - kProud + kStep; z < kRoof; z += kStep) {
        if (!seenFrom || seenFrom->x() < k) add(k, y, z);
        if (!seenFrom || seenFrom->x() > k + kFlange) add(k + kFlange, y, z);
      }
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
