#include "tests/bench/pcl_two_step.hpp"

#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/ndt.h>

namespace adit::bench {

using Point = pcl::PointXYZ;
using Cloud = pcl::PointCloud<Point>;

struct PclTwoStep::Impl {
  Cloud::Ptr map{new Cloud};
  PclFine fine = PclFine::Icp;
};

namespace {

Cloud::Ptr voxel(const Cloud::Ptr& in, float leaf) {
  Cloud::Ptr out(new Cloud);
  pcl::VoxelGrid<Point> vg;
  vg.setInputCloud(in);
  vg.setLeafSize(leaf, leaf, leaf);
  vg.filter(*out);
  return out;
}

Eigen::Matrix4f align(pcl::Registration<Point, Point>& reg, const Cloud::Ptr& scan, const Cloud::Ptr& map,
                      const Eigen::Matrix4f& guess) {
  reg.setInputSource(scan);
  reg.setInputTarget(map);
  Cloud out;
  reg.align(out, guess);
  const Eigen::Matrix4f T = reg.getFinalTransformation();
  // A diverged alignment keeps its start (the baseline gets the benefit of the doubt).
  return reg.hasConverged() && T.allFinite() ? T : guess;
}

// ICP and GICP: correspondences within `distance`, 30 iterations.
pcl::Registration<Point, Point>& configured(pcl::Registration<Point, Point>& reg, double distance) {
  reg.setMaxCorrespondenceDistance(distance);
  reg.setMaximumIterations(30);
  reg.setTransformationEpsilon(1e-6);
  return reg;
}

}  // namespace

PclTwoStep::PclTwoStep(const std::vector<Eigen::Vector3f>& map, PclFine fine) : impl_(std::make_unique<Impl>()) {
  for (const auto& p : map) impl_->map->push_back(Point(p.x(), p.y(), p.z()));
  impl_->fine = fine;
}
PclTwoStep::~PclTwoStep() = default;

Eigen::Isometry3d PclTwoStep::correct(const std::vector<Eigen::Vector3d>& scan,
                                      const Eigen::Isometry3d& prediction) const {
  Cloud::Ptr raw(new Cloud);
  for (const auto& p : scan)
    raw->push_back(Point(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  Cloud::Ptr local(new Cloud);
  pcl::CropBox<Point> crop;
  const Eigen::Vector3f c = prediction.translation().cast<float>();
  crop.setMin(Eigen::Vector4f(c.x() - 100, c.y() - 100, c.z() - 100, 1));
  crop.setMax(Eigen::Vector4f(c.x() + 100, c.y() + 100, c.z() + 100, 1));
  crop.setInputCloud(impl_->map);
  crop.filter(*local);

  pcl::IterativeClosestPoint<Point, Point> coarse;
  Eigen::Matrix4f T =
      align(configured(coarse, 2.0), voxel(raw, 1.0f), voxel(local, 1.0f), prediction.matrix().cast<float>());

  const Cloud::Ptr scanFine = voxel(raw, 0.3f), mapFine = voxel(local, 0.3f);
  switch (impl_->fine) {
    case PclFine::Icp: {
      pcl::IterativeClosestPoint<Point, Point> icp;
      T = align(configured(icp, 1.0), scanFine, mapFine, T);
      break;
    }
    case PclFine::Gicp: {
      pcl::GeneralizedIterativeClosestPoint<Point, Point> gicp;
      T = align(configured(gicp, 1.0), scanFine, mapFine, T);
      break;
    }
    case PclFine::Ndt: {
      pcl::NormalDistributionsTransform<Point, Point> ndt;
      ndt.setResolution(1.0f);
      ndt.setStepSize(0.1);
      ndt.setMaximumIterations(30);
      ndt.setTransformationEpsilon(1e-4);
      T = align(ndt, scanFine, mapFine, T);
      break;
    }
  }
  Eigen::Isometry3d out(T.cast<double>());
  out.linear() = Eigen::Quaterniond(out.linear()).normalized().toRotationMatrix();
  return out;
}

}  // namespace adit::bench
