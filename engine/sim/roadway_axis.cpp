#include "engine/sim/roadway_axis.hpp"

#include <algorithm>
#include <cmath>

namespace adit::sim {
namespace {
constexpr double kPeriodMin = 150, kPeriodMax = 400;  // [m] wavelengths of curves and grade

// Largest |f(s)| sampled every metre over [a, b].
template <class F>
double sampledMax(F f, double a, double b) {
  double m = 0;
  for (double s = a; s <= b + 0.5; s += 1.0) m = std::max(m, std::abs(f(std::min(s, b))));
  return m;
}
}  // namespace

RoadwayAxis::RoadwayAxis(double begin, double end, double curve_amplitude, double grade_max, std::uint64_t seed)
    : begin_(begin),
      end_(end),
      heading_(3, kPeriodMin, kPeriodMax, 0.0, 1.0, hashCombine(seed, 11)),
      grade_(3, kPeriodMin, kPeriodMax, 0.0, 1.0, hashCombine(seed, 12)) {
  heading0_ = heading_.value(0);
  const double hmax = sampledMax([&](double s) { return heading_.value(s) - heading0_; }, begin, end);
  heading_scale_ = hmax > 1e-12 ? curve_amplitude / hmax : 0.0;
  const double gmax = sampledMax([&](double s) { return grade_.value(s); }, begin, end);
  grade_.scale(gmax > 1e-12 ? grade_max / gmax : 0.0);

  // Nodes every step_, with a node exactly at s = 0 (the origin), covering [begin, end].
  const auto before = static_cast<std::size_t>(std::ceil(-begin / step_ - 1e-9));
  const auto after = static_cast<std::size_t>(std::ceil(end / step_ - 1e-9));
  first_ = -step_ * static_cast<double>(before);
  nodes_.assign(before + after + 1, Eigen::Vector3d::Zero());
  for (std::size_t i = before + 1; i < nodes_.size(); ++i)
    nodes_[i] = nodes_[i - 1] + integrate(nodeS(i - 1), nodeS(i));
  for (std::size_t i = before; i-- > 0;) nodes_[i] = nodes_[i + 1] - integrate(nodeS(i), nodeS(i + 1));
}

Eigen::Vector3d RoadwayAxis::tangent(double s) const {
  const double psi = heading(s), theta = grade(s);
  return {std::cos(theta) * std::cos(psi), std::cos(theta) * std::sin(psi), std::sin(theta)};
}

Eigen::Vector3d RoadwayAxis::left(double s) const {
  const double psi = heading(s);
  return {-std::sin(psi), std::cos(psi), 0.0};
}

Eigen::Vector2d RoadwayAxis::planarTangent(double s) const {
  const double psi = heading(s);
  return {std::cos(psi), std::sin(psi)};
}

Eigen::Vector3d RoadwayAxis::integrate(double a, double b) const {
  // 3-point Gauss-Legendre: exact for degree 5; the integrand varies over hundreds of metres.
  static const double x = std::sqrt(3.0 / 5.0);
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  return half * (5.0 / 9.0 * tangent(mid - half * x) + 8.0 / 9.0 * tangent(mid) + 5.0 / 9.0 * tangent(mid + half * x));
}

Eigen::Vector3d RoadwayAxis::position(double s) const {
  const double f = std::floor((s - first_) / step_);
  const auto i = static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(nodes_.size() - 2)));
  return nodes_[i] + integrate(nodeS(i), s);
}

double RoadwayAxis::sectionResidual(const Eigen::Vector2d& q, double s) const {
  return (q - position(s).head<2>()).dot(planarTangent(s));
}

RoadwayAxis::Projection RoadwayAxis::project(const Eigen::Vector2d& q) const {
  // f(s) = (q - p(s)) . h(s) falls through zero at the section holding q; near the axis it
  // is monotonic in s (f' = -cos(grade) + lateral * heading'), so bisect the node table.
  auto nodeResidual = [&](std::size_t i) { return (q - nodes_[i].head<2>()).dot(planarTangent(nodeS(i))); };
  std::size_t lo = 0, hi = nodes_.size() - 1;
  double s;
  if (nodeResidual(lo) <= 0) {
    s = nodeS(lo);
  } else if (nodeResidual(hi) >= 0) {
    s = nodeS(hi);
  } else {
    while (hi - lo > 1) {
      const std::size_t m = (lo + hi) / 2;
      (nodeResidual(m) > 0 ? lo : hi) = m;
    }
    const double flo = nodeResidual(lo), fhi = nodeResidual(hi);
    s = nodeS(lo) + step_ * flo / (flo - fhi);
    for (int it = 0; it < 8; ++it) {
      const double f = sectionResidual(q, s);
      const double lateral = (q - position(s).head<2>()).dot(left(s).head<2>());
      const double slope = std::cos(grade(s)) - lateral * headingRate(s);
      const double ds = f / std::max(slope, 0.1);
      s = std::clamp(s + ds, nodeS(lo) - step_, nodeS(hi) + step_);
      if (std::abs(ds) < 1e-10) break;
    }
  }
  const double clamped = std::clamp(s, begin_, end_);
  double beyond = 0;
  if (clamped <= begin_) beyond = std::max(0.0, -sectionResidual(q, clamped));
  if (clamped >= end_) beyond = std::max(0.0, sectionResidual(q, clamped));
  return {clamped, (q - position(clamped).head<2>()).dot(left(clamped).head<2>()), beyond};
}

}  // namespace adit::sim
