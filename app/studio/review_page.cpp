#include "app/studio/review_page.hpp"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGraphicsPolygonItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>

#include "app/studio/map_version_box.hpp"
#include "app/studio/page_host.hpp"
#include "app/studio/replay_items.hpp"
#include "app/studio/tool_column.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/progress.hpp"
#include "engine/core/temp_folder.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/text_lines.hpp"
#include "engine/project/map_workflow.hpp"
#include "engine/project/step_registry.hpp"
#include "engine/review/review_params.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/icons.hpp"
#include "widgets/layer_list.hpp"

namespace adit::studio {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QColor severityColour(const std::string& s) {
  return s == "blocking" ? QColor(230, 40, 40) : s == "warning" ? QColor(255, 160, 0) : QColor(60, 160, 255);
}

QRectF boxOf(const review::Finding& f, double margin) {
  return QRectF(QPointF(f.x_min - margin, f.y_min - margin), QPointF(f.x_max + margin, f.y_max + margin));
}

}  // namespace

struct ReviewPage::Shown {
  std::string map_id, version, path;
  core::GridMap map;
  std::string cloud_path;  // the 3D map the band comes from ("" for none)
  std::vector<QPointF> band;
  std::string selected;
};

ReviewPage::ReviewPage(PageHost* host, QWidget* parent)
    : QWidget(parent),
      host_(host),
      versions_(new MapVersionBox),
      find_(new QPushButton(tr("Find findings"))),
      apply_(new QPushButton(tr("Apply"))),
      discard_(new QPushButton(tr("Discard"))),
      sign_(new QPushButton(tr("Sign off"))),
      findings_(new QTreeWidget),
      state_(new QLabel),
      evidence_(new QLabel),
      bandNote_(new QLabel),
      note_(new QLineEdit),
      name_(new QLineEdit),
      role_(new QLineEdit),
      statement_(new QPlainTextEdit),
      brush_(new QDoubleSpinBox),
      map_(new widgets::GridMapView),
      band_(new widgets::GridMapView),
      tools_(new MapEditTools(map_, this)) {
  setObjectName("reviewPage");
  find_->setObjectName("findFindings");
  apply_->setObjectName("applyEdits");
  discard_->setObjectName("discardEdits");
  sign_->setObjectName("signOff");
  findings_->setObjectName("findings");
  state_->setObjectName("reviewState");
  evidence_->setObjectName("evidence");
  evidence_->setWordWrap(true);
  evidence_->setTextFormat(Qt::RichText);
  evidence_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  state_->setWordWrap(true);
  bandNote_->setWordWrap(true);
  map_->setObjectName("reviewMap");
  band_->setObjectName("wallBand");
  findings_->setHeaderLabels({tr("Finding"), tr("Kind"), tr("Severity"), tr("Status"), tr("Summary")});
  findings_->setMinimumWidth(200);
  state_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  evidence_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  bandNote_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  findings_->setRootIsDecorated(false);
  findings_->setAlternatingRowColors(true);
  findings_->header()->setStretchLastSection(true);

  // Top: the version and finding.
  auto* top = new QHBoxLayout;
  versions_->setToolTip(tr("The map version reviewed"));
  top->addWidget(versions_, 1);
  top->addWidget(find_);

  // Left: the findings, the chosen one's evidence and decision, the sign-off.
  auto* decide = new QHBoxLayout;
  note_->setPlaceholderText(tr("note (what was seen; needed for Noted)"));
  note_->setObjectName("findingNote");
  const auto decision = [&](const QString& text, const QString& status) {
    auto* b = new QToolButton;
    b->setText(text);
    b->setObjectName("mark-" + status);
    connect(b, &QPushButton::clicked, this, [this, status] {
      if (shown_ && !shown_->selected.empty()) markFinding(q(shown_->selected), status, note_->text());
    });
    decide->addWidget(b);
    decisions_ << b;
  };
  decision(tr("Accept"), "accepted");
  decision(tr("Fixed"), "fixed");
  decision(tr("Noted"), "noted");
  decision(tr("Reopen"), "open");

  auto* signBox = new QGroupBox(tr("Sign-off"));
  auto* signForm = new QFormLayout(signBox);
  name_->setObjectName("signName");
  role_->setObjectName("signRole");
  statement_->setObjectName("signStatement");
  statement_->setPlaceholderText(tr("e.g. The map matches the drive and the site survey; fit for autonomous haulage."));
  statement_->setMaximumHeight(60);
  signForm->addRow(tr("Name"), name_);
  signForm->addRow(tr("Role"), role_);
  signForm->addRow(tr("Statement"), statement_);
  signForm->addRow(sign_);

  auto* left = new QWidget;
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addLayout(top);
  leftLayout->addWidget(state_);
  leftLayout->addWidget(findings_, 3);
  leftLayout->addWidget(evidence_, 1);
  leftLayout->addWidget(note_);
  leftLayout->addLayout(decide);
  leftLayout->addWidget(signBox);

  // Centre: the edit tools over the map.
  auto* editBar = new QVBoxLayout;
  const auto toolButton = [&](const QString& text, const QString& tip, MapEditTools::Tool t, const QString& name) {
    return addToolButton(editBar, text, tip, name, [this, t] { tools_->setTool(t); });
  };
  toolButton(tr("Pan"), tr("Pan and zoom the map"), MapEditTools::Tool::None, "toolNavigate")->setChecked(true);
  toolButton(tr("Erase"), tr("Brush: the cells under it become free"), MapEditTools::Tool::Erase, "toolErase");
  toolButton(tr("Wall"), tr("Drag a straight wall of the brush's thickness"), MapEditTools::Tool::Wall, "toolWall");
  toolButton(tr("Fill free"), tr("Brush: unknown cells under it become free"), MapEditTools::Tool::FillFree,
             "toolFillFree");
  toolButton(tr("Fill rock"), tr("Brush: unknown cells under it become occupied"), MapEditTools::Tool::FillOccupied,
             "toolFillOccupied");
  brush_->setObjectName("brushSize");
  brush_->setRange(0.05, 5.0);
  brush_->setSingleStep(0.05);
  brush_->setValue(0.3);
  brush_->setSuffix(" m");
  brush_->setToolTip(tr("Brush size (a wall's thickness)"));
  connect(brush_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) { tools_->setBrush(v); });
  editBar->addWidget(brush_);
  addUndoRedo(editBar, tools_->undoStack(), "Edit");
  editBar->addWidget(apply_);
  editBar->addWidget(discard_);
  editBar->addStretch(1);
  auto* centre = new QWidget;
  auto* centreLayout = new QHBoxLayout(centre);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centreLayout->addLayout(editBar);
  centreLayout->addWidget(map_, 1);
  map_->layerList()->hide();  // one map and its findings: the room goes to the map

  // Right: the 3D map's wall band at the chosen finding.
  auto* right = bandPanel_ = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  auto* bandTitle = new QLabel(tr("<b>3D map: wall band at the 2D LiDARs' height</b>"));
  bandTitle->setWordWrap(true);
  rightLayout->addWidget(bandTitle);
  rightLayout->addWidget(bandNote_);
  rightLayout->addWidget(band_, 1);
  band_->layerList()->hide();

  auto* split = new QSplitter;
  split->addWidget(left);
  split->addWidget(centre);
  split->addWidget(right);
  split->setStretchFactor(1, 1);
  split->setSizes({330, 520, 260});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(split, 1);

  connect(versions_, &MapVersionBox::versionChosen, this, &ReviewPage::showVersion);
  connect(find_, &QPushButton::clicked, this, &ReviewPage::findFindings);
  connect(findings_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item) selectFinding(item->text(0));
  });
  connect(apply_, &QPushButton::clicked, this, &ReviewPage::applyEdits);
  connect(discard_, &QPushButton::clicked, tools_, &MapEditTools::clear);
  connect(sign_, &QPushButton::clicked, this,
          [this] { signOff(name_->text(), role_->text(), statement_->toPlainText()); });
  connect(tools_, &MapEditTools::editsChanged, this, &ReviewPage::previewEdits);
  tools_->setFixesOf([this](const review::MapEdit& e) { return findingsUnder(e); });
  refresh();
}

