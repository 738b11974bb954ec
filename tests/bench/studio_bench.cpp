// The 3D view with a 20-million-point cloud (generated, never stored): preparing it for
// the view (full-resolution parts + voxel overview), the first render, the frame time while
// the camera moves with the overview (the LOD path) and with the full cloud drawn at once,
// and the full cloud drawn part by part once still: how long until it is all there, and the
// longest the event loop waits meanwhile (a 5 ms timer's largest gap).
// Needs an X server: xvfb-run -a -s "-screen 0 1280x800x24" adit_bench_studio
#include <benchmark/benchmark.h>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "engine/io/point_cloud_file.hpp"
#include "widgets/cloud_refiner.hpp"
#include "widgets/cloud_view.hpp"

using adit::widgets::CloudView;

namespace {

// A room-and-pillar-like level, 400 m x 300 m: floor, roof and pillar walls, n points.
adit::core::PointCloud mineCloud(std::size_t n) {
  adit::core::PointCloud c;
  c.points.resize(n);
  c.intensity.resize(n);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const float x = 400 * u(rng), y = 300 * u(rng);
    const float floor = 0.01f * x;
    float z = floor;
    switch (i % 4) {
      case 0: break;
      case 1: z = floor + 5; break;
      default: {  // pillar walls on a 20 m grid
        const float px = std::round(x / 20) * 20, py = std::round(y / 20) * 20;
        c.points[i] = {px + (u(rng) < 0.5f ? -7.0f : 7.0f), py + 14 * u(rng) - 7, floor + 5 * u(rng)};
        c.intensity[i] = 500 + 100 * u(rng);
        continue;
      }
    }
    c.points[i] = {x, y, z};
    c.intensity[i] = 200 + 300 * u(rng);
  }
  return c;
}

struct Scene {
  CloudView view;
  std::shared_ptr<adit::widgets::CloudData> data;
  std::string pcd = "/tmp/adit_bench_studio_20M.pcd";
  static Scene*& instance() {
    static Scene* s = nullptr;
    return s;
  }
  static Scene& get() {
    if (!instance()) instance() = new Scene;
    return *instance();
  }
  static void destroy() {
    delete instance();
    instance() = nullptr;
  }

 private:
  Scene() {
    view.resize(1280, 800);
    view.show();
    QApplication::processEvents();
  }
  ~Scene() { std::remove(pcd.c_str()); }
};

constexpr std::size_t kPoints = 20'000'000;

// Open a 20 M-point binary PCD: read (engine/io) + full-resolution poly data + overview, as
// the studio's loadCloudData does.
void BM_LoadPcd20M(benchmark::State& state) {
  Scene& s = Scene::get();
  adit::io::writePointCloud(s.pcd, mineCloud(kPoints));
  for (auto _ : state) {
    adit::core::Progress p;
    s.data = adit::widgets::makeCloudData(adit::io::readPointCloud(s.pcd), "cloud.pcd", p);
  }
  state.counters["overview_points"] = static_cast<double>(s.data->overview_points);
  state.counters["voxel_m"] = s.data->voxel;
}

// From a loaded cloud to the first frame on screen (lod: 0 = Auto, the overview first;
// 1 = full resolution).
void BM_FirstFrame20M(benchmark::State& state) {
  Scene& s = Scene::get();
  for (auto _ : state) {
    s.view.clear();
    s.view.setLod(state.range(0) == 0 ? CloudView::Lod::Auto : CloudView::Lod::AlwaysFull);
    s.view.setCloud("mine", s.data);  // frames the scene and renders
  }
}

// One frame while the camera orbits (lod: 0 = overview, 1 = full resolution).
void BM_FrameWhileMoving(benchmark::State& state) {
  Scene& s = Scene::get();
  s.view.setLod(state.range(0) == 0 ? CloudView::Lod::AlwaysOverview : CloudView::Lod::AlwaysFull);
  s.view.render();
  vtkCamera* cam = s.view.renderer()->GetActiveCamera();
  for (auto _ : state) {
    cam->Azimuth(2);
    s.view.render();
  }
  state.counters["points_drawn"] = static_cast<double>(state.range(0) == 0 ? s.data->overview_points : s.data->points);
}

// Still after a camera move: the overview, then the full cloud part by part. Counters: the
// longest refinement step and the longest event-loop stall [ms], and the steps.
void BM_StillRefinement20M(benchmark::State& state) {
  Scene& s = Scene::get();
  s.view.setLod(CloudView::Lod::Auto);
  s.view.setStillDelay(1);
  vtkCamera* cam = s.view.renderer()->GetActiveCamera();
  double stall = 0, step = 0, steps = 0, median = 0;
  for (auto _ : state) {
    cam->Azimuth(5);
    s.view.render();  // a frame while moving: the refinement starts once still
    QElapsedTimer gap, total;
    QTimer tick;
    tick.setInterval(5);
    double longest = 0;
    gap.start();
    QObject::connect(&tick, &QTimer::timeout, [&] {
      longest = std::max(longest, static_cast<double>(gap.nsecsElapsed()) * 1e-6);
      gap.restart();
    });
    tick.start();
    total.start();
    while (s.view.refinedShare() < 1.0 && total.elapsed() < 120000)
      QApplication::processEvents(QEventLoop::AllEvents, 5);
    stall = std::max(stall, longest);
    step = std::max(step, s.view.refiner().longestStepMs());
    steps = s.view.refiner().steps();
    std::vector<double> ms = s.view.refiner().stepTimes();
    std::sort(ms.begin(), ms.end());
    if (!ms.empty()) median = ms[ms.size() / 2];
  }
  state.counters["median_step_ms"] = median;
  state.counters["longest_stall_ms"] = stall;
  state.counters["longest_step_ms"] = step;
  state.counters["steps"] = steps;
}

void BM_PickOn20M(benchmark::State& state) {
  Scene& s = Scene::get();
  s.view.setLod(CloudView::Lod::Auto);
  QVector3D p;
  for (auto _ : state) benchmark::DoNotOptimize(s.view.pickAt(QPoint(640, 400), p));
}

}  // namespace

BENCHMARK(BM_LoadPcd20M)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_FirstFrame20M)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_FrameWhileMoving)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_FrameWhileMoving)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_StillRefinement20M)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_PickOn20M)->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  Scene::destroy();  // the view goes before the application
  return 0;
}
