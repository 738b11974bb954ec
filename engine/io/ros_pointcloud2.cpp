#include "engine/io/ros_pointcloud2.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>

#include "engine/core/error.hpp"
#include "engine/io/ros_time.hpp"

namespace adit::io::detail {
namespace {

using sensor_msgs::PointField;

core::Error bad(const std::string& reason) { return core::Error("", "", reason); }

constexpr double kMaxFloat = std::numeric_limits<float>::max();
/// [s] Per-point times further from the header stamp than this are not a scan's (a sweep
/// lasts a fraction of a second): refused before they reach a stamp or a float.
constexpr double kMaxPointTime = 1e6;

std::size_t sizeOf(std::uint8_t datatype) {
  switch (datatype) {
    case PointField::INT8:
    case PointField::UINT8: return 1;
    case PointField::INT16:
    case PointField::UINT16: return 2;
    case PointField::INT32:
    case PointField::UINT32:
    case PointField::FLOAT32: return 4;
    case PointField::FLOAT64: return 8;
  }
  return 0;
}

template <class T>
double load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

/// One field of the point record, read as double whatever its datatype.
struct Field {
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;

  double read(const std::uint8_t* point) const {
    const std::uint8_t* p = point + offset;
    switch (datatype) {
      case PointField::INT8: return load<std::int8_t>(p);
      case PointField::UINT8: return load<std::uint8_t>(p);
      case PointField::INT16: return load<std::int16_t>(p);
      case PointField::UINT16: return load<std::uint16_t>(p);
      case PointField::INT32: return load<std::int32_t>(p);
      case PointField::UINT32: return load<std::uint32_t>(p);
      case PointField::FLOAT32: return load<float>(p);
      default: return load<double>(p);
    }
  }
};

std::string fieldNames(const sensor_msgs::PointCloud2& msg) {
  std::string s;
  for (const auto& f : msg.fields) s += (s.empty() ? "" : " ") + f.name;
  return s.empty() ? "none" : s;
}

/// The field called `name`, checked against point_step; nullopt if absent.
std::optional<Field> findField(const sensor_msgs::PointCloud2& msg, const std::string& name) {
  for (const auto& f : msg.fields) {
    if (f.name != name) continue;
    const std::size_t size = sizeOf(f.datatype);
    if (size == 0) {
      throw bad("PointCloud2 field '" + name + "' has unknown datatype " + std::to_string(f.datatype));
    }
    if (f.offset + size > msg.point_step) {
      throw bad("PointCloud2 field '" + name + "' (offset " + std::to_string(f.offset) + ", " + std::to_string(size) +
                " bytes) lies outside point_step " + std::to_string(msg.point_step));
    }
    return Field{f.offset, f.datatype};  // count > 1: the first element is used
  }
  return std::nullopt;
}

Field requireField(const sensor_msgs::PointCloud2& msg, const std::string& name) {
  const auto f = findField(msg, name);
  if (!f) throw bad("PointCloud2 has no '" + name + "' field (fields: " + fieldNames(msg) + ")");
  return *f;
}

void checkSizes(const sensor_msgs::PointCloud2& msg) {
  if (msg.is_bigendian) throw bad("PointCloud2 is big-endian (is_bigendian = true), which Adit does not read");
  if (msg.width == 0 || msg.height == 0) return;
  if (msg.point_step == 0) throw bad("PointCloud2 has point_step 0");
  if (std::uint64_t{msg.width} * msg.point_step > msg.row_step) {
    throw bad("PointCloud2 row_step " + std::to_string(msg.row_step) + " is smaller than width " +
              std::to_string(msg.width) + " x point_step " + std::to_string(msg.point_step));
  }
  const std::uint64_t need = std::uint64_t{msg.row_step} * msg.height;
  if (msg.data.size() < need) {
    throw bad("PointCloud2 data holds " + std::to_string(msg.data.size()) + " bytes, header says " +
              std::to_string(need) + " (row_step " + std::to_string(msg.row_step) + " x height " +
              std::to_string(msg.height) + ")");
  }
}

}  // namespace

core::LidarScan fromRos(const sensor_msgs::PointCloud2& msg) {
  checkSizes(msg);
  const Field fx = requireField(msg, "x"), fy = requireField(msg, "y"), fz = requireField(msg, "z");
  const auto intensity = findField(msg, "intensity");
  const auto ring = findField(msg, "ring");
  std::optional<Field> time;
  core::LidarScan scan;
  if ((time = findField(msg, "t"))) {
    scan.layout = core::LidarLayout::Ouster;
  } else if ((time = findField(msg, "time"))) {
    scan.layout = core::LidarLayout::Velodyne;
  } else if ((time = findField(msg, "timestamp"))) {
    scan.layout = core::LidarLayout::TimestampF64;
  }
  const double time_scale = scan.layout == core::LidarLayout::Ouster ? 1e-9 : 1.0;
  scan.frame_id = cleanFrame(msg.header.frame_id);
  scan.height = msg.height;
  scan.width = msg.width;

  std::vector<double> times;  // raw per-point times [s] (scaled, not yet normalised)
  scan.points.reserve(std::size_t{msg.width} * msg.height);
  times.reserve(std::size_t{msg.width} * msg.height);
  const std::uint32_t rows = msg.width == 0 ? 0 : msg.height;  // no points: data may be empty
  for (std::uint32_t row = 0; row < rows; ++row) {
    const std::uint8_t* row_data = msg.data.data() + std::size_t{row} * msg.row_step;
    for (std::uint32_t col = 0; col < msg.width; ++col) {
      const std::uint8_t* p = row_data + std::size_t{col} * msg.point_step;
      const Eigen::Vector3d xyz(fx.read(p), fy.read(p), fz.read(p));
      const double t = time ? time->read(p) * time_scale : 0.0;
      // A coordinate beyond a float's range (a float64 field) would not survive the cast either.
      if (!xyz.allFinite() || !std::isfinite(t) || xyz.isZero(0.0) || xyz.cwiseAbs().maxCoeff() > kMaxFloat) {
        ++scan.dropped_non_finite;
        continue;
      }
      core::LidarPoint point;
      point.position = xyz.cast<float>();
      const double i = intensity ? intensity->read(p) : 0.0;
      point.intensity = std::isfinite(i) && std::abs(i) <= kMaxFloat ? static_cast<float>(i) : 0.f;
      const double r = ring ? ring->read(p) : (msg.height > 1 ? row : 0);
      point.ring = static_cast<std::uint16_t>(std::clamp(std::isfinite(r) ? r : 0.0, 0.0, 65535.0));
      scan.points.push_back(point);
      times.push_back(t);
    }
  }

  const double header_s = msg.header.stamp.toSec();
  double earliest = 0;  // [s] relative to the header stamp
  if (!times.empty()) {
    earliest = *std::min_element(times.begin(), times.end());
    // "timestamp" may be absolute (closer to the header stamp than to 0) or relative.
    const bool absolute =
        scan.layout == core::LidarLayout::TimestampF64 && std::abs(earliest - header_s) < std::abs(earliest);
    if (absolute) {
      for (double& t : times) t -= header_s;
      earliest -= header_s;
    }
    const double latest = *std::max_element(times.begin(), times.end());
    if (std::abs(earliest) > kMaxPointTime || std::abs(latest) > kMaxPointTime) {
      char range[160];
      std::snprintf(range, sizeof range, "from %.9g to %.9g s from its header stamp; a scan's points lie within %g s",
                    earliest, latest, kMaxPointTime);
      throw bad(std::string("PointCloud2 has per-point times ") + range);
    }
  }
  const core::Duration shift = core::Duration::fromSeconds(earliest);
  scan.stamp = fromRos(msg.header.stamp) + shift;
  const double shift_s = shift.seconds();
  for (std::size_t k = 0; k < scan.points.size(); ++k) {
    scan.points[k].time_offset = static_cast<float>(std::max(0.0, times[k] - shift_s));
  }
  return scan;
}

namespace {

struct OutField {
  const char* name;
  std::uint32_t offset;
  std::uint8_t datatype;
};

struct LayoutSpec {
  std::vector<OutField> fields;
  std::uint32_t point_step;
};

const LayoutSpec& specOf(CloudFieldLayout layout) {
  static const LayoutSpec ouster{// as ouster_ros publishes os_cloud_node/points
                                 {{"x", 0, PointField::FLOAT32},
                                  {"y", 4, PointField::FLOAT32},
                                  {"z", 8, PointField::FLOAT32},
                                  {"intensity", 16, PointField::FLOAT32},
                                  {"t", 20, PointField::UINT32},
                                  {"reflectivity", 24, PointField::UINT16},
                                  {"ring", 26, PointField::UINT16},
                                  {"ambient", 28, PointField::UINT16},
                                  {"range", 32, PointField::UINT32}},
                                 48};
  static const LayoutSpec velodyne{// velodyne_pointcloud's PointXYZIRT, packed
                                   {{"x", 0, PointField::FLOAT32},
                                    {"y", 4, PointField::FLOAT32},
                                    {"z", 8, PointField::FLOAT32},
                                    {"intensity", 12, PointField::FLOAT32},
                                    {"ring", 16, PointField::UINT16},
                                    {"time", 18, PointField::FLOAT32}},
                                   22};
  static const LayoutSpec timestamp{// Hesai style
                                    {{"x", 0, PointField::FLOAT32},
                                     {"y", 4, PointField::FLOAT32},
                                     {"z", 8, PointField::FLOAT32},
                                     {"intensity", 12, PointField::FLOAT32},
                                     {"timestamp", 16, PointField::FLOAT64},
                                     {"ring", 24, PointField::UINT16}},
                                    32};
  switch (layout) {
    case CloudFieldLayout::Ouster: return ouster;
    case CloudFieldLayout::Velodyne: return velodyne;
    case CloudFieldLayout::TimestampF64: break;
  }
  return timestamp;
}

template <class T>
void store(std::uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

}  // namespace

sensor_msgs::PointCloud2 toRos(const core::LidarScan& scan, CloudFieldLayout layout) {
  const LayoutSpec& spec = specOf(layout);
  const std::uint32_t step = spec.point_step;
  sensor_msgs::PointCloud2 msg;
  // The header stamp is the scan start, moved back if a point has a negative offset
  // (layouts such as Ouster's cannot encode times before the header stamp).
  float base = 0.f;
  for (const auto& p : scan.points) base = std::min(base, p.time_offset);
  msg.header.stamp = toRos(scan.stamp + core::Duration::fromSeconds(base));
  msg.header.frame_id = scan.frame_id;
  const std::size_t n = scan.points.size();
  const bool organised = scan.height >= 1 && std::size_t{scan.height} * scan.width == n && n > 0;
  msg.height = organised ? scan.height : 1;
  msg.width = organised ? scan.width : static_cast<std::uint32_t>(n);
  for (const auto& f : spec.fields) {
    sensor_msgs::PointField pf;
    pf.name = f.name;
    pf.offset = f.offset;
    pf.datatype = f.datatype;
    pf.count = 1;
    msg.fields.push_back(pf);
  }
  msg.is_bigendian = false;
  msg.point_step = step;
  msg.row_step = step * msg.width;
  msg.data.assign(n * step, 0);
  msg.is_dense = true;
  const double header_s = msg.header.stamp.toSec();
  for (std::size_t k = 0; k < n; ++k) {
    const core::LidarPoint& pt = scan.points[k];
    std::uint8_t* p = msg.data.data() + k * step;
    store(p + 0, pt.position.x());
    store(p + 4, pt.position.y());
    store(p + 8, pt.position.z());
    if (!pt.position.allFinite()) msg.is_dense = false;
    const double offset = static_cast<double>(pt.time_offset) - base;  // >= 0 [s] since the header stamp
    switch (layout) {
      case CloudFieldLayout::Ouster:
        store(p + 16, pt.intensity);
        if (!(offset * 1e9 <= std::numeric_limits<std::uint32_t>::max())) {  // also catches NaN
          throw bad("point time offset " + std::to_string(offset) + " s does not fit Ouster's t field (uint32 ns)");
        }
        store(p + 20, static_cast<std::uint32_t>(std::llround(offset * 1e9)));
        store(p + 26, pt.ring);
        if (pt.position.allFinite()) {
          store(p + 32, static_cast<std::uint32_t>(std::llround(pt.position.cast<double>().norm() * 1000.0)));
        }
        break;
      case CloudFieldLayout::Velodyne:
        store(p + 12, pt.intensity);
        store(p + 16, pt.ring);
        store(p + 18, static_cast<float>(offset));
        break;
      case CloudFieldLayout::TimestampF64:
        store(p + 12, pt.intensity);
        store(p + 16, header_s + offset);
        store(p + 24, pt.ring);
        break;
    }
  }
  return msg;
}

}  // namespace adit::io::detail