ReviewPage::~ReviewPage() = default;

QString ReviewPage::mapId() const { return shown_ ? q(shown_->map_id) : QString(); }
QString ReviewPage::version() const { return shown_ ? q(shown_->version) : QString(); }

const review::Review* ReviewPage::shownReview() const {
  const project::Project* p = host_->currentProject();
  return p && shown_ ? p->reviewOf(shown_->map_id, shown_->version) : nullptr;
}

void ReviewPage::refresh() {
  const project::Project* p = host_->currentProject();
  versions_->setProject(p);
  if (!p || versions_->mapId().isEmpty()) {
    // Nothing of a closed project stays on screen.
    shown_.reset();
    qDeleteAll(outlines_);
    outlines_.clear();
    map_->clear();
    band_->clear();
    if (bandPoints_) bandPoints_->setPoints({});
    bandPanel_->hide();
    {
      QSignalBlocker block(tools_);
      tools_->clear();
    }
    findings_->clear();
    evidence_->clear();
    state_->setText(p ? tr("The project has no grid map yet: make one with the Grid step.")
                      : tr("Open a project to review its maps."));
    setDecisionEnabled();
    return;
  }
  if (shown_ && q(shown_->map_id) == versions_->mapId() && q(shown_->version) == versions_->version()) showReview();
}

