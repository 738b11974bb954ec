#include "widgets/icons.hpp"

#include <QFile>

static void initAditResources() { Q_INIT_RESOURCE(adit); }

namespace adit::widgets {

void initResources() {
  static const bool once = [] {
    initAditResources();
    return true;
  }();
  (void)once;
}

QIcon icon(const QString& name) {
  initResources();
  const QString path = ":/icons/" + name + ".svg";
  return QFile::exists(path) ? QIcon(path) : QIcon();
}

QString styleSheet() {
  initResources();
  QFile f(":/style.qss");
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

}  // namespace adit::widgets
