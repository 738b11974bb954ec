#pragma once
// The column of tools beside a workflow tab's map (Review's edit tools, Zones' drawing
// tools): checkable buttons of which one is on, and the undo / redo pair of the tab's stack.

#include <QString>
#include <functional>

class QToolButton;
class QUndoStack;
class QVBoxLayout;

namespace adit::studio {

/// A checkable, mutually exclusive tool button added to `column`; `chosen` runs when it is switched on.
QToolButton* addToolButton(QVBoxLayout* column, const QString& text, const QString& tip, const QString& name,
                           const std::function<void()>& chosen);
/// Undo and redo buttons of `stack` side by side, named "undo" + suffix and "redo" + suffix
/// ("undoEdit", "redoEdit").
void addUndoRedo(QVBoxLayout* column, QUndoStack* stack, const QString& suffix);

}  // namespace adit::studio
