#pragma once
// What adit-studio reads from files, off the GUI thread where it can take long: a log's
// topics and its odometry / ground-truth trajectories, trajectory files, and the markers
// and heading labels of a simulation manifest. Errors are the engine's core::Error.

#include <QString>
#include <QVector3D>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/io/bag_reader.hpp"
#include "widgets/cloud_data.hpp"
#include "widgets/cloud_view.hpp"

namespace adit::studio {

struct NamedTrajectory {
  QString id;    ///< unique within the session, e.g. "/work/x/log.bag:/odom"
  QString name;  ///< "odometry /odom"
  widgets::CloudView::TrajectoryKind kind = widgets::CloudView::TrajectoryKind::Other;
  core::Trajectory trajectory;
};

struct LogContents {
  QString path;
  std::vector<io::TopicInfo> topics;
  double duration_s = 0;
  std::size_t messages = 0;
  std::uint64_t bytes = 0;
  QString compression;
  std::vector<NamedTrajectory> trajectories;  ///< from its nav_msgs/Odometry topics
};

/// Opens the bag and reads every Odometry topic as a trajectory ("/ground_truth/..." as
/// ground truth, others as odometry). Reports progress per record; honours cancel.
LogContents readLog(const std::string& path, core::Progress& progress);

/// A PCD / PLY file (engine/io) as a CloudData for the 3D view. Throws core::Error from the reader.
std::shared_ptr<widgets::CloudData> loadCloudData(const std::string& path, core::Progress& progress,
                                                  const widgets::CloudDataOptions& options = {});

/// The kind a trajectory file's name suggests: truth/gt -> ground truth, odom -> odometry,
/// slam/optim/lio -> optimised, correct -> corrected.
widgets::CloudView::TrajectoryKind trajectoryKindOf(const QString& fileName);

/// Distance markers and heading labels of a simulation manifest.json (empty if none).
/// Throws core::Error for unreadable or invalid JSON.
std::vector<widgets::CloudView::Marker> manifestMarkers(const QString& manifestPath);

}  // namespace adit::studio
