#include "engine/io/ros_wire.hpp"

#include <cstring>
#include <string>

namespace adit::io::detail {
namespace {

// A cursor over the message's bytes that checks every length before it is used.
class Wire {
 public:
  Wire(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  void skip(std::size_t n, const char* field) {
    if (n > size_ - pos_) {
      throw WireError(std::string("the message ends inside field '") + field + "' (" + std::to_string(n) +
                      " bytes needed, " + std::to_string(size_ - pos_) + " remain)");
    }
    pos_ += n;
  }
  std::uint32_t u32(const char* field) {
    const std::size_t at = pos_;
    skip(4, field);
    std::uint32_t v = 0;
    std::memcpy(&v, data_ + at, 4);  // little-endian hosts only, as roscpp
    return v;
  }
  /// The length of an array (or string) of elements of `element` bytes each (at least that
  /// many when `exact` is false: structs holding strings).
  std::uint32_t length(const char* field, std::size_t element, bool exact = true) {
    const std::uint32_t n = u32(field);
    if (std::uint64_t{n} * element > size_ - pos_) {
      const std::string each =
          (exact ? "" : "at least ") + std::to_string(element) + (element == 1 ? " byte" : " bytes");
      throw WireError(std::string("field '") + field + "' says " + std::to_string(n) + " elements of " + each +
                      ", but " + std::to_string(size_ - pos_) + " bytes remain");
    }
    return n;
  }
  void string(const char* field) { skip(length(field, 1), field); }
  void fixedArray(const char* field, std::size_t element) {
    skip(std::size_t{length(field, element)} * element, field);
  }

  void header() {
    skip(4 + 8, "header.stamp");
    string("header.frame_id");
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

constexpr std::size_t kF64 = 8, kF32 = 4;

void pointCloud2(Wire& w) {
  w.header();
  w.skip(8, "height, width");
  const std::uint32_t fields = w.length("fields", 4 + 4 + 1 + 4, false);
  for (std::uint32_t i = 0; i < fields; ++i) {
    w.string("fields.name");
    w.skip(4 + 1 + 4, "fields.offset, datatype, count");
  }
  w.skip(1 + 4 + 4, "is_bigendian, point_step, row_step");
  w.fixedArray("data", 1);
  w.skip(1, "is_dense");
}

void imu(Wire& w) {
  w.header();
  w.skip((4 + 9 + 3 + 9 + 3 + 9) * kF64, "orientation .. linear_acceleration_covariance");
}

void laserScan(Wire& w) {
  w.header();
  w.skip(7 * kF32, "angle_min .. range_max");
  w.fixedArray("ranges", kF32);
  w.fixedArray("intensities", kF32);
}

void odometry(Wire& w) {
  w.header();
  w.string("child_frame_id");
  w.skip((7 + 36 + 6 + 36) * kF64, "pose, twist");
}

void tf(Wire& w) {
  const std::uint32_t n = w.length("transforms", 4 + 8 + 4 + 4 + 7 * kF64, false);
  for (std::uint32_t i = 0; i < n; ++i) {
    w.header();
    w.string("transforms.child_frame_id");
    w.skip(7 * kF64, "transforms.transform");
  }
}

void jointState(Wire& w) {
  w.header();
  const std::uint32_t names = w.length("name", 4, false);
  for (std::uint32_t i = 0; i < names; ++i) w.string("name");
  w.fixedArray("position", kF64);
  w.fixedArray("velocity", kF64);
  w.fixedArray("effort", kF64);
}

}  // namespace

void checkWire(MessageKind kind, const std::uint8_t* data, std::size_t size) {
  Wire w(data, size);
  switch (kind) {
    case MessageKind::PointCloud2: return pointCloud2(w);
    case MessageKind::Imu: return imu(w);
    case MessageKind::LaserScan: return laserScan(w);
    case MessageKind::Odometry: return odometry(w);
    case MessageKind::Tf: return tf(w);
    case MessageKind::JointState: return jointState(w);
    case MessageKind::String: return w.string("data");
    case MessageKind::Other: return;
  }
}

}  // namespace adit::io::detail
