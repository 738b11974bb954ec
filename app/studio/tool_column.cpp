#include "app/studio/tool_column.hpp"

#include <QHBoxLayout>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "widgets/icons.hpp"

namespace adit::studio {

QToolButton* addToolButton(QVBoxLayout* column, const QString& text, const QString& tip, const QString& name,
                           const std::function<void()>& chosen) {
  auto* b = new QToolButton;
  b->setText(text);
  b->setToolTip(tip);
  b->setObjectName(name);
  b->setCheckable(true);
  b->setAutoExclusive(true);
  b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  QObject::connect(b, &QToolButton::toggled, b, [chosen](bool on) {
    if (on) chosen();
  });
  column->addWidget(b);
  return b;
}

void addUndoRedo(QVBoxLayout* column, QUndoStack* stack, const QString& suffix) {
  auto* row = new QHBoxLayout;
  for (const bool undo : {true, false}) {
    auto* b = new QToolButton;
    b->setIcon(widgets::icon(undo ? "undo" : "redo"));
    b->setToolTip(undo ? QObject::tr("Undo") : QObject::tr("Redo"));
    b->setObjectName((undo ? "undo" : "redo") + suffix);
    QObject::connect(b, &QToolButton::clicked, stack, undo ? &QUndoStack::undo : &QUndoStack::redo);
    row->addWidget(b);
  }
  column->addLayout(row);
}

}  // namespace adit::studio
