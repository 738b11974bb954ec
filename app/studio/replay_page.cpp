#include "app/studio/replay_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QHBoxLayout>
#include <QLabel>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "app/studio/replay_items.hpp"
#include "engine/core/angles.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/report/localization_replay.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/icons.hpp"
#include "widgets/timeline_bar.hpp"

namespace adit::studio {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

constexpr int kTickMs = 40;  // 25 frames a second while playing
const QColor kEstimate(40, 140, 255), kTruth(40, 200, 80), kParticles(255, 140, 0), kScan(230, 30, 200);

QColor stateColour(const std::string& state) {
  if (state == "localized") return QColor(60, 170, 90);
  if (state == "uncertain") return QColor(230, 190, 40);
  if (state == "lost") return QColor(220, 50, 50);
  if (state == "map_disagreement") return QColor(240, 130, 30);
  return QColor(150, 150, 150);
}

bool badEvent(const std::string& kind) {
  return kind == "delocalized" || kind == "map_disagreement" || kind == "off_map" || kind == "uncertain";
}

QPen cosmetic(const QColor& c, double w) {
  QPen p(c, w);
  p.setCosmetic(true);
  return p;
}

// The estimate's path (stamps are the times since the first scan: only its shape is drawn).
core::Trajectory pathOf(const std::vector<report::ReplayRow>& rows) {
  std::vector<core::StampedPose> poses;
  for (const auto& r : rows) {
    const core::Stamp s = core::Stamp::fromSeconds(r.t);
    if (poses.empty() || s > poses.back().stamp) poses.push_back({s, core::toPose3(r.pose)});
  }
  return core::Trajectory(std::move(poses));
}

// The status line of a run at a time.
QString statusOf(const report::LocalizationReplay& replay, const report::LocalizationReplay::At& a,
                 const QString& runName) {
  if (!a.row) return QObject::tr("%1: before the first scan").arg(runName);
  const report::ReplayRow& r = *a.row;
  QString s = QObject::tr("%1 at %2 s: <b>%3</b> — x %4 m, y %5 m, heading %6°, std %7 m / %8°")
                  .arg(runName)
                  .arg(r.t, 0, 'f', 2)
                  .arg(q(r.state))
                  .arg(r.pose.x, 0, 'f', 2)
                  .arg(r.pose.y, 0, 'f', 2)
                  .arg(r.pose.yaw / core::kRadPerDeg, 0, 'f', 1)
                  .arg(std::sqrt(std::max(0.0, r.cov_xy.trace())), 0, 'f', 3)
                  .arg(r.std_yaw_deg, 0, 'f', 2);
  if (a.frame)
    s += QObject::tr("; %1 of %2 particles and %3 scan points of %4 s")
             .arg(a.frame->particles.size())
             .arg(r.particles)
             .arg(a.frame->scan.size())
             .arg(replay.frameTime(*a.frame), 0, 'f', 2);
  if (a.truth) {
    const double d = std::hypot(a.truth->x - r.pose.x, a.truth->y - r.pose.y);
    const double dyaw = std::remainder(r.pose.yaw - a.truth->yaw, 2 * core::kPi) / core::kRadPerDeg;
    s += QObject::tr("; error against the truth %1 m, %2°").arg(d, 0, 'f', 3).arg(dyaw, 0, 'f', 2);
  }
  if (!a.events.empty()) {
    // The latest instant with events, all of them (a delocalization and its recovery can share it).
    const double last = a.events.back()->t;
    QStringList what;
    for (const auto* e : a.events)
      if (e->t == last) what << QObject::tr("<b>%1</b> %2").arg(q(e->kind), q(e->reason).toHtmlEscaped());
    s += QObject::tr("<br>events at %1 s: %2").arg(last, 0, 'f', 2).arg(what.join("; "));
  }
  return s;
}

}  // namespace

