#include "widgets/cloud_lod.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace adit::widgets {
namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Open-addressing set of voxel keys (linear probing, grows at half load).
class KeySet {
 public:
  explicit KeySet(std::size_t expected) { resize(std::max<std::size_t>(1024, expected * 2)); }
  bool insert(std::uint64_t key) {
    if (size_ * 2 >= slots_.size()) resize(slots_.size() * 2);
    return place(key);
  }

 private:
  static constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();
  bool place(std::uint64_t key) {
    std::size_t i = mix(key) & mask_;
    while (slots_[i] != kEmpty) {
      if (slots_[i] == key) return false;
      i = (i + 1) & mask_;
    }
    slots_[i] = key;
    ++size_;
    return true;
  }
  void resize(std::size_t n) {
    std::size_t cap = 1;
    while (cap < n) cap <<= 1;
    std::vector<std::uint64_t> old;
    old.swap(slots_);
    slots_.assign(cap, kEmpty);
    mask_ = cap - 1;
    size_ = 0;
    for (std::uint64_t k : old)
      if (k != kEmpty) place(k);
  }
  std::vector<std::uint64_t> slots_;
  std::size_t mask_ = 0, size_ = 0;
};

}  // namespace

std::vector<std::uint32_t> voxelDecimate(const std::vector<Eigen::Vector3f>& points, double voxel,
                                         const std::vector<std::uint32_t>* subset, core::Progress* progress) {
  const std::size_t n = subset ? subset->size() : points.size();
  std::vector<std::uint32_t> out;
  if (n == 0) return out;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  for (std::size_t k = 0; k < n; ++k) lo = lo.cwiseMin(points[subset ? (*subset)[k] : k]);
  const double inv = 1.0 / voxel;
  KeySet keys(std::min<std::size_t>(n, 1 << 22));
  constexpr std::size_t kChunk = 1 << 20;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = subset ? (*subset)[k] : static_cast<std::uint32_t>(k);
    const Eigen::Vector3f& p = points[i];
    const auto cell = [&](int axis) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>((p[axis] - lo[axis]) * inv)) & 0x1FFFFF;
    };
    if (keys.insert(cell(0) << 42 | cell(1) << 21 | cell(2))) out.push_back(i);
    if (progress && (k + 1) % kChunk == 0) {
      progress->advance(static_cast<std::int64_t>(kChunk));
      progress->throwIfCancelled();
    }
  }
  if (progress) progress->advance(static_cast<std::int64_t>(n % kChunk));
  return out;
}

Decimation decimateToTarget(const std::vector<Eigen::Vector3f>& points, std::size_t target, core::Progress* progress) {
  Decimation d;
  if (points.size() <= target || target == 0) {
    d.indices.resize(points.size());
    std::iota(d.indices.begin(), d.indices.end(), 0u);
    return d;
  }
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d e = (hi - lo).cast<double>().cwiseMax(1e-3);
  // A first guess as if the points filled the box; real clouds are surfaces, so the count
  // then scales with 1 / voxel^2 and the guess is corrected with that law.
  double voxel = std::cbrt(e.prod() / static_cast<double>(target));
  d.indices = voxelDecimate(points, voxel, nullptr, progress);
  if (d.indices.size() < target / 4) {
    voxel *= std::sqrt(static_cast<double>(d.indices.size()) / (0.8 * static_cast<double>(target)));
    d.indices = voxelDecimate(points, voxel, nullptr, progress);
  }
  for (int k = 0; k < 6 && d.indices.size() > target + target * 3 / 10; ++k) {
    voxel *= std::sqrt(static_cast<double>(d.indices.size()) / static_cast<double>(target)) * 1.05;
    const std::vector<std::uint32_t> subset = std::move(d.indices);
    d.indices = voxelDecimate(points, voxel, &subset, nullptr);
  }
  d.voxel = voxel;
  return d;
}

}  // namespace adit::widgets
