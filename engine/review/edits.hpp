#pragma once
// Edits that fix a finding, each a recorded operation on a grid map: erase cells (a polygon
// becomes free), draw a wall (a polyline of a given width becomes occupied), fill unknown (the
// unknown cells of a polygon become free or occupied). Applying edits makes a new map; the
// reviewed one is never changed (the project records the result as a version "edit").
//
// EDITS.json: { "edits": [ { "op": "erase", "polygon": [[x, y], ...], "fixes": ["F003"],
//   "note": "..." }, { "op": "wall", "polyline": [[x, y], ...], "width": 0.2 },
//   { "op": "fill_unknown", "polygon": [...], "value": "free" | "occupied" } ] }   [m]
// An erase or a fill may instead be a brush stroke: "polyline" (one point or more) and "width"
// (the brush's size) in place of "polygon", as the studio's brush tools record them.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/grid_map.hpp"

namespace adit::review {

struct MapEdit {
  std::string op;                       ///< erase | wall | fill_unknown
  std::vector<Eigen::Vector2d> points;  ///< [m] polygon (erase, fill_unknown) or polyline (wall, stroke)
  bool stroke = false;                  ///< erase / fill_unknown: points are a brushed polyline
  double width = 0.2;                   ///< [m] a wall's thickness, a stroke's brush size
  std::string value;                    ///< fill_unknown: free | occupied
  std::vector<std::string> fixes;       ///< the findings it fixes
  std::string note;
};

/// The edits of an EDITS.json text. Throws core::Error naming `file` and the edit
/// ("edits[2]") for a wrong shape, an unknown op, a polygon of fewer than 3 points, ...
std::vector<MapEdit> readEdits(const std::string& json, const std::string& file);
/// The same as a JSON object's text ({"edits": [...]}).
std::string editsJson(const std::vector<MapEdit>& edits);

/// `map` with the edits applied in order; `changed` (when given) gets the cells each edit
/// changed.
core::GridMap applyEdits(const core::GridMap& map, const std::vector<MapEdit>& edits,
                         std::vector<std::size_t>* changed = nullptr);

}  // namespace adit::review
