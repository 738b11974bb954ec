#include "engine/core/transform_tree.hpp"

#include <set>

#include "engine/core/error.hpp"

namespace adit::core {

void TransformTree::add(const TransformStamped& t) {
  const std::string& parent = t.parent_frame;
  const std::string& child = t.child_frame;
  if (parent.empty() || child.empty()) throw Error("", "", "transform with an empty frame id");
  if (parent == child) throw Error("", "", "transform from '" + parent + "' to itself");
  // Adding parent -> child closes a cycle if child is already an ancestor of parent.
  for (std::string f = parent;;) {
    if (f == child) {
      throw Error("", "", "transform '" + parent + "' -> '" + child + "' would make a cycle");
    }
    const auto it = edges_.find(f);
    if (it == edges_.end()) break;
    f = it->second.parent;
  }
  edges_[child] = Edge{parent, t.transform, t.stamp};
}

bool TransformTree::hasFrame(const std::string& frame) const {
  if (edges_.count(frame)) return true;
  for (const auto& [child, edge] : edges_) {
    if (edge.parent == frame) return true;
  }
  return false;
}

std::vector<std::string> TransformTree::frames() const {
  std::set<std::string> all;
  for (const auto& [child, edge] : edges_) {
    all.insert(child);
    all.insert(edge.parent);
  }
  return {all.begin(), all.end()};
}

std::vector<TransformStamped> TransformTree::edges() const {
  std::vector<TransformStamped> out;
  for (const auto& [child, edge] : edges_) out.push_back({edge.stamp, edge.parent, child, edge.parent_from_child});
  return out;
}

std::string TransformTree::knownFrames() const {
  const auto all = frames();
  if (all.empty()) return "no frames are known";
  std::string s = "known frames: ";
  for (std::size_t i = 0; i < all.size(); ++i) s += (i ? ", " : "") + all[i];
  return s;
}

Pose3 TransformTree::fromRoot(const std::string& frame, std::string* root) const {
  Pose3 root_from_frame = Pose3::Identity();
  std::string f = frame;
  for (auto it = edges_.find(f); it != edges_.end(); it = edges_.find(f)) {
    root_from_frame = it->second.parent_from_child * root_from_frame;
    f = it->second.parent;
  }
  *root = f;
  return root_from_frame;
}

std::string TransformTree::rootOf(const std::string& frame) const {
  if (!hasFrame(frame)) throw Error("", "", "unknown frame '" + frame + "' (" + knownFrames() + ")");
  std::string root;
  fromRoot(frame, &root);
  return root;
}

Pose3 TransformTree::lookup(const std::string& target, const std::string& source) const {
  const std::string what = "no transform from '" + source + "' to '" + target + "': ";
  for (const std::string* f : {&source, &target}) {
    if (!hasFrame(*f)) throw Error("", "", what + "'" + *f + "' is not a known frame (" + knownFrames() + ")");
  }
  std::string source_root, target_root;
  const Pose3 root_from_source = fromRoot(source, &source_root);
  const Pose3 root_from_target = fromRoot(target, &target_root);
  if (source_root != target_root) {
    throw Error("", "", what + "they are in different trees (roots '" + source_root + "' and '" + target_root + "')");
  }
  // Composing through the root equals composing through the lowest common ancestor.
  return root_from_target.inverse(Eigen::Isometry) * root_from_source;
}

}  // namespace adit::core
