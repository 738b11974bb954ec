// File-format throughput: PointCloud2 encode/decode through a real bag (OS2-32 scans of
// 32 x 1024 points, Ouster layout, LZ4 chunks), opening such a bag of each compression (the
// layout check decompresses every LZ4 and BZ2 chunk), and map_server map reading at the size
// of the room-and-pillar zone (2400 x 1800 cells).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "engine/io/bag_reader.hpp"
#include "engine/io/bag_writer.hpp"
#include "engine/io/grid_map_file.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

core::LidarScan os2Scan(int k) {
  core::LidarScan s;
  s.stamp = core::Stamp::fromSeconds(1000 + 0.1 * k);
  s.frame_id = "os_sensor";
  s.height = 32;
  s.width = 1024;
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 1024; ++c) {
      core::LidarPoint p;
      const double az = -2 * M_PI * c / 1024, el = -22.5 * M_PI / 180 * r / 31;
      const float range = 5.f + static_cast<float>((r * 7 + c) % 13);
      p.position = Eigen::Vector3f(static_cast<float>(std::cos(el) * std::cos(az)),
                                   static_cast<float>(std::cos(el) * std::sin(az)), static_cast<float>(std::sin(el))) *
                   range;
      p.intensity = static_cast<float>(c % 255);
      p.time_offset = static_cast<float>(0.1 * c / 1024);
      p.ring = static_cast<std::uint16_t>(r);
      s.points.push_back(p);
    }
  return s;
}

// 50 scans (about 36 MB before compression).
std::string cloudBag(io::BagCompression c = io::BagCompression::LZ4) {
  static test::TempDir dir;
  const std::string p = dir.file("clouds" + std::to_string(static_cast<int>(c)) + ".bag");
  if (!std::filesystem::exists(p)) {
    io::LogWriter w(p, c);
    for (int k = 0; k < 50; ++k)
      w.write("/points", core::Stamp::fromSeconds(1000.1 + 0.1 * k), os2Scan(k), io::CloudFieldLayout::Ouster);
    w.close();
  }
  return p;
}

void BM_BagWriteOs2Scans(benchmark::State& state) {
  test::TempDir dir;
  const core::LidarScan scan = os2Scan(0);
  for (auto _ : state) {
    io::LogWriter w(dir.file("w.bag"), io::BagCompression::LZ4);
    for (int k = 0; k < 20; ++k)
      w.write("/points", core::Stamp::fromSeconds(1000 + 0.1 * k), scan, io::CloudFieldLayout::Ouster);
    w.close();
  }
  state.SetItemsProcessed(state.iterations() * 20 * 32768);
  state.counters["scans/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * 20), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BagWriteOs2Scans)->Unit(benchmark::kMillisecond);

void BM_BagReadOs2Scans(benchmark::State& state) {
  const std::string path = cloudBag();
  std::size_t points = 0;
  for (auto _ : state) {
    const io::LogReader log(path);
    io::LogStream s = log.stream({"/points"});
    while (auto r = s.next()) points += std::get<core::LidarScan>(r->message).points.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(points));
  state.counters["scans/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * 50), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BagReadOs2Scans)->Unit(benchmark::kMillisecond);

// LogReader's constructor: the layout check and rosbag's index. Arg: 0 none, 1 LZ4, 2 BZ2.
void BM_BagOpen50Os2Scans(benchmark::State& state) {
  const io::BagCompression c[3] = {io::BagCompression::None, io::BagCompression::LZ4, io::BagCompression::BZ2};
  const std::string path = cloudBag(c[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(io::LogReader(path).topics().size());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(std::filesystem::file_size(path)));
}
BENCHMARK(BM_BagOpen50Os2Scans)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_GridMapRead2400x1800(benchmark::State& state) {
  test::TempDir dir;
  core::GridMap m(2400, 1800, 0.05, core::Pose2(-2, -3, 0));
  for (std::size_t i = 0; i < m.cells.size(); ++i)
    m.cells[i] = static_cast<std::int8_t>((i % 7 == 0) ? 100 : (i % 3 ? 0 : -1));
  io::writeGridMap(dir.file("m.yaml"), m);
  for (auto _ : state) benchmark::DoNotOptimize(io::readGridMap(dir.file("m.yaml")).map.cells.data());
  state.SetItemsProcessed(state.iterations() * 2400 * 1800);
}
BENCHMARK(BM_GridMapRead2400x1800)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
