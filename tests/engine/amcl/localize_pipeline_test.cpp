// runLocalize on a sample log whose LHD drives over the room-and-pillar zone's sloping floor:
// where the beams go when the vehicle tilts.
#include "engine/amcl/localize_pipeline.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.hpp"
#include "engine/core/progress.hpp"
#include "engine/io/grid_map_file.hpp"
#include "tests/support/sample_logs.hpp"
#include "tests/support/temp_dir.hpp"

namespace adit::amcl {
namespace {

LocalizeResult localizeLoop(const std::string& map, const std::string& tiltMode) {
  const std::string loop = test::sampleLog("rp_loop_60s");
  AmclParams p;
  p.tilt.mode = tiltMode;
  core::Progress progress;
  return runLocalize({loop + "/log.bag", map, loop, loop, p}, progress);
}

}  // namespace

// Rolled and pitched up to a few degrees, the 2D LiDARs on their 2.8 m mast stand up to 0.15 m
// off where a flat pose puts them (today: RMSE 0.050 m through the IMU's tilt, 0.114 m flat).
TEST(LocalizePipeline, OnASlopingFloorBeamsThroughTheImuTiltTrackTheTrueMapWithLessThanHalfTheFlatError) {
  const std::string map = test::sampleLog("rp_loop_60s") + "/truth_map.yaml";
  const LocalizeResult tilted = localizeLoop(map, "auto"), flat = localizeLoop(map, "none");
  EXPECT_EQ(tilted.summary.tilt, "imu /imu (front_body)");
  EXPECT_EQ(tilted.summary.updates_flat, 0u);
  EXPECT_EQ(flat.summary.tilt, "none: tilt.mode none");
  EXPECT_LT(tilted.accuracy.position_rmse, 0.07);
  EXPECT_GT(flat.accuracy.position_rmse, 0.09);
  EXPECT_LT(tilted.accuracy.position_rmse, 0.5 * flat.accuracy.position_rmse);
}

TEST(LocalizePipeline, AMapTheGridStepMadeWithFlatBeamsIsLocalizedWithFlatBeams) {
  test::TempDir tmp;
  const std::string loop = test::sampleLog("rp_loop_60s");
  for (const char* f : {"truth_map.yaml", "truth_map.pgm"}) std::filesystem::copy_file(loop + "/" + f, tmp.file(f));
  std::ofstream(tmp.file("grid.json")) << R"({"method": "flattened", "beam_placement": "flat"})";
  const LocalizeResult r = localizeLoop(tmp.file("truth_map.yaml"), "auto");
  EXPECT_EQ(r.summary.tilt, "none: the map was made with flat beams (" + tmp.file("grid.json") + ": method flattened)");
  // Asked for by name, the IMU's tilt is used all the same.
  EXPECT_EQ(localizeLoop(tmp.file("truth_map.yaml"), "imu").summary.tilt, "imu /imu (front_body)");
}

// A copy of a flattened map without its grid.json (a bundle, an edit, another folder) still
// says so itself.
TEST(LocalizePipeline, AMapWhoseYamlSaysItsBeamsWereFlatIsLocalizedWithFlatBeams) {
  test::TempDir tmp;
  core::GridMap m = io::readGridMap(test::sampleLog("rp_loop_60s") + "/truth_map.yaml").map;
  m.beam_placement = "flat";
  io::writeGridMap(tmp.file("map.yaml"), m);
  EXPECT_EQ(localizeLoop(tmp.file("map.yaml"), "auto").summary.tilt,
            "none: the map was made with flat beams (adit_beam_placement in " + tmp.file("map.yaml") + ")");
  m.beam_placement = "tilted";  // and it outweighs a grid.json beside it
  io::writeGridMap(tmp.file("map.yaml"), m);
  std::ofstream(tmp.file("grid.json")) << R"({"method": "flattened"})";
  EXPECT_EQ(localizeLoop(tmp.file("map.yaml"), "auto").summary.tilt, "imu /imu (front_body)");
}

TEST(LocalizePipeline, TiltFromAnImuTheLogDoesNotHaveIsRefusedNamingTheLog) {
  const std::string loop = test::sampleLog("rp_loop_60s");
  AmclParams p;
  p.tilt.mode = "imu";
  p.tilt.imu_topic = "/no_imu";
  core::Progress progress;
  try {
    runLocalize({loop + "/log.bag", loop + "/truth_map.yaml", loop, "", p}, progress);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(std::string(e.what()), loop + "/log.bag: tilt.mode imu: no topic '/no_imu' in the log");
  }
}

}  // namespace adit::amcl
