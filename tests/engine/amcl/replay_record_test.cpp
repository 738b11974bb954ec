#include "engine/amcl/replay_record.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "engine/amcl/particle_set.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/temp_folder.hpp"

namespace adit::amcl {
namespace {

core::Stamp at(double s) { return core::Stamp::fromSeconds(100 + s); }

std::vector<Particle> particlesAlongX(int n) {
  std::vector<Particle> p;
  for (int i = 0; i < n; ++i) p.push_back({static_cast<double>(i), 1.0, 0.5, 1.0 / n});
  return p;
}

std::string errorOf(const std::string& path) {
  try {
    readReplay(path);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ReplayRecorder, RecordsAtTheRateAndAtEveryEvent) {
  ReplayParams p;
  p.rate_hz = 2;
  ReplayRecorder r(p);
  for (int i = 0; i <= 40; ++i) {  // 4 s at 10 Hz, a little off the rate's grid
    const core::Stamp t = at(0.1 * i + (i > 0 ? 0.003 : 0));
    if (r.due(t, i == 13)) r.add(t, core::Pose2(i, 0, 0), particlesAlongX(10), {});
  }
  // 0, 0.5, ..., 4.0 s (9 frames) and the event at 1.3 s, which does not shift the others.
  ASSERT_EQ(r.frames().size(), 10u);
  EXPECT_NEAR((r.frames()[3].stamp - at(0)).seconds(), 1.3, 0.005);
  EXPECT_NEAR((r.frames()[4].stamp - at(0)).seconds(), 1.5, 0.005);
}

TEST(ReplayRecorder, NothingIsRecordedAtRateZero) {
  ReplayParams p;
  p.rate_hz = 0;
  ReplayRecorder r(p);
  EXPECT_FALSE(r.due(at(0), true));
}

TEST(ReplayRecorder, ThinsParticlesAndPointsEvenlyToTheLimits) {
  ReplayParams p;
  p.max_particles = 100;
  p.max_scan_points = 50;
  ReplayRecorder r(p);
  std::vector<Eigen::Vector2d> scan;
  for (int i = 0; i < 1000; ++i) scan.emplace_back(i * 0.01, 0);
  r.add(at(0), {}, particlesAlongX(1000), scan);
  const ReplayFrame& f = r.frames().front();
  ASSERT_EQ(f.particles.size(), 100u);
  ASSERT_EQ(f.scan.size(), 50u);
  // Evenly: every tenth particle, every twentieth point, spanning the whole set.
  EXPECT_FLOAT_EQ(f.particles[1].x(), 10);
  EXPECT_FLOAT_EQ(f.particles.back().x(), 990);
  EXPECT_FLOAT_EQ(f.scan.back().x(), 9.8f);
}

TEST(ReplayFile, RoundTripsFramesExactlyAsFloat) {
  core::TempFolder dir;
  ReplayRecorder r(ReplayParams{});
  r.add(at(0), core::Pose2(1.25, -3.5, 0.7), particlesAlongX(5), {{1.5, 2.5}, {-0.25, 4}});
  r.add(at(0.5), core::Pose2(2, 3, -3), {}, {});
  writeReplay(dir.file("replay.bin"), r.frames());
  const auto back = readReplay(dir.file("replay.bin"));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].stamp, at(0));
  EXPECT_DOUBLE_EQ(back[0].pose.x, 1.25);
  EXPECT_DOUBLE_EQ(back[0].pose.yaw, 0.7);
  ASSERT_EQ(back[0].particles.size(), 5u);
  EXPECT_FLOAT_EQ(back[0].particles[4].x(), 4);
  EXPECT_FLOAT_EQ(back[0].particles[4].z(), 0.5f);
  ASSERT_EQ(back[0].scan.size(), 2u);
  EXPECT_FLOAT_EQ(back[0].scan[1].y(), 4);
  EXPECT_TRUE(back[1].particles.empty());
  EXPECT_DOUBLE_EQ(back[1].pose.yaw, -3);
}

TEST(ReplayFile, ACutOffFileNamesTheFrameThatIsCut) {
  core::TempFolder dir;
  ReplayRecorder r(ReplayParams{});
  for (int i = 0; i < 3; ++i) r.add(at(i), {}, particlesAlongX(20), {});
  writeReplay(dir.file("replay.bin"), r.frames());
  const std::string bytes = core::readFile(dir.file("replay.bin"));
  core::writeFileAtomic(dir.file("cut.bin"), bytes.substr(0, bytes.size() - 7));
  const std::string e = errorOf(dir.file("cut.bin"));
  EXPECT_NE(e.find("cut.bin"), std::string::npos) << e;
  EXPECT_NE(e.find("frame 3"), std::string::npos) << e;
}

TEST(ReplayFile, AFrameCountTheFileCannotHoldIsRefusedBeforeAllocating) {
  core::TempFolder dir;
  std::string bytes = "ADITRPL1";
  const std::uint32_t huge = 0xFFFFFFFFu;
  bytes.append(reinterpret_cast<const char*>(&huge), 4);
  bytes.append(64, '\0');
  core::writeFileAtomic(dir.file("huge.bin"), bytes);
  EXPECT_NE(errorOf(dir.file("huge.bin")).find("cannot fit"), std::string::npos);
  core::writeFileAtomic(dir.file("other.bin"), std::string("PK\x03\x04 not a replay"));
  EXPECT_NE(errorOf(dir.file("other.bin")).find("not a replay file"), std::string::npos);
}

}  // namespace adit::amcl

namespace adit::amcl {

// Damaged files (bytes flipped, cut, inserted: a USB stick, a killed writer) give an error
// naming the file, or frames that pass the reader's checks; never a crash or a hang.
TEST(ReplayFile, MutatedFilesGiveAnErrorNamingTheFileNeverACrash) {
  core::TempFolder dir;
  ReplayRecorder r(ReplayParams{});
  std::vector<Eigen::Vector2d> scan = {{1, 2}, {3, 4}, {5, 6}};
  for (int i = 0; i < 6; ++i) r.add(at(0.5 * i), core::Pose2(i, -i, 0.1 * i), particlesAlongX(7), scan);
  writeReplay(dir.file("good.bin"), r.frames());
  const std::string good = core::readFile(dir.file("good.bin"));
  std::mt19937 rng(11);
  int errors = 0, read = 0;
  for (int k = 0; k < 500; ++k) {
    std::string bytes = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % bytes.size();
      switch (rng() % 3) {
        case 0: bytes[pos] = static_cast<char>(rng()); break;
        case 1: bytes.resize(pos); break;
        default: bytes.insert(pos, 1 + rng() % 9, static_cast<char>(rng())); break;
      }
      if (bytes.empty()) bytes = "A";
    }
    const std::string path = dir.file("m" + std::to_string(k) + ".bin");
    core::writeFileAtomic(path, bytes);
    try {
      const auto frames = readReplay(path);
      ++read;
      for (std::size_t i = 1; i < frames.size(); ++i) ASSERT_GE(frames[i].stamp, frames[i - 1].stamp);
    } catch (const core::Error& e) {
      ++errors;
      ASSERT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(errors, 400);  // nearly every damage is caught
  EXPECT_EQ(errors + read, 500);
}

}  // namespace adit::amcl
