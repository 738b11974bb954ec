// The merge matrix: every kind of update map the tests know, merged from guesses a
// localization can give (within 1 m and 5 deg of the truth) and from guesses 10 m off, over
// seeds. Prints one table: how many right guesses were accepted within one cell (5 cm) and
// 0.2 deg, accepted farther off, or refused; how many 10 m guesses were refused. The target:
// every right guess accepted within a cell, every 10 m guess refused; a straight stretch
// (nothing pins the shift along it) refused either way.
//   build/tests/bench/adit_merge_matrix [seeds]   (default 5)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "engine/core/angles.hpp"
#include "engine/merge/map_merger.hpp"
#include "tests/engine/merge/map_windows.hpp"
#include "tests/engine/merge/paint.hpp"
#include "tests/engine/merge/test_zone.hpp"

using namespace adit;

namespace {

struct Case {
  std::string name;
  core::GridMap a, b;
  core::Pose2 truth;   // A_from_B
  bool pinned = true;  // false: a right guess must be refused too (nothing pins it)
};

struct Row {
  int right = 0, within = 0, off = 0, refused = 0, far = 0, farRefused = 0;
  double worst_m = 0, worst_deg = 0;
  std::vector<std::string> reasons;  // of the refused right guesses
};

double angleDeg(double a) { return std::abs(std::remainder(a, 2 * core::kPi)) / core::kRadPerDeg; }

// The update drives of the six blasts, damaged as a short drive maps (test_zone.hpp).
std::vector<Case> blastCases(unsigned seed) {
  std::vector<Case> out;
  for (int k = 1; k <= 6; ++k) {
    Eigen::Vector2d face, dir;
    test::blastFace(k, face, dir);
    const Eigen::Vector2d s = face - 14 * dir;
    Case c;
    c.name = "blast " + std::to_string(k) + " update drive (damaged walls)";
    c.truth = core::Pose2(s.x(), s.y(), std::atan2(dir.y(), dir.x()));
    c.a = test::zoneTruth(k - 1);
    test::Damage d;
    d.seed = seed;
    c.b = test::updateMap(test::zoneTruth(k), face - 4 * dir, c.truth, d);
    out.push_back(std::move(c));
  }
  return out;
}

// Maps made elsewhere: a corner window with one-cell walls (rock unknown or painted), merged
// into a map with walls three cells thick; a straight stretch of roadway.
std::vector<Case> outsideCases(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const core::GridMap& zone = test::zoneTruth(0);
  std::vector<Case> out;
  for (const bool painted : {false, true}) {
    Case c;
    c.name =
        std::string("22 m corner window, 1-cell walls") + (painted ? ", rock painted" : "") + ", into 3-cell walls";
    c.truth = core::Pose2(0.5 * u(rng), 0.5 * u(rng), 3 * u(rng) * core::kRadPerDeg);
    c.a = test::thickWalls(zone, 2);
    c.b = test::windowOf(zone, zone.origin.x - 1, zone.origin.y - 1, 22, c.truth, painted);
    out.push_back(std::move(c));
  }
  Case s;
  s.name = "9 m straight stretch of a 5 m roadway";
  s.truth = core::Pose2(0.5 * u(rng), 0.2 * u(rng), 1 * u(rng) * core::kRadPerDeg);
  s.a = test::paintRooms({{0, 4, 60, 9}}, 60, 13);
  s.b = test::windowOf(s.a, 20, 2, 9, s.truth, false);
  s.pinned = false;
  out.push_back(std::move(s));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const merge::MapMerger merger;
  std::vector<std::pair<std::string, Row>> rows;
  const auto rowOf = [&](const std::string& name) -> Row& {
    for (auto& r : rows)
      if (r.first == name) return r.second;
    rows.push_back({name, {}});
    return rows.back().second;
  };
  for (int seed = 1; seed <= seeds; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Case> cases = blastCases(static_cast<unsigned>(seed));
    for (Case& c : outsideCases(rng)) cases.push_back(std::move(c));
    for (const Case& c : cases) {
      Row& row = rowOf(c.name);
      // Right guesses: within 1 m and 5 deg (in B's frame, as a localization error is).
      for (int g = 0; g < 2; ++g) {
        const core::Pose2 guess = c.truth * core::Pose2(u(rng), u(rng), 5 * u(rng) * core::kRadPerDeg);
        const merge::MergeResult r = merger.merge(c.a, c.b, guess);
        ++row.right;
        if (r.refused) {
          ++row.refused;
          row.reasons.push_back(r.reason);
          continue;
        }
        const double dm = std::hypot(r.alignment.a_from_b.x - c.truth.x, r.alignment.a_from_b.y - c.truth.y);
        const double dd = angleDeg(r.alignment.a_from_b.yaw - c.truth.yaw);
        row.worst_m = std::max(row.worst_m, dm), row.worst_deg = std::max(row.worst_deg, dd);
        (dm <= 0.05 && dd <= 0.2 ? row.within : row.off)++;
      }
      // A guess 10 m off in a random direction.
      const double a = core::kPi * u(rng);
      const core::Pose2 far = c.truth * core::Pose2(10 * std::cos(a), 10 * std::sin(a), 0);
      ++row.far;
      try {
        row.farRefused += merger.merge(c.a, c.b, far).refused;
      } catch (const std::exception&) {
        ++row.farRefused;  // placed outside A: an error, nothing merged
      }
    }
  }
  std::printf(
      "| update map | right guesses | accepted within 5 cm / 0.2 deg | accepted farther (worst) | refused | "
      "10 m guesses refused |\n|---|---:|---:|---:|---:|---:|\n");
  for (const auto& [name, r] : rows)
    std::printf("| %s | %d | %d | %d (%.3f m, %.2f deg) | %d | %d of %d |\n", name.c_str(), r.right, r.within, r.off,
                r.worst_m, r.worst_deg, r.refused, r.farRefused, r.far);
  std::printf("\nWhy right guesses were refused:\n");
  for (const auto& [name, r] : rows)
    for (const std::string& why : r.reasons) std::printf("- %s: %s\n", name.c_str(), why.c_str());
  return 0;
}
