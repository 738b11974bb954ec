#pragma once
// A point cloud made ready for the 3D view off the GUI thread: the full-resolution VTK
// poly data, split for a large cloud into parts of a bounded size that each hold an even
// subsample (every k-th point), so that the view can draw the full cloud part by part without
// one long frame; and a voxel-decimated overview drawn while the camera moves (the whole cloud
// when it is small). Height and intensity arrays and the colour ranges. Building it is the
// slow part of opening a large map, so it runs in a Job with progress and cancel.

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/core/point_cloud.hpp"
#include "engine/core/progress.hpp"

namespace adit::widgets {

struct CloudData {
  std::string name;  ///< shown in the layer list
  /// The full cloud: one part when small, else parts of at most part_points points, part i
  /// holding points i, i + n, i + 2n, ... (n parts).
  std::vector<vtkSmartPointer<vtkPolyData>> parts;
  vtkSmartPointer<vtkPolyData> overview;  ///< == parts[0] when the cloud is small
  std::size_t points = 0;
  std::size_t overview_points = 0;
  double voxel = 0;    ///< [m] overview voxel, 0 without overview
  double bounds[6]{};  ///< xmin, xmax, ymin, ymax, zmin, zmax [m]
  bool has_intensity = false;
  double height_range[2]{0, 1};     ///< [m] 1st..99th percentile of z
  double intensity_range[2]{0, 1};  ///< 1st..99th percentile
  std::size_t dropped_non_finite = 0;
  bool hasOverview() const { return parts.size() > 1 || overview != parts.front(); }
};

// Sized so that one frame of the overview, or one part, takes well under 100 ms with software
// OpenGL on two cores (tests/bench/studio_bench.cpp, docs/benchmarks.md).
struct CloudDataOptions {
  std::size_t lod_threshold = 800'000;  ///< clouds above this get an overview and parts
  std::size_t overview_target = 400'000;
  std::size_t part_points = 75'000;
};

/// Point arrays "height" and "intensity" (when present), one poly-vertex cell.
std::shared_ptr<CloudData> makeCloudData(core::PointCloud cloud, const std::string& name, core::Progress& progress,
                                         const CloudDataOptions& options = {});

}  // namespace adit::widgets
