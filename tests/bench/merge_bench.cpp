// Map update speed: align + merge two 2400 x 1800 maps (120 m x 90 m at 5 cm), the issue's
// target being under 1 s. A is a room-and-pillar zone (14 m x 12 m pillars, 7 m rooms, walls
// one cell thick, 0.2 % speckle); B covers the same zone after one heading was blasted 8 m,
// with its own speckle, drawn in a frame 0.6 m / 2 degrees off A's (the guess is that
// frame, so the alignment has to recover the offset). Also the steps alone: the alignment,
// and the merge (re-grid, clean, merge rule, diff) at a known transform.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "engine/merge/map_merger.hpp"

using namespace adit;

namespace {

constexpr double kRes = 0.05;

// Free where the zone is open (rooms between pillars), walls where open meets rock.
bool openAt(double x, double y, bool blasted) {
  if (blasted && x > 52 && x < 59 && y >= 85 && y < 93) return true;  // the blasted heading
  if (x < 1 || y < 1 || x > 119 || y > 85) return false;
  const double px = std::fmod(x - 1, 21.0), py = std::fmod(y - 1, 19.0);
  return px < 7 || py < 7;
}

core::GridMap zone(const core::Pose2& worldFromMap, bool blasted, unsigned seed) {
  core::GridMap m(2400, 1800, kRes, core::Pose2(-1, -1, 0));
  std::mt19937 rng(seed);
  std::bernoulli_distribution speckle(0.002);
  std::vector<char> open(m.cells.size());
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const Eigen::Vector2d w =
          worldFromMap * Eigen::Vector2d(m.origin.x + (x + 0.5) * kRes, m.origin.y + (y + 0.5) * kRes);
      open[static_cast<std::size_t>(y) * m.width + x] = openAt(w.x(), w.y(), blasted);
    }
  for (int y = 1; y + 1 < m.height; ++y)
    for (int x = 1; x + 1 < m.width; ++x) {
      const auto i = static_cast<std::size_t>(y) * m.width + x;
      if (open[i]) {
        m.cells[i] = speckle(rng) ? 100 : 0;
        continue;
      }
      bool near = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) near |= open[i + dy * m.width + dx] != 0;
      if (near) m.cells[i] = 100;
    }
  return m;
}

struct Pair {
  core::GridMap a = zone(core::Pose2(), false, 1);
  core::Pose2 truth{0.6, -0.4, 2 * M_PI / 180};  // A_from_B
  core::GridMap b = zone(truth, true, 2);
};

const Pair& pair() {
  static const Pair p;
  return p;
}

void BM_AlignAndMerge2400x1800(benchmark::State& state) {
  const Pair& p = pair();
  const merge::MapMerger merger;
  double err = 0;
  for (auto _ : state) {
    const merge::MergeResult r = merger.merge(p.a, p.b, core::Pose2());
    if (r.refused) state.SkipWithError(r.reason.c_str());
    err = std::hypot(r.alignment.a_from_b.x - p.truth.x, r.alignment.a_from_b.y - p.truth.y);
    benchmark::DoNotOptimize(r.c.cells.data());
  }
  state.counters["error_m"] = err;
}
BENCHMARK(BM_AlignAndMerge2400x1800)->Unit(benchmark::kMillisecond)->UseRealTime();

// Arguments: ECC iterations per level, finest level [cm].
void BM_Align2400x1800(benchmark::State& state) {
  const Pair& p = pair();
  const merge::CellClassifier cls{merge::CellParams{}};
  merge::AlignParams ap;
  ap.iterations = static_cast<int>(state.range(0));
  ap.finest_cell = static_cast<double>(state.range(1)) / 100;
  merge::Alignment al;
  for (auto _ : state) benchmark::DoNotOptimize((al = merge::alignMaps(p.a, p.b, core::Pose2(), ap, cls)).correlation);
  state.counters["error_m"] = std::hypot(al.a_from_b.x - p.truth.x, al.a_from_b.y - p.truth.y);
  state.counters["error_deg"] = std::abs(al.a_from_b.yaw - p.truth.yaw) * 180 / M_PI;
  for (const auto& l : al.levels)
    state.counters["s_" + std::to_string(static_cast<int>(l.cell * 100)) + "cm"] = l.seconds;
}
BENCHMARK(BM_Align2400x1800)
    ->Args({30, 5})
    ->Args({10, 5})
    ->Args({5, 5})
    ->Args({30, 10})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_MergeAtKnownTransform2400x1800(benchmark::State& state) {
  const Pair& p = pair();
  const merge::CellClassifier cls{merge::CellParams{}};
  for (auto _ : state) {
    const merge::Frame f = merge::unionFrame(p.a, p.b, p.truth);
    core::GridMap b = merge::resample(p.b, p.truth, f, cls);
    merge::cleanMap(b, {}, cls);
    const core::GridMap a = merge::placeOnFrame(p.a, f);
    benchmark::DoNotOptimize(merge::mergeMaps(a, b, cls, nullptr).cells.data());
    benchmark::DoNotOptimize(merge::diffMaps(a, b, {}, cls).overlap_omega);
  }
}
BENCHMARK(BM_MergeAtKnownTransform2400x1800)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
