#include "engine/correct/map_index_cache.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "tests/engine/correct/synthetic_roadway.hpp"
#include "tests/support/temp_dir.hpp"

namespace adit::correct {
namespace {

// Every fine plane the scan's points meet, as (normal, offset) sums: equal indexes give
// equal sums to the last bit.
Eigen::Vector4d planeSum(const MapIndex& index, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const auto& p : points)
    if (const lio::VoxelPlane* v = index.fine().planeAt(p))
      sum += Eigen::Vector4d(v->normal.x(), v->normal.y(), v->normal.z(), v->offset);
  return sum;
}

// The same for the knn planes through the survey points nearest each point.
Eigen::Vector4d knnPlaneSum(const MapIndex& index, const std::vector<Eigen::Vector3d>& points,
                            const FineStepParams& p) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  lio::VoxelPlane v;
  for (const auto& q : points)
    if (index.survey()->planeNear(q, p.plane_neighbours, p.plane_thickness, v))
      sum += Eigen::Vector4d(v.normal.x(), v.normal.y(), v.normal.z(), v.offset);
  return sum;
}

class MapIndexCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = dir_.file("map.pcd");
    io::writePointCloud(map_, test::roadway(true, 3));
    for (const auto& q : test::roadway(true, 3).points) probe_.push_back(q.cast<double>());
  }
  adit::test::TempDir dir_;
  std::string map_;
  std::vector<Eigen::Vector3d> probe_;
  RegistrationParams params_;
};

TEST_F(MapIndexCacheTest, SecondLoadReadsTheCacheAndGivesTheSameIndex) {
  const LoadedMapIndex built = loadMapIndex(map_, params_, true);
  EXPECT_EQ(built.cache, "written");
  ASSERT_TRUE(std::filesystem::exists(mapIndexCachePath(map_)));
  const LoadedMapIndex read = loadMapIndex(map_, params_, true);
  EXPECT_EQ(read.cache, "read");
  EXPECT_EQ(read.index->stats().points, built.index->stats().points);
  EXPECT_EQ(read.index->stats().fine_planes, built.index->stats().fine_planes);
  EXPECT_EQ(read.index->columns().size(), built.index->columns().size());
  EXPECT_EQ(planeSum(*read.index, probe_), planeSum(*built.index, probe_));
  EXPECT_GT(planeSum(*read.index, probe_).head<3>().norm(), 0);
  ASSERT_NE(read.index->survey(), nullptr);
  EXPECT_EQ(read.index->survey()->size(), built.index->stats().points);
  EXPECT_EQ(knnPlaneSum(*read.index, probe_, params_.fine), knnPlaneSum(*built.index, probe_, params_.fine));
  EXPECT_GT(knnPlaneSum(*read.index, probe_, params_.fine).head<3>().norm(), 0);
}

TEST_F(MapIndexCacheTest, ACacheBuiltForOtherFinePlanesIsRebuilt) {
  loadMapIndex(map_, params_, true);
  RegistrationParams cells = params_;
  cells.fine.planes = "voxel";
  const LoadedMapIndex rebuilt = loadMapIndex(map_, cells, true);
  EXPECT_EQ(rebuilt.cache.rfind("rebuilt", 0), 0u) << rebuilt.cache;
  EXPECT_EQ(rebuilt.index->survey(), nullptr);
  EXPECT_EQ(loadMapIndex(map_, cells, true).cache, "read");
}

TEST_F(MapIndexCacheTest, ChangedMapOrCellSettingsRebuildTheCache) {
  loadMapIndex(map_, params_, true);
  io::writePointCloud(map_, test::roadway(false, 4));
  const LoadedMapIndex changed = loadMapIndex(map_, params_, true);
  EXPECT_EQ(changed.cache.rfind("rebuilt", 0), 0u) << changed.cache;
  EXPECT_EQ(loadMapIndex(map_, params_, true).cache, "read");
  RegistrationParams other = params_;
  other.fine.voxel = 0.8;
  EXPECT_EQ(loadMapIndex(map_, other, true).cache.rfind("rebuilt", 0), 0u);
}

TEST_F(MapIndexCacheTest, DamagedCacheIsRebuiltAndSaysWhy) {
  loadMapIndex(map_, params_, true);
  const std::string cache = mapIndexCachePath(map_);
  std::filesystem::resize_file(cache, std::filesystem::file_size(cache) / 2);
  const LoadedMapIndex damaged = loadMapIndex(map_, params_, true);
  EXPECT_NE(damaged.cache.find("ends inside"), std::string::npos) << damaged.cache;
  EXPECT_NE(damaged.cache.find("written"), std::string::npos) << damaged.cache;
  EXPECT_EQ(loadMapIndex(map_, params_, true).cache, "read");
}

TEST_F(MapIndexCacheTest, CacheOffNeitherReadsNorWrites) {
  const LoadedMapIndex off = loadMapIndex(map_, params_, false);
  EXPECT_EQ(off.cache, "off");
  EXPECT_FALSE(std::filesystem::exists(mapIndexCachePath(map_)));
}

TEST_F(MapIndexCacheTest, MissingMapIsAnErrorNamingIt) {
  try {
    loadMapIndex(dir_.file("none.pcd"), params_, true);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("none.pcd"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(mapIndexCachePath(dir_.file("none.pcd"))));
}

}  // namespace
}  // namespace adit::correct
