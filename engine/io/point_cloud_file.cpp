#include "engine/io/point_cloud_file.hpp"

#include <fmt/format.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/ply_write.hpp"

namespace adit::io {
namespace {

enum class Kind { Pcd, Ply };

Kind kindOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pcd") return Kind::Pcd;
  if (ext == ".ply") return Kind::Ply;
  throw core::Error(path, "", "unknown point cloud extension '" + ext + "' (expected .pcd or .ply)");
}

// Reads one numeric field of a PCLPointCloud2 as double, whatever its stored type.
class FieldReader {
 public:
  explicit FieldReader(const pcl::PCLPointField& f) : offset_(f.offset), type_(f.datatype) {}

  double at(const std::uint8_t* point) const {
    const std::uint8_t* p = point + offset_;
    switch (type_) {
      case pcl::PCLPointField::INT8: return load<std::int8_t>(p);
      case pcl::PCLPointField::UINT8: return load<std::uint8_t>(p);
      case pcl::PCLPointField::INT16: return load<std::int16_t>(p);
      case pcl::PCLPointField::UINT16: return load<std::uint16_t>(p);
      case pcl::PCLPointField::INT32: return load<std::int32_t>(p);
      case pcl::PCLPointField::UINT32: return load<std::uint32_t>(p);
      case pcl::PCLPointField::INT64: return static_cast<double>(load<std::int64_t>(p));
      case pcl::PCLPointField::UINT64: return static_cast<double>(load<std::uint64_t>(p));
      case pcl::PCLPointField::FLOAT32: return load<float>(p);
      case pcl::PCLPointField::FLOAT64: return load<double>(p);
      default: return std::nan("");
    }
  }

  static bool numeric(std::uint8_t t) {
    return t >= pcl::PCLPointField::INT8 && t <= pcl::PCLPointField::FLOAT64 && t != pcl::PCLPointField::BOOL;
  }

 private:
  template <class T>
  static double load(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  }
  std::uint32_t offset_;
  std::uint8_t type_;
};

std::optional<FieldReader> field(const std::string& path, const pcl::PCLPointCloud2& c,
                                 std::initializer_list<const char*> names) {
  for (const char* name : names) {
    for (const auto& f : c.fields) {
      if (f.name != name) continue;
      if (!FieldReader::numeric(f.datatype) || f.count < 1)
        throw core::Error(path, std::string("field '") + name + "'", "has a type that is not a number");
      return FieldReader(f);
    }
  }
  return std::nullopt;
}

pcl::PCLPointCloud2 toBlob(const core::PointCloud& cloud) {
  const bool withI = cloud.hasIntensity();
  pcl::PCLPointCloud2 blob;
  const char* names[] = {"x", "y", "z", "intensity"};
  for (std::uint32_t i = 0; i < (withI ? 4u : 3u); ++i) {
    pcl::PCLPointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    blob.fields.push_back(f);
  }
  blob.point_step = withI ? 16 : 12;
  blob.width = static_cast<std::uint32_t>(cloud.size());
  blob.height = 1;
  blob.row_step = blob.point_step * blob.width;
  blob.is_dense = true;
  blob.is_bigendian = false;
  blob.data.resize(static_cast<std::size_t>(blob.row_step));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::uint8_t* p = blob.data.data() + i * blob.point_step;
    std::memcpy(p, cloud.points[i].data(), 12);
    if (withI) std::memcpy(p + 12, &cloud.intensity[i], 4);
    if (!std::isfinite(cloud.points[i].x()) || !std::isfinite(cloud.points[i].y()) ||
        !std::isfinite(cloud.points[i].z()))
      blob.is_dense = false;
  }
  return blob;
}

int writePcd(CloudEncoding enc, const std::string& tmp, const pcl::PCLPointCloud2& blob) {
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  pcl::PCDWriter w;
  if (enc == CloudEncoding::Ascii) return w.writeASCII(tmp, blob, origin, orientation, 9);
  if (enc == CloudEncoding::Binary) return w.writeBinary(tmp, blob, origin, orientation);
  return w.writeBinaryCompressed(tmp, blob, origin, orientation);
}

