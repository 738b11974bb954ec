#include "engine/merge/merge_rule.hpp"

#include <gtest/gtest.h>

using namespace adit;

namespace {
const merge::CellClassifier kCls{merge::CellParams{}};
}

TEST(MergeRule, WhatBObservedReplacesAAndTheRestOfAIsKeptCellForCell) {
  core::GridMap a(6, 1, 0.05, core::Pose2()), b(6, 1, 0.05, core::Pose2());
  a.cells = {100, 100, 0, -1, 0, 40};
  b.cells = {0, -1, 100, 0, -1, -1};
  merge::MergeStats st;
  const core::GridMap c = merge::mergeMaps(a, b, kCls, &st);
  // blasted wall -> free; unknown in B keeps A's wall; new wall; new ground; A kept; uncertain kept.
  EXPECT_EQ(c.cells, (std::vector<std::int8_t>{0, 100, 100, 0, 0, 40}));
  EXPECT_EQ(st.observed, 3u);
  EXPECT_EQ(st.replaced, 2u);
  EXPECT_EQ(st.added, 1u);
  EXPECT_EQ(st.kept, 3u);
  EXPECT_EQ(st.kept_differing, 0u);
}

TEST(MergeRule, UnknownAndUncertainNeverOverwriteKnown) {
  core::GridMap a(4, 1, 0.05, core::Pose2()), b(4, 1, 0.05, core::Pose2());
  a.cells = {0, 100, 0, 100};
  b.cells = {-1, -1, 50, 30};  // 50 and 30 are between the thresholds: not knowledge
  const core::GridMap c = merge::mergeMaps(a, b, kCls, nullptr);
  EXPECT_EQ(c.cells, a.cells);
}

TEST(MergeRule, MapsOnDifferentFramesAreABug) {
  const core::GridMap a(4, 1, 0.05, core::Pose2()), b(5, 1, 0.05, core::Pose2());
  EXPECT_THROW(merge::mergeMaps(a, b, kCls, nullptr), std::invalid_argument);
}
