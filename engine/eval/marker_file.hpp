#pragma once
// Surveyed distance markers (the drone paper's signs every 100 m along the roadway),
// read from a simulation manifest.json ("markers": [{"id", "distance_m", "position":
// [x, y, z]}]) or from a CSV file with the columns id, distance_m, x, y, z (a header
// line and '#' comments allowed).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace adit::eval {

struct Marker {
  std::string id;                                      ///< e.g. "M300"
  double distance_m = 0;                               ///< along the roadway axis from its start
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] world frame
};

/// JSON when the name ends in .json or the text starts with '{', CSV otherwise. Throws
/// core::Error naming the file and the record (markers[i] or the line) on bad input, and
/// when the file holds no markers or an id twice.
std::vector<Marker> readMarkers(const std::string& path);

}  // namespace adit::eval
