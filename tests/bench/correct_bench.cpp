// Prior-map correction speed and accuracy on one core, against PCL's two-step pipeline on
// the same scans and map. The map is the simulator's survey cloud of the whole 1000 m coal
// roadway (its own 2 cm noise, 15 points/m^2). Scans: the 32 x 1024 LiDAR over 60 m from
// M300 (sample_logs/roadway_os2_60m) and the rosette LiDAR over 100 m from M200
// (sample_logs/roadway_livox_100m), one every 5 s, deskewed with the true trajectory (the
// LIO does that in the pipeline). Each correction starts 0.3 m along, 0.2 m across, 0.1 m up
// and 1 deg in yaw off the truth; the counters give the error after it (also along the
// flight and across it, in the body frame) and, for Adit, the directions left to the
// prediction and the share accepted. Argument 0: OS2-32 scans, 1: rosette scans.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "engine/correct/map_index_cache.hpp"
#include "engine/correct/registration.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "tests/bench/pcl_two_step.hpp"
#include "tests/support/sample_logs.hpp"

using namespace adit;

namespace {

struct Case {
  std::vector<Eigen::Vector3d> scan;  ///< body frame at the scan's end
  core::Pose3 truth;                  ///< map <- body then
};

struct Fixture {
  core::PointCloud map;
  std::vector<Case> cases;
};

Fixture load(const std::string& scenario) {
  Fixture x;
  const std::string dir = test::sampleLog(scenario);
  x.map = io::readPointCloud(dir + "/world_survey.pcd");
  const auto truth = io::readTum(dir + "/truth_base_link.tum");
  const io::LogReader log(dir + "/log.bag");
  const std::string topic = log.topicsOfKind(io::MessageKind::PointCloud2).front();
  const core::Pose3 mount = log.staticTransforms().lookup("base_link", log.topic(topic)->frame_id);
  io::LogStream s = log.stream({topic});
  while (auto r = s.next()) {
    if (r->index % 50 != 40) continue;  // every 5 s of the flight, after take-off
    const auto& scan = std::get<core::LidarScan>(r->message);
    float last = 0;
    for (const auto& q : scan.points) last = std::max(last, q.time_offset);
    const auto end = truth.at(scan.stamp + core::Duration::fromSeconds(last));
    if (!end) continue;
    Case c;
    c.truth = *end;
    const core::Pose3 inv = end->inverse();
    for (const auto& q : scan.points) {
      const auto at = truth.at(scan.stamp + core::Duration::fromSeconds(q.time_offset));
      if (at) c.scan.push_back(inv * (*at * (mount * q.position.cast<double>())));
    }
    x.cases.push_back(std::move(c));
  }
  return x;
}

const Fixture& fixture(int which) {
  static const Fixture os2 = load("roadway_os2_60m");
  static const Fixture livox = load("roadway_livox_100m");
  return which == 0 ? os2 : livox;
}

core::Pose3 offset(const core::Pose3& truth) {
  core::Pose3 d = core::Pose3::Identity();
  d.linear() = Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  d.translation() = Eigen::Vector3d(0.3, 0.2, 0.1);
  return truth * d;
}

struct Errors {
  std::size_t runs = 0;
  double before = 0, after = 0, along = 0, across = 0;

