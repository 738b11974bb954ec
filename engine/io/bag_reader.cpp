#include "engine/io/bag_reader.hpp"

#include <rosbag/bag.h>
#include <rosbag/query.h>
#include <rosbag/view.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "engine/core/error.hpp"
#include "engine/io/bag_errors.hpp"
#include "engine/io/bag_format.hpp"
#include "engine/io/bag_handle.hpp"
#include "engine/io/bag_topic_info.hpp"
#include "engine/io/ros_decode.hpp"
#include "engine/io/ros_time.hpp"

namespace adit::io {
namespace {

namespace fs = std::filesystem;

std::int64_t fileTime(const std::string& path) {
  std::error_code ec;
  const auto t = fs::last_write_time(path, ec);
  return ec ? -1 : static_cast<std::int64_t>(t.time_since_epoch().count());
}

/// Checks the file layout first (clear reasons; skipped when `checked` says this file was
/// checked already), then lets rosbag read the index. The check walks every chunk, and
/// decompresses the LZ4 and BZ2 ones, so it costs about as much as reading the bag.
detail::BagHandle openBag(const std::string& path, detail::BagLayout* layout = nullptr, bool checked = false) {
  if (!checked) {
    const detail::BagLayout l = detail::checkBagLayout(path);
    if (layout) *layout = l;
  }
  try {
    return detail::openBagLocked(path, rosbag::bagmode::Read);
  } catch (...) {
    detail::rethrowAsError(path, "");
  }
}

ros::Time clampedRosTime(core::Stamp s) {
  if (s <= detail::fromRos(ros::TIME_MIN)) return ros::TIME_MIN;
  if (s >= detail::fromRos(ros::TIME_MAX)) return ros::TIME_MAX;
  return detail::toRos(s);
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

}  // namespace

struct LogStream::Impl {
  std::string path;
  detail::BagHandle bag;
  std::unique_ptr<rosbag::View> view;  // after the bag: destroyed before it
  rosbag::View::iterator it;
  bool started = false;
  std::size_t total = 0;
  std::map<std::string, const TopicInfo*> topics;  // points into the LogReader's copy below
  std::vector<TopicInfo> infos;
  std::map<std::string, std::size_t> next_index;
};

LogStream::LogStream(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LogStream::LogStream(LogStream&&) noexcept = default;
LogStream& LogStream::operator=(LogStream&&) noexcept = default;
LogStream::~LogStream() = default;

std::size_t LogStream::total() const { return impl_ ? impl_->total : 0; }

std::optional<Record> LogStream::next() {
  if (!impl_) return std::nullopt;
  Impl& s = *impl_;
  try {
    if (!s.started) {
      s.it = s.view->begin();
      s.started = true;
    } else if (s.it != s.view->end()) {
      ++s.it;
    }
  } catch (...) {
    detail::rethrowAsError(s.path, "the message index");
  }
  if (s.it == s.view->end()) return std::nullopt;
  Record record;
  std::string name = "a message";
  try {
    const rosbag::MessageInstance& m = *s.it;
    record.topic = m.getTopic();
    const auto topic = s.topics.find(record.topic);
    if (topic == s.topics.end()) throw core::Error("", "", "message on unrequested topic " + record.topic);
    record.index = s.next_index[record.topic]++;
    record.receive_time = detail::fromRos(m.getTime());
    name = detail::recordName(record.index, record.topic, topic->second->type);
    record.message = detail::decode(m, topic->second->kind);
  } catch (...) {
    detail::rethrowAsError(s.path, name);
  }
  return record;
}

LogReader::LogReader(const std::string& path) : path_(path) {
  detail::BagLayout layout;
  file_time_ = fileTime(path);
  const auto bag = openBag(path, &layout);
  file_size_ = layout.file_size;
  compression_ = join(layout.compressions);
  try {
    topics_ = detail::readTopicInfos(*bag, path);
    rosbag::View all(*bag);
    message_count_ = all.size();
    if (message_count_ > 0) {
      start_ = detail::fromRos(all.getBeginTime());
      end_ = detail::fromRos(all.getEndTime());
    }
  } catch (...) {
    detail::rethrowAsError(path, "");
  }
}

LogReader::~LogReader() = default;
LogReader::LogReader(LogReader&&) noexcept = default;
LogReader& LogReader::operator=(LogReader&&) noexcept = default;

const TopicInfo* LogReader::topic(const std::string& name) const {
  const auto it = std::find_if(topics_.begin(), topics_.end(), [&](const TopicInfo& t) { return t.name == name; });
  return it == topics_.end() ? nullptr : &*it;
}

std::vector<std::string> LogReader::topicsOfKind(MessageKind k) const {
  std::vector<std::string> names;
  for (const auto& t : topics_) {
    if (t.kind == k) names.push_back(t.name);
  }
  return names;  // topics_ is sorted by name
}

core::TransformTree LogReader::staticTransforms() const {
  core::TransformTree tree;
  if (!topic("/tf_static")) return tree;
  LogStream s = stream({"/tf_static"});
  while (auto r = s.next()) {
    const auto* tfs = std::get_if<std::vector<core::TransformStamped>>(&r->message);
    if (!tfs) throw core::Error(path_, "topic /tf_static", "holds " + topic("/tf_static")->type + ", not transforms");
    try {
      for (const auto& t : *tfs) tree.add(t);
    } catch (const core::Error& e) {
      throw core::Error(path_, detail::recordName(r->index, r->topic, topic(r->topic)->type), e.reason());
    }
  }
  return tree;
}

LogStream LogReader::stream(const std::vector<std::string>& topics) const {
  return stream(topics, detail::fromRos(ros::TIME_MIN), detail::fromRos(ros::TIME_MAX));
}

LogStream LogReader::stream(const std::vector<std::string>& topics, core::Stamp start, core::Stamp end) const {
  if (topics.empty()) throw core::Error(path_, "", "no topics to stream");
  auto impl = std::make_unique<LogStream::Impl>();
  impl->path = path_;
  std::vector<std::string> names;
  for (const auto& name : topics) {
    const TopicInfo* info = topic(name);
    if (!info) {
      std::vector<std::string> present;
      for (const auto& t : topics_) present.push_back(t.name);
      throw core::Error(path_, "topic " + name,
                        "not in the bag (topics: " + (present.empty() ? "none" : join(present)) + ")");
    }
    if (info->kind == MessageKind::Other) {
      throw core::Error(path_, "topic " + name, "type " + info->type + " is not one Adit can decode");
    }
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      names.push_back(name);
      impl->infos.push_back(*info);
    }
  }
  for (const auto& info : impl->infos) impl->topics[info.name] = &info;  // infos no longer grows
  std::error_code ec;
  const bool unchanged = file_time_ != -1 && fileTime(path_) == file_time_ && fs::file_size(path_, ec) == file_size_;
  impl->bag = openBag(path_, nullptr, unchanged);
  try {
    const ros::Time t0 = clampedRosTime(start), t1 = clampedRosTime(end);
    impl->view = std::make_unique<rosbag::View>(*impl->bag, rosbag::TopicQuery(names), t0, t1);
    impl->total = impl->view->size();
    if (t0 > ros::TIME_MIN) {  // Record::index counts from the start of the bag
      for (const auto& name : names) {
        rosbag::View before(*impl->bag, rosbag::TopicQuery(name), ros::TIME_MIN, t0 - ros::Duration(0, 1));
        impl->next_index[name] = before.size();
      }
    }
  } catch (...) {
    detail::rethrowAsError(path_, "");
  }
  return LogStream(std::move(impl));
}

}  // namespace adit::io
