#include "app/studio/merge_page.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGraphicsPolygonItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QStackedWidget>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>
#include <nlohmann/json.hpp>

#include "app/studio/map_version_box.hpp"
#include "app/studio/page_host.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/pose.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/project/project.hpp"
#include "engine/project/step_registry.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/layer_list.hpp"

namespace adit::studio {
namespace {

using nlohmann::json;
QString q(const std::string& s) { return QString::fromStdString(s); }
double rad(double deg) { return deg * M_PI / 180.0; }

// B's cells drawn in A: a planar pose as Qt's row-vector transform.
QTransform placement(double x, double y, double yawDeg) {
  const double c = std::cos(rad(yawDeg)), s = std::sin(rad(yawDeg));
  return QTransform(c, s, -s, c, x, y);
}

double number(const json& j, const char* a, const char* b = nullptr) {
  const json* v = &j;
  for (const char* k : {a, b}) {
    if (!k) break;
    if (!v->is_object() || !v->contains(k)) return std::nan("");
    v = &(*v)[k];
  }
  return v->is_number() ? v->get<double>() : std::nan("");
}

widgets::GridMapView* smallView(const QString& name) {
  auto* v = new widgets::GridMapView;
  v->setObjectName(name);
  v->layerList()->hide();
  return v;
}

}  // namespace

MergePage::MergePage(PageHost* host, QWidget* parent)
    : QWidget(parent),
      host_(host),
      base_(new MapVersionBox),
      update_(new QComboBox),
      x_(new QDoubleSpinBox),
      y_(new QDoubleSpinBox),
      yaw_(new QDoubleSpinBox),
      fromRun_(new QComboBox),
      layout_(new QComboBox),
      acceptReason_(new QLineEdit),
      run_button_(new QPushButton(tr("Run merge"))),
      force_(new QPushButton(tr("Merge anyway"))),
      accept_(new QPushButton(tr("Accept C"))),
      reject_(new QPushButton(tr("Reject"))),
      restore_(new QPushButton(tr("Restore"))),
      drag_(new QPushButton(tr("Drag B"))),
      blend_(new QSlider(Qt::Horizontal)),
      numbers_(new QLabel),
      views_(new QStackedWidget),
      overlay_(smallView("mergeOverlay")),
      a_(smallView("mergeA")),
      b_(smallView("mergeB")),
      c_(smallView("mergeC")),
      history_(new QTreeWidget) {
  setObjectName("mergePage");
  update_->setEditable(true);
  update_->setObjectName("updateMap");
  update_->setToolTip(tr("The update map B (map_server YAML): a grid of the drive after the blast"));
  update_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  update_->setMinimumContentsLength(16);
  for (QDoubleSpinBox* s : {x_, y_}) {
    s->setRange(-9999, 9999);
    s->setDecimals(2);
    s->setSingleStep(0.1);
  }
  yaw_->setRange(-180, 180);
  yaw_->setWrapping(true);
  yaw_->setDecimals(1);
  fromRun_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  fromRun_->setMinimumContentsLength(10);
  fromRun_->setToolTip(tr("The update drive's localization on A: its first pose is where B starts"));
  drag_->setCheckable(true);
  drag_->setObjectName("dragUpdate");
  drag_->setToolTip(tr("Drag B over A: left button moves it, right button (or Shift) turns it about its middle"));
  blend_->setRange(0, 100);
  blend_->setValue(60);
  blend_->setObjectName("blend");
  blend_->setToolTip(tr("B's opacity over A"));
  layout_->addItems({tr("B over A"), tr("A, B and C side by side")});
  numbers_->setObjectName("mergeNumbers");
  numbers_->setWordWrap(true);
  numbers_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  numbers_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  acceptReason_->setPlaceholderText(tr("why merge a refused alignment (recorded)"));
  history_->setObjectName("versionHistory");
  history_->setHeaderLabels({tr("Version"), tr("Made by"), tr("Created")});
  history_->setRootIsDecorated(false);
  run_button_->setObjectName("runMerge");
  accept_->setObjectName("acceptMerge");
  reject_->setObjectName("rejectMerge");
  accept_->setToolTip(tr("Keep the merged map C as the current version"));
  reject_->setToolTip(tr("Keep A: it is restored as a new current version (the merge stays in the history)"));

  auto* form = new QFormLayout;
  form->addRow(tr("Base A"), base_);
  auto* updateRow = new QHBoxLayout;
  updateRow->addWidget(update_, 1);
  auto* browse = new QPushButton(tr("…"));
  updateRow->addWidget(browse);
  form->addRow(tr("Update B"), updateRow);
  auto* guess = new QHBoxLayout;
  guess->addWidget(x_);
  guess->addWidget(y_);
  guess->addWidget(yaw_);
  form->addRow(tr("B in A [m, m, °]"), guess);
  auto* guessFrom = new QHBoxLayout;
  guessFrom->addWidget(drag_);
  guessFrom->addWidget(fromRun_, 1);
  form->addRow(tr("Guess"), guessFrom);

  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addLayout(form);
  leftLayout->addWidget(run_button_);
  leftLayout->addWidget(numbers_);
  auto* forceRow = new QHBoxLayout;
  forceRow->addWidget(acceptReason_, 1);
  forceRow->addWidget(force_);
  leftLayout->addLayout(forceRow);
  auto* decide = new QHBoxLayout;
  decide->addWidget(accept_);
  decide->addWidget(reject_);
  leftLayout->addLayout(decide);
  leftLayout->addWidget(new QLabel(tr("<b>Version history</b>")));
  leftLayout->addWidget(history_, 1);
  leftLayout->addWidget(restore_);

  // A and B side by side above C, so that three maps fit beside the project's docks.
  auto* side = new QWidget;
  auto* sideLayout = new QGridLayout(side);
  sideLayout->setContentsMargins(0, 0, 0, 0);
  int k = 0;
  for (auto [v, title] : {std::pair{a_, tr("A (base)")}, {b_, tr("B (update)")}, {c_, tr("C (merged)")}}) {
    auto* col = new QVBoxLayout;
    col->addWidget(new QLabel(title));
    col->addWidget(v, 1);
    sideLayout->addLayout(col, k / 2, k % 2, 1, k == 2 ? 2 : 1);
    ++k;
  }
  views_->addWidget(overlay_);
  views_->addWidget(side);
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  auto* viewBar = new QHBoxLayout;
  viewBar->addWidget(layout_);
  viewBar->addWidget(new QLabel(tr("blend")));
  viewBar->addWidget(blend_, 1);
  rightLayout->addLayout(viewBar);
  rightLayout->addWidget(views_, 1);

  auto* split = new QSplitter;
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(1, 1);
  split->setSizes({300, 500});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(split);

  overlay_->view()->viewport()->installEventFilter(this);
  connect(base_, &MapVersionBox::versionChosen, this, &MergePage::setBase);
  connect(update_, &QComboBox::textActivated, this, &MergePage::setUpdate);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f =
        QFileDialog::getOpenFileName(this, tr("Update map B"), update_->currentText(), tr("Grid maps (*.yaml)"));
    if (!f.isEmpty()) setUpdate(f);
  });
  for (QDoubleSpinBox* s : {x_, y_, yaw_})
    connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double) { placeUpdate(); });
  connect(fromRun_, qOverload<int>(&QComboBox::activated), this, [this](int k) {
    if (k > 0) guessFromLocalization(fromRun_->itemData(k).toString());
  });
  connect(drag_, &QPushButton::toggled, this, [this](bool on) {
    overlay_->view()->setDragMode(on ? QGraphicsView::NoDrag : QGraphicsView::ScrollHandDrag);
    views_->setCurrentIndex(0);
    layout_->setCurrentIndex(0);
  });
  connect(run_button_, &QPushButton::clicked, this, [this] { runMerge(); });
  connect(force_, &QPushButton::clicked, this, [this] {
    if (acceptReason_->text().trimmed().isEmpty())
      host_->fail(tr("Merge anyway"), tr("say why the refused alignment is merged (it is recorded)"));
    else
      runMerge(acceptReason_->text().trimmed());
  });
  connect(accept_, &QPushButton::clicked, this, &MergePage::accept);
  connect(reject_, &QPushButton::clicked, this, &MergePage::reject);
  connect(restore_, &QPushButton::clicked, this, [this] {
    if (auto* item = history_->currentItem()) restore(item->text(0));
  });
  connect(layout_, qOverload<int>(&QComboBox::activated), this, &MergePage::setLayout);
  connect(blend_, &QSlider::valueChanged, this, &MergePage::setBlend);
  refresh();
}

