#include "app/report/cloud_figures.hpp"

#include <vtkActor.h>
#include <vtkAxisActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "engine/core/error.hpp"

// Last: Xlib defines macros (Status, None, Success) that other headers must not see.
#include <X11/Xlib.h>

namespace adit::report {
namespace {

constexpr std::size_t kMaxPoints = 3'000'000;  // more adds nothing at this image size

vtkNew<vtkPolyData> cloudPolyData(const core::PointCloud& cloud, double zMax, double& lo, double& hi) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> z;
  z->SetName("z");
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / kMaxPoints);
  std::vector<float> heights;
  for (std::size_t i = 0; i < cloud.size(); i += step) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (p.z() > zMax) continue;
    points->InsertNextPoint(p.x(), p.y(), p.z());
    z->InsertNextValue(p.z());
    heights.push_back(p.z());
  }
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) verts->InsertNextCell(1, &i);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->GetPointData()->SetScalars(z);
  // The colour range from the 1st to the 99th percentile: a few stray points do not wash it out.
  lo = 0, hi = 1;
  if (!heights.empty()) {
    const std::size_t a = heights.size() / 100, b = heights.size() - 1 - heights.size() / 100;
    std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(a), heights.end());
    lo = heights[a];
    std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(b), heights.end());
    hi = std::max(heights[b], static_cast<float>(lo + 0.1));
  }
  return poly;
}

vtkNew<vtkPolyData> linePolyData(const core::Trajectory& t) {
  vtkNew<vtkPoints> points;
  for (const core::StampedPose& p : t.poses()) {
    const Eigen::Vector3d x = p.pose.translation();
    points->InsertNextPoint(x.x(), x.y(), x.z());
  }
  vtkNew<vtkCellArray> lines;
  const vtkIdType n = points->GetNumberOfPoints();
  lines->InsertNextCell(n);
  for (vtkIdType i = 0; i < n; ++i) lines->InsertCellPoint(i);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

}  // namespace

bool hasDisplay() {
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d) return false;
  Display* x = XOpenDisplay(d);
  if (!x) return false;
  XCloseDisplay(x);
  return true;
}

