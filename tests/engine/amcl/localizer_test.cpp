#include "engine/amcl/localizer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/amcl/laser_model.hpp"
#include "engine/core/error.hpp"
#include "tests/engine/amcl/test_world.hpp"
#include "tests/support/error_text.hpp"

namespace adit::amcl {
namespace {

// The truth and odometry of a drive around the pillar at (20..26, 6..13) at 2 m/s, one pose per
// 20 Hz scan; the odometry has a 2 % scale error, 1 % yaw rate error and noise.
struct Drive {
  std::vector<core::Pose2> truth;
  std::vector<core::Pose2> odom;
};

// Position after s metres along the closed rectangle (17, 3) - (29, 3) - (29, 16) - (17, 16).
Eigen::Vector2d alongRectangle(double s) {
  const std::vector<Eigen::Vector2d> corners = {{17, 3}, {29, 3}, {29, 16}, {17, 16}};
  const double len[] = {12, 13, 12, 13};
  double u = std::fmod(s + 50.0, 50.0);
  int leg = 0;
  while (u > len[leg]) u -= len[leg], ++leg;
  const Eigen::Vector2d a = corners[static_cast<std::size_t>(leg)],
                        b = corners[static_cast<std::size_t>((leg + 1) % 4)];
  return a + (b - a) * (u / len[leg]);
}

Drive rectangleDrive(double seconds, unsigned seed) {
  Drive d;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  core::Pose2 odo, prev;
  for (int k = 0; k < static_cast<int>(seconds * 20); ++k) {
    const double s = 0.1 * k;
    // Heading from the chord over 2 m: corners are cut on a short curve, as a vehicle drives.
    const Eigen::Vector2d p = alongRectangle(s), dir = alongRectangle(s + 1) - alongRectangle(s - 1);
    const core::Pose2 t(p.x(), p.y(), std::atan2(dir.y(), dir.x()));
    if (k > 0) {
      const core::Pose2 step = core::between(prev, t);
      odo = odo * core::Pose2(step.x * 1.02 + 0.002 * g(rng), step.y, step.yaw * 1.01 + 0.001 * g(rng));
    }
    prev = t;
    d.truth.push_back(t);
    d.odom.push_back(odo);
  }
  return d;
}

AmclParams testParams() {
  AmclParams p;
  p.filter.update_min_d = 0.1;
  p.laser.max_beams = 120;
  return p;
}

// The beams of a scan rendered in `world` from the body at `truth` (the laser at the body's origin).
BeamSet scanBeams(const LikelihoodField& world, const core::Pose2& truth, std::size_t k, const AmclParams& p) {
  BeamSet b;
  BeamCounts c;
  addScanBeams(test::renderScan(world, truth, 0.01, static_cast<unsigned>(k)), core::Pose2(), core::Pose2(),
               core::Pose2(), p.laser, false, b, c);
  return b;
}

double errorOf(const LocalizerStep& s, const core::Pose2& t) { return std::hypot(s.pose.x - t.x, s.pose.y - t.y); }

}  // namespace

TEST(Localizer, TracksADriveAroundAPillarWithinFiveCentimetres) {
  const core::GridMap map = test::pillarMap();
  const AmclParams p = testParams();
  Localizer loc(map, p);
  const Drive d = rectangleDrive(30, 1);
  loc.initialize(d.truth[0], 0.2, 0.05, core::Stamp{}, "test");
  double sq = 0, worst = 0;
  int n = 0;
  for (std::size_t k = 0; k < d.truth.size(); ++k) {
    const BeamSet b = scanBeams(loc.field(), d.truth[k], k, p);
    const auto st = loc.step(core::Stamp::fromSeconds(0.05 * k), d.odom[k], b, false);
    if (k < 40) continue;  // the first 2 s converge from the 0.2 m initial spread
    const double e = errorOf(st, d.truth[k]);
    sq += e * e, worst = std::max(worst, e), ++n;
  }
  EXPECT_LT(std::sqrt(sq / n), 0.05);
  EXPECT_LT(worst, 0.15);
  for (const auto& e : loc.events()) EXPECT_NE(e.kind, "delocalized");
}

TEST(Localizer, RecoversFromAKidnapWithinFiveSeconds) {
  const core::GridMap map = test::pillarMap();
  const AmclParams p = testParams();
  Localizer loc(map, p);
  const Drive d = rectangleDrive(30, 2);
  loc.initialize(d.truth[0], 0.1, 0.02, core::Stamp{}, "test");
  // From step 200 on the vehicle is really 14 m further west (the odometry does not know).
  double recoveredAt = -1;
  bool delocalized = false;
  for (std::size_t k = 0; k < d.truth.size(); ++k) {
    const core::Pose2 truth = k >= 200 ? core::Pose2(-14, 0, 0) * d.truth[k] : d.truth[k];
    const BeamSet b = scanBeams(loc.field(), truth, k, p);
    const auto st = loc.step(core::Stamp::fromSeconds(0.05 * k), d.odom[k], b, false);
    for (const auto& e : loc.events()) delocalized |= e.kind == "delocalized";
    if (k > 200 && recoveredAt < 0 && errorOf(st, truth) < 0.1) recoveredAt = 0.05 * (k - 200);
    if (recoveredAt >= 0 && k > 200 + 20 * 2) {
      EXPECT_LT(errorOf(st, truth), 0.2) << "step " << k;
    }
  }
  EXPECT_TRUE(delocalized);
  ASSERT_GE(recoveredAt, 0);
  EXPECT_LT(recoveredAt, 5.0);
}

TEST(Localizer, TellsAChangedMapApartFromBeingLost) {
  const core::GridMap map = test::pillarMap();
  core::GridMap world = map;
  // A ventilation curtain across the corridor 3 m ahead and equipment parked along its south
  // side: about half of the beams end on things the map does not have.
  auto fill = [&](double x0, double y0, double x1, double y1) {
    for (int y = static_cast<int>(y0 / world.resolution); y < static_cast<int>(y1 / world.resolution); ++y)
      for (int x = static_cast<int>(x0 / world.resolution); x < static_cast<int>(x1 / world.resolution); ++x)
        world.at(x, y) = 100;
  };
  fill(20, 0.5, 20.2, 6);
  fill(12, 1.2, 19, 1.5);
  const AmclParams p = testParams();
  Localizer loc(map, p);
  const LikelihoodField worldField(world, p.laser);
  const Drive d = rectangleDrive(3, 3);
  loc.initialize(d.truth[0], 0.05, 0.01, core::Stamp{}, "test");
  for (std::size_t k = 0; k < d.truth.size(); ++k) {
    // The vehicle waits (odometry and truth fixed at the start) while the scans disagree.
    const BeamSet b = scanBeams(worldField, d.truth[0], k, p);
    const core::Pose2 wiggle(0.12 * (k % 2), 0, 0);  // enough travel for filter updates
    const auto st = loc.step(core::Stamp::fromSeconds(0.05 * k), d.odom[0] * wiggle, b, false);
    EXPECT_LT(errorOf(st, d.truth[0]), 0.5);
  }
  const auto& ev = loc.events();
  EXPECT_TRUE(std::any_of(ev.begin(), ev.end(), [](const auto& e) { return e.kind == "map_disagreement"; }));
  EXPECT_FALSE(std::any_of(ev.begin(), ev.end(), [](const auto& e) { return e.kind == "delocalized"; }));
}

// A map surveyed only near the start (cells more than 6 m away unknown, as a short mapping
// range leaves them) seen by a laser that reaches 30 m: at the right pose 43 % of the returns end
// in unknown cells. They must not count against the pose, or the global start finds no clear
// match and spreads its particles over the whole map (on the real Malaga log of issue 21 it
// then settled only after up to 22 s of driving).
TEST(Localizer, AGlobalStartOnAMapSurveyedOnlyNearbyFindsThePoseAtTheFirstScan) {
  const core::GridMap world = test::pillarMap();
  const core::Pose2 start(18.5, 4.5, 0.3);
  const core::GridMap map = test::surveyedWithin(world, {start.x, start.y}, 6.0);
  const AmclParams p = testParams();
  const LikelihoodField worldField(world, p.laser);
  Localizer loc(map, p);
  const BeamSet b = scanBeams(worldField, start, 0, p);
  const Agreement atTruth = scanAgreement(loc.field(), b, start, p.monitor.verify_wall);
  ASSERT_GT(atTruth.off_map, 0.25) << "the test needs returns beyond the surveyed part";
  const auto st = loc.step(core::Stamp{}, core::Pose2(), b, false);
  EXPECT_LT(errorOf(st, start), 0.3);
  const auto& ev = loc.events();
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.front().kind, "global_localization");
  EXPECT_EQ(ev.front().reason.find("no clear match"), std::string::npos) << ev.front().reason;
}

