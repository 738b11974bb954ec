#include "engine/amcl/particle_set.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/kld_sampling.hpp"

namespace adit::amcl {
namespace {

struct BinIndex {
  int x, y, yaw;
};

BinIndex binIndex(const Particle& q, double binXy, int nYaw) {
  double a = std::fmod(q.yaw, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return {static_cast<int>(std::floor(q.x / binXy)), static_cast<int>(std::floor(q.y / binXy)),
          static_cast<int>(a / (2 * M_PI) * nYaw) % nYaw};
}

std::uint64_t keyOf(const BinIndex& b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(b.x) & 0xFFFFFF) << 40) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(b.y) & 0xFFFFFF) << 16) |
         static_cast<std::uint64_t>(b.yaw & 0xFFFF);
}

int yawBins(const FilterParams& p) { return std::max(1, static_cast<int>(std::lround(360.0 / p.bin_yaw_deg))); }

// Union-find over the occupied bins.
int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

void ParticleSet::setUniform() {
  const double w = p_.empty() ? 0.0 : 1.0 / static_cast<double>(p_.size());
  for (auto& q : p_) q.w = w;
}

double ParticleSet::normalize() {
  double sum = 0;
  for (const auto& q : p_) sum += q.w;
  if (!(sum > 0) || !std::isfinite(sum)) {
    setUniform();
    return 0;
  }
  for (auto& q : p_) q.w /= sum;
  return sum;
}

double ParticleSet::effectiveSampleSize() const {
  double s = 0;
  for (const auto& q : p_) s += q.w * q.w;
  return s > 0 ? 1.0 / s : 0.0;
}

std::size_t ParticleSet::kldCount(const FilterParams& p, double z) const {
  const int nYaw = yawBins(p);
  std::unordered_map<std::uint64_t, double> bins;
  bins.reserve(p_.size());
  for (const auto& q : p_) bins[keyOf(binIndex(q, p.bin_xy, nYaw))] += q.w;
  const auto lo = static_cast<double>(p.min_particles), hi = static_cast<double>(p.max_particles);
  double n = std::clamp(static_cast<double>(p_.size()), lo, hi);
  for (int iter = 0; iter < 4; ++iter) {
    double k = 0;
    for (const auto& b : bins) k += std::min(1.0, n * b.second);
    const double next = std::clamp(kldSampleCount(static_cast<std::size_t>(std::lround(k)), p.kld_err, z), lo, hi);
    if (std::abs(next - n) < 1) break;
    n = next;
  }
  return static_cast<std::size_t>(std::lround(n));
}

void ParticleSet::resample(std::size_t n, std::mt19937_64& rng) {
  scratch_.resize(n);
  if (p_.empty() || n == 0) {
    p_.swap(scratch_);
    return;
  }
  const double step = 1.0 / static_cast<double>(n);
  double u = std::uniform_real_distribution<double>(0.0, step)(rng);
  double c = p_[0].w;
  std::size_t i = 0;
  for (std::size_t m = 0; m < n; ++m) {
    while (u > c && i + 1 < p_.size()) c += p_[++i].w;
    scratch_[m] = p_[i];
    scratch_[m].w = step;
    u += step;
  }
  p_.swap(scratch_);
}

PoseEstimate ParticleSet::estimate(const FilterParams& p) const {
  PoseEstimate e;
  if (p_.empty()) return e;
  const int nYaw = yawBins(p);
  std::unordered_map<std::uint64_t, int> binOf;
  std::vector<BinIndex> bins;
  std::vector<int> particleBin(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const BinIndex b = binIndex(p_[i], p.bin_xy, nYaw);
    const auto [it, fresh] = binOf.emplace(keyOf(b), static_cast<int>(bins.size()));
    if (fresh) bins.push_back(b);
    particleBin[i] = it->second;
  }
  std::vector<int> parent(bins.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t b = 0; b < bins.size(); ++b)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int da = -1; da <= 1; ++da) {
          const BinIndex nb{bins[b].x + dx, bins[b].y + dy, (bins[b].yaw + da + nYaw) % nYaw};
          const auto it = binOf.find(keyOf(nb));
          if (it != binOf.end()) parent[findRoot(parent, static_cast<int>(b))] = findRoot(parent, it->second);
        }
  std::unordered_map<int, double> clusterWeight;
  for (std::size_t i = 0; i < p_.size(); ++i) clusterWeight[findRoot(parent, particleBin[i])] += p_[i].w;
  e.clusters = static_cast<int>(clusterWeight.size());
  const auto best = std::max_element(clusterWeight.begin(), clusterWeight.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  double w = 0, mx = 0, my = 0, sc = 0, ss = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (findRoot(parent, particleBin[i]) == best->first) {
      w += p_[i].w, mx += p_[i].w * p_[i].x, my += p_[i].w * p_[i].y;
      sc += p_[i].w * std::cos(p_[i].yaw), ss += p_[i].w * std::sin(p_[i].yaw);
    }
  double total = 0;
  for (const auto& q : p_) total += q.w;
  if (!(w > 0)) return e;
  mx /= w, my /= w;
  const double yaw = std::atan2(ss, sc);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (findRoot(parent, particleBin[i]) == best->first) {
      const Eigen::Vector3d d(p_[i].x - mx, p_[i].y - my, core::wrapAngle(p_[i].yaw - yaw));
      cov += p_[i].w * d * d.transpose();
    }
  e.pose = core::Pose2(mx, my, yaw);
  e.cov = cov / w;
  e.cluster_weight = total > 0 ? w / total : 0;
  return e;
}

}  // namespace adit::amcl
