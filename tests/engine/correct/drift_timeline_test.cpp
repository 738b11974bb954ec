#include "engine/correct/drift_timeline.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace adit::correct {
namespace {

core::Stamp at(double s) { return core::Stamp::fromSeconds(1000 + s); }

core::Pose3 shift(double x) {
  core::Pose3 T = core::Pose3::Identity();
  T.translation().x() = x;
  return T;
}

}  // namespace

TEST(DriftTimeline, EachCorrectionHoldsFromItsScanTimeOn) {
  DriftTimeline t(shift(1));
  t.apply(at(10), shift(2));
  t.apply(at(20), shift(3));
  EXPECT_DOUBLE_EQ(t.at(at(0)).translation().x(), 1);
  EXPECT_DOUBLE_EQ(t.at(at(9.999)).translation().x(), 1);
  EXPECT_DOUBLE_EQ(t.at(at(10)).translation().x(), 2);
  EXPECT_DOUBLE_EQ(t.at(at(19)).translation().x(), 2);
  EXPECT_DOUBLE_EQ(t.at(at(25)).translation().x(), 3);
  EXPECT_DOUBLE_EQ(t.current().translation().x(), 3);
  EXPECT_DOUBLE_EQ(t.initial().translation().x(), 1);
  EXPECT_EQ(t.changes(), 2u);
}

TEST(DriftTimeline, RecomposesEveryOdometryPoseWithoutLosingOrReorderingAny) {
  DriftTimeline t(shift(0));
  t.apply(at(0.5), shift(0.25));  // a correction computed at 0.5 s that landed later
  core::Trajectory odo;
  for (int i = 0; i < 10; ++i) odo.push_back({at(0.1 * i), shift(i)});
  const core::Trajectory out = t.recompose(odo);
  ASSERT_EQ(out.size(), odo.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].stamp, odo[i].stamp);
    EXPECT_NEAR(out[i].pose.translation().x(), static_cast<double>(i) + (i >= 5 ? 0.25 : 0.0), 1e-12) << i;
  }
}

TEST(DriftTimeline, RefusesACorrectionOlderThanTheLastOne) {
  DriftTimeline t(shift(0));
  t.apply(at(5), shift(1));
  EXPECT_THROW(t.apply(at(4), shift(2)), std::invalid_argument);
}

}  // namespace adit::correct
