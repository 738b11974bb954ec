#include "app/studio/documents.hpp"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <map>

#include "engine/core/error.hpp"
#include "engine/io/log_topics.hpp"
#include "engine/io/point_cloud_file.hpp"

namespace adit::studio {

using Kind = widgets::CloudView::TrajectoryKind;

LogContents readLog(const std::string& path, core::Progress& progress) {
  progress.begin("opening " + QFileInfo(QString::fromStdString(path)).fileName().toStdString());
  const io::LogReader reader(path);
  LogContents c;
  c.path = QString::fromStdString(path);
  c.topics = reader.topics();
  c.duration_s = (reader.endTime() - reader.startTime()).seconds();
  c.messages = reader.messageCount();
  c.bytes = reader.fileSize();
  c.compression = QString::fromStdString(reader.compression());
  const std::vector<std::string> odom = reader.topicsOfKind(io::MessageKind::Odometry);
  if (odom.empty()) return c;
  std::map<std::string, core::Trajectory> poses;
  for (const std::string& topic : odom) {
    io::OdometryReadOptions any;
    any.min_poses = 0;  // an empty topic is shown as nothing, not refused
    core::Trajectory t = io::readOdometryTopic(reader, topic, any, &progress).trajectory;
    if (!t.empty()) poses[topic] = std::move(t);
  }
  for (const auto& [topic, list] : poses) {
    NamedTrajectory t;
    const QString name = QString::fromStdString(topic);
    const bool truth = name.startsWith("/ground_truth");
    t.kind = truth ? Kind::GroundTruth : Kind::Odometry;
    t.id = c.path + ":" + name;
    t.name = widgets::CloudView::nameOf(t.kind) + " " + name;
    t.trajectory = list;
    c.trajectories.push_back(std::move(t));
  }
  return c;
}

std::shared_ptr<widgets::CloudData> loadCloudData(const std::string& path, core::Progress& progress,
                                                  const widgets::CloudDataOptions& options) {
  progress.begin("reading " + QFileInfo(QString::fromStdString(path)).fileName().toStdString());
  std::size_t dropped = 0;
  core::PointCloud cloud = io::readPointCloud(path, &dropped);
  progress.throwIfCancelled();
  auto d = widgets::makeCloudData(std::move(cloud), QFileInfo(QString::fromStdString(path)).fileName().toStdString(),
                                  progress, options);
  d->dropped_non_finite = dropped;
  return d;
}

Kind trajectoryKindOf(const QString& fileName) {
  const QString n = QFileInfo(fileName).fileName().toLower();
  if (n.contains("truth") || n.startsWith("gt") || n.contains("_gt")) return Kind::GroundTruth;
  if (n.contains("correct")) return Kind::Corrected;
  if (n.contains("slam") || n.contains("optim") || n.contains("lio")) return Kind::Optimised;
  if (n.contains("odom")) return Kind::Odometry;
  return Kind::Other;
}

std::vector<widgets::CloudView::Marker> manifestMarkers(const QString& manifestPath) {
  QFile f(manifestPath);
  if (!f.open(QIODevice::ReadOnly)) throw core::Error(manifestPath.toStdString(), "", "cannot be read");
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &err);
  if (doc.isNull())
    throw core::Error(manifestPath.toStdString(), "byte " + std::to_string(err.offset),
                      "not valid JSON: " + err.errorString().toStdString());
  std::vector<widgets::CloudView::Marker> out;
  const QJsonObject root = doc.object();
  for (const QJsonValue& m : root.value("markers").toArray()) {
    const QJsonArray p = m.toObject().value("position").toArray();
    if (p.size() != 3) continue;
    out.push_back({QVector3D(static_cast<float>(p[0].toDouble()), static_cast<float>(p[1].toDouble()),
                             static_cast<float>(p[2].toDouble())),
                   m.toObject().value("id").toVariant().toString()});
  }
  for (const QJsonValue& h : root.value("world").toObject().value("headings").toArray()) {
    const QJsonArray c = h.toObject().value("face_centre").toArray();
    if (c.size() != 2) continue;
    out.push_back({QVector3D(static_cast<float>(c[0].toDouble()), static_cast<float>(c[1].toDouble()), 2.0f),
                   h.toObject().value("name").toString()});
  }
  return out;
}

}  // namespace adit::studio
