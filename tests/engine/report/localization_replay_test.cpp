// A localize run's files read back as the studio's replay shows them: the state and the
// particle frame at or before a time, the truth at that time, the events so far.
#include "engine/report/localization_replay.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/amcl/particle_set.hpp"
#include "engine/core/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace adit::report {
namespace {

constexpr double kStart = 1700000000.0;

/// A run that drives along x at 1 m/s for 4 s, a scan every 0.5 s, a frame every second, an
/// event at 2.5 s, and a truth 0.1 m to the left.
void writeRun(const test::TempDir& dir, bool withTruth) {
  std::string csv = "time,x,y,yaw_deg,std_x,std_y,std_yaw_deg,cov_xy,particles,updated,agreement,state\n";
  for (int i = 0; i <= 8; ++i)
    csv += std::to_string(kStart + 0.5 * i) + "," + std::to_string(0.5 * i) + ",0,0,0.2,0.1,1.5,0,500,1,0.9," +
           (i >= 5 ? "lost" : "localized") + "\n";
  test::writeText(dir.file("covariance.csv"), csv);
  test::writeText(dir.file("events.json"), R"({"events":[{"time":")" + std::to_string(kStart + 2.5) +
                                               R"(","kind":"delocalized","reason":"look-alike"}]})");
  std::string truth;
  for (int i = 0; i <= 8; ++i)
    truth += std::to_string(kStart + 0.5 * i) + " " + std::to_string(0.5 * i) + " 0.1 0 0 0 0 1\n";
  test::writeText(dir.file("truth.tum"), truth);
  test::writeText(dir.file("localize.json"), R"({"inputs":{"map":"/maps/m.yaml","truth":")" +
                                                 (withTruth ? dir.file("truth.tum") : "") +
                                                 R"("},"frames":{"body":"base_link"}})");
  amcl::ReplayRecorder rec(amcl::ReplayParams{});
  for (int s = 0; s <= 4; ++s)
    rec.add(core::Stamp::fromSeconds(kStart + s), core::Pose2(s, 0, 0), {{double(s), 0, 0, 1}}, {{1.0, 2.0}});
  amcl::writeReplay(dir.file("replay.bin"), rec.frames());
}

}  // namespace

TEST(LocalizationReplay, AtATimeGivesTheLastStateAndFrameAndTheTruthThere) {
  test::TempDir dir;
  writeRun(dir, true);
  const auto r = LocalizationReplay::load(dir.path());
  EXPECT_NEAR(r.duration(), 4.0, 1e-6);
  EXPECT_EQ(r.mapPath(), "/maps/m.yaml");
  EXPECT_TRUE(r.note().empty()) << r.note();
  const auto a = r.at(2.7);
  ASSERT_TRUE(a.row && a.frame && a.truth);
  EXPECT_NEAR(a.row->t, 2.5, 1e-6);
  EXPECT_NEAR(a.row->pose.x, 2.5, 1e-6);
  EXPECT_EQ(a.row->state, "lost");
  EXPECT_NEAR(a.row->cov_xy(0, 0), 0.04, 1e-9);
  EXPECT_NEAR(r.frameTime(*a.frame), 2.0, 1e-6);
  EXPECT_NEAR(a.frame->particles.front().x(), 2.0, 1e-6);
  EXPECT_NEAR(a.truth->x, 2.7, 1e-6);  // interpolated, not the last sample
  EXPECT_NEAR(a.truth->y, 0.1, 1e-6);
  ASSERT_EQ(a.events.size(), 1u);
  EXPECT_EQ(a.events.front()->kind, "delocalized");
  EXPECT_TRUE(r.at(2.4).events.empty());
  EXPECT_EQ(r.at(-1).row, nullptr);
}

TEST(LocalizationReplay, WithoutTruthOrFramesSaysWhy) {
  test::TempDir dir;
  writeRun(dir, false);
  std::remove(dir.file("replay.bin").c_str());
  const auto r = LocalizationReplay::load(dir.path(), "/elsewhere/m.yaml");
  EXPECT_EQ(r.mapPath(), "/elsewhere/m.yaml");
  EXPECT_FALSE(r.at(1).truth);
  EXPECT_EQ(r.at(1).frame, nullptr);
  EXPECT_NE(r.note().find("no ground truth"), std::string::npos) << r.note();
  EXPECT_NE(r.note().find("no particles"), std::string::npos) << r.note();
}

TEST(LocalizationReplay, ADamagedStateFileNamesItsLine) {
  test::TempDir dir;
  writeRun(dir, false);
  test::writeText(dir.file("covariance.csv"),
                  "time,x,y,yaw_deg,std_x,std_y,std_yaw_deg,cov_xy,particles,updated,agreement,state\n"
                  "5,0,0,0,1,1,1,0,1,1,1,localized\n3,0,0,0,1,1,1,0,1,1,1,localized\n");
  try {
    LocalizationReplay::load(dir.path());
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("covariance.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST(CovarianceEllipse, HoldsNinetyFivePercentAlongThePrincipalAxes) {
  // sigma 2 m along 30 deg, 1 m across: the 95 % ellipse's semi-axes are sqrt(5.991) sigma.
  const double a = 30 * M_PI / 180;
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const Eigen::Matrix2d cov = R * Eigen::Vector2d(4, 1).asDiagonal() * R.transpose();
  const Ellipse e = covarianceEllipse(cov);
  EXPECT_NEAR(e.major, 2 * std::sqrt(5.991), 1e-3);
  EXPECT_NEAR(e.minor, std::sqrt(5.991), 1e-3);
  EXPECT_NEAR(std::remainder(e.angle - a, M_PI), 0, 1e-9);
}

}  // namespace adit::report
