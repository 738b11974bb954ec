// Bundle export and verify at mine scale: a 2400 x 1800 grid (120 m x 90 m at 5 cm, the
// room-and-pillar zone), its layers, and a 10-million-point global cloud (a drone bundle,
// voxelised to 0.1 m on export). Counters: the bundle's size, the cloud points kept.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "engine/bundle/bundle.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

struct Scene {
  test::TempDir dir;
  bundle::KeyPair key = bundle::createKey(dir.file("keys"), "bench");
  core::PointCloud cloud;
  bundle::BundleContents contents;
  static Scene& get() {
    static Scene s;
    return s;
  }
  Scene() {
    // Pillars on a 20 m grid, 5 m roadways: walls, free roadway, unknown rock inside the pillars.
    core::GridMap m(2400, 1800, 0.05, core::Pose2(0, 0, 0), 0);
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const int px = x % 400, py = y % 400;
        const bool pillar = px >= 100 && py >= 100;
        const bool wall = pillar && (px < 103 || py < 103);
        m.at(x, y) = wall ? 100 : pillar ? core::GridMap::kUnknown : 0;
      }
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> ux(0, 120), uy(0, 90), uz(0, 4);
    cloud.points.reserve(10'000'000);
    for (int i = 0; i < 10'000'000; ++i) cloud.points.emplace_back(ux(rng), uy(rng), uz(rng));
    contents.map_id = "zone", contents.map_version = "v0001", contents.map_sha256 = "bench";
    contents.map = std::move(m);
    contents.review_json = R"({"signoff": {"name": "bench", "role": "bench"}})";
    contents.review_signed = true;
    contents.zones = bundle::readZoneSet(
        R"({"zones": [{"type": "keepout", "polygon": [[10, 10], [20, 10], [20, 20], [10, 20]]},
                      {"type": "speed", "percent": 30, "polygon": [[40, 40], [60, 40], [60, 60], [40, 60]]}]})",
        "bench");
    contents.amcl_yaml = "seed: 1\n";
    contents.cloud = &cloud;
    contents.cloud_voxel = 0.1;
  }
};

void BM_ExportBundle(benchmark::State& state) {
  Scene& s = Scene::get();
  s.contents.cloud = state.range(0) ? &s.cloud : nullptr;
  const std::string file = s.dir.file("bench.aditbundle");
  for (auto _ : state) {
    std::filesystem::remove(file);
    benchmark::DoNotOptimize(bundle::exportBundle(s.contents, s.key, file));
  }
  state.counters["bundle_MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
}
BENCHMARK(BM_ExportBundle)->Arg(0)->Arg(1)->ArgName("cloud")->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_VerifyBundle(benchmark::State& state) {
  Scene& s = Scene::get();
  s.contents.cloud = state.range(0) ? &s.cloud : nullptr;
  const std::string file = s.dir.file("verify.aditbundle");
  std::filesystem::remove(file);
  bundle::exportBundle(s.contents, s.key, file);
  for (auto _ : state) benchmark::DoNotOptimize(bundle::verifyBundle(file, s.key.pub));
  state.counters["bundle_MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
}
BENCHMARK(BM_VerifyBundle)->Arg(0)->Arg(1)->ArgName("cloud")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
