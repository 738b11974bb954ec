#pragma once
// Static extrinsics as a forest of parent -> child rigid transforms (what /tf_static
// holds): add edges, then look up the transform between any two connected frames. Pure
// Eigen, no ROS.

#include <map>
#include <string>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/sensor_data.hpp"

namespace adit::core {

class TransformTree {
 public:
  /// Adds the edge parent -> child; replaces an existing edge with the same child. Throws
  /// core::Error if the edge would close a cycle (or parent == child).
  void add(const TransformStamped& t);

  bool hasFrame(const std::string& frame) const;

  /// Transform that maps points in `source` frame into `target` frame (composes up to the
  /// common ancestor and down). Throws core::Error naming both frames (and the known ones)
  /// when a frame is unknown or the two are not connected.
  Pose3 lookup(const std::string& target, const std::string& source) const;

  /// The top of the tree that holds `frame` (the frame itself if it has no parent). Throws
  /// core::Error if the frame is unknown.
  std::string rootOf(const std::string& frame) const;

  std::vector<std::string> frames() const;            ///< sorted
  std::vector<TransformStamped> edges() const;        ///< sorted by child frame
  std::size_t size() const { return edges_.size(); }  ///< number of edges
  bool empty() const { return edges_.empty(); }

 private:
  struct Edge {
    std::string parent;
    Pose3 parent_from_child;
    Stamp stamp;
  };
  /// Transform root <- frame, and the root.
  Pose3 fromRoot(const std::string& frame, std::string* root) const;
  std::string knownFrames() const;

  std::map<std::string, Edge> edges_;  // keyed by child frame
};

}  // namespace adit::core