MergePage::~MergePage() = default;

void MergePage::refresh() {
  const project::Project* p = host_->currentProject();
  base_->setProject(p);
  // The project's grid maps that are not versions already: update candidates.
  const QString keep = update_->currentText();
  update_->clear();
  fromRun_->clear();
  fromRun_->addItem(tr("from the update drive's localization…"));
  if (p) {
    for (const project::RunRecord& r : p->runs()) {
      if (r.status != project::RunStatus::Succeeded) continue;
      if (r.step == "grid") update_->addItem(q(p->outputFolder(r) + "/map.yaml"));
      if (r.step == "localize") fromRun_->addItem(tr("localize run %1").arg(q(r.id)), q(r.id));
    }
  }
  update_->setCurrentText(keep);
  if (!p) {  // nothing of a closed project stays on screen
    clearResult();
    overlay_->clear();
    numbers_->clear();
    map_id_.clear(), base_version_.clear();
  }
  listHistory();
  accept_->setEnabled(false);
  reject_->setEnabled(false);
  force_->setEnabled(refused_);
  acceptReason_->setEnabled(refused_);
}

bool MergePage::setBase(const QString& mapId, const QString& version) {
  const project::Project* p = host_->currentProject();
  const project::MapRecord* m = p ? p->map(mapId.toStdString()) : nullptr;
  const project::MapVersion* v = m ? m->version(version.toStdString()) : nullptr;
  if (!v) return false;
  {
    QSignalBlocker block(base_);
    base_->choose(mapId, version);
  }
  try {
    overlay_->setMap(io::readGridMap(p->absolutePath(v->path)).map, tr("A: %1@%2").arg(mapId, version));
  } catch (const core::Error& e) {
    host_->fail(tr("Merge"), q(e.what()));
    return false;
  }
  map_id_ = mapId, base_version_ = version;
  listHistory();
  return true;
}

