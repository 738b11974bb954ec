// Level of detail: voxel decimation keeps one point per voxel and meets its target.
#include "widgets/cloud_lod.hpp"

#include <QtTest>
#include <random>

#include "widgets/cloud_data.hpp"

using adit::widgets::decimateToTarget;
using adit::widgets::voxelDecimate;

namespace {

// A 100 m x 50 m floor and a 4 m wall, n points.
std::vector<Eigen::Vector3f> surface(std::size_t n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Eigen::Vector3f> pts(n);
  for (std::size_t i = 0; i < n; ++i)
    pts[i] = i % 3 ? Eigen::Vector3f(100 * u(rng), 50 * u(rng), 0) : Eigen::Vector3f(100 * u(rng), 50, 4 * u(rng));
  return pts;
}

}  // namespace

class CloudLodTest : public QObject {
  Q_OBJECT
 private slots:
  void decimationKeepsTheFirstPointOfEachVoxel() {
    const std::vector<Eigen::Vector3f> pts = {
        {0.1f, 0.1f, 0}, {0.2f, 0.3f, 0}, {1.5f, 0.1f, 0}, {0.9f, 0.9f, 0.9f}, {1.1f, 0.2f, 0}};
    const auto kept = voxelDecimate(pts, 1.0);
    QCOMPARE(kept, (std::vector<std::uint32_t>{0, 2}));
  }

  void theOverviewMeetsItsTargetOnASurfaceCloud() {
    const auto pts = surface(2'000'000);
    const auto d = decimateToTarget(pts, 100'000);
    QVERIFY2(d.indices.size() >= 25'000 && d.indices.size() <= 130'000, std::to_string(d.indices.size()).c_str());
    QVERIFY(d.voxel > 0.05 && d.voxel < 1.0);
    QVERIFY(std::is_sorted(d.indices.begin(), d.indices.end()));
  }

  void smallCloudsKeepEveryPoint() {
    const auto pts = surface(1000);
    QCOMPARE(decimateToTarget(pts, 5000).indices.size(), std::size_t(1000));
  }

  void cloudDataHasAnOverviewOnlyAboveTheThreshold() {
    adit::core::PointCloud c;
    c.points = surface(50'000);
    adit::core::Progress p;
    auto small = adit::widgets::makeCloudData(c, "small", p, {100'000, 10'000});
    QVERIFY(!small->hasOverview());
    QCOMPARE(small->parts.size(), std::size_t(1));
    QCOMPARE(small->parts[0]->GetNumberOfPoints(), vtkIdType(50'000));
    auto big = adit::widgets::makeCloudData(c, "big", p, {20'000, 5'000});
    QVERIFY(big->hasOverview());
    QVERIFY(big->overview_points < 7'000 && big->overview_points > 1'000);
    QVERIFY(std::abs(big->height_range[1] - 4.0) < 0.2);
    QVERIFY(std::abs(big->bounds[1] - 100.0) < 0.1);
  }

  void aLargeCloudIsSplitIntoEvenSubsamplesHoldingEveryPointOnce() {
    adit::core::PointCloud c;
    c.points = surface(50'003);
    adit::core::Progress p;
    auto big = adit::widgets::makeCloudData(c, "big", p, {20'000, 5'000, 10'000});
    QCOMPARE(big->parts.size(), std::size_t(6));  // ceil(50003 / 10000)
    vtkIdType total = 0;
    for (const auto& part : big->parts) {
      QVERIFY(part->GetNumberOfPoints() <= 10'000);
      total += part->GetNumberOfPoints();
    }
    QCOMPARE(total, vtkIdType(50'003));
    // Part 2 holds points 2, 8, 14, ...: an even subsample spanning the whole cloud.
    double q[3];
    big->parts[2]->GetPoint(1, q);
    QCOMPARE(static_cast<float>(q[0]), c.points[8].x());
    const auto last = static_cast<std::size_t>(2 + 6 * (big->parts[2]->GetNumberOfPoints() - 1));
    QVERIFY(last + 6 >= c.points.size());
    big->parts[2]->GetPoint(big->parts[2]->GetNumberOfPoints() - 1, q);
    QCOMPARE(static_cast<float>(q[0]), c.points[last].x());
  }
};

QTEST_MAIN(CloudLodTest)
#include "cloud_lod_test.moc"
