#pragma once
// Point cloud files: PCD (ascii, binary, binary_compressed) and PLY (ascii, binary little
// endian), read through PCL behind this header (no PCL type leaks out); PCD is written by
// PCL, PLY by our own exact writer (ply_write.hpp). Reads
// x y z and, if present, intensity (PCD field "intensity"; PLY property "intensity" or
// CloudCompare's "scalar_intensity"), any numeric field type. Non-finite points are dropped
// and counted. Errors are core::Error naming the file.

#include <cstddef>
#include <string>

#include "engine/core/point_cloud.hpp"

namespace adit::io {

enum class CloudEncoding { Binary, Ascii, BinaryCompressed };  ///< PLY: Binary (little endian) or Ascii

/// .pcd or .ply (by extension, case-insensitive). A point with a non-finite coordinate (or
/// intensity) is dropped and counted in *droppedNonFinite (optional). Errors: missing file,
/// unknown extension, parse failure reported by PCL, cloud without x / y / z.
core::PointCloud readPointCloud(const std::string& path, std::size_t* droppedNonFinite = nullptr);

/// By extension, atomically (PCD through core::writeViaTempPath, which keeps the extension
/// for PCL; PLY through core::writeFileAtomic). Floats come back exactly in every encoding;
/// empty clouds are fine. Errors: unknown
/// extension, PLY with BinaryCompressed, intensity count != point count, PCL failure.
void writePointCloud(const std::string& path, const core::PointCloud& cloud, CloudEncoding enc = CloudEncoding::Binary);

}  // namespace adit::io
