#pragma once
// The centre line of the coal roadway on its floor: heading and grade vary smoothly
// (sums of long-wavelength sinusoids), the position is their integral over chainage s
// (3D arc length, s = 0 at the origin heading +x). Positions come from a node table
// every 0.5 m plus a Gauss-Legendre integral from the node, so they are smooth to
// rounding in s. project() finds the section (vertical plane across the axis) that a
// planar point lies in.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/sim/roadway_waves.hpp"

namespace adit::sim {

class RoadwayAxis {
 public:
  /// Axis over chainage [begin, end] (begin <= 0 <= end); the heading varies by up to
  /// curve_amplitude [rad] from 0 (the heading at s = 0), the grade by up to grade_max [rad].
  RoadwayAxis(double begin, double end, double curve_amplitude, double grade_max, std::uint64_t seed);

  double begin() const { return begin_; }
  double end() const { return end_; }
  double heading(double s) const { return heading_scale_ * (heading_.value(s) - heading0_); }
  double headingRate(double s) const { return heading_scale_ * heading_.derivative(s); }
  double grade(double s) const { return grade_.value(s); }

  Eigen::Vector3d position(double s) const;  ///< floor-level centre point [m]
  Eigen::Vector3d tangent(double s) const;   ///< unit, with grade
  Eigen::Vector3d left(double s) const;      ///< unit, horizontal
  Eigen::Vector2d planarTangent(double s) const;

  struct Projection {
    double s = 0;        ///< chainage of the section through the point, clamped to [begin, end]
    double lateral = 0;  ///< [m] signed offset along left(s)
    double beyond = 0;   ///< [m] how far the point lies past begin() or end() along the axis (else 0)
  };
  Projection project(const Eigen::Vector2d& q) const;

 private:
  double nodeS(std::size_t i) const { return first_ + step_ * static_cast<double>(i); }
  Eigen::Vector3d integrate(double a, double b) const;
  double sectionResidual(const Eigen::Vector2d& q, double s) const;

  double begin_, end_;
  WaveSum heading_, grade_;
  double heading0_ = 0, heading_scale_ = 0;
  double first_ = 0, step_ = 0.5;
  std::vector<Eigen::Vector3d> nodes_;
};

}  // namespace adit::sim