bool ReviewPage::showVersion(const QString& mapId, const QString& version) {
  const project::Project* p = host_->currentProject();
  const project::MapRecord* m = p ? p->map(mapId.toStdString()) : nullptr;
  const project::MapVersion* v = m ? m->version(version.toStdString()) : nullptr;
  if (!v) return false;
  if (versions_->mapId() != mapId || versions_->version() != version) {
    QSignalBlocker block(versions_);
    versions_->choose(mapId, version);
  }
  auto shown = std::make_unique<Shown>();
  shown->map_id = mapId.toStdString(), shown->version = version.toStdString();
  shown->path = p->absolutePath(v->path);
  try {
    shown->map = io::readGridMap(shown->path).map;
  } catch (const core::Error& e) {
    host_->fail(tr("Review"), q(e.what()));
    return false;
  }
  if (shown_ && shown_->cloud_path.size()) shown->cloud_path = shown_->cloud_path, shown->band = shown_->band;
  shown_ = std::move(shown);
  map_->setMap(shown_->map, mapId + "@" + version);
  {
    QSignalBlocker block(tools_);
    tools_->clear();
  }
  loadWallBand();
  showReview();
  return true;
}

void ReviewPage::loadWallBand() {
  const project::Project* p = host_->currentProject();
  project::ReviewPlan plan;
  try {
    plan = project::planReview(*p, shown_->map_id, shown_->version);
  } catch (const core::Error& e) {
    bandNote_->setText(q(e.what()));
    return;
  }
  if (!plan.inputs.has("cloud")) {
    shown_->cloud_path.clear(), shown_->band.clear();
    bandNote_->setText(tr("No 3D map is behind this version (it was not made from a SLAM run of this project)."));
    bandPanel_->hide();
    return;
  }
  const std::string cloud = plan.inputs.get("cloud");
  if (cloud != shown_->cloud_path) {
    shown_->band.clear();
    try {
      QApplication::setOverrideCursor(Qt::WaitCursor);
      const core::PointCloud c = io::readPointCloud(cloud);
      QApplication::restoreOverrideCursor();
      const double h =
          io::text::parseFiniteNumbers(plan.inputs.get("lidar-height"), 1, "metres", "", "lidar-height")[0];
      core::Pose2 at;
      if (plan.inputs.has("cloud-placement"))
        at = io::text::parsePose2Deg(plan.inputs.get("cloud-placement"), "cloud-placement");
      const double half = review::ReviewParams{}.band_half_height;
      const double cs = std::cos(at.yaw), sn = std::sin(at.yaw);
      // The band as the review step sees it: points within half of the LiDARs' height, on the grid.
      for (const Eigen::Vector3f& pt : c.points)
        if (std::isfinite(pt.z()) && std::abs(pt.z() - h) <= half)
          shown_->band.emplace_back(at.x + cs * pt.x() - sn * pt.y(), at.y + sn * pt.x() + cs * pt.y());
      shown_->cloud_path = cloud;
    } catch (const core::Error& e) {
      QApplication::restoreOverrideCursor();
      bandNote_->setText(q(e.what()));
      bandPanel_->show();
      band_->hide();
      return;
    }
  }
  bandPanel_->show();
  band_->show();
  band_->setMap(shown_->map, tr("grid"));
  band_->setLayerOpacity("occupancy", 0.45);
  if (!bandPoints_) {
    bandPoints_ = new PointsItem(QColor(0, 220, 255), 2.0);
    bandPoints_->setZValue(10);
    band_->view()->scene()->addItem(bandPoints_);
  }
  bandPoints_->setPoints(shown_->band);
  bandNote_->setText(tr("%1 points of %2 within ±%3 m of the LiDARs' height (cyan) over the grid (grey).")
                         .arg(shown_->band.size())
                         .arg(q(cloud))
                         .arg(review::ReviewParams{}.band_half_height));
}

