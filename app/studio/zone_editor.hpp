#pragma once
// ZoneEditor: keepout and speed zones and named target poses drawn and edited on a
// GridMapView, as nav2 and VDA 5050 vehicles get them (bundle::ZoneSet). Tools: Select
// (drag a vertex, drag a zone or a target, click to choose), Keepout and Speed (click the
// vertices; a click on the first vertex or a double click closes the polygon; Escape or a
// right click drops it), Target (press at the position, drag towards the heading). Vertices
// snap to other zones' vertices within 8 screen pixels, so that neighbouring zones share
// their edges. Every change is one step on the undo stack.

#include <QObject>
#include <QPointF>
#include <QString>
#include <vector>

#include "engine/bundle/zones.hpp"

class QGraphicsItem;
class QGraphicsPathItem;
class QGraphicsPixmapItem;
class QUndoStack;

namespace adit::widgets {
class GridMapView;
}

namespace adit::studio {

class ZoneEditor : public QObject {
  Q_OBJECT
 public:
  enum class Tool { Select, Keepout, Speed, Target };
  explicit ZoneEditor(widgets::GridMapView* view, QObject* parent = nullptr);
  ~ZoneEditor() override;

  /// Starts from `z` (a stored version): no undo step, nothing changed.
  void load(const bundle::ZoneSet& z);
  const bundle::ZoneSet& zones() const { return zones_; }
  /// Replaces the set as one undoable step called `what`.
  void change(const bundle::ZoneSet& after, const QString& what);
  QUndoStack* undoStack() const { return stack_; }

  void setTool(Tool t);
  Tool tool() const { return tool_; }
  /// A new speed zone's limit [% of the vehicle's speed].
  void setNewSpeedPercent(double p) { newSpeedPercent_ = p; }

  /// "zone:K1", "target:2" (the target's index) or "".
  QString selection() const { return selection_; }
  void select(const QString& key);

  // What the mouse does, callable from tests (world [m]).
  /// A polygon of the current tool's kind through `points` (snapped); returns its id ("" if < 3 points).
  QString addZone(const std::vector<QPointF>& points);
  /// A target at `at` heading towards `towards`; returns its index.
  int addTarget(const QPointF& at, const QPointF& towards);
  /// Moves vertex k of a zone to `to` (snapped); false for an unknown zone or vertex.
  bool moveVertex(const QString& zoneId, int k, const QPointF& to);
  /// `w` moved onto the nearest vertex of another zone within 8 screen pixels.
  QPointF snapped(const QPointF& w, const QString& exceptZone) const;

  /// Shows the masks the vehicle will get (bundle::rasterise on the map's cells) over the map.
  /// False and *error when the set cannot be rasterised (percent and absolute speed zones mixed).
  bool showMasks(bool on, QString* error = nullptr);
  bool masksShown() const { return masks_ != nullptr; }
  /// Cells in the keepout and speed masks when shown.
  std::size_t keepoutCells() const { return keepoutCells_; }
  std::size_t speedCells() const { return speedCells_; }

 signals:
  void zonesChanged();
  void selectionChanged(const QString& key);

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  friend class ZoneSetCommand;
  void set(const bundle::ZoneSet& z);
  void redraw();
  void drawDraft(const QPointF& cursor);
  double pixelsToWorld(double px) const;
  QString nextId(const std::string& prefix) const;
  /// What is under a world point: a vertex ("zone:K1", k), a zone body (k = -1), a target.
  QString hit(const QPointF& w, int* vertex) const;

  widgets::GridMapView* view_;
  QUndoStack* stack_;
  bundle::ZoneSet zones_;
  Tool tool_ = Tool::Select;
  double newSpeedPercent_ = 50;
  QString selection_;
  std::vector<QPointF> draft_;  // the polygon being drawn
  QGraphicsPathItem* draftItem_ = nullptr;
  QList<QGraphicsItem*> items_;
  QGraphicsPixmapItem* masks_ = nullptr;
  std::size_t keepoutCells_ = 0, speedCells_ = 0;
  // A drag in progress with the select tool (or the target tool's heading).
  QString dragKey_;
  int dragVertex_ = -1;
  QPointF dragFrom_;
  bundle::ZoneSet dragStart_;
  bool dragging_ = false;
};

}  // namespace adit::studio
