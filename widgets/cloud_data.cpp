#include "widgets/cloud_data.hpp"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "widgets/cloud_lod.hpp"

namespace adit::widgets {
namespace {

template <class Get>
vtkSmartPointer<vtkPolyData> polyData(std::size_t n, const Get& get, bool intensity) {
  auto xyz = vtkSmartPointer<vtkFloatArray>::New();
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(n));
  auto height = vtkSmartPointer<vtkFloatArray>::New();
  height->SetName("height");
  height->SetNumberOfTuples(static_cast<vtkIdType>(n));
  auto inten = vtkSmartPointer<vtkFloatArray>::New();
  inten->SetName("intensity");
  if (intensity) inten->SetNumberOfTuples(static_cast<vtkIdType>(n));
  float* p = xyz->GetPointer(0);
  float* h = height->GetPointer(0);
  float* in = intensity ? inten->GetPointer(0) : nullptr;
  for (std::size_t k = 0; k < n; ++k) get(k, p + 3 * k, h + k, in ? in + k : nullptr);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(xyz);
  // One poly-vertex cell with 32-bit ids: a fifth of the memory of one cell per point.
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfTuples(n ? 2 : 1);
  offsets->SetValue(0, 0);
  if (n) offsets->SetValue(1, static_cast<vtkTypeInt32>(n));
  auto conn = vtkSmartPointer<vtkTypeInt32Array>::New();
  conn->SetNumberOfTuples(static_cast<vtkIdType>(n));
  std::iota(conn->GetPointer(0), conn->GetPointer(0) + n, 0);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, conn);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(cells);
  poly->GetPointData()->AddArray(height);
  if (intensity) poly->GetPointData()->AddArray(inten);
  return poly;
}

// 1st and 99th percentile of values sampled from `pick(i)`, i < n.
template <class Pick>
void robustRange(std::size_t n, const Pick& pick, double out[2]) {
  if (n == 0) return;
  std::vector<float> sample;
  const std::size_t stride = std::max<std::size_t>(1, n / 200000);
  for (std::size_t i = 0; i < n; i += stride) sample.push_back(pick(i));
  const auto at = [&](double q) {
    auto it = sample.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(sample.size() - 1));
    std::nth_element(sample.begin(), it, sample.end());
    return static_cast<double>(*it);
  };
  out[0] = at(0.01);
  out[1] = at(0.99);
  if (out[1] <= out[0]) out[1] = out[0] + 1e-3;
}

void boundsOf(const core::PointCloud& cloud, double b[6]) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3f& p : cloud.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (cloud.points.empty()) lo.setZero(), hi.setZero();
  for (int a = 0; a < 3; ++a) b[2 * a] = lo[a], b[2 * a + 1] = hi[a];
}

}  // namespace

std::shared_ptr<CloudData> makeCloudData(core::PointCloud cloud, const std::string& name, core::Progress& progress,
                                         const CloudDataOptions& options) {
  auto d = std::make_shared<CloudData>();
  d->name = name;
  const std::size_t n = cloud.size();
  d->points = n;
  d->has_intensity = cloud.hasIntensity();
  const bool withIntensity = d->has_intensity;
  const bool large = n > options.lod_threshold;
  const std::size_t parts = large ? (n + options.part_points - 1) / std::max<std::size_t>(1, options.part_points) : 1;
  progress.begin("building the full-resolution cloud", static_cast<std::int64_t>(parts), "parts");
  for (std::size_t part = 0; part < parts; ++part) {
    // Part `part` holds points part, part + parts, part + 2 parts, ...
    const std::size_t count = n > part ? (n - part + parts - 1) / parts : 0;
    d->parts.push_back(polyData(
        count,
        [&](std::size_t k, float* p, float* h, float* in) {
          const std::size_t i = part + k * parts;
          const Eigen::Vector3f& q = cloud.points[i];
          p[0] = q.x();
          p[1] = q.y();
          p[2] = q.z();
          *h = q.z();
          if (in) *in = cloud.intensity[i];
        },
        withIntensity));
    progress.advance();
    progress.throwIfCancelled();
  }
  progress.setFraction(1.0);
  progress.throwIfCancelled();
  boundsOf(cloud, d->bounds);
  robustRange(
      n, [&](std::size_t i) { return cloud.points[i].z(); }, d->height_range);
  if (withIntensity)
    robustRange(
        n, [&](std::size_t i) { return cloud.intensity[i]; }, d->intensity_range);
  d->overview = d->parts.front();
  d->overview_points = n;
  if (large) {
    progress.begin("building the overview (voxel decimation)", static_cast<std::int64_t>(2 * n), "points");
    const Decimation dec = decimateToTarget(cloud.points, options.overview_target, &progress);
    progress.throwIfCancelled();
    d->voxel = dec.voxel;
    d->overview_points = dec.indices.size();
    d->overview = polyData(
        dec.indices.size(),
        [&](std::size_t k, float* p, float* h, float* in) {
          const std::uint32_t i = dec.indices[k];
          const Eigen::Vector3f& q = cloud.points[i];
          p[0] = q.x();
          p[1] = q.y();
          p[2] = q.z();
          *h = q.z();
          if (in) *in = cloud.intensity[i];
        },
        withIntensity);
  }
  return d;
}

}  // namespace adit::widgets
