#include "tests/bench/pcl_gicp_odometry.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

#include <deque>

namespace adit::bench {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

struct PclGicpOdometry::Impl {
  double voxel;
  int mapScans;
  std::deque<Cloud::Ptr> recent;  // world frame
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(), velocity = Eigen::Isometry3d::Identity();
  bool first = true;

  Cloud::Ptr downsample(const Cloud::Ptr& in) const {
    Cloud::Ptr out(new Cloud);
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(in);
    vg.setLeafSize(static_cast<float>(voxel), static_cast<float>(voxel), static_cast<float>(voxel));
    vg.filter(*out);
    return out;
  }
};

PclGicpOdometry::PclGicpOdometry(double voxel, int mapScans) : impl_(std::make_unique<Impl>()) {
  impl_->voxel = voxel;
  impl_->mapScans = mapScans;
}
PclGicpOdometry::~PclGicpOdometry() = default;

Eigen::Isometry3d PclGicpOdometry::add(const std::vector<Eigen::Vector3f>& points) {
  Cloud::Ptr raw(new Cloud);
  for (const auto& p : points) raw->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  Cloud::Ptr scan = impl_->downsample(raw);
  // GICP needs a few neighbours per point for its covariances; drop isolated returns.
  if (scan->size() < 50) return impl_->pose;
  if (!impl_->first) {
    Cloud::Ptr map(new Cloud);
    for (const auto& c : impl_->recent) *map += *c;
    pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
    gicp.setInputSource(scan);
    gicp.setInputTarget(impl_->downsample(map));
    gicp.setMaxCorrespondenceDistance(1.0);
    gicp.setMaximumIterations(30);
    gicp.setTransformationEpsilon(1e-6);
    gicp.setCorrespondenceRandomness(10);
    gicp.setMaximumOptimizerIterations(20);
    Cloud aligned;
    Eigen::Isometry3d guess = impl_->pose * impl_->velocity;
    guess.linear() = Eigen::Quaterniond(guess.linear()).normalized().toRotationMatrix();
    gicp.align(aligned, guess.matrix().cast<float>());
    Eigen::Isometry3d result(gicp.getFinalTransformation().cast<double>());
    // A diverged alignment keeps the prediction (the baseline gets the benefit of the doubt).
    if (!gicp.hasConverged() || !result.matrix().allFinite() ||
        (result.translation() - guess.translation()).norm() > 1.0)
      result = guess;
    impl_->velocity = impl_->pose.inverse() * result;
    impl_->pose = result;
  }
  impl_->first = false;
  Cloud::Ptr world(new Cloud);
  pcl::transformPointCloud(*scan, *world, impl_->pose.matrix().cast<float>());
  impl_->recent.push_back(world);
  if (static_cast<int>(impl_->recent.size()) > impl_->mapScans) impl_->recent.pop_front();
  return impl_->pose;
}

}  // namespace adit::bench
