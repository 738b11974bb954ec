#pragma once
// Writes a point cloud as PLY (ascii or binary_little_endian): vertex x y z [intensity] as
// float. Our own writer because PCL 1.13's PLYWriter prints ASCII with 6 significant digits
// whatever precision it is given (1 cm at 1 km) and refuses empty clouds. Internal to
// engine/io (used by point_cloud_file.cpp); PCL reads the result.

#include <iosfwd>

#include "engine/core/point_cloud.hpp"

namespace adit::io {

/// Whole file to `out`; ASCII floats in shortest round-trip form, so both encodings are exact.
void writePly(std::ostream& out, const core::PointCloud& cloud, bool binary);

}  // namespace adit::io
