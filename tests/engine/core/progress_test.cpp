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
