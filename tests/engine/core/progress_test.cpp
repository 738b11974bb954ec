#include "engine/core/progress.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "engine/core/error.hpp"

using namespace adit::core;

TEST(Progress, FractionFollowsItemCounts) {
  Progress p;
  p.begin("scans", 200, "scans");
  p.advance(50);
  auto s = p.snapshot();
  EXPECT_DOUBLE_EQ(s.fraction, 0.25);
  EXPECT_EQ(s.done, 50);
  EXPECT_EQ(s.message, "scans");
  p.finish();
  EXPECT_DOUBLE_EQ(p.snapshot().fraction, 1.0);
  EXPECT_TRUE(p.snapshot().finished);
}

TEST(Progress, ExplicitFractionIsClamped) {
  Progress p;
  p.setFraction(1.7);
  EXPECT_DOUBLE_EQ(p.snapshot().fraction, 1.0);
}

TEST(Progress, CancelFromAnotherThreadStopsTheWorker) {
  Progress p;
  p.begin("work", 1000000);
  std::thread worker([&] {
    try {
      for (int i = 0; i < 1000000; ++i) {
        p.throwIfCancelled();
        p.advance();
        std::this_thread::yield();
      }
      FAIL() << "worker was not cancelled";
    } catch (const Cancelled&) {
    }
  });
  while (p.snapshot().done < 10) std::this_thread::yield();
  p.requestCancel();
  worker.join();
  EXPECT_TRUE(p.snapshot().cancel_requested);
  EXPECT_LT(p.snapshot().done, 1000000);
}

TEST(Progress, WeightedStagesFillTheBarOnceInOrder) {
  Progress p;
  {
    Progress::Stage odometry(p, 0.8, "odometry");
    p.begin("odometry", 100, "scans");
    p.advance(50);
    EXPECT_NEAR(p.snapshot().fraction, 0.4, 1e-12);
    EXPECT_NEAR(p.snapshot().stage_fraction, 0.5, 1e-12);
    EXPECT_EQ(p.snapshot().message, "odometry");
  }
  EXPECT_NEAR(p.snapshot().fraction, 0.8, 1e-12);  // the stage's share, even if it did not count to the end
  {
    Progress::Stage map(p, 0.2, "map");
    p.setFraction(0.5);
    EXPECT_NEAR(p.snapshot().fraction, 0.9, 1e-12);
  }
  p.finish();
  EXPECT_DOUBLE_EQ(p.snapshot().fraction, 1.0);
}

TEST(Progress, NestedStagesSplitTheirParentsShare) {
  Progress p;
  Progress::Stage grid(p, 0.5, "grid");
  {
    Progress::Stage matching(p, 0.8, "scan matching");  // 0.8 of the grid's 0.5
    p.begin("matching", 10);
    p.advance(10);
    EXPECT_NEAR(p.snapshot().fraction, 0.4, 1e-12);
  }
  Progress::Stage mapping(p, 0.2, "mapping");
  p.begin("mapping", 4);
  p.advance(2);
  EXPECT_NEAR(p.snapshot().fraction, 0.45, 1e-12);
}

TEST(Progress, ASecondBeginInOneStageDoesNotSendTheBarBack) {
  Progress p;
  p.begin("first pass", 10);
  p.advance(6);
  EXPECT_NEAR(p.snapshot().fraction, 0.6, 1e-12);
  p.begin("second pass", 10);
  p.advance(1);
  EXPECT_NEAR(p.snapshot().fraction, 0.6, 1e-12);  // held until the second pass passes it
  p.advance(8);
  EXPECT_NEAR(p.snapshot().fraction, 0.9, 1e-12);
}

TEST(Progress, TheEtaComesFromTheOverallFractionAndIsUnknownAtTheStart) {
  Progress p;
  EXPECT_LT(p.snapshot().eta_s, 0);
  p.begin("work", 4);
  p.advance(1);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const Progress::Snapshot s = p.snapshot();
  ASSERT_GE(s.eta_s, 0);
  // A quarter done after elapsed_s: three quarters to go at the same rate.
  EXPECT_NEAR(s.eta_s, 3 * s.elapsed_s, 0.05 * s.elapsed_s);
  p.finish();
  EXPECT_DOUBLE_EQ(p.snapshot().eta_s, 0);
}
