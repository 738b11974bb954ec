#include "engine/io/log_topics.hpp"

#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/transform_tree.hpp"

namespace adit::io {
namespace {

std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto a = item.find_first_not_of(' '), b = item.find_last_not_of(' ');
    if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
  }
  return out;
}

void checkTopic(const LogReader& log, const std::string& topic, MessageKind kind, const std::string& what) {
  const TopicInfo* info = log.topic(topic);
  if (!info) throw core::Error(log.path(), "topic '" + topic + "'", "no such topic in the log");
  if (info->kind != kind) throw core::Error(log.path(), "topic '" + topic + "'", "is " + info->type + ", not " + what);
}

}  // namespace

bool isGroundTruthTopic(const std::string& topic) { return topic.rfind("/ground_truth", 0) == 0; }

std::string chooseTopic(const LogReader& log, const std::string& wanted, MessageKind kind, const std::string& what) {
  if (!wanted.empty()) {
    checkTopic(log, wanted, kind, what);
    return wanted;
  }
  for (const std::string& t : log.topicsOfKind(kind))
    if (!isGroundTruthTopic(t)) return t;
  return "";
}

std::string requireTopic(const LogReader& log, const std::string& wanted, MessageKind kind, const std::string& what) {
  std::string t = chooseTopic(log, wanted, kind, what);
  if (t.empty()) throw core::Error(log.path(), "", "the log has no " + what + " topic");
  return t;
}

std::vector<std::string> chooseTopics(const LogReader& log, const std::string& wanted, MessageKind kind,
                                      const std::string& what) {
  std::vector<std::string> topics = splitCommas(wanted);
  for (const std::string& t : topics) checkTopic(log, t, kind, what);
  if (topics.empty())
    for (const std::string& t : log.topicsOfKind(kind))
      if (!isGroundTruthTopic(t)) topics.push_back(t);
  if (topics.empty()) throw core::Error(log.path(), "", "the log has no " + what + " topic");
  return topics;
}

OdometryTrack readOdometryTopic(const LogReader& log, const std::string& topic, const OdometryReadOptions& options,
                                core::Progress* progress) {
  OdometryTrack out;
  std::vector<core::StampedPose> poses;
  LogStream s = log.stream({topic});
  if (progress) progress->begin("reading " + topic, static_cast<std::int64_t>(s.total()), "messages");
  while (auto r = s.next()) {
    if (progress) {
      progress->advance();
      if (r->index % 256 == 0) progress->throwIfCancelled();
    }
    const auto& m = std::get<core::OdometrySample>(r->message);
    out.child_frame = m.child_frame_id;
    if (!poses.empty() && !(poses.back().stamp < m.stamp)) {
      ++out.dropped;  // repeated or backwards stamp: a trajectory needs increasing time
      continue;
    }
    if (options.max_gap > 0 && !poses.empty() && (m.stamp - poses.back().stamp).seconds() > options.max_gap)
      out.gaps.emplace_back(poses.back().stamp, m.stamp);
    poses.push_back({m.stamp, options.flatten ? core::toPose3(core::toPose2(m.pose)) : m.pose});
  }
  if (poses.size() < options.min_poses)
    throw core::Error(log.path(), "topic '" + topic + "'",
                      poses.empty()
                          ? std::string("has no messages")
                          : "has " + std::to_string(poses.size()) + " usable odometry message(s), fewer than " +
                                std::to_string(options.min_poses));
  out.trajectory = core::Trajectory(std::move(poses));
  return out;
}

std::map<std::string, core::Pose2> laserMounts(const LogReader& log, const std::vector<std::string>& topics,
                                               const std::string& body) {
  const core::TransformTree tree = log.staticTransforms();
  std::map<std::string, core::Pose2> mounts;
  for (const std::string& t : topics) {
    const std::string& f = log.topic(t)->frame_id;
    if (!tree.hasFrame(f) || !tree.hasFrame(body) || tree.rootOf(f) != tree.rootOf(body))
      throw core::Error(log.path(), "/tf_static",
                        "no static transform from the odometry frame '" + body + "' to the 2D LiDAR frame '" + f + "'");
    mounts[t] = core::toPose2(tree.lookup(body, f));
  }
  return mounts;
}

}  // namespace adit::io
