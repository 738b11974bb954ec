#include "app/studio/zones_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/studio/map_version_box.hpp"
#include "app/studio/page_host.hpp"
#include "app/studio/tool_column.hpp"
#include "app/studio/zone_editor.hpp"
#include "engine/bundle/masks.hpp"
#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/project/project.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/icons.hpp"
#include "widgets/layer_list.hpp"

namespace adit::studio {
namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

ZonesPage::ZonesPage(PageHost* host, QWidget* parent)
    : QWidget(parent),
      host_(host),
      versions_(new MapVersionBox),
      map_(new widgets::GridMapView),
      editor_(new ZoneEditor(map_, this)),
      list_(new QTreeWidget),
      name_(new QLineEdit),
      type_(new QComboBox),
      kind_(new QComboBox),
      limit_(new QDoubleSpinBox),
      yaw_(new QDoubleSpinBox),
      masks_(new QCheckBox(tr("Show the masks the vehicle gets"))),
      save_(new QPushButton(tr("Save zones"))),
      delete_(new QPushButton(tr("Delete"))),
      state_(new QLabel),
      maskNote_(new QLabel) {
  setObjectName("zonesPage");
  map_->setObjectName("zonesMap");
  map_->layerList()->hide();
  list_->setObjectName("zoneList");
  save_->setObjectName("saveZones");
  delete_->setObjectName("deleteZone");
  masks_->setObjectName("showMasks");
  state_->setObjectName("zonesState");
  state_->setWordWrap(true);
  maskNote_->setWordWrap(true);
  state_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  maskNote_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  list_->setHeaderLabels({tr("Layer"), tr("Kind"), tr("Limit / heading")});
  list_->setRootIsDecorated(false);
  list_->setMinimumWidth(200);
  type_->addItem(tr("keepout"), "keepout");
  type_->addItem(tr("speed, % of the vehicle's"), "percent");
  type_->addItem(tr("speed, m/s"), "mps");
  for (const char* k : {"dump", "draw", "parking", "other"}) kind_->addItem(k, k);
  limit_->setRange(0.1, 100);
  limit_->setDecimals(1);
  yaw_->setRange(-180, 180);
  yaw_->setSuffix(" °");
  yaw_->setWrapping(true);
  name_->setObjectName("zoneName");
  limit_->setObjectName("zoneLimit");

  auto* props = new QFormLayout;
  props->addRow(tr("Name"), name_);
  props->addRow(tr("Zone"), type_);
  props->addRow(tr("Limit"), limit_);
  props->addRow(tr("Target kind"), kind_);
  props->addRow(tr("Heading"), yaw_);

  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(versions_);
  leftLayout->addWidget(state_);
  leftLayout->addWidget(list_, 1);
  leftLayout->addLayout(props);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(delete_);
  buttons->addWidget(save_);
  leftLayout->addLayout(buttons);
  leftLayout->addWidget(masks_);
  leftLayout->addWidget(maskNote_);

  auto* tools = new QVBoxLayout;
  const auto toolButton = [&](const QString& text, const QString& tip, ZoneEditor::Tool t, const QString& name) {
    return addToolButton(tools, text, tip, name, [this, t] { editor_->setTool(t); });
  };
  toolButton(tr("Select"), tr("Choose, drag a vertex, a zone or a target; drag elsewhere to pan"),
             ZoneEditor::Tool::Select, "toolSelect")
      ->setChecked(true);
  toolButton(tr("Keepout"), tr("Click the vertices; click the first one or double-click to close"),
             ZoneEditor::Tool::Keepout, "toolKeepout");
  toolButton(tr("Speed"), tr("Click the vertices of a speed zone; click the first one or double-click to close"),
             ZoneEditor::Tool::Speed, "toolSpeed");
  toolButton(tr("Target"), tr("Press at the target's position, drag towards its heading"), ZoneEditor::Tool::Target,
             "toolTarget");
  addUndoRedo(tools, editor_->undoStack(), "Zones");
  tools->addStretch(1);
  auto* centre = new QWidget;
  auto* centreLayout = new QHBoxLayout(centre);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centreLayout->addLayout(tools);
  centreLayout->addWidget(map_, 1);

  auto* split = new QSplitter;
  split->addWidget(left);
  split->addWidget(centre);
  split->setStretchFactor(1, 1);
  split->setSizes({300, 600});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(split);

  connect(versions_, &MapVersionBox::versionChosen, this, &ZonesPage::showVersion);
  connect(editor_, &ZoneEditor::zonesChanged, this, &ZonesPage::listZones);
  connect(editor_, &ZoneEditor::selectionChanged, this, &ZonesPage::showSelected);
  connect(list_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item && !showing_) editor_->select(item->data(0, Qt::UserRole).toString());
  });
  connect(save_, &QPushButton::clicked, this, &ZonesPage::save);
  connect(delete_, &QPushButton::clicked, this, &ZonesPage::deleteSelected);
  connect(masks_, &QCheckBox::toggled, this, [this](bool on) {
    QString error;
    if (!editor_->showMasks(on, &error)) {
      maskNote_->setText(error);
      return;
    }
    listZones();
  });
  connect(name_, &QLineEdit::editingFinished, this, &ZonesPage::applyProperties);
  connect(type_, qOverload<int>(&QComboBox::activated), this, [this](int) { applyProperties(); });
  connect(kind_, qOverload<int>(&QComboBox::activated), this, [this](int) { applyProperties(); });
  connect(limit_, &QDoubleSpinBox::editingFinished, this, &ZonesPage::applyProperties);
  connect(yaw_, &QDoubleSpinBox::editingFinished, this, &ZonesPage::applyProperties);
  refresh();
}