ReplayPage::ReplayPage(QWidget* parent)
    : QWidget(parent),
      map_(new widgets::GridMapView),
      timeline_(new widgets::TimelineBar),
      play_(new QToolButton),
      speedBox_(new QComboBox),
      time_(new QLabel),
      status_(new QLabel),
      note_(new QLabel),
      showParticles_(new QCheckBox(tr("Particles"))),
      showScan_(new QCheckBox(tr("Scan"))),
      showTruth_(new QCheckBox(tr("Truth"))),
      follow_(new QCheckBox(tr("Follow"))),
      timer_(new QTimer(this)),
      clock_(std::make_unique<QElapsedTimer>()) {
  setObjectName("replayPage");
  map_->setObjectName("replayMap");
  timeline_->setObjectName("replayTimeline");
  play_->setObjectName("replayPlay");
  speedBox_->setObjectName("replaySpeed");
  status_->setObjectName("replayStatus");
  note_->setObjectName("replayNote");
  time_->setObjectName("replayTime");
  play_->setIcon(widgets::icon("play"));
  play_->setToolTip(tr("Play / pause (the log's time, at the chosen speed)"));
  play_->setCheckable(true);
  for (double s : {0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) speedBox_->addItem(QString("%1x").arg(s), s);
  speedBox_->setCurrentIndex(2);
  speedBox_->setToolTip(tr("Replay speed"));
  time_->setMinimumWidth(110);
  for (QCheckBox* c : {showParticles_, showScan_, showTruth_}) c->setChecked(true);
  follow_->setObjectName("replayFollow");
  follow_->setToolTip(tr("Keep the vehicle in the middle of the map view (zoom in to see the particles)"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  note_->setWordWrap(true);
  note_->setStyleSheet("color: #c08000;");

  auto* controls = new QHBoxLayout;
  controls->addWidget(play_);
  controls->addWidget(speedBox_);
  controls->addWidget(time_);
  controls->addWidget(timeline_, 1);
  for (QCheckBox* c : {showParticles_, showScan_, showTruth_, follow_}) controls->addWidget(c);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(map_, 1);
  layout->addLayout(controls);
  layout->addWidget(status_);
  layout->addWidget(note_);

  QGraphicsScene* scene = map_->view()->scene();
  particles_ = new PointsItem(kParticles, 3, 0.3);
  scan_ = new PointsItem(kScan, 3);
  ellipse_ = scene->addEllipse(QRectF(), cosmetic(kEstimate, 2), QBrush(QColor(40, 140, 255, 50)));
  estimate_ = scene->addPath(arrowPath(1.5), cosmetic(kEstimate, 3));
  truth_ = scene->addPath(arrowPath(1.5), cosmetic(kTruth, 3));
  scene->addItem(particles_);
  scene->addItem(scan_);
  int z = 20;
  for (QGraphicsItem* i : std::initializer_list<QGraphicsItem*>{particles_, scan_, ellipse_, truth_, estimate_})
    i->setZValue(z++);

  timer_->setInterval(kTickMs);
  connect(timer_, &QTimer::timeout, this, &ReplayPage::tick);
  connect(play_, &QToolButton::toggled, this, [this](bool on) { on ? play() : pause(); });
  connect(speedBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int i) { speed_ = speedBox_->itemData(i).toDouble(); });
  connect(timeline_, &widgets::TimelineBar::scrubbed, this, [this](double t) { setTime(t); });
  for (QCheckBox* c : {showParticles_, showScan_, showTruth_, follow_})
    connect(c, &QCheckBox::toggled, this, [this] { redraw(); });
  connect(map_, &widgets::GridMapView::poseSet, this,
          [this](double x, double y, double yaw) { emit poseChosen(replay_ ? q(replay_->mapPath()) : "", x, y, yaw); });
  clear();
}

ReplayPage::~ReplayPage() = default;

void ReplayPage::clear() {
  pause();
  replay_.reset();
  run_name_.clear();
  map_->clear();
  timeline_->setDuration(0);
  timeline_->setMarks({});
  timeline_->setBands({});
  t_ = 0;
  status_->setText(tr("Select a localize run in the project tree to replay it here."));
  note_->hide();
  redraw();
}

void ReplayPage::showFailure(const QString& message) {
  clear();
  status_->setText(message);
}

bool ReplayPage::showRun(const project::RunRecord& run, const project::Project& project) {
  const QString name = tr("run %1").arg(q(run.id));
  if (run.step != "localize") {
    showFailure(tr("Run %1 is a %2 run: only localize runs have a replay.").arg(q(run.id), q(run.step)));
    return false;
  }
  if (run.status != project::RunStatus::Succeeded) {
    showFailure(tr("Run %1 did not succeed (%2): it has nothing to replay.").arg(q(run.id), q(toString(run.status))));
    return false;
  }
  const auto stored = [&](const char* input) {
    const project::RunInput* in = run.input(input);
    return in && !in->value.empty() ? project.absolutePath(in->value) : std::string();
  };
  return load(q(project.outputFolder(run)), stored("map"), stored("truth"), name);
}

bool ReplayPage::showFolder(const QString& folder) { return load(folder, "", "", QFileInfo(folder).fileName()); }

bool ReplayPage::load(const QString& folder, const std::string& map, const std::string& truth, const QString& name) {
  std::unique_ptr<report::LocalizationReplay> r;
  core::GridMap grid;
  try {
    r = std::make_unique<report::LocalizationReplay>(
        report::LocalizationReplay::load(folder.toStdString(), map, truth));
    grid = io::readGridMap(r->mapPath()).map;
  } catch (const std::exception& e) {
    showFailure(tr("Cannot replay %1: %2").arg(name, q(e.what())));
    return false;
  }
  clear();
  replay_ = std::move(r);
  run_name_ = name;
  map_->setMap(grid, QFileInfo(q(replay_->mapPath())).fileName());
  map_->addTrajectory(pathOf(replay_->rows()), tr("estimate (%1)").arg(name), kEstimate);
  if (!replay_->truth().empty()) map_->addTrajectory(replay_->truth(), tr("ground truth"), kTruth);
  timeline_->setDuration(replay_->duration());
  std::vector<widgets::TimelineBar::Mark> marks;
  for (const auto& e : replay_->events())
    marks.push_back({e.t, q(e.kind + (e.reason.empty() ? "" : ": " + e.reason)),
                     badEvent(e.kind) ? QColor(220, 40, 40) : QColor(90, 90, 90)});
  timeline_->setMarks(std::move(marks));
  std::vector<widgets::TimelineBar::Band> bands;
  for (const auto& row : replay_->rows()) {
    const QColor c = stateColour(row.state);
    if (!bands.empty() && bands.back().colour == c)
      bands.back().t1 = row.t;
    else
      bands.push_back({row.t, row.t, c});
  }
  for (std::size_t i = 1; i < bands.size(); ++i) bands[i - 1].t1 = bands[i].t0;
  timeline_->setBands(std::move(bands));
  note_->setText(q(replay_->note()));
  note_->setVisible(!replay_->note().empty());
  map_->fitToWindow();
  setTime(0);
  return true;
}

double ReplayPage::duration() const { return replay_ ? replay_->duration() : 0; }

void ReplayPage::setTime(double t) {
  t_ = std::clamp(t, 0.0, duration());
  timeline_->setTime(t_);
  redraw();
}

void ReplayPage::play() {
  if (!replay_) return;
  if (t_ >= duration()) setTime(0);  // from the start again
  clock_->start();
  timer_->start();
  const QSignalBlocker b(play_);
  play_->setChecked(true);
  play_->setIcon(widgets::icon("pause"));
}

void ReplayPage::pause() {
  timer_->stop();
  const QSignalBlocker b(play_);
  play_->setChecked(false);
  play_->setIcon(widgets::icon("play"));
}

bool ReplayPage::playing() const { return timer_->isActive(); }

void ReplayPage::setSpeed(double factor) {
  const int i = speedBox_->findData(factor);
  if (i >= 0) speedBox_->setCurrentIndex(i);
  speed_ = factor;
}

void ReplayPage::tick() {
  // By the wall clock, so a slow redraw does not slow the replay's time down.
  const double dt = clock_->restart() * 1e-3 * speed_;
  setTime(t_ + dt);
  if (t_ >= duration()) pause();
}

void ReplayPage::redraw() {
  const report::LocalizationReplay::At a = replay_ ? replay_->at(t_) : report::LocalizationReplay::At{};
  const bool haveRow = a.row != nullptr;
  estimate_->setVisible(haveRow);
  ellipse_->setVisible(haveRow);
  if (haveRow) {
    const core::Pose2& p = a.row->pose;
    estimate_->setPos(p.x, p.y);
    estimate_->setRotation(p.yaw / core::kRadPerDeg);
    const report::Ellipse e = report::covarianceEllipse(a.row->cov_xy);
    ellipse_->setRect(QRectF(-e.major, -e.minor, 2 * e.major, 2 * e.minor));
    ellipse_->setPos(p.x, p.y);
    ellipse_->setRotation(e.angle / core::kRadPerDeg);
    if (follow_->isChecked()) map_->view()->centerOn(p.x, p.y);
  }
  std::vector<QPointF> pts, scan;
  std::vector<double> headings;
  if (a.frame && showParticles_->isChecked())
    for (const auto& q : a.frame->particles) pts.emplace_back(q.x(), q.y()), headings.push_back(q.z());
  if (a.frame && showScan_->isChecked())
    for (const auto& b : a.frame->scan) {
      const Eigen::Vector2d w = a.frame->pose * b.cast<double>();
      scan.emplace_back(w.x(), w.y());
    }
  particles_->setPoints(std::move(pts), std::move(headings));
  scan_->setPoints(std::move(scan));
  truth_->setVisible(a.truth && showTruth_->isChecked());
  if (a.truth) {
    truth_->setPos(a.truth->x, a.truth->y);
    truth_->setRotation(a.truth->yaw / core::kRadPerDeg);
  }
  time_->setText(tr("%1 / %2 s").arg(t_, 0, 'f', 1).arg(duration(), 0, 'f', 1));
  if (replay_) status_->setText(statusOf(*replay_, a, run_name_));
}

QString ReplayPage::statusText() const { return replay_ ? statusOf(*replay_, replay_->at(t_), run_name_) : QString(); }

QPointF ReplayPage::estimateShownAt() const { return estimate_->isVisible() ? estimate_->pos() : QPointF(NAN, NAN); }
std::size_t ReplayPage::particlesShown() const { return particles_->count(); }
std::size_t ReplayPage::scanPointsShown() const { return scan_->count(); }
bool ReplayPage::truthShown() const { return truth_->isVisible(); }

}  // namespace adit::studio