std::size_t ReviewPage::wallBandPointsShown() const {
  return bandPoints_ && band_->isVisibleTo(this) ? bandPoints_->count() : 0;
}

void ReviewPage::showReview() {
  const review::Review* r = shownReview();
  const QString keep = shown_ ? q(shown_->selected) : QString();
  {
    QSignalBlocker block(findings_);
    findings_->clear();
    if (r)
      for (const review::Finding& f : r->findings) {
        auto* item = new QTreeWidgetItem(findings_, {q(f.id), q(f.kind), q(f.severity), q(f.status),
                                                     q(f.summary + (f.note.empty() ? "" : " — " + f.note))});
        item->setForeground(2, severityColour(f.severity));
        item->setToolTip(4, q(f.summary));
        if (f.status == "open" && f.severity == "blocking") item->setIcon(3, widgets::icon("run-failed"));
      }
    for (int c = 0; c < 4; ++c) findings_->resizeColumnToContents(c);
  }
  find_->setText(r ? tr("Find again") : tr("Find findings"));
  find_->setEnabled(shown_ && (!r || !r->signoff));
  const bool signedOff = r && r->signoff;
  if (!r) {
    state_->setText(tr("No review of this version yet: press Find findings."));
  } else if (signedOff) {
    state_->setText(tr("<b>Signed</b> by %1 (%2) on %3: %4")
                        .arg(q(r->signoff->name), q(r->signoff->role), q(r->signoff->time), q(r->signoff->statement)));
  } else {
    const auto blocking = r->openBlocking();
    QStringList ids;
    for (const review::Finding* f : blocking) ids << q(f->id);
    std::size_t open = 0;
    for (const review::Finding& f : r->findings) open += f.status == "open";
    state_->setText(blocking.empty()
                        ? tr("Review <b>%1</b>: %2 findings, %3 open, none blocking: it can be signed off.")
                              .arg(q(r->state()))
                              .arg(r->findings.size())
                              .arg(open)
                        : tr("Review <b>open</b>: %1 findings, %2 open; sign-off is blocked by %3.")
                              .arg(r->findings.size())
                              .arg(open)
                              .arg(ids.join(", ")));
  }
  sign_->setEnabled(r && !signedOff && r->openBlocking().empty());
  for (QWidget* w : std::initializer_list<QWidget*>{name_, role_, statement_}) w->setEnabled(r && !signedOff);
  showFindingOutlines();
  if (!keep.isEmpty() && r && r->finding(keep.toStdString()))
    selectFinding(keep);
  else
    showEvidence(nullptr);
  setDecisionEnabled();
}

void ReviewPage::showFindingOutlines() {
  qDeleteAll(outlines_);
  outlines_.clear();
  const review::Review* r = shownReview();
  if (!r) return;
  for (const review::Finding& f : r->findings) {
    QPolygonF poly;
    for (const Eigen::Vector2d& v : f.polygon) poly << QPointF(v.x(), v.y());
    if (poly.size() < 3) poly = QPolygonF(boxOf(f, 0));
    const bool chosen = shown_ && f.id == shown_->selected;
    QPen pen(severityColour(f.severity), chosen ? 3.5 : 2.0);
    pen.setCosmetic(true);
    if (f.status != "open") pen.setStyle(Qt::DashLine);
    auto* item = map_->view()->scene()->addPolygon(poly, pen);
    item->setZValue(8);
    item->setToolTip(q(f.id + ": " + f.summary));
    outlines_ << item;
    // Small findings get a ring so that they can be found at any zoom.
    if (f.x_max - f.x_min < 1.0 && f.y_max - f.y_min < 1.0) {
      const QPointF c((f.x_min + f.x_max) / 2, (f.y_min + f.y_max) / 2);
      auto* ring = map_->view()->scene()->addEllipse(QRectF(c - QPointF(0.8, 0.8), c + QPointF(0.8, 0.8)), pen);
      ring->setZValue(8);
      outlines_ << ring;
    }
  }
}

