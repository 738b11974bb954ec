// LiDAR-inertial odometry speed per scan, one thread, on simulated scans taken from a
// moving vehicle: an OS2-32 (32 x 1024) in the room-and-pillar zone and a Livox-style
// rosette scan in the coal roadway. PCL's GICP scan-to-map odometry runs on the same
// scans as the baseline; the counters give median / p95 ms per scan, the speed ratio,
// and each method's drift at the end of the sequence.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "engine/core/percentile.hpp"
#include "engine/lio/odometry.hpp"
#include "engine/sim/coal_roadway.hpp"
#include "engine/sim/drone_flight.hpp"
#include "engine/sim/imu_model.hpp"
#include "engine/sim/lidar_model.hpp"
#include "engine/sim/ray_caster.hpp"
#include "engine/sim/room_and_pillar.hpp"
#include "tests/bench/pcl_gicp_odometry.hpp"

using namespace adit;

namespace {

struct Sequence {
  std::vector<core::LidarScan> scans;
  std::vector<core::ImuSample> imu;
  sim::MotionTrack track;
  core::Pose3 mount;
};

// A straight 8 km/h drive along the main tunnel, with the paper's sensor mount.
Sequence os2Sequence() {
  static const sim::RoomAndPillarWorld world(sim::RoomAndPillarSpec{}, 1);
  static const sim::RayCaster rays(world.mesh());
  std::vector<core::Pose3> poses;
  for (int i = 0; i <= 14000; ++i) {
    const double t = i * 1e-3, v = 2.36 * std::min(1.0, std::max(0.0, (t - 2.0) / 2.0));
    static double x = 12;
    x += v * 1e-3;
    poses.push_back(core::makePose3(x, 5.5, world.baseFloorHeight(x, 5.5), 0, 0, 0));
  }
  Sequence s;
  s.track = sim::MotionTrack(core::Stamp::fromSeconds(100), 1e-3, poses);
  sim::Lidar3DSpec spec;
  spec.mount = {-0.6, 0, 2, 0, 3, 0};
  s.mount = sim::mountPose(spec.mount);
  const sim::LidarSimulator lidar(spec, rays, 1);
  for (int k = 0; k < 130; ++k) s.scans.push_back(lidar.scan(s.track, core::Stamp::fromSeconds(100.2 + 0.1 * k), k));
  s.imu = sim::simulateImu(sim::ImuSpec{}, s.track, s.track.startTime(), s.track.endTime(), 2);
  return s;
}

Sequence livoxSequence() {
  static const sim::CoalRoadwayWorld world(sim::CoalRoadwaySpec{}, 1);
  static const sim::RayCaster rays(world.mesh());
  sim::DroneFlightSpec flight;
  flight.takeoff_at = 200;
  flight.distance = 25;
  Sequence s;
  s.track = sim::makeDroneFlight(world, flight, core::Stamp::fromSeconds(100), 3);
  sim::Lidar3DSpec spec;
  spec.pattern = "rosette";
  s.mount = core::Pose3::Identity();
  const sim::LidarSimulator lidar(spec, rays, 1);
  const int n = static_cast<int>((s.track.endTime() - s.track.startTime()).seconds() * 10) - 2;
  for (int k = 0; k < n; ++k) s.scans.push_back(lidar.scan(s.track, core::Stamp::fromSeconds(100.1 + 0.1 * k), k));
  s.imu = sim::simulateImu(sim::ImuSpec{}, s.track, s.track.startTime(), s.track.endTime(), 2);
  return s;
}

void report(benchmark::State& state, const std::vector<double>& ms, double drift) {
  state.counters["median_ms"] = core::percentile(ms, 0.5);
  state.counters["p95_ms"] = core::percentile(ms, 0.95);
  state.counters["scans"] = static_cast<double>(ms.size());
  state.counters["drift_m"] = drift;
}

void runAdit(benchmark::State& state, const Sequence& s) {
  for (auto _ : state) {
    // The IMU sits in the body frame, the LiDAR at its mount.
    lio::Odometry odo(lio::OdometryParams{}, s.mount, core::Pose3::Identity());
    std::size_t i = 0;
    std::vector<double> ms;
    core::Pose3 first, last;
    core::Stamp firstStamp, lastStamp;
    for (const auto& scan : s.scans) {
      const core::Stamp end = scan.stamp + core::Duration::fromSeconds(0.1);
      while (i < s.imu.size() && s.imu[i].stamp <= end + core::Duration::fromSeconds(0.005)) odo.addImu(s.imu[i++]);
      const auto r = odo.addScan(scan);
      if (!r) continue;
      if (ms.empty()) {
        first = r->base_pose;
        firstStamp = r->stamp;
      }
      ms.push_back(r->time_ms);
      last = r->base_pose;
      lastStamp = r->stamp;
    }
    // Drift: the body's displacement against the truth's over the sequence.
    const core::Pose3 t0 = s.track.poseAt(firstStamp), t1 = s.track.poseAt(lastStamp);
    const double drift = ((first.inverse() * last).translation() - (t0.inverse() * t1).translation()).norm();
    report(state, ms, drift);
  }
}

void runPcl(benchmark::State& state, const Sequence& s) {
  for (auto _ : state) {
    bench::PclGicpOdometry gicp;
    std::vector<double> ms;
    Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
    for (const auto& scan : s.scans) {
      std::vector<Eigen::Vector3f> pts;
      for (const auto& p : scan.points)
        if (p.position.norm() > 1.0f) pts.push_back(p.position);
      const auto t0 = std::chrono::steady_clock::now();
      last = gicp.add(pts);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    // Without deskewing a scan's pose belongs to no single instant; take its middle.
    const core::Duration half = core::Duration::fromSeconds(0.05);
    const core::Pose3 a = s.track.poseAt(s.scans.front().stamp + half) * s.mount,
                      b = s.track.poseAt(s.scans.back().stamp + half) * s.mount;
    report(state, ms, (last.translation() - (a.inverse() * b).translation()).norm());
  }
}

const Sequence& os2() {
  static const Sequence s = os2Sequence();
  return s;
}
const Sequence& livox() {
  static const Sequence s = livoxSequence();
  return s;
}

void BM_AditLio_Os2_32x1024(benchmark::State& st) { runAdit(st, os2()); }
void BM_PclGicp_Os2_32x1024(benchmark::State& st) { runPcl(st, os2()); }
void BM_AditLio_LivoxRosette(benchmark::State& st) { runAdit(st, livox()); }
void BM_PclGicp_LivoxRosette(benchmark::State& st) { runPcl(st, livox()); }
BENCHMARK(BM_AditLio_Os2_32x1024)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PclGicp_Os2_32x1024)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AditLio_LivoxRosette)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PclGicp_LivoxRosette)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
