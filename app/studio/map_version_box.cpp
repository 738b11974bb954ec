#include "app/studio/map_version_box.hpp"

#include <QShowEvent>

#include "engine/project/project.hpp"

namespace adit::studio {
namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

MapVersionBox::MapVersionBox(QWidget* parent) : QComboBox(parent) {
  setObjectName("mapVersion");
  setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  setMinimumContentsLength(18);
  connect(this, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int) { announce(); });
}

void MapVersionBox::announce() {
  if (mapId().isEmpty()) return;
  pending_ = !isVisible();
  if (!pending_) emit versionChosen(mapId(), version());
}

void MapVersionBox::showEvent(QShowEvent* e) {
  QComboBox::showEvent(e);
  if (pending_) announce();
}

void MapVersionBox::setProject(const project::Project* p, bool gridOnly) {
  const QString keep = currentData().toString();
  QSignalBlocker block(this);
  clear();
  if (p)
    for (const project::MapRecord& m : p->maps()) {
      if (gridOnly && m.kind != project::ArtifactKind::GridMap) continue;
      for (auto v = m.versions.rbegin(); v != m.versions.rend(); ++v) {
        QString text = q(m.id + "@" + v->id + " — " + v->operation);
        if (&*v == &m.current()) text += tr(" — current");
        if (const review::Review* r = p->reviewOf(m.id, v->id)) text += tr(" — review %1").arg(q(r->state()));
        addItem(text, q(m.id + "@" + v->id));
      }
    }
  const int k = findData(keep);
  setCurrentIndex(k >= 0 ? k : (count() > 0 ? 0 : -1));
  block.unblock();
  if (currentData().toString() != keep) announce();
}

QString MapVersionBox::mapId() const { return currentData().toString().section('@', 0, 0); }
QString MapVersionBox::version() const { return currentData().toString().section('@', 1); }

bool MapVersionBox::choose(const QString& mapId, const QString& version) {
  const int k = findData(mapId + "@" + version);
  if (k < 0) return false;
  if (k == currentIndex())
    emit versionChosen(mapId, version);
  else
    setCurrentIndex(k);
  return true;
}

}  // namespace adit::studio
