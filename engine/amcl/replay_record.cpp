#include "engine/amcl/replay_record.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ostream>

#include "engine/amcl/particle_set.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::amcl {
namespace {

const char kMagic[8] = {'A', 'D', 'I', 'T', 'R', 'P', 'L', '1'};

template <class T>
void put(std::ostream& out, T v) {
  static_assert(std::is_arithmetic<T>::value, "numbers only");
  out.write(reinterpret_cast<const char*>(&v), sizeof v);  // little endian: the only targets we build for
}

/// Reads numbers from the file's bytes, refusing to run past the end.
class Cursor {
 public:
  Cursor(const std::string& bytes, const std::string& path) : b_(bytes), path_(path) {}
  template <class T>
  T get(const std::string& record) {
    need(sizeof(T), record);
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  void need(std::size_t n, const std::string& record) const {
    if (b_.size() - at_ < n)
      throw core::Error(path_, record, fmt::format("the file ends {} bytes early (cut off?)", n - (b_.size() - at_)));
  }
  std::size_t left() const { return b_.size() - at_; }

 private:
  const std::string& b_;
  const std::string& path_;
  std::size_t at_ = 0;
};

/// n indices spread evenly over [0, size).
template <class F>
void evenly(std::size_t size, std::size_t n, F f) {
  if (size <= n) {
    for (std::size_t i = 0; i < size; ++i) f(i);
    return;
  }
  for (std::size_t k = 0; k < n; ++k) f(k * size / n);
}

}  // namespace

bool ReplayRecorder::due(core::Stamp t, bool force) const {
  if (p_.rate_hz <= 0) return false;
  return frames_.empty() || force || t >= next_;
}

void ReplayRecorder::add(core::Stamp t, const core::Pose2& estimate, const std::vector<Particle>& particles,
                         const std::vector<Eigen::Vector2d>& scanInBody) {
  ReplayFrame f;
  f.stamp = t;
  f.pose = estimate;
  evenly(particles.size(), static_cast<std::size_t>(p_.max_particles), [&](std::size_t i) {
    const Particle& q = particles[i];
    f.particles.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.yaw));
  });
  evenly(scanInBody.size(), static_cast<std::size_t>(p_.max_scan_points),
         [&](std::size_t i) { f.scan.push_back(scanInBody[i].cast<float>()); });
  frames_.push_back(std::move(f));
  // On a fixed grid of times from the first frame, so scan times that miss the grid by a
  // little do not stretch the interval, and a frame forced by an event does not shift it.
  const core::Duration period = core::Duration::fromSeconds(1.0 / std::max(p_.rate_hz, 1e-9));
  if (frames_.size() == 1) next_ = t;
  while (next_ <= t) next_ = next_ + period;
}

void writeReplay(const std::string& path, const std::vector<ReplayFrame>& frames) {
  core::writeFileAtomic(path, [&](std::ostream& out) {
    out.write(kMagic, sizeof kMagic);
    put(out, static_cast<std::uint32_t>(frames.size()));
    for (const ReplayFrame& f : frames) {
      put(out, f.stamp.ns);
      put(out, f.pose.x), put(out, f.pose.y), put(out, f.pose.yaw);
      put(out, static_cast<std::uint32_t>(f.particles.size()));
      put(out, static_cast<std::uint32_t>(f.scan.size()));
      for (const auto& p : f.particles) put(out, p.x()), put(out, p.y()), put(out, p.z());
      for (const auto& s : f.scan) put(out, s.x()), put(out, s.y());
    }
  });
}

std::vector<ReplayFrame> readReplay(const std::string& path) {
  const std::string bytes = core::readFile(path);
  Cursor c(bytes, path);
  c.need(sizeof kMagic, "header");
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw core::Error(path, "header", "not a replay file (no ADITRPL1 signature)");
  for (std::size_t i = 0; i < sizeof kMagic; ++i) c.get<char>("header");
  const auto count = c.get<std::uint32_t>("header");
  // The smallest frame is 40 bytes: a count larger than the file can hold is damage.
  constexpr std::size_t kFrameHeader = 8 + 3 * 8 + 2 * 4;
  if (count > c.left() / kFrameHeader)
    throw core::Error(path, "header", fmt::format("{} frames cannot fit in {} bytes", count, c.left()));
  std::vector<ReplayFrame> frames(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::string rec = fmt::format("frame {}", k + 1);
    ReplayFrame& f = frames[k];
    f.stamp.ns = c.get<std::int64_t>(rec);
    f.pose.x = c.get<double>(rec), f.pose.y = c.get<double>(rec), f.pose.yaw = c.get<double>(rec);
    const auto np = c.get<std::uint32_t>(rec), ns = c.get<std::uint32_t>(rec);
    c.need(static_cast<std::size_t>(np) * 12 + static_cast<std::size_t>(ns) * 8, rec);
    if (!std::isfinite(f.pose.x) || !std::isfinite(f.pose.y) || !std::isfinite(f.pose.yaw))
      throw core::Error(path, rec, "the estimate is not a finite pose");
    if (k > 0 && f.stamp < frames[k - 1].stamp) throw core::Error(path, rec, "goes back in time");
    f.particles.resize(np);
    for (auto& p : f.particles) p.x() = c.get<float>(rec), p.y() = c.get<float>(rec), p.z() = c.get<float>(rec);
    f.scan.resize(ns);
    for (auto& s : f.scan) s.x() = c.get<float>(rec), s.y() = c.get<float>(rec);
  }
  if (c.left() != 0) throw core::Error(path, "end", fmt::format("{} bytes after the last frame", c.left()));
  return frames;
}

}  // namespace adit::amcl
