// Simulator throughput: Embree ray casting in the room-and-pillar zone (one thread and
// all threads), one OS2-32 scan (32 x 1024) and one LMS511 scan from a moving vehicle,
// and the true 2D map of the whole zone at 5 cm.
#include <benchmark/benchmark.h>

#include "engine/sim/lidar_model.hpp"
#include "engine/sim/noise.hpp"
#include "engine/sim/ray_caster.hpp"
#include "engine/sim/room_and_pillar.hpp"
#include "engine/sim/truth_map.hpp"

using namespace adit::sim;
using adit::core::Stamp;

namespace {

const RoomAndPillarWorld& zone() {
  static const RoomAndPillarWorld w(RoomAndPillarSpec{}, 1);
  return w;
}

const RayCaster& caster() {
  static const RayCaster rc(zone().mesh());
  return rc;
}

// 32768 rays from random points of open ground in random directions.
void randomRays(std::vector<Eigen::Vector3f>& o, std::vector<Eigen::Vector3f>& d) {
  Rng rng(3);
  while (o.size() < 32768) {
    const double x = rng.uniform(0, 120), y = rng.uniform(0, 90);
    if (!zone().isFree(x, y, 1.0)) continue;
    o.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(zone().baseFloorHeight(x, y) + 2));
    Eigen::Vector3f v(static_cast<float>(rng.gaussian()), static_cast<float>(rng.gaussian()),
                      static_cast<float>(0.3 * rng.gaussian()));
    d.push_back(v.normalized());
  }
}

void BM_RayCastOneThread(benchmark::State& state) {
  std::vector<Eigen::Vector3f> o, d;
  randomRays(o, d);
  const RayCaster& rc = caster();
  for (auto _ : state)
    for (std::size_t i = 0; i < o.size(); ++i) benchmark::DoNotOptimize(rc.cast(o[i], d[i], 0.3f, 120.f));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(o.size()));
  state.counters["triangles"] = static_cast<double>(rc.triangleCount());
}
BENCHMARK(BM_RayCastOneThread)->Unit(benchmark::kMillisecond);

void BM_RayCastAllThreads(benchmark::State& state) {
  std::vector<Eigen::Vector3f> o, d;
  randomRays(o, d);
  std::vector<RayHit> hits;
  for (auto _ : state) caster().castMany(o, d, 0.3f, 120.f, hits);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(o.size()));
}
BENCHMARK(BM_RayCastAllThreads)->Unit(benchmark::kMillisecond)->UseRealTime();

MotionTrack drivingTrack() {
  std::vector<adit::core::Pose3> poses;
  for (int i = 0; i <= 1000; ++i) poses.push_back(adit::core::makePose3(30 + 2.36 * i * 1e-3, 5.5, 1, 0, 0, 0));
  return MotionTrack(Stamp::fromSeconds(0), 1e-3, poses);
}

void BM_Os2ScanFromMovingVehicle(benchmark::State& state) {
  Lidar3DSpec spec;
  spec.mount = {-0.6, 0, 2, 0, 3, 0};
  const LidarSimulator sim(spec, caster(), 1);
  const MotionTrack track = drivingTrack();
  std::uint64_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sim.scan(track, Stamp::fromSeconds(0.2), k++).points.data());
  state.SetItemsProcessed(state.iterations() * 32 * 1024);
}
BENCHMARK(BM_Os2ScanFromMovingVehicle)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Lms511ScanFromMovingVehicle(benchmark::State& state) {
  Lidar2DSpec spec;
  spec.mount = {0.6, 0, 2.8, 0, 0, 0};
  const Laser2DSimulator sim(spec, caster(), 1);
  const MotionTrack track = drivingTrack();
  std::uint64_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sim.scan(track, Stamp::fromSeconds(0.2), k++).ranges.data());
  state.SetItemsProcessed(state.iterations() * 761);
}
BENCHMARK(BM_Lms511ScanFromMovingVehicle)->Unit(benchmark::kMicrosecond);

void BM_TruthMapWholeZone(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(makeTruthMap(zone(), caster(), TruthMapSpec{}, Eigen::Vector2d(30, 5.5)).cells.data());
}
BENCHMARK(BM_TruthMapWholeZone)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildZoneMeshAndIndex(benchmark::State& state) {
  for (auto _ : state) {
    const RoomAndPillarWorld w(RoomAndPillarSpec{}, 2);
    const RayCaster rc(w.mesh());
    benchmark::DoNotOptimize(rc.triangleCount());
  }
}
BENCHMARK(BM_BuildZoneMeshAndIndex)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