void renderCloudView(const std::string& png, const core::PointCloud& cloud, const core::Trajectory& trajectory,
                     CloudView view, const std::string& title, double roofCut) {
  if (cloud.empty()) throw core::Error(png, "", "the cloud is empty");
  double zMax = std::numeric_limits<double>::infinity();
  if (view == CloudView::Top && roofCut > 0 && !trajectory.empty()) {
    double top = -std::numeric_limits<double>::infinity();
    for (const core::StampedPose& p : trajectory.poses()) top = std::max(top, p.pose.translation().z());
    zMax = top + roofCut;
  }
  double lo = 0, hi = 1;
  vtkNew<vtkPolyData> points = cloudPolyData(cloud, zMax, lo, hi);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
  lut->SetTableRange(lo, hi);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(points);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(lo, hi);
  mapper->SetColorModeToMapScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  // A side view of a tunnel tens of metres long and a few high is a thin line at true scale:
  // heights are stretched (by a whole factor, said in the caption and kept out of the axis).
  double raw[6];
  points->GetBounds(raw);
  double stretch = 1;
  if (view == CloudView::Side && raw[5] - raw[4] > 0)
    stretch = std::clamp(std::floor(0.25 * (raw[1] - raw[0]) / (raw[5] - raw[4])), 1.0, 10.0);
  actor->SetScale(1, 1, stretch);
  actor->GetProperty()->SetPointSize(1.5);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  // The trajectory in a layer above the points: never hidden by walls in front of it.
  vtkNew<vtkRenderer> overlay;
  overlay->SetLayer(1);
  overlay->InteractiveOff();
  vtkNew<vtkActor> path;
  vtkNew<vtkPolyDataMapper> pathMapper;
  vtkNew<vtkPolyData> line = linePolyData(trajectory);
  if (!trajectory.empty()) {
    pathMapper->SetInputData(line);
    pathMapper->ScalarVisibilityOff();
    path->SetMapper(pathMapper);
    path->SetScale(1, 1, stretch);
    path->GetProperty()->SetColor(0.0, 0.0, 0.0);
    path->GetProperty()->SetLineWidth(3.0);
    overlay->AddActor(path);
  }
  // The data on the left 86 % of the image, the colour bar in a renderer of its own on the right.
  constexpr double kDataWidth = 0.86;
  constexpr int kWidth = 1200, kHeight = 800;
  renderer->SetViewport(0, 0, kDataWidth, 1);
  overlay->SetViewport(0, 0, kDataWidth, 1);
  vtkNew<vtkRenderer> side;
  side->SetViewport(kDataWidth, 0, 1, 1);
  side->SetBackground(1, 1, 1);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("z [m]");
  bar->SetNumberOfLabels(6);
  bar->GetTitleTextProperty()->SetColor(0, 0, 0);
  bar->GetLabelTextProperty()->SetColor(0, 0, 0);
  bar->SetPosition(0.15, 0.1);
  bar->SetWidth(0.7);
  bar->SetHeight(0.8);
  side->AddActor2D(bar);
  vtkNew<vtkTextActor> caption;
  caption->SetInput((title + (trajectory.empty() ? "" : "  (black: trajectory)") +
                     (stretch > 1 ? "  heights x" + std::to_string(static_cast<int>(stretch)) : ""))
                        .c_str());
  caption->GetTextProperty()->SetColor(0, 0, 0);
  caption->GetTextProperty()->SetFontSize(16);
  caption->SetPosition(10, kHeight - 28);
  renderer->AddActor2D(caption);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetNumberOfLayers(2);
  window->AddRenderer(renderer);
  window->AddRenderer(side);
  window->AddRenderer(overlay);
  window->SetSize(kWidth, kHeight);
  overlay->SetActiveCamera(renderer->GetActiveCamera());

  // Orthographic, framed on the data with a margin for the axes.
  double b[6];
  actor->GetBounds(b);  // as drawn (heights stretched in the side view)
  const bool top = view == CloudView::Top;
  const double u0 = b[0], u1 = b[1];                            // across the image: x
  const double v0 = top ? b[2] : b[4], v1 = top ? b[3] : b[5];  // up the image: y (top) or z (side)
  const double aspect = kDataWidth * kWidth / kHeight;
  const double half = std::max((v1 - v0) / 2, (u1 - u0) / 2 / aspect) * 1.2 + 0.5;
  const double cu = (u0 + u1) / 2, cv = (v0 + v1) / 2;
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  const double span = std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1.0});
  if (top) {
    const double cz = (b[4] + b[5]) / 2;
    cam->SetFocalPoint(cu, cv, cz);
    cam->SetPosition(cu, cv, cz + 2 * span);
    cam->SetViewUp(0, 1, 0);
  } else {
    const double cy = (b[2] + b[3]) / 2;
    cam->SetFocalPoint(cu, cy, cv);
    cam->SetPosition(cu, cy - 2 * span, cv);
    cam->SetViewUp(0, 0, 1);
  }
  cam->SetParallelScale(half);
  renderer->ResetCameraClippingRange();
  // Axes in world coordinates along the bottom and left edges of the data (a frame 7-9 % in).
  const double mx = 0.09, my = 0.07;
  const auto axis = [&](double x0, double y0, double x1, double y1, double lo, double hi, const char* label) {
    vtkNew<vtkAxisActor2D> a;
    a->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    a->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    a->GetPositionCoordinate()->SetValue(x0, y0);
    a->GetPosition2Coordinate()->SetValue(x1, y1);
    a->SetRange(lo, hi);
    a->SetTitle(label);
    a->SetNumberOfLabels(7);
    a->AdjustLabelsOff();
    a->SetLabelFormat(std::abs(hi - lo) < 30 ? "%.1f" : "%.0f");  // rounding must not move a label by a metre
    a->GetProperty()->SetColor(0, 0, 0);
    a->GetLabelTextProperty()->SetColor(0, 0, 0);
    a->GetTitleTextProperty()->SetColor(0, 0, 0);
    a->GetLabelTextProperty()->ShadowOff();
    a->GetTitleTextProperty()->ShadowOff();
    a->SetFontFactor(0.9);
    renderer->AddActor2D(a);
  };
  const double uHalf = half * aspect;
  // Normalised viewport u in [0, 1] shows world cu - uHalf + 2 uHalf u.
  axis(mx, my, 1 - mx, my, cu - uHalf * (1 - 2 * mx), cu + uHalf * (1 - 2 * mx), "x [m]");
  // The left axis is drawn top to bottom so its labels sit outside the frame.
  axis(mx, 1 - my, mx, my, (cv + half * (1 - 2 * my)) / stretch, (cv - half * (1 - 2 * my)) / stretch,
       top ? "y [m]" : "z [m]");
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(png.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  std::error_code ec;
  if (!std::filesystem::exists(png, ec) || std::filesystem::file_size(png, ec) == 0)
    throw core::Error(png, "", "the 3D view could not be rendered (no OpenGL context?)");
}

}  // namespace adit::report