// What a PCD header announces, checked before PCL reads it (PCL's own header reader already
// allocates the whole cloud): the data of a binary file must be in the file, an ASCII file
// needs at least two bytes a point, and the cloud (PCL's buffer and ours) must fit in this
// machine's memory. A header this cannot read is left to PCL to reject.
void checkAnnouncedSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t points = 0, width = 0, height = 1, step = 0, dataStart = 0;
  std::vector<std::uint64_t> sizes, counts;
  std::string line, data;
  while (data.empty() && std::getline(in, line) && dataStart < (1u << 16)) {
    dataStart += line.size() + 1;
    std::istringstream words(line);
    std::string key;
    words >> key;
    std::uint64_t v = 0;
    if (key == "SIZE" || key == "COUNT")
      for (auto& list = key == "SIZE" ? sizes : counts; words >> v;) list.push_back(v);
    else if (key == "WIDTH")
      words >> width;
    else if (key == "HEIGHT")
      words >> height;
    else if (key == "POINTS")
      words >> points;
    else if (key == "DATA")
      words >> data;
  }
  if (data.empty() || sizes.empty()) return;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::uint64_t count = i < counts.size() ? counts[i] : 1;
    if (sizes[i] > 64 || count > (1u << 20)) return;  // not a header this can read: PCL rejects it
    step += sizes[i] * count;
  }
  constexpr std::uint64_t kMaxPoints = std::uint64_t(1) << 40;  // also keeps the products below from overflowing
  if (points > kMaxPoints || static_cast<long double>(width) * height > kMaxPoints)
    throw core::Error(
        path, "header",
        fmt::format("announces {} points ({} x {}), more than any cloud Adit reads", points, width, height));
  const std::uint64_t n = std::max(points, width * height);
  if (step == 0) return;
  std::error_code ec;
  const std::uint64_t fileBytes = std::filesystem::file_size(path, ec);
  const std::uint64_t bytes = n * step;
  const auto gib = [](std::uint64_t b) { return static_cast<double>(b) / (1024.0 * 1024 * 1024); };
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const std::uint64_t memory = pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * page : 0;
  const std::uint64_t need = bytes + n * 4 * sizeof(float);  // PCL's buffer + our points and intensity
  if (memory && need > memory)
    throw core::Error(path, "header",
                      fmt::format("announces {} points ({:.1f} GiB to read), more than this machine's {:.1f} GiB of "
                                  "memory",
                                  n, gib(need), gib(memory)));
  if (data == "binary" && dataStart + bytes > fileBytes)
    throw core::Error(path, "header",
                      fmt::format("announces {} points ({} bytes of binary data) but the file holds {} bytes after "
                                  "its header (cut off?)",
                                  n, bytes, fileBytes > dataStart ? fileBytes - dataStart : 0));
  if (data == "ascii" && n > fileBytes / 2)
    throw core::Error(path, "header",
                      fmt::format("announces {} points, more than an ASCII file of {} bytes can hold", n, fileBytes));
}

}  // namespace

core::PointCloud readPointCloud(const std::string& path, std::size_t* droppedNonFinite) {
  const Kind kind = kindOf(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::Error(path, "", "no such file");
  if (std::filesystem::file_size(path, ec) == 0) throw core::Error(path, "", "the file is empty");

  pcl::PCLPointCloud2 blob;
  int rc = 0;
  try {
    if (kind == Kind::Pcd) {
      // PCL 1.13's PCDReader::read dereferences the first field unchecked: a file whose
      // header has no FIELDS (any non-PCD file) crashes it, so look at the header first.
      checkAnnouncedSize(path);
      pcl::PCDReader reader;
      Eigen::Vector4f origin;
      Eigen::Quaternionf orientation;
      int version = 0, dataType = 0;
      unsigned int dataStart = 0;
      rc = reader.readHeader(path, blob, origin, orientation, version, dataType, dataStart);
      if (rc >= 0 && blob.fields.empty())
        throw core::Error(path, "", "PCL cannot parse it as PCD (the header has no FIELDS)");
      if (rc >= 0) rc = reader.read(path, blob);
    } else {
      pcl::PLYReader reader;
      rc = reader.read(path, blob);
    }
  } catch (const core::Error&) {
    throw;
  } catch (const std::exception& e) {
    throw core::Error(path, "", std::string("PCL cannot parse it: ") + e.what());
  }
  if (rc < 0)
    throw core::Error(path, "",
                      std::string("PCL cannot parse it as ") + (kind == Kind::Pcd ? "PCD" : "PLY") + " (error " +
                          std::to_string(rc) + ")");

  const auto x = field(path, blob, {"x"}), y = field(path, blob, {"y"}), z = field(path, blob, {"z"});
  if (!x || !y || !z) throw core::Error(path, "", "the cloud has no x / y / z fields");
  const auto intensity = field(path, blob, {"intensity", "scalar_intensity"});

  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  if (blob.data.size() < n * blob.point_step)
    throw core::Error(path, "", "PCL returned less data than the header announces");
  core::PointCloud cloud;
  cloud.points.reserve(n);
  if (intensity) cloud.intensity.reserve(n);
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = blob.data.data() + i * blob.point_step;
    const Eigen::Vector3f v(static_cast<float>(x->at(p)), static_cast<float>(y->at(p)), static_cast<float>(z->at(p)));
    const float inten = intensity ? static_cast<float>(intensity->at(p)) : 0.0f;
    if (!v.allFinite() || !std::isfinite(inten)) {
      ++dropped;
      continue;
    }
    cloud.points.push_back(v);
    if (intensity) cloud.intensity.push_back(inten);
  }
  if (droppedNonFinite) *droppedNonFinite = dropped;
  return cloud;
}

void writePointCloud(const std::string& path, const core::PointCloud& cloud, CloudEncoding enc) {
  const Kind kind = kindOf(path);
  if (cloud.hasIntensity() && cloud.intensity.size() != cloud.size())
    throw core::Error(path, "",
                      "the cloud has " + std::to_string(cloud.size()) + " points but " +
                          std::to_string(cloud.intensity.size()) + " intensities");
  if (kind == Kind::Ply && enc == CloudEncoding::BinaryCompressed)
    throw core::Error(path, "", "PLY has no binary_compressed encoding (use Binary or Ascii)");
  if (kind == Kind::Ply) {
    core::writeFileAtomic(path, [&](std::ostream& out) { writePly(out, cloud, enc == CloudEncoding::Binary); });
    return;
  }
  const pcl::PCLPointCloud2 blob = toBlob(cloud);
  core::writeViaTempPath(path, [&](const std::string& tmp) {
    int rc = 0;
    try {
      rc = writePcd(enc, tmp, blob);
    } catch (const std::exception& e) {
      throw core::Error(path, "", std::string("PCL failed to write the cloud: ") + e.what());
    }
    if (rc < 0) throw core::Error(path, "", "PCL failed to write the cloud (error " + std::to_string(rc) + ")");
  });
}

}  // namespace adit::io