bool ReviewPage::selectFinding(const QString& id) {
  const review::Review* r = shownReview();
  const review::Finding* f = r ? r->finding(id.toStdString()) : nullptr;
  if (!f) return false;
  shown_->selected = f->id;
  {
    QSignalBlocker block(findings_);
    const auto items = findings_->findItems(id, Qt::MatchExactly, 0);
    if (!items.isEmpty()) findings_->setCurrentItem(items.front());
  }
  showFindingOutlines();
  const QRectF box = boxOf(*f, std::max(2.0, 0.5 * std::max(f->x_max - f->x_min, f->y_max - f->y_min)));
  map_->zoomToRect(box);
  if (band_->isVisibleTo(this)) band_->zoomToRect(box);
  note_->setText(q(f->note));
  showEvidence(f);
  setDecisionEnabled();
  return true;
}

QString ReviewPage::selectedFinding() const { return shown_ ? q(shown_->selected) : QString(); }

void ReviewPage::showEvidence(const review::Finding* f) {
  if (!f) {
    evidence_->setText(shownReview() ? tr("Choose a finding to see it on the map and its evidence.") : QString());
    return;
  }
  QString html = tr("<b>%1</b> %2 (%3, %4)<br>%5<br>")
                     .arg(q(f->id), q(f->kind), q(f->severity), q(f->status), q(f->summary).toHtmlEscaped());
  html += tr("at x %1 … %2 m, y %3 … %4 m<br>")
              .arg(f->x_min, 0, 'f', 2)
              .arg(f->x_max, 0, 'f', 2)
              .arg(f->y_min, 0, 'f', 2)
              .arg(f->y_max, 0, 'f', 2);
  for (const auto& [k, v] : f->evidence) html += QString("%1 = %2<br>").arg(q(k)).arg(v, 0, 'g', 4);
  if (!f->note.empty()) html += tr("note: %1").arg(q(f->note).toHtmlEscaped());
  evidence_->setText(html);
}

QString ReviewPage::evidenceText() const { return evidence_->text(); }
QString ReviewPage::stateText() const { return state_->text(); }

void ReviewPage::setDecisionEnabled() {
  const review::Review* r = shownReview();
  const bool can = r && !r->signoff && shown_ && !shown_->selected.empty();
  for (QToolButton* b : decisions_) b->setEnabled(can);
  note_->setEnabled(can);
  const bool edits = !tools_->edits().empty();
  apply_->setEnabled(edits);
  discard_->setEnabled(edits);
  apply_->setText(edits ? tr("Apply %1").arg(tools_->edits().size()) : tr("Apply"));
  apply_->setToolTip(tr("Apply the edits: the map's next version is made from them"));
}

widgets::Job* ReviewPage::findFindings() {
  project::Project* p = host_->currentProject();
  if (!p || !shown_) {
    host_->fail(tr("Review"), tr("open a project and choose a map version first"));
    return nullptr;
  }
  if (const review::Review* r = shownReview(); r && r->signoff) {
    host_->fail(
        tr("Review"),
        tr("the review of %1@%2 is signed; its findings stay as signed").arg(q(shown_->map_id), q(shown_->version)));
    return nullptr;
  }
  project::ReviewPlan plan;
  try {
    plan = project::planReview(*p, shown_->map_id, shown_->version);
  } catch (const core::Error& e) {
    host_->fail(tr("Review"), q(e.what()));
    return nullptr;
  }
  for (const std::string& n : plan.notes) host_->say(tr("review: %1").arg(q(n)));
  const project::Step& step = project::stepNamed("review");
  const std::string mapId = shown_->map_id, version = shown_->version;
  return host_->runStepJob(
      step, std::shared_ptr<project::StepParams>(step.makeParams()), plan.inputs,
      [this, mapId, version](const project::RunRecord& run) {
        project::Project* p = host_->currentProject();
        if (!p || run.status != project::RunStatus::Succeeded) return;  // the failure is reported
        try {
          project::adoptReviewRun(*p, mapId, version, run);
        } catch (const core::Error& e) {
          host_->fail(tr("Review"), q(e.what()));
        }
        host_->projectChanged();
        showVersion(q(mapId), q(version));
      },
      QString());
}