bool MergePage::setUpdate(const QString& mapYaml) {
  core::GridMap b;
  try {
    b = io::readGridMap(mapYaml.toStdString()).map;
  } catch (const core::Error& e) {
    host_->fail(tr("Merge"), q(e.what()));
    return false;
  }
  update_->setCurrentText(mapYaml);
  updateCentre_ = QPointF(b.origin.x + 0.5 * b.width * b.resolution, b.origin.y + 0.5 * b.height * b.resolution);
  overlay_->setOverlay(b, tr("B: %1").arg(QFileInfo(mapYaml).fileName()), QColor(230, 40, 120));
  setBlend(blend_->value());
  placeUpdate();
  return true;
}

void MergePage::setGuess(double x, double y, double yawDeg) {
  QSignalBlocker bx(x_), by(y_), byaw(yaw_);
  x_->setValue(x);
  y_->setValue(y);
  yaw_->setValue(std::remainder(yawDeg, 360.0));
  placeUpdate();
}

double MergePage::guessX() const { return x_->value(); }
double MergePage::guessY() const { return y_->value(); }
double MergePage::guessYawDeg() const { return yaw_->value(); }

void MergePage::placeUpdate() { overlay_->setOverlayPlacement(placement(x_->value(), y_->value(), yaw_->value())); }

void MergePage::dragUpdate(const QPointF& from, const QPointF& to, bool rotate) {
  if (!rotate) return setGuess(x_->value() + to.x() - from.x(), y_->value() + to.y() - from.y(), yaw_->value());
  // Turned about the middle of B's footprint, which stays where it is drawn.
  const QPointF c = placement(x_->value(), y_->value(), yaw_->value()).map(updateCentre_);
  const double turn = std::atan2(to.y() - c.y(), to.x() - c.x()) - std::atan2(from.y() - c.y(), from.x() - c.x());
  const double yaw = yaw_->value() + turn * 180.0 / M_PI;
  const QPointF moved = placement(0, 0, yaw).map(updateCentre_);
  setGuess(c.x() - moved.x(), c.y() - moved.y(), yaw);
}

