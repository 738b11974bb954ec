#pragma once
// The application's icons (SVG, resources/icons/) and style sheet, compiled into the
// widgets library as Qt resources.

#include <QIcon>
#include <QString>

namespace adit::widgets {

/// resources/icons/<name>.svg; an empty icon for an unknown name.
QIcon icon(const QString& name);
/// resources/style.qss.
QString styleSheet();
/// Registers the resources (needed once when linking the static library).
void initResources();

}  // namespace adit::widgets