void ZonesPage::refresh() {
  const project::Project* p = host_->currentProject();
  versions_->setProject(p);
  if (!p || versions_->mapId().isEmpty()) {
    map_->clear();
    editor_->load({});
    map_id_.clear();
    state_->setText(p ? tr("The project has no grid map yet.") : tr("Open a project to draw its vehicle layers."));
  }
}

bool ZonesPage::showVersion(const QString& mapId, const QString& version) {
  const project::Project* p = host_->currentProject();
  const project::MapRecord* m = p ? p->map(mapId.toStdString()) : nullptr;
  const project::MapVersion* v = m ? m->version(version.toStdString()) : nullptr;
  if (!v) return false;
  if (versions_->mapId() != mapId || versions_->version() != version) {
    QSignalBlocker block(versions_);
    versions_->choose(mapId, version);
  }
  try {
    map_->setMap(io::readGridMap(p->absolutePath(v->path)).map, mapId + "@" + version);
  } catch (const core::Error& e) {
    host_->fail(tr("Zones"), q(e.what()));
    return false;
  }
  // Zones belong to the map id: the same set over every version. Unsaved edits stay when only
  // the version under them changes.
  if (mapId != map_id_) {
    map_id_ = mapId;
    bundle::ZoneSet z;
    saved_json_ = bundle::zoneSetJson(z);
    if (const project::ZoneSetRecord* sets = p->zoneSets(mapId.toStdString()); sets && !sets->versions.empty()) {
      try {
        z = bundle::readZoneSet(sets->versions.back().json, p->file() + ": zones of " + mapId.toStdString());
      } catch (const core::Error& e) {
        host_->fail(tr("Zones"), q(e.what()));
      }
      saved_json_ = bundle::zoneSetJson(z);
    }
    editor_->load(z);
  } else {
    editor_->showMasks(editor_->masksShown());
  }
  listZones();
  return true;
}

bool ZonesPage::unsaved() const { return !map_id_.isEmpty() && bundle::zoneSetJson(editor_->zones()) != saved_json_; }

void ZonesPage::listZones() {
  showing_ = true;
  list_->clear();
  const bundle::ZoneSet& z = editor_->zones();
  for (const bundle::Zone& zone : z.zones) {
    const QString limit = zone.type == "keepout" ? QString()
                          : zone.speed_mps > 0   ? tr("%1 m/s").arg(zone.speed_mps)
                                                 : tr("%1 %").arg(zone.percent);
    auto* item =
        new QTreeWidgetItem(list_, {q(zone.id + (zone.name.empty() ? "" : " " + zone.name)), q(zone.type), limit});
    item->setData(0, Qt::UserRole, "zone:" + q(zone.id));
  }
  for (std::size_t i = 0; i < z.targets.size(); ++i) {
    const bundle::TargetPose& t = z.targets[i];
    auto* item = new QTreeWidgetItem(
        list_, {q(t.name), tr("target (%1)").arg(q(t.kind)), tr("%1 °").arg(t.yaw * 180.0 / M_PI, 0, 'f', 0)});
    item->setData(0, Qt::UserRole, QString("target:%1").arg(i));
  }
  for (int c = 0; c < 3; ++c) list_->resizeColumnToContents(c);
  showing_ = false;
  const project::Project* p = host_->currentProject();
  const project::ZoneSetRecord* sets = p && !map_id_.isEmpty() ? p->zoneSets(map_id_.toStdString()) : nullptr;
  const QString stored = sets && !sets->versions.empty() ? q(sets->versions.back().id) : tr("none saved yet");
  state_->setText(tr("Layers of map <b>%1</b>: %2 zones, %3 targets; zone set %4%5")
                      .arg(map_id_)
                      .arg(z.zones.size())
                      .arg(z.targets.size())
                      .arg(stored, unsaved() ? tr(" — <b>unsaved changes</b>") : QString()));
  if (editor_->masksShown())
    maskNote_->setText(tr("Masks on the map's %1 x %2 cells: %3 keepout cells (red), %4 speed-limited cells (orange).")
                           .arg(map_->map() ? map_->map()->width : 0)
                           .arg(map_->map() ? map_->map()->height : 0)
                           .arg(editor_->keepoutCells())
                           .arg(editor_->speedCells()));
  else
    maskNote_->clear();
  save_->setEnabled(unsaved());
  showSelected();
}

