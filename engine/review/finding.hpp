#pragma once
// One automatic finding of a map review: what kind of problem, where (a polygon in map
// coordinates and its bounding box), how bad (severity), the numbers that show it, and
// what the engineer decided (status and note).

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace adit::review {

/// Kinds: "double_wall", "unknown_hole", "see_through", "speckle", "mismatch_3d",
/// "version_disagreement".
struct Finding {
  std::string id;  ///< "F001", in the order found
  std::string kind;
  std::string severity;                               ///< blocking | warning | info
  std::vector<Eigen::Vector2d> polygon;               ///< [m] outline in the map frame
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;  ///< [m] bounding box
  std::string summary;                                ///< one sentence for the table
  std::map<std::string, double> evidence;             ///< the numbers ("area_m2", "omega", ...)
  std::string status = "open";                        ///< open | accepted | fixed | noted
  std::string note;                                   ///< the engineer's, when the status was set
};

/// "blocking", "warning", "info" in that order of weight; false for anything else.
bool isSeverity(const std::string& s);
/// "open", "accepted" (as it is), "fixed" (by an edit), "noted" (left, with a note saying why).
bool isStatus(const std::string& s);

}  // namespace adit::review
