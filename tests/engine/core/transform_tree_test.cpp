#include "engine/core/transform_tree.hpp"

#include <gtest/gtest.h>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"

using namespace adit::core;

namespace {

TransformStamped edge(const std::string& parent, const std::string& child, const Pose3& T) {
  return TransformStamped{Stamp{}, parent, child, T};
}

std::string errorOf(const TransformTree& tree, const std::string& target, const std::string& source) {
  try {
    tree.lookup(target, source);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

void expectNear(const Pose3& a, const Pose3& b) {
  EXPECT_TRUE(a.matrix().isApprox(b.matrix(), 1e-12)) << a.matrix() << "\nvs\n" << b.matrix();
}

// A vehicle: base_link -> os_sensor -> os_lidar, base_link -> laser_front, base_link -> laser_rear.
TransformTree vehicle() {
  TransformTree t;
  t.add(edge("base_link", "os_sensor", makePose3(0.5, 0, 2.0, 0, 0, kPi / 2)));
  t.add(edge("os_sensor", "os_lidar", makePose3(0, 0, 0.036, 0, 0, kPi)));
  t.add(edge("base_link", "laser_front", makePose3(1.5, 0, 0.5, 0, 0, 0)));
  t.add(edge("base_link", "laser_rear", makePose3(-1.5, 0, 0.5, 0, 0, kPi)));
  return t;
}

}  // namespace

TEST(TransformTree, ChainComposesParentToChild) {
  const TransformTree t = vehicle();
  // A point at the lidar origin lies 0.036 m above os_sensor, which is 2 m above base_link.
  const Pose3 T = t.lookup("base_link", "os_lidar");
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0.5, 0, 2.036), 1e-12));
  expectNear(T, makePose3(0.5, 0, 2.0, 0, 0, kPi / 2) * makePose3(0, 0, 0.036, 0, 0, kPi));
  // The lidar's x axis points along base_link -y (yaw pi/2 + pi).
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(TransformTree, InverseDirectionIsTheInverse) {
  const TransformTree t = vehicle();
  expectNear(t.lookup("os_lidar", "base_link"), t.lookup("base_link", "os_lidar").inverse());
  const Eigen::Vector3d p_base(2.0, 0, 0.5);  // 0.5 m ahead of the front laser
  EXPECT_TRUE((t.lookup("laser_front", "base_link") * p_base).isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-12));
}

TEST(TransformTree, SiblingsComposeThroughTheCommonAncestor) {
  const TransformTree t = vehicle();
  // The rear laser faces backwards 3 m behind the front one: a point 1 m ahead of the
  // front laser is 4 m behind the rear laser, i.e. at x = -4 in its frame.
  const Eigen::Vector3d p = t.lookup("laser_rear", "laser_front") * Eigen::Vector3d(1, 0, 0);
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(-4, 0, 0), 1e-12)) << p.transpose();
  expectNear(t.lookup("laser_rear", "os_lidar"),
             t.lookup("laser_rear", "base_link") * t.lookup("base_link", "os_lidar"));
}

TEST(TransformTree, SameFrameIsIdentity) { expectNear(vehicle().lookup("os_lidar", "os_lidar"), Pose3::Identity()); }

TEST(TransformTree, UnknownFrameErrorNamesBothFramesAndTheKnownOnes) {
  EXPECT_EQ(errorOf(vehicle(), "base_link", "velodyne"),
            "no transform from 'velodyne' to 'base_link': 'velodyne' is not a known frame (known frames: base_link, "
            "laser_front, laser_rear, os_lidar, os_sensor)");
  EXPECT_EQ(errorOf(TransformTree(), "a", "b"),
            "no transform from 'b' to 'a': 'b' is not a known frame (no frames are known)");
}

TEST(TransformTree, DisconnectedTreesNameTheirRoots) {
  TransformTree t = vehicle();
  t.add(edge("map", "odom", Pose3::Identity()));
  EXPECT_EQ(errorOf(t, "odom", "laser_front"),
            "no transform from 'laser_front' to 'odom': they are in different trees (roots 'base_link' and 'map')");
  EXPECT_EQ(t.rootOf("os_lidar"), "base_link");
  EXPECT_EQ(t.rootOf("map"), "map");
}

TEST(TransformTree, AddingTheSameChildReplacesItsEdge) {
  TransformTree t = vehicle();
  t.add(edge("base_link", "laser_front", makePose3(2.0, 0, 0.5, 0, 0, 0)));
  EXPECT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.lookup("base_link", "laser_front").translation().x(), 2.0);
}

TEST(TransformTree, ListsFramesAndEdges) {
  const TransformTree t = vehicle();
  EXPECT_EQ(t.frames(), (std::vector<std::string>{"base_link", "laser_front", "laser_rear", "os_lidar", "os_sensor"}));
  EXPECT_TRUE(t.hasFrame("base_link"));
  EXPECT_TRUE(t.hasFrame("os_lidar"));
  EXPECT_FALSE(t.hasFrame("map"));
  ASSERT_EQ(t.edges().size(), 4u);
  EXPECT_EQ(t.edges()[2].child_frame, "os_lidar");
  EXPECT_EQ(t.edges()[2].parent_frame, "os_sensor");
}

TEST(TransformTree, CyclesAreRejected) {
  TransformTree t = vehicle();
  EXPECT_THROW(t.add(edge("os_lidar", "base_link", Pose3::Identity())), Error);
  EXPECT_THROW(t.add(edge("a", "a", Pose3::Identity())), Error);
  EXPECT_EQ(t.size(), 4u);
  EXPECT_EQ(t.rootOf("os_lidar"), "base_link");
}