TEST(Localizer, RefusesAnInitialPoseOutsideFreeSpace) {
  const core::GridMap map = test::pillarMap();
  Localizer loc(map, testParams());
  const std::string e =
      adit::test::errorOf([&] { loc.initialize(core::Pose2(6.05, 8, 0), 0.1, 0.1, core::Stamp{}, "m.yaml"); });
  EXPECT_NE(e.find("m.yaml: initial pose: (6.05, 8.00) is not in free space of the map (occupied)"), std::string::npos)
      << e;
}

TEST(Localizer, LoadingEndReinitialisesWithTheLargeSpread) {
  const core::GridMap map = test::pillarMap();
  const AmclParams p = testParams();
  Localizer loc(map, p);
  loc.initialize(core::Pose2(18, 3, 0), 0.05, 0.01, core::Stamp{}, "test");
  loc.setMode(core::Stamp::fromSeconds(1), "loading");
  loc.setMode(core::Stamp::fromSeconds(2), "navigating");
  BeamSet none;
  loc.step(core::Stamp::fromSeconds(2.1), core::Pose2(), none, false);
  const PoseEstimate e = loc.particles().estimate(p.filter);
  EXPECT_NEAR(std::sqrt(0.5 * (e.cov(0, 0) + e.cov(1, 1))), p.loading.reinit_std_xy, 0.1);
  EXPECT_EQ(loc.particles().size(), static_cast<std::size_t>(p.filter.max_particles));
  ASSERT_GE(loc.events().size(), 3u);
  EXPECT_EQ(loc.events()[1].kind, "loading_start");
  EXPECT_EQ(loc.events()[2].kind, "loading_end");
}

TEST(Localizer, AnOdometryGapWidensTheMotionNoise) {
  const core::GridMap map = test::pillarMap();
  AmclParams p = testParams();
  p.filter.min_particles = p.filter.max_particles = 3000;
  double spread[2];
  for (int gap = 0; gap < 2; ++gap) {
    Localizer loc(map, p);
    loc.initialize(core::Pose2(18, 3, 0), 0.0, 0.0, core::Stamp{}, "test");
    BeamSet none;  // no beams: the update is the motion step alone
    loc.step(core::Stamp{}, core::Pose2(), none, false);
    BeamSet one;
    one.ends = {{100, 100}}, one.origins = {{0, 0}}, one.angles = {0}, one.ranges = {1}, one.max_reading = {true};
    loc.step(core::Stamp::fromSeconds(1), core::Pose2(1, 0, 0), one, gap == 1);
    spread[gap] = std::sqrt(loc.particles().estimate(p.filter).cov(0, 0));
  }
  // alphas x gap_noise_gain (4): twice the standard deviation.
  EXPECT_NEAR(spread[1] / spread[0], 2.0, 0.2);
  EXPECT_NEAR(spread[0], std::sqrt(p.motion.alpha3), 0.03);
}

}  // namespace adit::amcl
