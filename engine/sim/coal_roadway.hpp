#pragma once
// The long coal roadway of the drone paper: a gently curving, gently graded tunnel of
// rectangular (roof bolts, W-straps) or arched (U-steel sets) section, with cables and
// a pipe along one wall, short cross-cut stubs and distance markers every 100 m. Long
// stretches look the same, as real roadways do: the geometry is degenerate along the axis
// apart from the cross-cuts and the slight curvature.
//
// Frame: the axis starts at the origin heading +x with the floor at z = 0; chainage s is
// the 3D arc length along the axis on the floor. The roadway runs on for end_run metres
// beyond chainages 0 and length before its end walls, so that a drone can stand on
// markers M0 and M<length>.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/params.hpp"
#include "engine/sim/world.hpp"

namespace adit::sim {

struct CoalRoadwaySpec {
  double length = 1000;                             ///< [m] along the axis (markers M0 .. M<length>)
  std::string section = "rectangular";              ///< rectangular | arched
  double width = 5.0, height = 3.5;                 ///< [m] section; arched: height at the crown, walls up to 2.5 m
  double curve_amplitude_deg = 8;                   ///< largest heading change (smooth, wavelengths 150-400 m)
  double grade_max_deg = 3;                         ///< largest grade (smooth)
  double support_spacing = 1.0;                     ///< [m] steel sets (arched) or roof-bolt rows (rectangular)
  bool cables = true, pipes = true;                 ///< three cables at ~2.2 m and a 0.3 m pipe at 0.6 m, right wall
  std::vector<double> crosscuts = {150, 420, 730};  ///< [m] chainages of cross-cut stubs (left, right, ...)
  double crosscut_length = 15;                      ///< [m] stub length beyond the roadway wall
  double roughness = 0.03;                          ///< [m] rock surface displacement amplitude (wavelength ~0.5 m)
  double marker_spacing = 100;                      ///< [m] distance markers every this
  double end_run = 5;                               ///< [m] roadway beyond chainages 0 and length before the end walls

  template <class V>
  void visit(V& v) {
    v.field("length", length, {"m", "roadway length along the axis", 20, 20000});
    v.field("section", section, {"", "cross-section shape", -1e300, 1e300, "rectangular|arched"});
    v.field("width", width, {"m", "section width", 3, 12});
    v.field("height", height, {"m", "section height (arched: at the crown)", 2.5, 8});
    v.field("curve_amplitude_deg", curve_amplitude_deg, {"deg", "largest heading change of the gentle curves", 0, 30});
    v.field("grade_max_deg", grade_max_deg, {"deg", "largest grade", 0, 10});
    v.field("support_spacing", support_spacing, {"m", "spacing of steel sets / roof-bolt rows", 0.5, 5});
    v.field("cables", cables, {"", "three cables hung on hooks along the right wall"});
    v.field("pipes", pipes, {"", "a 0.3 m pipe along the right wall"});
    v.field("crosscuts", crosscuts, {"m", "chainages of cross-cut stubs, alternating left and right"});
    v.field("crosscut_length", crosscut_length, {"m", "cross-cut stub length beyond the wall", 2, 100});
    v.field("roughness", roughness, {"m", "rock surface displacement amplitude", 0, 0.2});
    v.field("marker_spacing", marker_spacing, {"m", "distance between distance markers", 1, 20000});
    v.field("end_run", end_run, {"m", "roadway beyond the first and last chainage before the end walls", 2, 100});
  }
};

class RoadwayGeometry;

class CoalRoadwayWorld : public World {
 public:
  /// Throws std::invalid_argument naming the field when the spec is inconsistent
  /// (unknown section, cross-cuts off the roadway or overlapping).
  CoalRoadwayWorld(const CoalRoadwaySpec& spec, std::uint64_t seed);

  std::string kind() const override { return "coal_roadway"; }
  const TriangleMesh& mesh() const override { return mesh_; }
  /// Floor under (x, y): the floor is flat across the section, at the height of the axis
  /// point whose section holds (x, y) (in a cross-cut: of the roadway floor it meets).
  double floorHeight(double x, double y) const override;
  /// Inside the section laterally (cross-cut stubs included) and clear of the end walls
  /// by `clearance` [m]. Conservative at the corners where a cross-cut meets the roadway.
  bool isFree(double x, double y, double clearance) const override;
  Eigen::AlignedBox2d extent() const override { return extent_; }
  /// "M0", "M100", ...: on the floor at the axis, every marker_spacing up to length.
  std::vector<Marker> markers() const override;

  /// Axis at chainage s: floor-level centre point, unit tangent (with grade), unit left
  /// normal (horizontal). Defined on [-end_run, length + end_run].
  struct AxisPoint {
    Eigen::Vector3d position, tangent, left;
  };
  AxisPoint axisAt(double s) const;
  double length() const { return spec_.length; }
  const CoalRoadwaySpec& spec() const { return spec_; }
  /// Height of the roof (without supports) above the floor at lateral offset y [m].
  double roofHeight(double lateral) const;

 private:
  CoalRoadwaySpec spec_;
  std::shared_ptr<const RoadwayGeometry> geometry_;
  TriangleMesh mesh_;
  Eigen::AlignedBox2d extent_;
};

}  // namespace adit::sim