bool MergePage::eventFilter(QObject* watched, QEvent* e) {
  if (!drag_->isChecked() || watched != overlay_->view()->viewport()) return QWidget::eventFilter(watched, e);
  const auto* m = dynamic_cast<QMouseEvent*>(e);
  if (!m) return QWidget::eventFilter(watched, e);
  const QPointF w = overlay_->view()->mapToScene(m->pos());
  switch (e->type()) {
    case QEvent::MouseButtonPress:
      dragging_ = true;
      rotating_ = m->button() == Qt::RightButton || (m->modifiers() & Qt::ShiftModifier);
      dragFrom_ = w;
      return true;
    case QEvent::MouseMove:
      if (!dragging_) return false;
      dragUpdate(dragFrom_, w, rotating_);
      dragFrom_ = w;
      return true;
    case QEvent::MouseButtonRelease: dragging_ = false; return true;
    default: return QWidget::eventFilter(watched, e);
  }
}

bool MergePage::guessFromLocalization(const QString& runId) {
  const project::Project* p = host_->currentProject();
  const project::RunRecord* r = p ? p->run(runId.toStdString()) : nullptr;
  if (!r || r->step != "localize") return false;
  try {
    const core::Trajectory t = io::readTum(p->outputFolder(*r) + "/poses.tum");
    if (t.empty()) throw core::Error(p->outputFolder(*r) + "/poses.tum", "", "has no poses");
    // B was mapped from the start of the update drive: where the drive started on A is B's origin in A.
    const core::Pose2 start = core::toPose2(t[0].pose);
    setGuess(start.x, start.y, start.yaw * 180.0 / M_PI);
  } catch (const core::Error& e) {
    host_->fail(tr("Merge"), q(e.what()));
    return false;
  }
  host_->say(tr("initial guess from the first pose of localize run %1").arg(runId));
  return true;
}

widgets::Job* MergePage::runMerge(const QString& acceptReason) {
  const project::Project* p = host_->currentProject();
  const project::MapRecord* m = p ? p->map(map_id_.toStdString()) : nullptr;
  const project::MapVersion* v = m ? m->version(base_version_.toStdString()) : nullptr;
  if (!v || update_->currentText().isEmpty()) {
    host_->fail(tr("Merge"), tr("choose the base version A and the update map B first"));
    return nullptr;
  }
  const project::Step& step = project::stepNamed("merge");
  project::StepInputs in;
  in.set("base", p->absolutePath(v->path));
  in.set("update", update_->currentText().toStdString());
  in.set("initial", QString("%1,%2,%3")
                        .arg(x_->value(), 0, 'f', 3)
                        .arg(y_->value(), 0, 'f', 3)
                        .arg(yaw_->value(), 0, 'f', 3)
                        .toStdString());
  if (!acceptReason.isEmpty()) in.set("accept", acceptReason.toStdString());
  return host_->runStepJob(
      step, std::shared_ptr<project::StepParams>(step.makeParams()), in,
      [this](const project::RunRecord& r) { showMergeRun(q(r.id)); }, map_id_);
}

void MergePage::clearResult() {
  qDeleteAll(regions_);
  regions_.clear();
  regionCount_ = 0;
  run_.clear();
  refused_ = false;
  found_shift_ = {};
  found_yaw_ = 0;
  for (widgets::GridMapView* v : {a_, b_, c_}) v->clear();
}

