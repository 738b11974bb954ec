#pragma once
// A point cloud made ready for the 3D view off the GUI thread: the full-resolution VTK
// poly data and a voxel-decimated overview (the same object when the cloud is small),
// with height and intensity arrays and the colour ranges. Building it is the slow part of
// opening a large map, so it runs in a Job with progress and cancel.

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>

#include "engine/core/point_cloud.hpp"
#include "engine/core/progress.hpp"

namespace adit::widgets {

struct CloudData {
  std::string name;  ///< shown in the layer list
  vtkSmartPointer<vtkPolyData> full;
  vtkSmartPointer<vtkPolyData> overview;  ///< == full when the cloud is small
  std::size_t points = 0;
  std::size_t overview_points = 0;
  double voxel = 0;    ///< [m] overview voxel, 0 without overview
  double bounds[6]{};  ///< xmin, xmax, ymin, ymax, zmin, zmax [m]
  bool has_intensity = false;
  double height_range[2]{0, 1};     ///< [m] 1st..99th percentile of z
  double intensity_range[2]{0, 1};  ///< 1st..99th percentile
  std::size_t dropped_non_finite = 0;
  bool hasOverview() const { return overview != full; }
};

struct CloudDataOptions {
  std::size_t lod_threshold = 3'000'000;  ///< clouds above this get an overview
  std::size_t overview_target = 1'000'000;
};

/// Point arrays "height" and "intensity" (when present), one poly-vertex cell.
std::shared_ptr<CloudData> makeCloudData(core::PointCloud cloud, const std::string& name, core::Progress& progress,
                                         const CloudDataOptions& options = {});

}  // namespace adit::widgets
