// `adit export LOG --topic T --out FILE`: takes data out of a bag into the plain file
// formats: an odometry topic (nav_msgs/Odometry) as a trajectory (TUM or KITTI by
// extension), one message of a PointCloud2 topic as a point cloud (PCD or PLY).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/core/error.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/log_topics.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"

namespace adit::cli {
namespace {

struct ExportOptions {
  std::string log, topic, out;
  std::size_t index = 0;
};

void exportOdometry(const io::LogReader& log, const ExportOptions& o, Streams io) {
  const io::OdometryTrack t = io::readOdometryTopic(log, o.topic, {});
  io::writeTrajectory(o.out, t.trajectory, io::trajectoryFormatOf(o.out));
  io.out << "exported " << t.trajectory.size() << " poses (" << t.trajectory.length() << " m) of " << o.topic << " to "
         << o.out;
  if (t.dropped) io.out << "; skipped " << t.dropped << " messages whose stamp did not increase";
  io.out << "\n";
}

void exportCloud(const io::LogReader& log, const ExportOptions& o, Streams io) {
  io::LogStream s = log.stream({o.topic});
  while (auto r = s.next()) {
    if (r->index != o.index) continue;
    const auto& scan = std::get<core::LidarScan>(r->message);
    core::PointCloud cloud;
    cloud.points.reserve(scan.points.size());
    cloud.intensity.reserve(scan.points.size());
    for (const auto& p : scan.points) {
      cloud.points.push_back(p.position);
      cloud.intensity.push_back(p.intensity);
    }
    io::writePointCloud(o.out, cloud);
    io.out << "exported scan " << o.index << " of " << o.topic << " (" << cloud.size() << " points, "
           << scan.dropped_non_finite << " invalid dropped) to " << o.out << "\n";
    return;
  }
  throw core::Error(log.path(), "topic " + o.topic,
                    "has no message " + std::to_string(o.index) + " (it has " + std::to_string(s.total()) + ")");
}

void run(const ExportOptions& o, Streams io) {
  const io::LogReader log(o.log);
  const io::TopicInfo* t = log.topic(o.topic);
  if (!t) throw core::Error(o.log, "", "has no topic " + o.topic);
  const std::string ext = std::filesystem::path(o.out).extension().string();
  if (t->kind == io::MessageKind::Odometry) {
    if (ext != ".tum" && ext != ".txt" && ext != ".kitti")
      throw CLI::ValidationError("--out", "an odometry topic exports to a trajectory file (.tum .txt .kitti)");
    exportOdometry(log, o, io);
  } else if (t->kind == io::MessageKind::PointCloud2) {
    if (ext != ".pcd" && ext != ".ply")
      throw CLI::ValidationError("--out", "a PointCloud2 topic exports to a point cloud file (.pcd .ply)");
    exportCloud(log, o, io);
  } else {
    throw core::Error(o.log, "topic " + o.topic,
                      "is " + t->type + "; export takes nav_msgs/Odometry or sensor_msgs/PointCloud2 topics");
  }
}

}  // namespace

void addExportCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("export", "Export an odometry topic as a trajectory or a LiDAR scan as a point cloud");
  auto o = std::make_shared<ExportOptions>();
  cmd->add_option("LOG", o->log, "ROS1 bag file")->required();
  cmd->add_option("--topic", o->topic, "Topic to export")->required();
  cmd->add_option("--out", o->out, "Output file (.tum .txt .kitti for odometry; .pcd .ply for clouds)")->required();
  cmd->add_option("--index", o->index, "PointCloud2: which message (0-based)")->capture_default_str();
  cmd->callback([o, io] { run(*o, io); });
}

}  // namespace adit::cli
