// Grid mapping and map metrics speed. Mapping: the simulated loop's two 2D LiDARs
// (sample_logs/rp_loop_60s, 25 Hz, 761 beams each) with the true trajectory, scans
// decoded and posed once, then mapped (rays + log-odds traversal) on one core; the
// beams/s counter gives the time of the paper's 12-minute mapping drive
// (12 * 60 * 25 * 2 * 761 = 27.4 M beams). Metrics: a 2400 x 1800 room-and-pillar-like
// map (plus noise and a double wall) against its truth.
#include <benchmark/benchmark.h>

#include <random>

#include "engine/grid/map_metrics.hpp"
#include "engine/grid/occupancy_mapper.hpp"
#include "engine/grid/pose_chain.hpp"
#include "engine/grid/scan_rays.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/log_topics.hpp"
#include "engine/io/trajectory_file.hpp"
#include "tests/support/sample_logs.hpp"

using namespace adit;

namespace {

struct PosedScan {
  core::LaserScan2D scan;
  core::Pose2 first, last;
};

const std::vector<PosedScan>& loopScans() {
  static const std::vector<PosedScan> scans = [] {
    const std::string dir = test::sampleLog("rp_loop_60s");
    const io::LogReader log(dir + "/log.bag");
    const auto topics = io::chooseTopics(log, "", io::MessageKind::LaserScan, "sensor_msgs/LaserScan");
    const grid::PoseChain chain(log, io::readTum(dir + "/truth_front_body.tum"), "front_body", topics, {});
    std::vector<PosedScan> out;
    io::LogStream s = log.stream(topics);
    while (auto r = s.next()) {
      const auto& scan = std::get<core::LaserScan2D>(r->message);
      const auto a = chain.laserPose2(scan.frame_id, scan.stamp),
                 b = chain.laserPose2(scan.frame_id, grid::scanEnd(scan));
      if (a && b) out.push_back({scan, *a, *b});
    }
    return out;
  }();
  return scans;
}

void BM_MapLoopScans(benchmark::State& state) {
  const auto& scans = loopScans();
  grid::MappingParams p;
  p.max_range = static_cast<double>(state.range(0));
  std::size_t beams = 0;
  std::vector<grid::Ray> rays;
  for (auto _ : state) {
    grid::OccupancyMapper mapper(p);
    grid::BeamCounts c;
    for (const auto& s : scans) {
      rays.clear();
      grid::scanRays(s.scan, s.first, s.last, p, rays, c);
      mapper.insert(rays);
    }
    beams += c.hits + c.max_range;
    benchmark::DoNotOptimize(mapper.cellsUpdated());
  }
  state.counters["beams_per_s"] = benchmark::Counter(static_cast<double>(beams), benchmark::Counter::kIsRate);
  state.counters["scans"] = static_cast<double>(scans.size());
}
BENCHMARK(BM_MapLoopScans)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

core::GridMap pillarMap(int w, int h, int shift, double noise, bool ghost) {
  core::GridMap m(w, h, 0.05, core::Pose2(0, 0, 0), 0);
  std::mt19937 rng(3);
  std::bernoulli_distribution flip(noise);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int px = (x + shift) % 420, py = y % 380;  // 14 m x 12 m pillars, 7 m rooms
      const bool inPillar = px >= 140 && py >= 140;
      const bool wall = inPillar && (px == 140 || py == 140 || px == 419 || py == 379);
      m.at(x, y) = wall ? 100 : inPillar ? -1 : 0;
      if (flip(rng)) m.at(x, y) = m.at(x, y) == 100 ? 0 : 100;
      if (ghost && px == 134 && py >= 140) m.at(x, y) = 100;
    }
  return m;
}

void BM_Metrics2400x1800(benchmark::State& state) {
  const core::GridMap truth = pillarMap(2400, 1800, 0, 0, false);
  const core::GridMap map = pillarMap(2400, 1800, 1, 0.002, true);
  for (auto _ : state) benchmark::DoNotOptimize(grid::compareMaps(map, truth, {}).omega);
}
BENCHMARK(BM_Metrics2400x1800)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
