// Prior-map correction speed and accuracy on one core: the simulated 200 m coal roadway
// (sample_logs/roadway_200m, drone, 16-ring LiDAR) registered to the simulator's survey
// cloud (its own 2 cm noise). Scans are deskewed with the true trajectory (the LIO does it
// in the pipeline) and the prediction is put 0.3 m along, 0.2 m across, 0.1 m up and 1 deg
// in yaw off the truth; the counters give the error after correction (also along the
// flight and across it, in the body frame), the directions left to the prediction and the
// share of corrections accepted. Also the map index's build time.
#include <benchmark/benchmark.h>

#include "engine/correct/registration.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"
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

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    const std::string dir = test::sampleLog("roadway_200m");
    x.map = io::readPointCloud(dir + "/world_survey.pcd");
    const auto truth = io::readTum(dir + "/truth_base_link.tum");
    const io::LogReader log(dir + "/log.bag");
    const std::string topic = log.topicsOfKind(io::MessageKind::PointCloud2).front();
    const core::Pose3 mount = log.staticTransforms().lookup("base_link", log.topic(topic)->frame_id);
    io::LogStream s = log.stream({topic});
    while (auto r = s.next()) {
      if (r->index % 100 != 50) continue;  // every 10 s of the flight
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
  }();
  return f;
}

core::Pose3 offset(const core::Pose3& truth) {
  core::Pose3 d = core::Pose3::Identity();
  d.linear() = Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  d.translation() = Eigen::Vector3d(0.3, 0.2, 0.1);
  return truth * d;
}

void BM_TwoStepCorrection(benchmark::State& state) {
  const Fixture& f = fixture();
  const correct::RegistrationParams p;
  const correct::MapIndex map(f.map, p, "world_survey.pcd");
  std::size_t k = 0, accepted = 0, runs = 0;
  double err = 0, errBefore = 0, along = 0, across = 0, unobserved = 0;
  for (auto _ : state) {
    const Case& c = f.cases[k++ % f.cases.size()];
    const core::Pose3 start = offset(c.truth);
    const auto r = correct::registerScan(map, c.scan, start, p);
    ++runs;
    accepted += r.accepted;
    err += (r.pose.translation() - c.truth.translation()).norm();
    const Eigen::Vector3d e = c.truth.linear().transpose() * (r.pose.translation() - c.truth.translation());
    along += std::abs(e.x()), across += e.tail<2>().norm(), unobserved += r.unobserved;
    errBefore += (start.translation() - c.truth.translation()).norm();
    if (!r.accepted) state.SetLabel(r.reason);  // the last rejection's reason
  }
  state.counters["error_before_m"] = errBefore / static_cast<double>(runs);
  state.counters["error_after_m"] = err / static_cast<double>(runs);
  state.counters["along_after_m"] = along / static_cast<double>(runs);
  state.counters["across_after_m"] = across / static_cast<double>(runs);
  state.counters["unobserved_directions"] = unobserved / static_cast<double>(runs);
  state.counters["accepted_share"] = static_cast<double>(accepted) / static_cast<double>(runs);
  state.counters["scans"] = static_cast<double>(f.cases.size());
}
BENCHMARK(BM_TwoStepCorrection)->Unit(benchmark::kMillisecond);

void BM_MapIndexBuild(benchmark::State& state) {
  const Fixture& f = fixture();
  const correct::RegistrationParams p;
  for (auto _ : state) benchmark::DoNotOptimize(correct::MapIndex(f.map, p, "world_survey.pcd"));
  state.counters["map_points"] = static_cast<double>(f.map.size());
}
BENCHMARK(BM_MapIndexBuild)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
