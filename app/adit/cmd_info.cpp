// `adit info LOG`: what is in a ROS1 bag and what Adit recognises on each topic, like
// `rosbag info` plus a line per topic saying how Adit will use it.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/core/stamp.hpp"
#include "engine/io/bag_reader.hpp"

namespace adit::cli {
namespace {

std::string humanSize(std::uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 4) {
    v /= 1024.0;
    ++u;
  }
  return u == 0 ? fmt::format("{:.0f} {}", v, units[u]) : fmt::format("{:.1f} {}", v, units[u]);
}

void printText(const io::LogReader& log, std::ostream& out) {
  const double duration = (log.endTime() - log.startTime()).seconds();
  out << "path:        " << log.path() << "\n";
  out << "duration:    " << std::fixed << std::setprecision(3) << duration << " s\n";
  out << "start:       " << core::formatSeconds(log.startTime(), 6) << "\n";
  out << "end:         " << core::formatSeconds(log.endTime(), 6) << "\n";
  out << "size:        " << humanSize(log.fileSize()) << "\n";
  out << "messages:    " << log.messageCount() << "\n";
  out << "compression: " << log.compression() << "\n";
  out << "topics:\n";
  std::size_t nameWidth = 5, typeWidth = 4;
  for (const auto& t : log.topics()) {
    nameWidth = std::max(nameWidth, t.name.size());
    typeWidth = std::max(typeWidth, t.type.size());
  }
  for (const auto& t : log.topics()) {
    const std::string rate = fmt::format("{:8.2f} Hz", t.rate_hz);
    out << "  " << std::left << std::setw(static_cast<int>(nameWidth)) << t.name << "  "
        << std::setw(static_cast<int>(typeWidth)) << t.type << std::right << std::setw(9) << t.count << " msgs " << rate
        << std::setw(10) << std::setprecision(2) << (t.last - t.first).seconds() << " s\n";
    out << "  " << std::string(nameWidth, ' ') << "  -> "
        << (t.kind == io::MessageKind::Other ? std::string("not used by Adit") : t.details) << "\n";
  }
}

void printJson(const io::LogReader& log, std::ostream& out) {
  nlohmann::json j;
  j["path"] = log.path();
  j["start"] = log.startTime().seconds();
  j["end"] = log.endTime().seconds();
  j["duration"] = (log.endTime() - log.startTime()).seconds();
  j["size_bytes"] = log.fileSize();
  j["messages"] = log.messageCount();
  j["compression"] = log.compression();
  for (const auto& t : log.topics()) {
    j["topics"].push_back({{"name", t.name},
                           {"type", t.type},
                           {"kind", io::toString(t.kind)},
                           {"count", t.count},
                           {"rate_hz", t.rate_hz},
                           {"duration", (t.last - t.first).seconds()},
                           {"frame_id", t.frame_id},
                           {"details", t.details}});
  }
  out << j.dump(2) << "\n";
}

}  // namespace

void addInfoCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("info", "Show the topics of a ROS1 bag and what Adit recognises on each");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("LOG", *path, "ROS1 bag file")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  cmd->callback([=] {
    const io::LogReader log(*path);
    if (*json)
      printJson(log, io.out);
    else
      printText(log, io.out);
  });
}

}  // namespace adit::cli
