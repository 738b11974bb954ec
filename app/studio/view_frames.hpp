#pragma once
// The frames of one view's layers (engine/project/frames.hpp): the view shows the frame of its
// first map or cloud (its first layer while it has none); a layer in another frame is moved
// into it when the project links the two frames, and otherwise drawn apart with a warning (in
// the layer list's "Other frames" group, hidden when the view has a map or cloud to mislead
// against). A map or cloud arriving in a view that had none gives the view its frame, and the
// layers there are placed again; a map or cloud in a frame the view cannot relate to its own
// does the same (the file just opened is what the user looks at: the stale layers go apart).
// All are placed again when the project's links change.

#include <QString>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/pose.hpp"

namespace adit::project {
class FrameBook;
}

namespace adit::studio {

class ViewFrames {
 public:
  struct Placement {
    std::optional<core::Pose3> view_T_layer;  ///< nullopt: no link (drawn apart)
    QString warning;                          ///< why it is apart, or how it was aligned
    bool hide = false;                        ///< apart, and the view has a map or cloud
  };
  using Place = std::function<void(const Placement&)>;

  /// `exists`: whether the view still has a layer (the user can remove layers).
  explicit ViewFrames(std::function<bool(const QString&)> exists) : exists_(std::move(exists)) {}

  void setBook(const project::FrameBook* book);
  /// A layer in `frame`; an anchor is a map or a cloud. Calls `place` now, and again whenever
  /// the view's frame or the project's links change.
  void add(const QString& id, const std::string& frame, bool anchor, Place place);
  void remove(const QString& id);
  void clear();
  /// Places every layer again (after the project's links changed).
  void refresh();
  const std::string& frame() const { return frame_; }
  /// The frame a layer was added in ("" for none).
  std::string frameOf(const QString& id) const;

 private:
  struct Layer {
    QString id;
    std::string frame;
    bool anchor = false;
    Place place;
  };
  Placement placementOf(const std::string& frame) const;
  void prune();
  std::function<bool(const QString&)> exists_;
  const project::FrameBook* book_ = nullptr;
  std::vector<Layer> layers_;
  std::string frame_;
  bool anchored_ = false;
};

}  // namespace adit::studio
