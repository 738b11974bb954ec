#include "app/studio/view_frames.hpp"

#include <algorithm>

#include "engine/project/frames.hpp"

namespace adit::studio {
namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

void ViewFrames::setBook(const project::FrameBook* book) {
  book_ = book;
  refresh();
}

void ViewFrames::prune() {
  layers_.erase(std::remove_if(layers_.begin(), layers_.end(), [this](const Layer& l) { return !exists_(l.id); }),
                layers_.end());
  anchored_ = std::any_of(layers_.begin(), layers_.end(), [](const Layer& l) { return l.anchor; });
  if (layers_.empty()) frame_.clear();
}

ViewFrames::Placement ViewFrames::placementOf(const std::string& frame) const {
  Placement p;
  if (frame == frame_) {
    p.view_T_layer = core::Pose3::Identity();
    return p;
  }
  std::string how;
  if (book_)
    if (const auto T = book_->transform(frame, frame_, &how)) {
      p.view_T_layer = *T;
      p.warning = QString("aligned from %1 by %2").arg(q(project::FrameBook::describe(frame)), q(how));
      return p;
    }
  p.warning = QString(
                  "in %1, but the view shows %2 and no run of the project links the two (an eval of the "
                  "trajectory against the truth, or a grid aligned to it, would): drawn apart")
                  .arg(q(project::FrameBook::describe(frame)), q(project::FrameBook::describe(frame_)));
  p.hide = anchored_;
  return p;
}

void ViewFrames::add(const QString& id, const std::string& frame, bool anchor, Place place) {
  // A layer of the same id is replaced (a map opened over the previous one).
  layers_.erase(std::remove_if(layers_.begin(), layers_.end(), [&](const Layer& l) { return l.id == id; }),
                layers_.end());
  prune();
  layers_.push_back({id, frame, anchor, std::move(place)});
  // The first map or cloud sets the view's frame (a trajectory only while there is none); a
  // map or cloud the view cannot relate to its frame is what the user now looks at: it sets
  // the frame, and the layers it cannot relate to go apart.
  const bool unrelated = anchor && anchored_ && frame != frame_ && !(book_ && book_->transform(frame, frame_));
  if (layers_.size() == 1 || (anchor && !anchored_) || unrelated) {
    const bool changed = frame_ != frame;
    frame_ = frame;
    anchored_ = anchored_ || anchor;
    if (changed) {
      refresh();
      return;
    }
  }
  anchored_ = anchored_ || anchor;
  layers_.back().place(placementOf(frame));
}

void ViewFrames::remove(const QString& id) {
  layers_.erase(std::remove_if(layers_.begin(), layers_.end(), [&](const Layer& l) { return l.id == id; }),
                layers_.end());
  prune();
}

void ViewFrames::clear() {
  layers_.clear();
  frame_.clear();
  anchored_ = false;
}

void ViewFrames::refresh() {
  prune();
  for (const Layer& l : layers_) l.place(placementOf(l.frame));
}

std::string ViewFrames::frameOf(const QString& id) const {
  for (const Layer& l : layers_)
    if (l.id == id) return l.frame;
  return {};
}

}  // namespace adit::studio
