#pragma once
// Grid map files in the ROS map_server / nav2 map_server format: a YAML file (image,
// resolution, origin, negate, occupied_thresh, free_thresh, optional mode) next to an
// image whose top row is the map's highest y. Reading follows nav2's map_io
// (loadMapYaml + loadMapFromFile, Humble..Jazzy) pixel for pixel, and rejects what nav2
// would choke on or silently misread with a core::Error naming the file and the key.
//
// (nav2's 2025 Eigen rewrite of loadMapFromFile differs only at exact threshold equality,
// >= / <= instead of > / <, and makes any pixel with alpha < 255 unknown in trinary too.)
//
// Beware nav2's trap: its map_saver writes unknown cells as gray 205 (p = 50/255 = 0.196)
// together with free_thresh 0.25, so nav2 (and this reader) load those cells as FREE.
// writeGridMap therefore writes a free_thresh that keeps 205 unknown (see below).

#include <string>

#include "engine/core/grid_map.hpp"

namespace adit::io {

enum class MapMode { Trinary, Scale, Raw };
const char* toString(MapMode m);  ///< "trinary", "scale", "raw"

struct MapMetadata {         // the YAML's content
  std::string image;         ///< as written in the YAML (relative to the YAML's folder unless absolute)
  double resolution = 0.05;  ///< [m/cell]
  core::Pose2 origin;        ///< x, y, yaw of the lower-left corner of cell (0, 0) (yaw as read; Adit writes 0)
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
  MapMode mode = MapMode::Trinary;
  std::string beam_placement;  ///< adit_beam_placement: flat | tilted ("" when absent); see core::GridMap
};

struct LoadedMap {
  core::GridMap map;
  MapMetadata meta;
  std::string image_path;  ///< resolved against the YAML's folder
};

/// Occupancy from a pixel of shade s (0 black .. 1 white, mean of the colour channels):
/// p = 1 - s, or s if negate. trinary: p > occupied_thresh -> 100, p < free_thresh -> 0, else
/// -1 (an alpha channel is averaged in as a fourth channel, as nav2 does); scale: not fully
/// opaque -> -1, else as trinary but in between -> rint(100 (p - free) / (occ - free));
/// raw: v = round(255 s), v <= 100 -> v, else -1 (negate ignored).
/// Images: .pgm (P5 / P2, own parser), anything else through OpenCV (PNG, BMP, ...).
/// Errors: YAML syntax, missing required key (named), empty image, origin without 3
/// numbers, unknown mode, non-numeric values, resolution <= 0 or non-finite, thresholds
/// outside [0, 1] or free_thresh >= occupied_thresh, image missing or undecodable, image
/// width or height 0 or over 32767, adit_beam_placement other than flat or tilted. Unknown
/// keys are ignored, as nav2 does.
LoadedMap readGridMap(const std::string& yamlPath);

struct MapWriteOptions {
  MapMode mode = MapMode::Trinary;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
};

/// Writes `<stem>.yaml` and its image next to it, each atomically (image first); the
/// YAML's image is the image's file name; origin yaw is written as 0; negate as 0.
/// * trinary -> `<stem>.pgm` (P5) as nav2's map_saver: cell <= rint(100 free) -> 254,
///   cell >= rint(100 occ) -> 0, else and unknown -> 205. The YAML keeps the given
///   thresholds when nav2 reloads 0 / 205 / 254 as 100 / -1 / 0 with them, otherwise it
///   says occupied_thresh 0.65 / free_thresh 0.196 (ROS 1 map_saver's values); with the
///   default free_thresh 0.25 the YAML therefore says 0.196.
/// * scale -> `<stem>.png` (gray + alpha, as nav2's saver picks PNG for scale: PGM has
///   no transparency); unknown cells are transparent; each cell gets the gray level that
///   nav2's loader, with the thresholds written, turns back into that cell value (exact
///   when (occ - free) * 255 >= 100, e.g. the defaults; otherwise the nearest level).
/// * raw -> `<stem>.pgm` with the cell value as the pixel, 255 for unknown.
/// Errors (core::Error naming the path): yamlPath not ending in .yaml / .yml, folder missing,
/// empty or inconsistent map, size over 32767, resolution <= 0, thresholds not
/// 0 <= free < occupied <= 1.
void writeGridMap(const std::string& yamlPath, const core::GridMap& map, const MapWriteOptions& opt = {});

}  // namespace adit::io
