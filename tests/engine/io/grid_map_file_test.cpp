#include "engine/io/grid_map_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using adit::test::errorOf;
using adit::test::TempDir;
using adit::test::writeText;
using Rows = std::vector<std::vector<int>>;

namespace {

const std::string kMaps = std::string(ADIT_TEST_DATA_DIR) + "/maps/";

// The cells as the image shows them: first row = highest y.
Rows topDown(const core::GridMap& m) {
  Rows rows;
  for (int y = m.height - 1; y >= 0; --y) {
    rows.emplace_back();
    for (int x = 0; x < m.width; ++x) rows.back().push_back(m.at(x, y));
  }
  return rows;
}

// Every value -1..100 once, then more unknowns, on a 17 x 7 grid.
core::GridMap allValues() {
  core::GridMap m(17, 7, 0.05, core::Pose2(-12.25, 3.125, 0.3));
  for (std::size_t i = 0; i < m.cells.size(); ++i)
    m.cells[i] = static_cast<std::int8_t>(i <= 101 ? static_cast<int>(i) - 1 : -1);
  return m;
}

}  // namespace

TEST(GridMapFile, Nav2FixtureTrinaryCellsAreWhatNav2Loads) {
  const io::LoadedMap m = io::readGridMap(kMaps + "nav2_6x4.yaml");
  // 0 -> 100, 254 -> 0, 205 -> 0 (p = 0.196 < free_thresh 0.25: nav2 loads map_saver's unknown as free),
  // 128 -> -1, 89 (p = 0.651) -> 100, 90 (p = 0.647) -> -1, 192 (p = 0.247) -> 0, 190 (p = 0.255) -> -1.
  EXPECT_EQ(topDown(m.map),
            (Rows{{100, 0, 0, -1, 100, -1}, {0, 0, 0, 0, 0, 0}, {0, -1, -1, 100, 0, 100}, {100, 100, 100, 0, 0, 0}}));
  EXPECT_EQ(m.map.at(0, 3), 100);  // image top-left pixel is the top-left (highest y) cell
  EXPECT_EQ(m.map.at(3, 0), 0);    // image bottom row is cell row 0
  EXPECT_EQ(m.map.width, 6);
  EXPECT_EQ(m.map.height, 4);
  EXPECT_DOUBLE_EQ(m.map.resolution, 0.5);
  EXPECT_DOUBLE_EQ(m.map.origin.x, -1.5);
  EXPECT_DOUBLE_EQ(m.map.origin.y, 2.0);
  EXPECT_EQ(m.image_path, kMaps + "nav2_6x4.pgm");
  EXPECT_EQ(m.meta.image, "nav2_6x4.pgm");
  EXPECT_EQ(m.meta.mode, io::MapMode::Trinary);
  EXPECT_FALSE(m.meta.negate);
  EXPECT_DOUBLE_EQ(m.meta.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(m.meta.free_thresh, 0.25);
}

TEST(GridMapFile, Nav2FixtureScaleModeScalesInBetweenPixels) {
  // 128: rint(100 (0.498 - 0.25) / 0.4) = 62; 90 -> 99; 190 -> 1; 100 -> 89.
  EXPECT_EQ(topDown(io::readGridMap(kMaps + "nav2_6x4_scale.yaml").map),
            (Rows{{100, 0, 0, 62, 100, 99}, {0, 0, 0, 0, 0, 0}, {0, 1, 89, 100, 0, 100}, {100, 100, 100, 0, 0, 0}}));
}

TEST(GridMapFile, Nav2FixtureRawModeTakesPixelValuesUpTo100) {
  EXPECT_EQ(topDown(io::readGridMap(kMaps + "nav2_6x4_raw.yaml").map),
            (Rows{{0, -1, -1, -1, 89, 90}, {-1, -1, -1, -1, -1, -1}, {-1, -1, 100, 50, -1, 0}, {0, 0, 0, -1, -1, -1}}));
}

TEST(GridMapFile, Nav2FixtureNegateMakesWhiteOccupiedAndModeDefaultsToTrinary) {
  const io::LoadedMap m = io::readGridMap(kMaps + "nav2_6x4_negate.yaml");
  EXPECT_TRUE(m.meta.negate);
  EXPECT_EQ(m.meta.mode, io::MapMode::Trinary);
  EXPECT_EQ(topDown(m.map), (Rows{{0, 100, 100, -1, -1, -1},
                                  {100, 100, 100, 100, 100, 100},
                                  {100, 100, -1, 0, 100, 0},
                                  {0, 0, 0, 100, 100, 100}}));
}

TEST(GridMapFile, ImageInSubFolderIsResolvedAgainstTheYamlFolder) {
  const io::LoadedMap m = io::readGridMap(kMaps + "corridor.yaml");
  EXPECT_EQ(m.meta.image, "images/corridor_3x2.pgm");
  EXPECT_EQ(m.image_path, kMaps + "images/corridor_3x2.pgm");
  EXPECT_EQ(m.meta.mode, io::MapMode::Trinary);  // "Trinary": nav2 lower-cases the mode
  EXPECT_DOUBLE_EQ(m.meta.origin.yaw, 0.5);      // kept as read
  EXPECT_DOUBLE_EQ(m.map.origin.x, 10.0);
  EXPECT_DOUBLE_EQ(m.map.origin.y, -5.0);
  EXPECT_DOUBLE_EQ(m.map.resolution, 0.1);
  // free_thresh 0.196 (ROS 1 map_saver): 205 stays unknown.
  EXPECT_EQ(topDown(m.map), (Rows{{100, -1, 0}, {0, 0, 100}}));
}

TEST(GridMapFile, PngAlphaIsUnknownInScaleModeAndAveragedInTrinaryLikeNav2) {
  // Pixels (gray, alpha): top (0, 255) (0, 0); bottom (254, 255) (128, 128).
  EXPECT_EQ(topDown(io::readGridMap(kMaps + "alpha_scale.yaml").map), (Rows{{100, -1}, {0, -1}}));
  // Trinary averages alpha in as a fourth channel: transparent black (shade 0) is occupied.
  EXPECT_EQ(topDown(io::readGridMap(kMaps + "alpha_trinary.yaml").map), (Rows{{100, 100}, {0, -1}}));
}

TEST(GridMapFile, TrinaryRoundTripKeepsCellsAndMetadata) {
  TempDir dir;
  core::GridMap m(5, 3, 0.05, core::Pose2(-1.5, 2.0, 0.7));
  const std::int8_t v[] = {-1, 0, 100};
  for (std::size_t i = 0; i < m.cells.size(); ++i) m.cells[i] = v[(i * 7) % 3];
  io::writeGridMap(dir.file("m.yaml"), m);
  const io::LoadedMap back = io::readGridMap(dir.file("m.yaml"));
  EXPECT_EQ(back.map.cells, m.cells);
  EXPECT_EQ(back.map.width, 5);
  EXPECT_EQ(back.map.height, 3);
  EXPECT_EQ(back.map.resolution, 0.05);
  EXPECT_EQ(back.map.origin.x, -1.5);
  EXPECT_EQ(back.map.origin.y, 2.0);
  EXPECT_EQ(back.map.origin.yaw, 0.0);  // written as 0
  EXPECT_EQ(back.meta.image, "m.pgm");
  EXPECT_EQ(back.meta.mode, io::MapMode::Trinary);
  EXPECT_FALSE(back.meta.negate);
  EXPECT_EQ(back.meta.occupied_thresh, 0.65);
  EXPECT_EQ(back.meta.free_thresh, 0.196);  // 0.25 would turn the 205 pixels into free cells
  EXPECT_EQ(core::readFile(dir.file("m.yaml")),
            "image: m.pgm\nmode: trinary\nresolution: 0.05\norigin: [-1.5, 2, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(core::readFile(dir.file("m.pgm")).substr(0, 11), "P5\n5 3\n255\n");
}

TEST(GridMapFile, TheBeamPlacementIsOurLastKeyAndComesBackWhileOtherToolsMapsSayNone) {
  TempDir dir;
  core::GridMap m(2, 1, 0.05, core::Pose2());
  m.beam_placement = "flat";
  io::writeGridMap(dir.file("m.yaml"), m);
  EXPECT_EQ(core::readFile(dir.file("m.yaml")),
            "image: m.pgm\nmode: trinary\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nadit_beam_placement: flat\n");
  EXPECT_EQ(io::readGridMap(dir.file("m.yaml")).map.beam_placement, "flat");
  m.beam_placement = "";
  io::writeGridMap(dir.file("n.yaml"), m);
  EXPECT_EQ(io::readGridMap(dir.file("n.yaml")).map.beam_placement, "");
  core::writeFileAtomic(dir.file("n.yaml"), core::readFile(dir.file("n.yaml")) + "adit_beam_placement: sideways\n");
  EXPECT_EQ(errorOf([&] { io::readGridMap(dir.file("n.yaml")); }),
            dir.file("n.yaml") + ": key 'adit_beam_placement': expected flat or tilted, got 'sideways'");
  m.beam_placement = "sideways";
  EXPECT_EQ(errorOf([&] { io::writeGridMap(dir.file("o.yaml"), m); }),
            dir.file("o.yaml") + ": the map's beam placement must be flat or tilted, got 'sideways'");
}

TEST(GridMapFile, TrinaryWriteClassifiesLikeNav2MapSaverAndKeepsUsableThresholds) {
  TempDir dir;
  core::GridMap m(6, 1, 0.1, core::Pose2());
  m.cells = {-1, 10, 11, 79, 80, 101};
  io::writeGridMap(dir.file("m.yaml"), m, {io::MapMode::Trinary, 0.8, 0.1});
  const std::string pgm = core::readFile(dir.file("m.pgm"));
  EXPECT_EQ(pgm.substr(pgm.size() - 6), std::string("\xcd\xfe\xcd\xcd\x00\xcd", 6));  // 205 254 205 205 0 205
  const io::LoadedMap back = io::readGridMap(dir.file("m.yaml"));
  EXPECT_EQ(back.meta.occupied_thresh, 0.8);
  EXPECT_EQ(back.meta.free_thresh, 0.1);
  EXPECT_EQ(back.map.cells, (std::vector<std::int8_t>{-1, 0, -1, -1, 100, -1}));
}

TEST(GridMapFile, ScaleRoundTripKeepsEveryCellValueAndThresholds) {
  TempDir dir;
  const core::GridMap m = allValues();
  for (const auto& [occ, free] : {std::pair{0.65, 0.25}, std::pair{1.0, 0.0}, std::pair{0.9, 0.5}}) {
    io::writeGridMap(dir.file("s.yaml"), m, {io::MapMode::Scale, occ, free});
    const io::LoadedMap back = io::readGridMap(dir.file("s.yaml"));
    EXPECT_EQ(back.map.cells, m.cells) << "occ " << occ << " free " << free;
    EXPECT_EQ(back.meta.image, "s.png");
    EXPECT_EQ(back.meta.mode, io::MapMode::Scale);
    EXPECT_EQ(back.meta.occupied_thresh, occ);
    EXPECT_EQ(back.meta.free_thresh, free);
    EXPECT_EQ(back.map.origin.x, -12.25);
    EXPECT_EQ(back.map.origin.y, 3.125);
  }
}

TEST(GridMapFile, RawRoundTripKeepsEveryCellValue) {
  TempDir dir;
  const core::GridMap m = allValues();
  io::writeGridMap(dir.file("r.yaml"), m, {io::MapMode::Raw, 0.65, 0.25});
  EXPECT_EQ(io::readGridMap(dir.file("r.yaml")).map.cells, m.cells);
}

TEST(GridMapFile, BadYamlIsRejectedNamingTheKey) {
  TempDir dir;
  writeText(dir.file("ok.pgm"), "P2 2 1 255 0 254\n");
  const std::string y = dir.file("m.yaml");
  const std::string good =
      "image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
  const auto load = [&](const std::string& text) {
    writeText(y, text);
    return errorOf([&] { io::readGridMap(y); });
  };
  ASSERT_EQ(load(good), "no error");
  for (const char* key : {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    std::string text = good;
    const std::size_t at = text.find(std::string(key) + ":");
    text.erase(at, text.find('\n', at) + 1 - at);
    EXPECT_EQ(load(text), y + ": key '" + key + "': required tag is missing");
  }
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return load(text);
  };
  EXPECT_EQ(with("origin: [0, 0, 0]", "origin: [0, 0]"),
            y + ": key 'origin': expected 3 elements [x, y, yaw], found 2");
  EXPECT_EQ(with("origin: [0, 0, 0]", "origin: 3"), y + ": key 'origin': expected a list [x, y, yaw]");
  EXPECT_EQ(with("origin: [0, 0, 0]", "origin: [0, east, 0]"), y + ": key 'origin': expected a number, got 'east'");
  EXPECT_EQ(with("negate: 0", "negate: 0\nmode: fancy"),
            y + ": key 'mode': unknown mode 'fancy' (expected trinary, scale or raw)");
  EXPECT_EQ(with("free_thresh: 0.25", "free_thresh: 0.7"),
            y + ": key 'free_thresh': free_thresh 0.7 must be below occupied_thresh 0.65");
  EXPECT_EQ(with("occupied_thresh: 0.65", "occupied_thresh: 1.5"),
            y + ": key 'occupied_thresh': must be within [0, 1], got 1.5");
  EXPECT_EQ(with("free_thresh: 0.25", "free_thresh: -0.1"), y + ": key 'free_thresh': must be within [0, 1], got -0.1");
  EXPECT_EQ(with("resolution: 0.05", "resolution: 0"),
            y + ": key 'resolution': must be a positive number of metres per cell, got 0");
  EXPECT_EQ(with("resolution: 0.05", "resolution: -1"),
            y + ": key 'resolution': must be a positive number of metres per cell, got -1");
  EXPECT_EQ(with("resolution: 0.05", "resolution: .inf"),
            y + ": key 'resolution': must be a positive number of metres per cell, got inf");
  EXPECT_EQ(with("resolution: 0.05", "resolution: fine"), y + ": key 'resolution': expected a number, got 'fine'");
  EXPECT_EQ(with("resolution: 0.05", "resolution:"), y + ": key 'resolution': has no value");
  EXPECT_EQ(with("negate: 0", "negate: maybe"), y + ": key 'negate': expected 0, 1, true or false, got 'maybe'");
  EXPECT_EQ(with("image: ok.pgm", "image: \"\""), y + ": key 'image': is empty (expected the image file's name)");
  EXPECT_EQ(with("image: ok.pgm", "image: gone.pgm"),
            dir.file("gone.pgm") + ": no such image file (named by 'image' in " + y + ")");
  EXPECT_EQ(load("- image\n- ok.pgm\n"), y + ": expected a YAML mapping of key: value (a map_server map file)");
  EXPECT_EQ(load("image: [ok.pgm\n").rfind(y + ": line 2: YAML syntax error: ", 0), 0u);
  EXPECT_EQ(errorOf([&] { io::readGridMap(dir.file("none.yaml")); }), dir.file("none.yaml") + ": no such file");
}

TEST(GridMapFile, BadImagesAreRejectedNamingTheImage) {
  TempDir dir;
  const std::string y = dir.file("m.yaml"), img = dir.file("m.pgm");
  writeText(y,
            "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n");
  const auto load = [&](const std::string& pixels) {
    writeText(img, pixels);
    return errorOf([&] { io::readGridMap(y); });
  };
  EXPECT_EQ(load("P6\n2 1\n255\n" + std::string(6, '\0')), img + ": not a PGM file: magic 'P6' (expected P5 or P2)");
  EXPECT_EQ(load("P5\n400 300\n255\n" + std::string(1000, 'x')),
            img + ": pixel data: expected 120000 bytes of pixels, found 1000");
  EXPECT_EQ(load("P5\n40000 1\n255\n" + std::string(40000, 'x')),
            img + ": the image is 40000 x 1 pixels; a map must have 1 to 32767 cells per side");
  EXPECT_EQ(load("P5\n1 40000\n255\n" + std::string(40000, 'x')),
            img + ": the image is 1 x 40000 pixels; a map must have 1 to 32767 cells per side");
  EXPECT_EQ(load("P2\n0 4\n255\n"), img + ": the image is 0 x 4 pixels; a map must have 1 to 32767 cells per side");

  writeText(y,
            "image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n");
  writeText(dir.file("m.png"), "not a png at all");
  EXPECT_EQ(errorOf([&] { io::readGridMap(y); }),
            dir.file("m.png") + ": cannot be decoded as an image (not a PGM, PNG, BMP, ... file)");
}

TEST(GridMapFile, InvalidWritesAreRejectedAndLeaveExistingFilesAsTheyWere) {
  TempDir dir;
  core::GridMap m(2, 2, 0.05, core::Pose2(), 0);
  io::writeGridMap(dir.file("m.yaml"), m);
  const std::string yaml = core::readFile(dir.file("m.yaml")), pgm = core::readFile(dir.file("m.pgm"));

  core::GridMap broken = m;
  broken.cells.pop_back();
  EXPECT_EQ(errorOf([&] { io::writeGridMap(dir.file("m.yaml"), broken); }),
            dir.file("m.yaml") + ": the map has 3 cells, not width * height");
  EXPECT_EQ(errorOf([&] {
              io::writeGridMap(dir.file("m.yaml"), m, {io::MapMode::Scale, 0.3, 0.6});
            }),
            dir.file("m.yaml") +
                ": thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1, got free 0.6, "
                "occupied 0.3");
  core::GridMap wide(40000, 1, 0.05, core::Pose2());
  EXPECT_EQ(errorOf([&] { io::writeGridMap(dir.file("m.yaml"), wide); }),
            dir.file("m.yaml") + ": the map is 40000 x 1 cells; a map must have 1 to 32767 cells per side");
  EXPECT_EQ(core::readFile(dir.file("m.yaml")), yaml);
  EXPECT_EQ(core::readFile(dir.file("m.pgm")), pgm);

  EXPECT_EQ(errorOf([&] { io::writeGridMap(dir.file("m.pgm"), m); }),
            dir.file("m.pgm") + ": a map file name must end in .yaml (the image goes next to it)");
  const std::string missing = dir.file("no/such/m.yaml");
  EXPECT_EQ(errorOf([&] { io::writeGridMap(missing, m); }), missing + ": the folder does not exist");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 2);  // no temp files left
}

TEST(GridMapFile, AbsoluteImagePathIsUsedAsIsAndOddFileNamesAreQuoted) {
  TempDir dir, other;
  core::GridMap m(3, 1, 0.25, core::Pose2(1, 2, 0));
  m.cells = {0, -1, 100};
  io::writeGridMap(other.file("my map: v2.yaml"), m);
  EXPECT_NE(core::readFile(other.file("my map: v2.yaml")).find("image: \"my map: v2.pgm\"\n"), std::string::npos);
  EXPECT_EQ(io::readGridMap(other.file("my map: v2.yaml")).map.cells, m.cells);

  writeText(dir.file("abs.yaml"), "image: \"" + other.file("my map: v2.pgm") +
                                      "\"\nresolution: 0.25\norigin: [1, 2, 0]\nnegate: false\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const io::LoadedMap back = io::readGridMap(dir.file("abs.yaml"));
  EXPECT_EQ(back.image_path, other.file("my map: v2.pgm"));
  EXPECT_EQ(back.map.cells, m.cells);
}