bool MergePage::showMergeRun(const QString& runId) {
  const project::Project* p = host_->currentProject();
  const project::RunRecord* r = p ? p->run(runId.toStdString()) : nullptr;
  if (!r || r->step != "merge") return false;
  clearResult();
  const std::string folder = p->outputFolder(*r);
  // A run that failed before aligning (B placed off A, say) has no diff.json: its error is the reason.
  json d = {{"refused", true}, {"reason", r->error}};
  if (QFileInfo::exists(q(folder + "/diff.json"))) try {
      d = json::parse(core::readFile(folder + "/diff.json"));
    } catch (const std::exception& e) {
      d["reason"] = std::string("diff.json cannot be read: ") + e.what();
    }
  run_ = runId;
  if (const auto mv = p->mapVersionOf(p->absolutePath(r->input("base")->value))) {
    map_id_ = q(mv->first->id), base_version_ = q(mv->second->id);
    QSignalBlocker block(base_);
    base_->choose(map_id_, base_version_);
  }
  update_->setCurrentText(q(p->absolutePath(r->input("update")->value)));
  refused_ = d.value("refused", false);
  const json& a = d.contains("alignment") ? d["alignment"] : json::object();
  const double tx = number(a, "transform", "x"), ty = number(a, "transform", "y"),
               tyaw = number(a, "transform", "yaw_deg");
  if (!refused_ && std::isfinite(tx)) found_shift_ = QPointF(tx, ty), found_yaw_ = tyaw;
  try {
    const core::GridMap A = io::readGridMap(p->absolutePath(r->input("base")->value)).map;
    const core::GridMap B = io::readGridMap(p->absolutePath(r->input("update")->value)).map;
    overlay_->setMap(A, tr("A"));
    overlay_->setOverlay(B, tr("B"), QColor(230, 40, 120));
    updateCentre_ = QPointF(B.origin.x + 0.5 * B.width * B.resolution, B.origin.y + 0.5 * B.height * B.resolution);
    a_->setMap(A, tr("A"));
    b_->setMap(B, tr("B"));
    if (QFileInfo::exists(q(folder + "/map.yaml"))) c_->setMap(io::readGridMap(folder + "/map.yaml").map, tr("C"));
  } catch (const core::Error& e) {
    host_->fail(tr("Merge"), q(e.what()));
  }
  // B drawn where the run placed it (its guess when refused).
  if (!refused_ && std::isfinite(tx))
    setGuess(tx, ty, tyaw);
  else if (d.contains("alignment") && a.contains("initial"))
    setGuess(number(a, "initial", "x"), number(a, "initial", "y"), number(a, "initial", "yaw_deg"));
  setBlend(blend_->value());
  // The changed regions, dashed (as the room-and-pillar paper's figures 20-25), with their areas.
  int regions = 0;
  double area = 0;
  if (d.contains("diff") && d["diff"].contains("regions"))
    for (const json& region : d["diff"]["regions"]) {
      QPolygonF poly;
      for (const json& v : region.value("polygon", json::array()))
        if (v.is_array() && v.size() == 2) poly << QPointF(v[0].get<double>(), v[1].get<double>());
      const double m2 = region.value("area_m2", 0.0);
      area += m2;
      ++regions;
      for (widgets::GridMapView* view : {overlay_, c_}) {
        QPen pen(QColor(0, 170, 255), 2, Qt::DashLine);
        pen.setCosmetic(true);
        auto* item = view->view()->scene()->addPolygon(poly, pen);
        item->setZValue(9);
        regions_ << item;
        auto* label = view->view()->scene()->addSimpleText(tr("%1 m²").arg(m2, 0, 'f', 1));
        label->setBrush(QColor(0, 120, 200));
        label->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        label->setPos(poly.boundingRect().topLeft());
        label->setZValue(10);
        regions_ << label;
      }
    }
  regionCount_ = regions;
  const auto pct = [](double v) { return std::isfinite(v) ? QString("%1 %").arg(100 * v, 0, 'f', 0) : QString("–"); };
  QString text = refused_
                     ? tr("<b>Not merged</b> (run %1): %2<br>").arg(runId, q(d.value("reason", "")).toHtmlEscaped())
                     : tr("<b>Merged</b> (run %1)%2<br>")
                           .arg(runId, d.contains("accepted_refusal") || r->input("accept")
                                           ? tr(", a refused alignment accepted by hand")
                                           : QString());
  if (d.contains("alignment")) {
    text += tr("correlation %1 (at least %2), overlap %3 (at least %4)<br>")
                .arg(number(a, "correlation"), 0, 'f', 3)
                .arg(number(a, "min_correlation"), 0, 'f', 2)
                .arg(number(a, "overlap"), 0, 'f', 3)
                .arg(number(a, "min_overlap"), 0, 'f', 2);
    text += tr("walls agreeing: B on A %1, A on B %2; conditioning %3<br>")
                .arg(pct(number(a, "walls_b_on_a")), pct(number(a, "walls_a_on_b")))
                .arg(number(a, "conditioning"), 0, 'f', 2);
  }
  if (d.contains("overlap"))
    text += tr("omega %1, wall omega %2 outside the change<br>")
                .arg(number(d, "overlap", "omega"), 0, 'f', 3)
                .arg(number(d, "overlap", "wall_omega"), 0, 'f', 3);
  if (!refused_)
    text += tr("B in A: x %1 m, y %2 m, yaw %3°<br>").arg(tx, 0, 'f', 3).arg(ty, 0, 'f', 3).arg(tyaw, 0, 'f', 3);
  text += tr("%1 changed region(s), %2 m²").arg(regions).arg(area, 0, 'f', 1);
  numbers_->setText(text);
  force_->setEnabled(refused_);
  acceptReason_->setEnabled(refused_);
  // The version the run made (C), and whether it is still the current one.
  const project::MapRecord* m = p->map(map_id_.toStdString());
  bool isCurrent = false, made = false;
  if (m)
    for (const project::MapVersion& v : m->versions)
      if (v.run == r->id) made = true, isCurrent = &v == &m->current();
  accept_->setEnabled(made && isCurrent);
  reject_->setEnabled(made && isCurrent);
  listHistory();
  return true;
}