  void add(const Case& c, const core::Pose3& start, const core::Pose3& result) {
    ++runs;
    before += (start.translation() - c.truth.translation()).norm();
    after += (result.translation() - c.truth.translation()).norm();
    const Eigen::Vector3d e = c.truth.linear().transpose() * (result.translation() - c.truth.translation());
    along += std::abs(e.x()), across += e.tail<2>().norm();
  }
  void report(benchmark::State& state, std::size_t cases) const {
    const double n = static_cast<double>(std::max<std::size_t>(runs, 1));
    state.counters["error_before_m"] = before / n;
    state.counters["error_after_m"] = after / n;
    state.counters["along_after_m"] = along / n;
    state.counters["across_after_m"] = across / n;
    state.counters["scans"] = static_cast<double>(cases);
  }
};

void BM_AditTwoStep(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  const correct::RegistrationParams p;
  const correct::MapIndex map(f.map, p, "world_survey.pcd");
  std::size_t k = 0, accepted = 0;
  double unobserved = 0;
  Errors e;
  for (auto _ : state) {
    const Case& c = f.cases[k++ % f.cases.size()];
    const core::Pose3 start = offset(c.truth);
    const auto r = correct::registerScan(map, c.scan, start, p);
    e.add(c, start, r.pose);
    accepted += r.accepted, unobserved += r.unobserved;
    if (!r.accepted) state.SetLabel(r.reason);  // the last rejection's reason
  }
  e.report(state, f.cases.size());
  state.counters["unobserved_directions"] = unobserved / static_cast<double>(e.runs);
  state.counters["accepted_share"] = static_cast<double>(accepted) / static_cast<double>(e.runs);
}
BENCHMARK(BM_AditTwoStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void pclTwoStep(benchmark::State& state, bench::PclFine fine) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  std::vector<Eigen::Vector3f> pts(f.map.points.begin(), f.map.points.end());
  const bench::PclTwoStep pcl(pts, fine);
  std::size_t k = 0;
  Errors e;
  for (auto _ : state) {
    const Case& c = f.cases[k++ % f.cases.size()];
    const core::Pose3 start = offset(c.truth);
    e.add(c, start, pcl.correct(c.scan, start));
  }
  e.report(state, f.cases.size());
}
void BM_PclIcpThenIcp(benchmark::State& state) { pclTwoStep(state, bench::PclFine::Icp); }
void BM_PclIcpThenGicp(benchmark::State& state) { pclTwoStep(state, bench::PclFine::Gicp); }
void BM_PclIcpThenNdt(benchmark::State& state) { pclTwoStep(state, bench::PclFine::Ndt); }
BENCHMARK(BM_PclIcpThenIcp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(8);
BENCHMARK(BM_PclIcpThenGicp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(8);
BENCHMARK(BM_PclIcpThenNdt)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(8);

// The map index of the survey cloud (arg 0: 311 k points), of the true cloud (arg 1) and of
// the true cloud 8 times over with 5 mm jitter (arg 2: millions of points, the size of a
// dense laser survey of the roadway), with its peak memory; and loading the survey's PCD.
const core::PointCloud& indexMap(int which) {
  static const core::PointCloud truth = io::readPointCloud(test::sampleLog("roadway_os2_60m") + "/world_truth.pcd");
  static const core::PointCloud dense = [] {
    core::PointCloud d;
    std::mt19937 rng(5);
    std::normal_distribution<float> g(0.f, 0.005f);
    for (int k = 0; k < 8; ++k)
      for (const auto& p : truth.points) d.points.push_back(p + Eigen::Vector3f(g(rng), g(rng), g(rng)));
    return d;
  }();
  return which == 0 ? fixture(0).map : which == 1 ? truth : dense;
}

void BM_MapIndexBuild(benchmark::State& state) {
  const core::PointCloud& map = indexMap(static_cast<int>(state.range(0)));
  const correct::RegistrationParams p;
  std::size_t cells = 0;
  double memory = 0;
  for (auto _ : state) {
    const correct::MapIndex index(map, p, "map.pcd");
    memory = static_cast<double>(index.stats().memory_bytes) / (1 << 20);
    cells = index.stats().coarse_cells + index.stats().fine_cells;
  }
  state.counters["index_mb"] = memory;
  state.counters["map_points"] = static_cast<double>(map.size());
  state.counters["cells"] = static_cast<double>(cells);
}
BENCHMARK(BM_MapIndexBuild)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_MapLoadAndIndex(benchmark::State& state) {
  const std::string file = test::sampleLog("roadway_os2_60m") + "/world_survey.pcd";
  const correct::RegistrationParams p;
  for (auto _ : state) benchmark::DoNotOptimize(correct::MapIndex(io::readPointCloud(file), p, file));
}
BENCHMARK(BM_MapLoadAndIndex)->Unit(benchmark::kMillisecond);

// Loading a map file as `adit correct` does (arg 0: the survey, arg 1: the dense map of
// BM_MapIndexBuild as a binary PCD), without (arg 2 = 0) and with (1) the index cache next
// to it. With the cache the file is still read once, for its content hash.
void BM_MapIndexLoad(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "adit_bench_map_cache";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / (state.range(0) == 0 ? "survey.pcd" : "dense.pcd")).string();
  if (!std::filesystem::exists(file)) io::writePointCloud(file, indexMap(state.range(0) == 0 ? 0 : 2));
  std::filesystem::remove(correct::mapIndexCachePath(file));
  const bool cache = state.range(1) != 0;
  const correct::RegistrationParams p;
  if (cache) correct::loadMapIndex(file, p, true);  // writes the cache
  for (auto _ : state) {
    const correct::LoadedMapIndex loaded = correct::loadMapIndex(file, p, cache);
    if (cache && loaded.cache != "read") state.SkipWithError(("cache " + loaded.cache).c_str());
  }
  state.counters["map_mb"] = static_cast<double>(std::filesystem::file_size(file)) / (1 << 20);
  if (cache)
    state.counters["cache_mb"] =
        static_cast<double>(std::filesystem::file_size(correct::mapIndexCachePath(file))) / (1 << 20);
}
BENCHMARK(BM_MapIndexLoad)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