void ZonesPage::showSelected() {
  showing_ = true;
  const QString key = editor_->selection();
  const bundle::ZoneSet& z = editor_->zones();
  const bundle::Zone* zone = nullptr;
  const bundle::TargetPose* target = nullptr;
  if (key.startsWith("zone:"))
    for (const bundle::Zone& c : z.zones)
      if (q(c.id) == key.section(':', 1)) zone = &c;
  if (key.startsWith("target:") && key.section(':', 1).toUInt() < z.targets.size())
    target = &z.targets[key.section(':', 1).toUInt()];
  for (int i = 0; i < list_->topLevelItemCount(); ++i)
    if (list_->topLevelItem(i)->data(0, Qt::UserRole).toString() == key) list_->setCurrentItem(list_->topLevelItem(i));
  name_->setEnabled(zone || target);
  type_->setEnabled(zone);
  limit_->setEnabled(zone && zone->type == "speed");
  kind_->setEnabled(target);
  yaw_->setEnabled(target);
  delete_->setEnabled(zone || target);
  name_->setText(zone ? q(zone->name) : target ? q(target->name) : QString());
  if (zone) {
    type_->setCurrentIndex(zone->type == "keepout" ? 0 : zone->speed_mps > 0 ? 2 : 1);
    limit_->setSuffix(zone->speed_mps > 0 ? " m/s" : " %");
    limit_->setValue(zone->speed_mps > 0 ? zone->speed_mps : zone->percent);
  }
  if (target) {
    kind_->setCurrentIndex(std::max(0, kind_->findData(q(target->kind))));
    yaw_->setValue(target->yaw * 180.0 / M_PI);
  }
  showing_ = false;
}

void ZonesPage::applyProperties() {
  if (showing_) return;
  const QString key = editor_->selection();
  bundle::ZoneSet after = editor_->zones();
  if (key.startsWith("zone:")) {
    for (bundle::Zone& z : after.zones) {
      if (q(z.id) != key.section(':', 1)) continue;
      z.name = name_->text().toStdString();
      const QString type = type_->currentData().toString();
      const bool wasPercent = z.type == "speed" && z.percent > 0, wasMps = z.type == "speed" && z.speed_mps > 0;
      z.type = type == "keepout" ? "keepout" : "speed";
      z.percent = z.speed_mps = 0;
      // A zone turned into another kind starts from a usual limit; otherwise the value typed.
      if (type == "percent") z.percent = wasPercent ? std::clamp(limit_->value(), 1.0, 100.0) : 50.0;
      if (type == "mps") z.speed_mps = wasMps ? std::clamp(limit_->value(), 0.1, 10.0) : 1.5;
    }
  } else if (key.startsWith("target:")) {
    auto& t = after.targets[key.section(':', 1).toUInt()];
    t.name = name_->text().toStdString();
    t.kind = kind_->currentData().toString().toStdString();
    t.yaw = yaw_->value() * M_PI / 180.0;
  } else {
    return;
  }
  if (bundle::zoneSetJson(after) != bundle::zoneSetJson(editor_->zones()))
    editor_->change(after, tr("edit %1").arg(key));
}

bool ZonesPage::deleteSelected() {
  const QString key = editor_->selection();
  bundle::ZoneSet after = editor_->zones();
  if (key.startsWith("zone:")) {
    const auto it = std::find_if(after.zones.begin(), after.zones.end(),
                                 [&](const bundle::Zone& z) { return q(z.id) == key.section(':', 1); });
    if (it == after.zones.end()) return false;
    after.zones.erase(it);
  } else if (key.startsWith("target:") && key.section(':', 1).toUInt() < after.targets.size()) {
    after.targets.erase(after.targets.begin() + key.section(':', 1).toUInt());
  } else {
    return false;
  }
  editor_->select(QString());
  editor_->change(after, tr("delete %1").arg(key));
  return true;
}

QString ZonesPage::save() {
  project::Project* p = host_->currentProject();
  if (!p || map_id_.isEmpty()) return QString();
  std::string id;
  try {
    const std::string json = bundle::zoneSetJson(editor_->zones());
    bundle::readZoneSet(json, tr("the zones of %1").arg(map_id_).toStdString());  // what a vehicle's loader checks
    if (map_->map()) bundle::rasterise(editor_->zones(), *map_->map());           // one kind of speed limit
    id = p->addZoneSet(map_id_.toStdString(), json).id;
    saved_json_ = json;
  } catch (const core::Error& e) {
    host_->fail(tr("Save zones"), q(e.what()));
    return QString();
  }
  host_->say(tr("zones of %1 saved as zone set %2").arg(map_id_, q(id)));
  host_->projectChanged();
  listZones();
  return q(id);
}

QString ZonesPage::stateText() const { return state_->text(); }

}  // namespace adit::studio
