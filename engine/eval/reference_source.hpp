#pragma once
// What `adit eval` inputs may name. The reference: a trajectory file, or a simulator
// run folder (the output of `adit simulate`), whose manifest.json lists the ground-truth
// trajectory and the world's distance markers. The estimate: a trajectory file, or a
// SLAM output folder (the output of `adit slam`: optimised.tum, else odometry.tum).

#include <string>

namespace adit::eval {

struct ReferenceSource {
  std::string trajectory;  ///< the reference trajectory file
  std::string markers;     ///< the manifest when it lists markers, else ""
};

/// A file: itself, no markers. A folder: its manifest's first ground-truth file
/// (truth_base_link.tum for a drone, truth_front_body.tum for an LHD) and the manifest
/// for the markers. Throws core::Error naming the folder when it has no manifest.json or
/// the manifest names no ground truth that exists.
ReferenceSource resolveReference(const std::string& path);

/// A file: itself. A folder: its optimised.tum, else its odometry.tum; throws
/// core::Error naming the folder when it has neither.
std::string resolveEstimate(const std::string& path);

}  // namespace adit::eval
