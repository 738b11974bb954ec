#include "engine/grid/frame_alignment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"

using namespace adit;

TEST(FrameAlignment, RecoversAKnownPlanarTransform) {
  core::Trajectory ref, est;
  const core::Pose2 A(12.0, -3.5, 0.7);
  for (int i = 0; i < 50; ++i) {
    const core::Pose3 p = core::makePose3(0.3 * i, std::sin(0.2 * i), 0.1 * i, 0.01, 0.02, 0.1 * i);
    const core::Stamp t = core::Stamp::fromSeconds(100 + 0.1 * i);
    est.push_back({t, p});
    ref.push_back({t, core::toPose3(A) * p});
  }
  const grid::PlanarAlignment al = grid::alignPlanar(est, ref, "ref.tum");
  EXPECT_NEAR(al.ref_from_est.x, 12.0, 1e-9);
  EXPECT_NEAR(al.ref_from_est.y, -3.5, 1e-9);
  EXPECT_NEAR(al.ref_from_est.yaw, 0.7, 1e-9);
  EXPECT_LT(al.rmse, 1e-9);
  const core::Trajectory moved = grid::transformed(est, al.ref_from_est);
  EXPECT_LT((moved[10].pose.translation() - ref[10].pose.translation()).norm(), 1e-9);
}

TEST(FrameAlignment, TrajectoriesThatDoNotOverlapInTimeAreRefusedNamingTheReference) {
  core::Trajectory a, b;
  for (int i = 0; i < 5; ++i) {
    a.push_back({core::Stamp::fromSeconds(i), core::Pose3::Identity()});
    b.push_back({core::Stamp::fromSeconds(100 + i), core::Pose3::Identity()});
  }
  try {
    grid::alignPlanar(a, b, "truth.tum");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_EQ(e.file(), "truth.tum");
  }
}
