#include "engine/correct/survey_points.hpp"

#include <gtest/gtest.h>

#include <random>

namespace adit::correct {
namespace {

// A 2 m x 2 m patch of the plane z = height every 0.05 m with 1 cm noise, at (x0, y0).
std::vector<Eigen::Vector3f> patch(double x0, double y0, double height, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 0.01);
  std::vector<Eigen::Vector3f> out;
  for (double x = 0; x < 2; x += 0.05)
    for (double y = 0; y < 2; y += 0.05) out.push_back(Eigen::Vector3d(x0 + x, y0 + y, height + g(rng)).cast<float>());
  return out;
}

}  // namespace

TEST(SurveyPoints, FitsThePlaneOfTheNearestPointsFarFromTheMapOrigin) {
  const SurveyPoints survey(patch(900, -400, 35, 1), 0.3);
  lio::VoxelPlane plane;
  ASSERT_TRUE(survey.planeNear({901, -399, 35.05}, 8, 0.02, plane));
  EXPECT_NEAR(std::abs(plane.normal.z()), 1.0, 1e-3);
  // The plane passes within the noise of the surface under the query.
  EXPECT_NEAR(plane.normal.dot(Eigen::Vector3d(901, -399, 35)) + plane.offset, 0.0, 0.01);
  EXPECT_EQ(plane.points, 8);
}

TEST(SurveyPoints, HasNoPlaneBeyondItsRadiusOrAcrossAStep) {
  std::vector<Eigen::Vector3f> step = patch(0, 0, 1.0, 2);
  for (const auto& q : patch(1, 0, 1.13, 3))  // a steel set's face 13 cm below the lagging
    if (q.x() >= 2) step.push_back(q);
  const SurveyPoints survey(step, 0.3);
  lio::VoxelPlane plane;
  EXPECT_FALSE(survey.planeNear({1, 1, 1.5}, 8, 0.02, plane));  // 0.5 m above: nothing in reach
  // On the step, 16 neighbours span both levels: too thick. (8 may hold just one row of each,
  // two lines that a steep plane joins: the sides of a set sampled twice.)
  EXPECT_FALSE(survey.planeNear({2.0, 1, 1.06}, 16, 0.02, plane));
  EXPECT_TRUE(survey.planeNear({1.5, 1, 1.0}, 8, 0.02, plane));
  EXPECT_TRUE(survey.planeNear({2.5, 1, 1.13}, 8, 0.02, plane));
  EXPECT_NEAR(plane.normal.dot(Eigen::Vector3d(2.5, 1, 1.13)) + plane.offset, 0.0, 0.01);
}

}  // namespace adit::correct
