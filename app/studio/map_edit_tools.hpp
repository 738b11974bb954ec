#pragma once
// MapEditTools: the Review tab's edit tools on a GridMapView. The eraser and the two fill
// brushes record a brush stroke (review::MapEdit with stroke = true, width = the brush size)
// along the drag; the wall tool records a straight wall from press to release. Every edit goes
// on an undo stack; nothing touches the reviewed map: the page previews the edits applied to
// it, and applying them makes the map's next version (project::editVersion).

#include <QObject>
#include <QPointF>
#include <functional>
#include <vector>

#include "engine/review/edits.hpp"

class QGraphicsPathItem;
class QUndoStack;

namespace adit::widgets {
class GridMapView;
}

namespace adit::studio {

class MapEditTools : public QObject {
  Q_OBJECT
 public:
  enum class Tool { None, Erase, Wall, FillFree, FillOccupied };
  explicit MapEditTools(widgets::GridMapView* view, QObject* parent = nullptr);
  ~MapEditTools() override;

  /// None gives the mouse back to the view (pan, zoom, measure).
  void setTool(Tool t);
  Tool tool() const { return tool_; }
  void setBrush(double metres) { brush_ = metres; }
  double brush() const { return brush_; }
  /// Which findings an edit fixes (the page's choice: the finding it was drawn on).
  void setFixesOf(std::function<std::vector<std::string>(const review::MapEdit&)> f) { fixesOf_ = std::move(f); }

  /// An edit as the current tool makes it from a drag through `points` (world [m]); what the
  /// mouse does, callable from tests. False for a stroke the tool cannot make (a wall of one point).
  bool addStroke(const std::vector<QPointF>& points);
  const std::vector<review::MapEdit>& edits() const { return edits_; }
  QUndoStack* undoStack() const { return stack_; }
  /// Forgets every edit (after they were applied, or another version was chosen).
  void clear();

 signals:
  void editsChanged();

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  friend class AddMapEditCommand;
  void push(review::MapEdit e);
  void pop();
  void drawStroke();

  widgets::GridMapView* view_;
  QUndoStack* stack_;
  Tool tool_ = Tool::None;
  double brush_ = 0.3;
  std::function<std::vector<std::string>(const review::MapEdit&)> fixesOf_;
  std::vector<review::MapEdit> edits_;
  std::vector<QPointF> stroke_;  // the drag in progress
  QGraphicsPathItem* strokeItem_ = nullptr;
};

}  // namespace adit::studio
