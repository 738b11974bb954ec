// AMCL speed on one core: one filter update (motion + measurement + resampling) with
// 10,000 and with 300 particles and 360 beams (180 from each 2D LiDAR), and a global
// relocalization over the whole 120 m x 90 m room-and-pillar map (2400 x 1800 cells).
// The scans are real ones of the simulated sample loop (rp_loop_60s) on its true map.
#include <benchmark/benchmark.h>

#include "engine/amcl/beam_set.hpp"
#include "engine/amcl/global_relocalizer.hpp"
#include "engine/amcl/kld_sampling.hpp"
#include "engine/amcl/laser_model.hpp"
#include "engine/amcl/localizer.hpp"
#include "engine/amcl/motion_model.hpp"
#include "engine/grid/pose_chain.hpp"
#include "engine/grid/scan_rays.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/log_topics.hpp"
#include "engine/io/trajectory_file.hpp"
#include "tests/support/sample_logs.hpp"

using namespace adit;

namespace {

struct Fixture {
  core::GridMap map;
  amcl::BeamSet beams;  ///< both lasers' beams at one moment, body frame
  core::Pose2 truth;    ///< the rear body then
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    const std::string dir = test::sampleLog("rp_loop_60s");
    x.map = io::readGridMap(dir + "/truth_map.yaml").map;
    const io::LogReader log(dir + "/log.bag");
    const auto tree = log.staticTransforms();
    const auto truth = io::readTum(dir + "/truth_rear_body.tum");
    amcl::LaserParams lp;
    lp.max_beams = 180;
    amcl::BeamCounts counts;
    io::LogStream s = log.stream(io::chooseTopics(log, "", io::MessageKind::LaserScan, "sensor_msgs/LaserScan"));
    int taken = 0;
    while (auto r = s.next()) {
      if (r->index < 400) continue;  // well into the drive
      const auto& scan = std::get<core::LaserScan2D>(r->message);
      const core::Pose2 mount = core::toPose2(tree.lookup("rear_body", scan.frame_id));
      amcl::addScanBeams(scan, mount, core::Pose2(), core::Pose2(), lp, false, x.beams, counts);
      x.truth = core::toPose2(*truth.at(scan.stamp));
      if (++taken == 2) break;
    }
    return x;
  }();
  return f;
}

void BM_FilterUpdate(benchmark::State& state) {
  const Fixture& f = fixture();
  amcl::AmclParams p;
  p.filter.min_particles = p.filter.max_particles = static_cast<int>(state.range(0));
  p.filter.selective_resampling = false;  // resample every update: the full cost
  amcl::Localizer loc(f.map, p);
  loc.initialize(f.truth, 0.1, 0.02, core::Stamp{}, "bench");
  core::Pose2 odom;
  std::int64_t k = 0;
  for (auto _ : state) {
    odom = odom * core::Pose2(0.25 * ((k++ % 2) ? 1 : -1), 0, 0);  // enough travel for an update
    benchmark::DoNotOptimize(loc.step(core::Stamp::fromSeconds(0.1 * static_cast<double>(k)), odom, f.beams, false));
  }
  state.counters["beams"] = static_cast<double>(f.beams.size());
  state.counters["particle_beams_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(state.range(0) * f.beams.size()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FilterUpdate)->Arg(10000)->Arg(300)->Unit(benchmark::kMillisecond);

// The parts of one update with 10,000 particles, to see where the time goes.
void BM_UpdateParts(benchmark::State& state) {
  const Fixture& f = fixture();
  amcl::AmclParams p;
  const amcl::LikelihoodField field(f.map, p.laser);
  amcl::ParticleSet set;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < 10000; ++i)
    set.particles().push_back({f.truth.x + 0.1 * g(rng), f.truth.y + 0.1 * g(rng), f.truth.yaw + 0.02 * g(rng), 1e-4});
  const double z = amcl::kldZ(p.filter.kld_z, p.filter.kld_z_mode);
  for (auto _ : state) {
    switch (state.range(0)) {
      case 0:
        amcl::applyMotion("diff", amcl::alphasOf(p.motion, p.motion.alpha3, 1), core::Pose2(),
                          core::Pose2(0.2, 0, 0.01), set.particles(), rng);
        break;
      case 1:
        benchmark::DoNotOptimize(amcl::weighLikelihoodField(field, f.beams, p.laser, set.particles()));
        set.setUniform();
        break;
      case 2: benchmark::DoNotOptimize(set.estimate(p.filter)); break;
      case 3: benchmark::DoNotOptimize(set.kldCount(p.filter, z)); break;
      default: set.resample(10000, rng); break;
    }
  }
  static const char* names[] = {"motion", "measurement", "cluster estimate", "kld count", "resample"};
  state.SetLabel(names[state.range(0)]);
}
BENCHMARK(BM_UpdateParts)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

void BM_GlobalRelocalization(benchmark::State& state) {
  const Fixture& f = fixture();
  amcl::AmclParams p;
  const amcl::LikelihoodField field(f.map, p.laser);
  const amcl::GlobalRelocalizer reloc(field, p.relocalizer, p.relocalizer.resolution);
  std::vector<Eigen::Vector2d> pts(f.beams.ends.begin(), f.beams.ends.end());
  double err = 0;
  for (auto _ : state) {
    const auto c = reloc.search(pts);
    err = c.empty() ? -1 : std::hypot(c[0].pose.x - f.truth.x, c[0].pose.y - f.truth.y);
  }
  state.counters["best_candidate_error_m"] = err;
  state.counters["map_cells"] = static_cast<double>(f.map.width) * f.map.height;
}
BENCHMARK(BM_GlobalRelocalization)->Unit(benchmark::kMillisecond);

void BM_RelocalizerPrecompute(benchmark::State& state) {
  const Fixture& f = fixture();
  amcl::AmclParams p;
  const amcl::LikelihoodField field(f.map, p.laser);
  for (auto _ : state) benchmark::DoNotOptimize(amcl::GlobalRelocalizer(field, p.relocalizer, 0.1));
}
BENCHMARK(BM_RelocalizerPrecompute)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
