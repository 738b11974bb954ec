#include "tests/engine/merge/test_zone.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <random>

#include "engine/core/params.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/merge/regrid.hpp"
#include "engine/merge/versions.hpp"
#include "engine/sim/room_and_pillar.hpp"
#include "engine/sim/simulator.hpp"
#include "engine/sim/truth_map.hpp"

namespace adit::test {
namespace {

sim::RoomAndPillarSpec zoneSpec() {
  sim::RoomAndPillarSpec s;
  s.zone_x = 70;
  s.zone_y = 50;
  s.elevation_change = 1;
  for (const char* h : {"N2", "N3", "E1", "N2", "W1", "N4"}) s.blasts.push_back({h, 6.0});
  return s;
}

constexpr std::uint64_t kSeed = 7;

// The true maps take seconds each and ctest runs every test in its own process: they are
// cached in the build tree, keyed by the simulator version and the zone's parameters.
std::string cachePath(int state) {
  core::GridMap key(1, 1, 0.05, core::Pose2());
  const std::string text = std::string(sim::kSimulatorVersion) + core::paramsToYaml(zoneSpec()) + std::to_string(kSeed);
  key.cells.assign(text.begin(), text.end());
  key.width = static_cast<int>(text.size());
  return std::string(ADIT_MERGE_CACHE_DIR) + "/zone-" + merge::mapHash(key) + "/state" + std::to_string(state) +
         ".yaml";
}

core::GridMap makeTruth(int state) {
  const std::string path = cachePath(state);
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return io::readGridMap(path).map;
  const sim::RoomAndPillarWorld w(zoneSpec(), kSeed, state);
  const sim::RayCaster rc(w.mesh());
  core::GridMap m = makeTruthMap(w, rc, sim::TruthMapSpec{}, Eigen::Vector2d(10, 4));
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  io::writeGridMap(path, m);  // atomic: parallel test processes may both write it
  return io::readGridMap(path).map;
}

}  // namespace

const core::GridMap& zoneTruth(int state) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<core::GridMap>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[state];
  if (!slot) slot = std::make_unique<core::GridMap>(makeTruth(state));
  return *slot;
}

void blastFace(int k, Eigen::Vector2d& centre, Eigen::Vector2d& direction) {
  const sim::RoomAndPillarSpec s = zoneSpec();
  const sim::RoomAndPillarWorld w(s, kSeed, k);
  const sim::Heading* h = w.heading(s.blasts[static_cast<std::size_t>(k - 1)].heading);
  centre = h->face_centre;
  direction = h->direction;
}

std::vector<bool> observedMask(const core::GridMap& truth, const Eigen::Vector2d& centre, double radius) {
  std::vector<bool> m(truth.cells.size(), false);
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x) {
      const Eigen::Vector2d p(truth.origin.x + (x + 0.5) * truth.resolution,
                              truth.origin.y + (y + 0.5) * truth.resolution);
      m[static_cast<std::size_t>(y) * truth.width + x] = (p - centre).norm() <= radius;
    }
  return m;
}

core::GridMap updateMap(const core::GridMap& truth, const Eigen::Vector2d& centre, const core::Pose2& start,
                        const Damage& d) {
  core::GridMap seen = truth;
  const auto mask = observedMask(truth, centre, d.radius);
  std::mt19937 rng(d.seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> dir(0, 3);
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (std::size_t i = 0; i < seen.cells.size(); ++i)
    if (!mask[i]) seen.cells[i] = core::GridMap::kUnknown;
  const core::GridMap clean = seen;
  for (int y = 1; y + 1 < seen.height; ++y)
    for (int x = 1; x + 1 < seen.width; ++x) {
      const std::int8_t v = clean.at(x, y);
      if (v == 100) {
        const double r = u(rng);
        if (r < d.wall_drop) {
          seen.at(x, y) = 0;
        } else if (r < d.wall_drop + d.wall_shift) {
          const int k = dir(rng);
          if (clean.at(x + dx[k], y + dy[k]) == 0) seen.at(x + dx[k], y + dy[k]) = 100, seen.at(x, y) = 0;
        }
      } else if (v == 0 && u(rng) < d.speckle) {
        seen.at(x, y) = 100;
      }
    }
  // Into the drive's frame: B's world = start^-1 * truth's world, on a fresh 5 cm grid.
  const merge::CellClassifier cls{merge::CellParams{}};
  const core::Pose2 bFromT = start.inverse();
  double x0, y0, x1, y1;
  merge::knownBounds(seen, bFromT, cls, x0, y0, x1, y1);
  merge::Frame f;
  f.resolution = truth.resolution;
  f.x0 = std::floor(x0 / f.resolution) * f.resolution - 0.5;
  f.y0 = std::floor(y0 / f.resolution) * f.resolution - 0.5;
  f.width = static_cast<int>(std::ceil((x1 - f.x0) / f.resolution)) + 10;
  f.height = static_cast<int>(std::ceil((y1 - f.y0) / f.resolution)) + 10;
  return merge::resample(seen, bFromT, f, cls);
}

}  // namespace adit::test
