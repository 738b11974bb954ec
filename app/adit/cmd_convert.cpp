// `adit convert IN OUT`: between trajectory formats (TUM, KITTI), between point cloud
// formats (PCD ASCII/binary/compressed, PLY ASCII/binary), and map_server maps (re-save
// in another mode). The kind of file is told by the extensions.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"

namespace adit::cli {
namespace {

enum class FileKind { Trajectory, Cloud, Map, Unknown };

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

FileKind kindOf(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".tum" || ext == ".txt" || ext == ".kitti") return FileKind::Trajectory;
  if (ext == ".pcd" || ext == ".ply") return FileKind::Cloud;
  if (ext == ".yaml" || ext == ".yml") return FileKind::Map;
  return FileKind::Unknown;
}

const char* nameOf(FileKind k) {
  switch (k) {
    case FileKind::Trajectory: return "trajectory";
    case FileKind::Cloud: return "point cloud";
    case FileKind::Map: return "grid map";
    case FileKind::Unknown: break;
  }
  return "unknown";
}

struct ConvertOptions {
  std::string in, out;
  std::string encoding = "binary";
  std::string in_times, out_times;
  double period = 0.1;
  std::string mode = "trinary";
};

io::CloudEncoding encodingOf(const std::string& e) {
  if (e == "ascii") return io::CloudEncoding::Ascii;
  if (e == "compressed") return io::CloudEncoding::BinaryCompressed;
  return io::CloudEncoding::Binary;
}

io::MapMode mapModeOf(const std::string& m) {
  if (m == "scale") return io::MapMode::Scale;
  if (m == "raw") return io::MapMode::Raw;
  return io::MapMode::Trinary;
}

void convert(const ConvertOptions& o, Streams io) {
  const FileKind from = kindOf(o.in), to = kindOf(o.out);
  if (from == FileKind::Unknown)
    throw CLI::ValidationError(
        "IN", "cannot tell the kind of '" + o.in + "' from its extension (.tum .txt .kitti .pcd .ply .yaml)");
  if (to == FileKind::Unknown)
    throw CLI::ValidationError(
        "OUT", "cannot tell the kind of '" + o.out + "' from its extension (.tum .txt .kitti .pcd .ply .yaml)");
  if (from != to)
    throw CLI::ValidationError("OUT", std::string("cannot convert a ") + nameOf(from) + " into a " + nameOf(to));

  switch (from) {
    case FileKind::Trajectory: {
      const bool kittiIn = io::trajectoryFormatOf(o.in) == io::TrajectoryFormat::Kitti;
      const core::Trajectory t = kittiIn ? io::readKitti(o.in, o.in_times, o.period) : io::readTum(o.in);
      if (lowerExtension(o.out) == ".kitti")
        io::writeKitti(o.out, t, o.out_times);
      else
        io::writeTum(o.out, t);
      io.out << "converted " << t.size() << " poses (" << t.length() << " m) from " << o.in << " to " << o.out << "\n";
      break;
    }
    case FileKind::Cloud: {
      std::size_t dropped = 0;
      const core::PointCloud c = io::readPointCloud(o.in, &dropped);
      io::writePointCloud(o.out, c, encodingOf(o.encoding));
      io.out << "converted " << c.size() << " points" << (c.hasIntensity() ? " with intensity" : "") << " from " << o.in
             << " to " << o.out;
      if (dropped) io.out << " (" << dropped << " non-finite points dropped)";
      io.out << "\n";
      break;
    }
    case FileKind::Map: {
      const io::LoadedMap m = io::readGridMap(o.in);
      io::MapWriteOptions w;
      w.mode = mapModeOf(o.mode);
      w.occupied_thresh = m.meta.occupied_thresh;
      w.free_thresh = m.meta.free_thresh;
      io::writeGridMap(o.out, m.map, w);
      io.out << "converted a " << m.map.width << " x " << m.map.height << " map at " << m.map.resolution << " m from "
             << o.in << " to " << o.out << " (" << io::toString(w.mode) << ")\n";
      break;
    }
    case FileKind::Unknown: break;
  }
}

}  // namespace

void addConvertCommand(CLI::App& app, Streams io) {
  auto* cmd =
      app.add_subcommand("convert", "Convert trajectories (TUM <-> KITTI), point clouds (PCD <-> PLY) and grid maps");
  auto o = std::make_shared<ConvertOptions>();
  cmd->add_option("IN", o->in, "Input file (.tum .txt .kitti .pcd .ply .yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("OUT", o->out, "Output file; its extension selects the format")->required();
  cmd->add_option("--encoding", o->encoding, "Point cloud encoding")
      ->check(CLI::IsMember({"binary", "ascii", "compressed"}))
      ->capture_default_str();
  cmd->add_option("--times", o->out_times, "KITTI output: also write the stamps to this times file");
  cmd->add_option("--in-times", o->in_times, "KITTI input: stamps from this times file")->check(CLI::ExistingFile);
  cmd->add_option("--period", o->period, "KITTI input without times file: seconds between poses")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--mode", o->mode, "Grid map output mode")
      ->check(CLI::IsMember({"trinary", "scale", "raw"}))
      ->capture_default_str();
  cmd->callback([o, io] { convert(*o, io); });
}

}  // namespace adit::cli