int MergePage::changedRegionsShown() const { return regionCount_; }
QString MergePage::numbersText() const { return numbers_->text(); }

bool MergePage::accept() {
  const project::Project* p = host_->currentProject();
  const project::MapRecord* m = p ? p->map(map_id_.toStdString()) : nullptr;
  if (!m || run_.isEmpty() || q(m->current().run) != run_) return false;
  host_->say(tr("merge run %1 accepted: %2@%3 is the current version").arg(run_, map_id_, q(m->current().id)));
  accept_->setEnabled(false);
  reject_->setEnabled(false);
  return true;
}

QString MergePage::reject() {
  const project::Project* p = host_->currentProject();
  const project::MapRecord* m = p ? p->map(map_id_.toStdString()) : nullptr;
  if (!m || run_.isEmpty() || q(m->current().run) != run_) return QString();
  const QString base = q(m->current().parent);
  const QString v = restore(base);
  if (!v.isEmpty()) host_->say(tr("merge run %1 rejected: %2 restored as %3").arg(run_, base, v));
  accept_->setEnabled(false);
  reject_->setEnabled(false);
  return v;
}

QString MergePage::restore(const QString& version) {
  project::Project* p = host_->currentProject();
  if (!p || map_id_.isEmpty()) return QString();
  std::string id;
  try {
    id = p->restoreMapVersion(map_id_.toStdString(), version.toStdString()).id;
  } catch (const core::Error& e) {
    host_->fail(tr("Restore"), q(e.what()));
    return QString();
  }
  host_->projectChanged();
  listHistory();
  return q(id);
}

void MergePage::listHistory() {
  history_->clear();
  const project::Project* p = host_->currentProject();
  const project::MapRecord* m = p ? p->map(map_id_.toStdString()) : nullptr;
  if (!m) return;
  for (auto v = m->versions.rbegin(); v != m->versions.rend(); ++v) {
    QString how = q(v->operation);
    if (!v->parent.empty()) how += tr(" of %1").arg(q(v->parent));
    if (v->operation == "restore") {
      const json d = json::parse(v->details.empty() ? "{}" : v->details, nullptr, false);
      if (d.is_object() && d.contains("restored_from"))
        how = tr("restore of %1").arg(q(d["restored_from"].get<std::string>()));
    }
    if (!v->run.empty()) how += tr(" (run %1)").arg(q(v->run));
    if (&*v == &m->current()) how += tr(" — current");
    new QTreeWidgetItem(history_, {q(v->id), how, q(v->created)});
  }
  history_->resizeColumnToContents(0);
}

QStringList MergePage::history() const {
  QStringList out;
  for (int i = 0; i < history_->topLevelItemCount(); ++i)
    out << history_->topLevelItem(i)->text(0) + " " + history_->topLevelItem(i)->text(1);
  return out;
}

void MergePage::setLayout(int mode) {
  layout_->setCurrentIndex(mode);
  views_->setCurrentIndex(mode);
  if (mode == 1)
    for (widgets::GridMapView* v : {a_, b_, c_}) v->fitToWindow();
}

void MergePage::setBlend(int percent) {
  blend_->setValue(percent);
  overlay_->setLayerOpacity("overlay", percent / 100.0);
}

}  // namespace adit::studio