bool ReviewPage::markFinding(const QString& id, const QString& status, const QString& note) {
  project::Project* p = host_->currentProject();
  review::Review* r = p && shown_ ? p->reviewOf(shown_->map_id, shown_->version) : nullptr;
  if (!r) {
    host_->fail(tr("Review"), tr("this version has no review yet: find its findings first"));
    return false;
  }
  try {
    review::setStatus(*r, id.toStdString(), status.toStdString(), note.toStdString());
  } catch (const core::Error& e) {
    host_->fail(tr("Review"), q(e.what()));
    return false;
  }
  host_->say(tr("%1@%2: finding %3 %4").arg(q(shown_->map_id), q(shown_->version), id, status));
  const bool saved = host_->projectChanged();
  showReview();
  return saved;
}

std::vector<std::string> ReviewPage::findingsUnder(const review::MapEdit& e) const {
  // An edit fixes the chosen finding when it touches the finding's box.
  const review::Review* r = shownReview();
  const review::Finding* f = r && shown_ ? r->finding(shown_->selected) : nullptr;
  if (!f) return {};
  const QRectF box = boxOf(*f, e.width / 2);
  for (const Eigen::Vector2d& v : e.points)
    if (box.contains(QPointF(v.x(), v.y()))) return {f->id};
  return {};
}

void ReviewPage::previewEdits() {
  if (!shown_) return;
  const auto& edits = tools_->edits();
  map_->setMap(edits.empty() ? shown_->map : review::applyEdits(shown_->map, edits),
               q(shown_->map_id + "@" + shown_->version) +
                   (edits.empty() ? QString() : tr(" + %1 edit(s), not applied").arg(edits.size())));
  setDecisionEnabled();
}

QString ReviewPage::applyEdits() {
  project::Project* p = host_->currentProject();
  if (!p || !shown_ || tools_->edits().empty()) return QString();
  std::string newVersion;
  try {
    core::TempFolder tmp("adit-edits");
    const std::string file = tmp.file("edits.json");
    core::writeFileAtomic(file, review::editsJson(tools_->edits()) + "\n");
    core::Progress progress;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    newVersion = project::editVersion(*p, shown_->map_id, shown_->version, file, progress);
    QApplication::restoreOverrideCursor();
  } catch (const core::Error& e) {
    QApplication::restoreOverrideCursor();
    host_->fail(tr("Apply edits"), q(e.what()));
    return QString();
  }
  host_->say(tr("%1 edit(s) applied to %2@%3: the new version is %4")
                 .arg(tools_->edits().size())
                 .arg(q(shown_->map_id), q(shown_->version), q(newVersion)));
  const QString mapId = q(shown_->map_id);
  tools_->clear();
  host_->projectChanged();
  versions_->setProject(host_->currentProject());
  showVersion(mapId, q(newVersion));
  return q(newVersion);
}

bool ReviewPage::signOff(const QString& name, const QString& role, const QString& statement) {
  project::Project* p = host_->currentProject();
  review::Review* r = p && shown_ ? p->reviewOf(shown_->map_id, shown_->version) : nullptr;
  if (!r) {
    host_->fail(tr("Sign off"), tr("this version has no review yet: find its findings first"));
    return false;
  }
  try {
    review::sign(*r, {name.toStdString(), role.toStdString(), "", statement.toStdString(), ""},
                 p->map(shown_->map_id)->version(shown_->version)->sha256);
  } catch (const core::Error& e) {
    host_->fail(tr("Sign off"), q(e.what()));
    return false;
  }
  host_->say(tr("review of %1@%2 signed off by %3 (%4)").arg(q(shown_->map_id), q(shown_->version), name, role));
  const bool saved = host_->projectChanged();
  versions_->setProject(host_->currentProject());
  showReview();
  return saved;
}

}  // namespace adit::studio
