#pragma once
// Bringing two grid maps onto one cell grid. The common frame is A's cell grid (A's
// resolution, cell edges on A's), grown to cover B where the transform puts it: C is
// never smaller than A, and A's cells land on it unchanged. B is resampled into that
// frame through the transform A_from_B: every target cell looks at the B cells under it
// (one sample per B cell, so a finer B loses no wall) and takes the most informative one
// (occupied over free over uncertain over unknown); a coarser B is sampled at the target
// cell's centre. Resolutions that do not divide each other are re-gridded the same way
// and reported (`note`).

#include <string>

#include "engine/core/grid_map.hpp"
#include "engine/merge/cell_class.hpp"

namespace adit::merge {

/// An axis-aligned cell grid: cell (i, j) spans [x0 + i res, x0 + (i + 1) res) x ...
struct Frame {
  double resolution = 0.05;  ///< [m / cell]
  double x0 = 0, y0 = 0;     ///< [m] lower-left corner of cell (0, 0)
  int width = 0, height = 0;
};

/// A's grid (origin yaw must be 0), grown to cover `b` placed by aFromB. Throws core::Error
/// naming `aName` if A's origin is rotated or the union is over 32767 cells a side.
Frame unionFrame(const core::GridMap& a, const core::GridMap& b, const core::Pose2& aFromB,
                 const std::string& aName = "A");

/// `a` copied onto `f`, which must share A's cell edges and contain it; elsewhere unknown.
core::GridMap placeOnFrame(const core::GridMap& a, const Frame& f);

/// `b` resampled onto `f` through fFromB (maps B's world frame into f's world frame).
core::GridMap resample(const core::GridMap& b, const core::Pose2& fFromB, const Frame& f, const CellClassifier& cls);

/// "" when resolutions are equal or divide each other, else a sentence saying B was re-gridded.
std::string resolutionNote(double aRes, double bRes);

/// World bounding box of the cells `m` knows (free or occupied), placed by T; false if none.
bool knownBounds(const core::GridMap& m, const core::Pose2& T, const CellClassifier& cls, double& xmin, double& ymin,
                 double& xmax, double& ymax);

}  // namespace adit::merge
