#include "widgets/cloud_view.hpp"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLegendBoxActor.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPointPicker.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/cloud_refiner.hpp"
#include "widgets/cloud_view_actors.hpp"
#include "widgets/icons.hpp"
#include "widgets/layer_list.hpp"

namespace adit::widgets {

struct CloudView::Impl {
  struct Cloud {
    QString id;
    std::shared_ptr<CloudData> data;
    std::vector<vtkSmartPointer<vtkActor>> parts;  // the full cloud (CloudData::parts)
    vtkSmartPointer<vtkActor> overview;            // == parts[0] for a small cloud
    bool visible = true;
    bool large() const { return data->hasOverview(); }
  };
  struct Traj {
    QString id, name;
    TrajectoryKind kind = TrajectoryKind::Other;
    vtkSmartPointer<vtkActor> actor;
    double t_begin = 0, t_end = 0;  // relative to time_origin [s]
    bool visible = true;
  };
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkLookupTable> heightLut = actors::lookupTable(ColorMapKind::Turbo);
  vtkSmartPointer<vtkLookupTable> intensityLut = actors::lookupTable(ColorMapKind::Grey);
  vtkSmartPointer<vtkLookupTable> timeLut = actors::lookupTable(ColorMapKind::Viridis);
  vtkSmartPointer<vtkScalarBarActor> cloudBar = vtkSmartPointer<vtkScalarBarActor>::New();
  vtkSmartPointer<vtkScalarBarActor> timeBar = vtkSmartPointer<vtkScalarBarActor>::New();
  vtkSmartPointer<vtkLegendBoxActor> legend = vtkSmartPointer<vtkLegendBoxActor>::New();
  vtkSmartPointer<vtkPointPicker> picker = vtkSmartPointer<vtkPointPicker>::New();
  vtkSmartPointer<vtkCallbackCommand> callback = vtkSmartPointer<vtkCallbackCommand>::New();
  std::vector<Cloud> clouds;
  std::vector<Traj> trajs;
  std::vector<vtkSmartPointer<vtkProp>> markers;
  bool markers_visible = true;
  std::vector<vtkSmartPointer<vtkProp>> picks;
  double time_origin = NAN;
  int point_size = 2;
  QTimer still;
  std::unique_ptr<CloudRefiner> refiner;
  bool interacting = false;
  int press[2] = {0, 0};
  QLabel* status = nullptr;
  QComboBox* colour = nullptr;
  QToolButton* toolButtons[3] = {nullptr, nullptr, nullptr};

  Cloud* cloud(const QString& id) {
    for (auto& c : clouds)
      if (c.id == id) return &c;
    return nullptr;
  }
  Traj* traj(const QString& id) {
    for (auto& t : trajs)
      if (t.id == id) return &t;
    return nullptr;
  }
  double sceneSize() {
    double b[6];
    renderer->ComputeVisiblePropBounds(b);
    if (b[0] > b[1]) return 10;
    return std::max(1.0, std::sqrt(std::pow(b[1] - b[0], 2) + std::pow(b[3] - b[2], 2) + std::pow(b[5] - b[4], 2)));
  }
};

namespace {

void styleBar(vtkScalarBarActor* bar, vtkLookupTable* lut, const char* title, double x) {
  bar->SetLookupTable(lut);
  bar->SetTitle(title);
  bar->SetNumberOfLabels(5);
  bar->SetMaximumWidthInPixels(70);
  bar->SetMaximumHeightInPixels(320);
  bar->SetPosition(x, 0.08);
  bar->SetWidth(0.08);
  bar->SetHeight(0.55);
  bar->SetLabelFormat("%.1f");
  bar->UnconstrainedFontSizeOn();
  bar->GetTitleTextProperty()->SetFontSize(14);
  bar->GetTitleTextProperty()->ItalicOff();
  bar->GetTitleTextProperty()->ShadowOff();
  bar->GetLabelTextProperty()->SetFontSize(12);
  bar->GetLabelTextProperty()->ItalicOff();
  bar->GetLabelTextProperty()->ShadowOff();
  bar->SetVisibility(false);
}

}  // namespace

CloudView::CloudView(QWidget* parent)
    : QWidget(parent), d_(std::make_unique<Impl>()), vtk_(new QVTKOpenGLNativeWidget), layers_(new LayerList) {
  vtk_->setObjectName("cloudVtk");
  d_->window->SetMultiSamples(0);
  vtk_->setRenderWindow(d_->window);
  d_->window->AddRenderer(d_->renderer);
  d_->renderer->GradientBackgroundOn();
  d_->renderer->SetBackground(0.07, 0.08, 0.10);
  d_->renderer->SetBackground2(0.22, 0.24, 0.28);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  vtk_->interactor()->SetInteractorStyle(style);
  styleBar(d_->cloudBar, d_->heightLut, "height [m]", 0.86);
  styleBar(d_->timeBar, d_->timeLut, "time [s]", 0.01);
  d_->renderer->AddActor2D(d_->cloudBar);
  d_->renderer->AddActor2D(d_->timeBar);
  d_->legend->SetPosition(0.01, 0.80);
  d_->legend->SetPosition2(0.22, 0.18);
  d_->legend->BorderOff();
  d_->legend->SetVisibility(false);
  d_->renderer->AddActor2D(d_->legend);
  d_->picker->SetTolerance(0.005);
  d_->picker->PickFromListOn();

  // Camera interaction starts and ends (LOD), clicks (picking).
  d_->callback->SetClientData(this);
  d_->callback->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    auto* v = static_cast<CloudView*>(self);
    vtkRenderWindowInteractor* rwi = v->vtk_->interactor();
    switch (event) {
      case vtkCommand::StartInteractionEvent:
        v->d_->interacting = true;
        v->d_->still.stop();
        if (v->lod_ == Lod::Auto) v->showOverview(true);
        break;
      case vtkCommand::EndInteractionEvent:
        v->d_->interacting = false;
        if (v->lod_ == Lod::Auto) v->d_->still.start();
        break;
      case vtkCommand::LeftButtonPressEvent:
        rwi->GetEventPosition(v->d_->press);
        // With the pick and measure tools the left button picks: the camera style must not
        // see it, or it grabs the interactor's focus and the release never reaches us.
        if (v->tool_ != Tool::Navigate) v->d_->callback->SetAbortFlag(1);
        break;
      case vtkCommand::LeftButtonReleaseEvent: {
        const int* p = rwi->GetEventPosition();
        if (v->tool_ == Tool::Navigate) break;
        v->d_->callback->SetAbortFlag(1);
        if (std::abs(p[0] - v->d_->press[0]) + std::abs(p[1] - v->d_->press[1]) < 4) {
          const double dpr = v->vtk_->devicePixelRatioF();
          v->onClick(QPoint(static_cast<int>(p[0] / dpr), static_cast<int>((rwi->GetSize()[1] - 1 - p[1]) / dpr)));
        }
        break;
      }
      default: break;
    }
  });
  style->AddObserver(vtkCommand::StartInteractionEvent, d_->callback);
  style->AddObserver(vtkCommand::EndInteractionEvent, d_->callback);
  vtk_->interactor()->AddObserver(vtkCommand::LeftButtonPressEvent, d_->callback, 1.0);
  vtk_->interactor()->AddObserver(vtkCommand::LeftButtonReleaseEvent, d_->callback, 1.0);
  d_->still.setSingleShot(true);
  d_->still.setInterval(300);
  connect(&d_->still, &QTimer::timeout, this, [this] { showOverview(false); });
  d_->refiner = std::make_unique<CloudRefiner>(d_->window, d_->renderer);
  connect(d_->refiner.get(), &CloudRefiner::progressed, this, [this](double, bool complete) {
    updateStatus();
    if (complete && showing_overview_) {
      showing_overview_ = false;
      emit lodChanged(false);
    }
  });
  // Something else rendered (a change, a resize): the image is the overview again; refine it
  // once the view is still.
  connect(d_->refiner.get(), &CloudRefiner::invalidated, this, [this] {
    if (lod_ != Lod::Auto || !anyLargeShown()) return;
    if (!showing_overview_) {
      showing_overview_ = true;
      emit lodChanged(true);
    }
    updateStatus();
    if (!d_->interacting) d_->still.start();
  });

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  buildToolbar(layout);
  auto* split = new QSplitter;
  split->addWidget(vtk_);
  split->addWidget(layers_);
  split->setStretchFactor(0, 1);
  split->setSizes({900, 170});
  layers_->setOpacityColumnVisible(false);
  layout->addWidget(split, 1);
  connect(layers_, &LayerList::visibilityChanged, this, [this](const QString& id, bool on) {
    setLayerVisible(id, on);
    render();
  });
  connect(layers_, &LayerList::removeRequested, this, [this](const QString& id) {
    removeLayer(id);
    render();
  });
}

CloudView::~CloudView() {
  // The interactor may outlive us by a moment; it must not call back into a dead view.
  d_->callback->SetClientData(nullptr);
  d_->callback->SetCallback(nullptr);
}

void CloudView::buildToolbar(QBoxLayout* layout) {
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  const auto button = [&](const QString& iconName, const QString& text, const QString& tip, const QString& name) {
    auto* b = new QToolButton;
    b->setIcon(icon(iconName));
    b->setText(text);
    b->setToolTip(tip);
    b->setObjectName(name);
    b->setAutoRaise(true);
    b->setToolButtonStyle(Qt::ToolButtonIconOnly);
    bar->addWidget(b);
    return b;
  };
  connect(button("view-top", tr("Top"), tr("Look down from above (orthographic)"), "cameraTop"), &QToolButton::clicked,
          this, [this] { setCamera(Camera::Top); });
  connect(button("view-side", tr("Side"), tr("Look from the side (orthographic)"), "cameraSide"), &QToolButton::clicked,
          this, [this] { setCamera(Camera::Side); });
  connect(button("view-free", tr("Free"), tr("Free perspective view"), "cameraFree"), &QToolButton::clicked, this,
          [this] { setCamera(Camera::Free); });
  connect(button("zoom-fit", tr("Fit"), tr("Frame everything shown"), "cameraFit"), &QToolButton::clicked, this,
          [this] { resetCamera(); });
  bar->addSpacing(12);
  d_->colour = new QComboBox;
  d_->colour->setObjectName("colorMode");
  d_->colour->addItems({tr("Height"), tr("Intensity")});
  d_->colour->setToolTip(tr("Colour the clouds by height or by intensity"));
  connect(d_->colour, qOverload<int>(&QComboBox::activated), this,
          [this](int i) { setColorMode(i == 0 ? ColorMode::Height : ColorMode::Intensity); });
  bar->addWidget(d_->colour);
  auto* time = button("time", tr("Time"), tr("Colour trajectories by time instead of by kind"), "timeColoring");
  time->setToolButtonStyle(Qt::ToolButtonIconOnly);
  time->setCheckable(true);
  connect(time, &QToolButton::toggled, this, [this](bool on) { setTrajectoryTimeColoring(on); });
  auto* size = new QSpinBox;
  size->setRange(1, 8);
  size->setValue(d_->point_size);
  size->setSuffix(tr(" px"));
  size->setToolTip(tr("Point size"));
  size->setObjectName("pointSize");
  connect(size, qOverload<int>(&QSpinBox::valueChanged), this, [this](int px) { setPointSize(px); });
  bar->addWidget(size);
  bar->addSpacing(12);
  const char* toolIcons[] = {"navigate", "pick", "measure"};
  const QString toolNames[] = {tr("Navigate"), tr("Pick"), tr("Measure")};
  const QString toolTips[] = {tr("Rotate, pan and zoom the camera"), tr("Click a point to see its coordinates"),
                              tr("Click two points to measure the distance between them")};
  for (int i = 0; i < 3; ++i) {
    auto* b = button(toolIcons[i], toolNames[i], toolTips[i], QString("tool") + toolNames[i]);
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setCheckable(true);
    d_->toolButtons[i] = b;
    connect(b, &QToolButton::clicked, this, [this, i] { setTool(static_cast<Tool>(i)); });
  }
  d_->toolButtons[0]->setChecked(true);
  bar->addStretch(1);
  d_->status = new QLabel;
  d_->status->setObjectName("lodStatus");
  bar->addWidget(d_->status);
  layout->addLayout(bar);
}

void CloudView::setCloud(const QString& id, std::shared_ptr<CloudData> data, bool visible) {
  const bool wasEmpty = isEmpty();
  removeLayer(id);
  Impl::Cloud c;
  c.id = id;
  c.data = std::move(data);
  c.visible = visible;
  for (const auto& part : c.data->parts) {
    c.parts.push_back(actors::cloud(part, d_->heightLut, d_->point_size));
    c.parts.back()->SetVisibility(visible);
  }
  c.overview = c.large() ? actors::cloud(c.data->overview, d_->heightLut, d_->point_size + 1) : c.parts.front();
  c.overview->SetVisibility(visible);
  d_->clouds.push_back(c);
  layers_->setLayer(id, QString::fromStdString(c.data->name), visible, 1.0, false, QColor(), true);
  placeActors();
  // A large cloud appears at once as its overview; the full cloud follows part by part.
  const bool overviewFirst = lod_ == Lod::Auto && c.large();
  showOverview(lod_ == Lod::AlwaysOverview || overviewFirst);
  if (overviewFirst) d_->still.start();
  updateColoring();
  if (wasEmpty) setCamera(Camera::Free);
}

void CloudView::addTrajectory(const QString& id, const QString& name, const core::Trajectory& t, TrajectoryKind kind) {
  if (t.empty()) return;
  const bool wasEmpty = isEmpty();
  removeLayer(id);
  if (std::isnan(d_->time_origin)) d_->time_origin = t.startTime().seconds();
  Impl::Traj tr;
  tr.id = id;
  tr.name = name;
  tr.kind = kind;
  tr.actor = actors::trajectory(t, d_->time_origin, colorOf(kind));
  tr.t_begin = t.startTime().seconds() - d_->time_origin;
  tr.t_end = t.endTime().seconds() - d_->time_origin;
  d_->renderer->AddActor(tr.actor);
  d_->trajs.push_back(tr);
  layers_->setLayer(id, name, true, 1.0, false, colorOf(kind), true);
  updateColoring();
  if (wasEmpty) setCamera(Camera::Free);
}

void CloudView::setMarkers(const std::vector<Marker>& markers) {
  for (auto& p : d_->markers) d_->renderer->RemoveViewProp(p);
  d_->markers.clear();
  const double r = std::clamp(d_->sceneSize() / 300.0, 0.1, 2.0);
  for (const Marker& m : markers) {
    d_->markers.push_back(actors::sphere(m.position, r, QColor(255, 214, 0)));
    d_->markers.push_back(actors::label(m.position, m.label, QColor(255, 230, 120), 14));
  }
  for (auto& p : d_->markers) {
    p->SetVisibility(d_->markers_visible);
    d_->renderer->AddViewProp(p);
  }
  if (markers.empty())
    layers_->removeLayer("markers");
  else
    layers_->setLayer("markers", tr("Markers (%1)").arg(markers.size()), d_->markers_visible, 1.0, false);
}

void CloudView::setLayerTransform(const QString& id, const core::Pose3& view_T_layer) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  const Eigen::Matrix4d T = view_T_layer.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, T(r, c));
  const bool identity = view_T_layer.isApprox(core::Pose3::Identity());
  const auto apply = [&](vtkActor* a) { a->SetUserMatrix(identity ? nullptr : m.Get()); };
  if (auto* c = d_->cloud(id)) {
    for (auto& a : c->parts) apply(a);
    apply(c->overview);
  }
  if (auto* t = d_->traj(id)) apply(t->actor);
}

void CloudView::removeLayer(const QString& id) {
  for (auto it = d_->clouds.begin(); it != d_->clouds.end(); ++it)
    if (it->id == id) {
      for (auto& a : it->parts) d_->renderer->RemoveActor(a);
      d_->renderer->RemoveActor(it->overview);
      d_->clouds.erase(it);
      placeActors();
      break;
    }
  for (auto it = d_->trajs.begin(); it != d_->trajs.end(); ++it)
    if (it->id == id) {
      d_->renderer->RemoveActor(it->actor);
      d_->trajs.erase(it);
      break;
    }
  if (id == "markers") setMarkers({});
  layers_->removeLayer(id);
  updateColoring();
}

void CloudView::clear() {
  for (const QString& id : layerIds()) removeLayer(id);
  setMarkers({});
  clearPicks();
  d_->time_origin = NAN;
  updateColoring();
}

QStringList CloudView::layerIds() const { return layers_->layerIds(); }

void CloudView::setLayerVisible(const QString& id, bool visible) {
  if (auto* c = d_->cloud(id)) {
    c->visible = visible;
    for (auto& a : c->parts) a->SetVisibility(visible);
    c->overview->SetVisibility(visible);
    placeActors();
  }
  if (auto* t = d_->traj(id)) {
    t->visible = visible;
    t->actor->SetVisibility(visible);
  }
  if (id == "markers") {
    d_->markers_visible = visible;
    for (auto& p : d_->markers) p->SetVisibility(visible);
  }
  layers_->showState(id, visible, 1.0);
  updateStatus();
  updateColoring();
}

bool CloudView::isLayerVisible(const QString& id) const { return layers_->isLayerVisible(id); }

bool CloudView::isEmpty() const { return d_->clouds.empty() && d_->trajs.empty(); }

std::size_t CloudView::visiblePoints() const {
  std::size_t n = 0;
  for (const auto& c : d_->clouds)
    if (c.visible) n += c.data->points;
  return n;
}

bool CloudView::anyLargeShown() const {
  return std::any_of(d_->clouds.begin(), d_->clouds.end(), [](const auto& c) { return c.visible && c.large(); });
}

void CloudView::placeActors() {
  // The main renderer draws each large cloud's overview (or, forced to full, its parts); the
  // refiner draws the parts of the visible ones over that image.
  const bool full = lod_ == Lod::AlwaysFull;
  std::vector<vtkActor*> parts;
  std::vector<std::size_t> points;
  for (auto& c : d_->clouds) {
    const auto place = [&](vtkActor* a, bool in) {
      if (in && !d_->renderer->HasViewProp(a)) d_->renderer->AddActor(a);
      if (!in && d_->renderer->HasViewProp(a)) d_->renderer->RemoveActor(a);
    };
    if (!c.large()) {
      place(c.overview, true);
      continue;
    }
    place(c.overview, !full);
    for (auto& a : c.parts) place(a, full);
    if (!c.visible || full) continue;
    for (std::size_t i = 0; i < c.parts.size(); ++i) {
      parts.push_back(c.parts[i]);
      points.push_back(static_cast<std::size_t>(c.data->parts[i]->GetNumberOfPoints()));
    }
  }
  d_->refiner->setParts(std::move(parts), std::move(points));
}

void CloudView::showOverview(bool overview) {
  if (lod_ == Lod::AlwaysFull) overview = false;
  if (lod_ == Lod::AlwaysOverview) overview = true;
  if (!anyLargeShown()) overview = false;
  d_->refiner->stop();
  // Moving: the overview's points a pixel larger, to close the gaps between them; refining:
  // the size of the full cloud's, which the image then becomes.
  const bool refine = !overview && lod_ == Lod::Auto && anyLargeShown();
  for (auto& c : d_->clouds)
    if (c.large()) c.overview->GetProperty()->SetPointSize(d_->point_size + (refine ? 0 : 1));
  const bool changed = showing_overview_ != overview && !refine;
  if (!refine) showing_overview_ = overview;
  if (refine) d_->refiner->start();  // lodChanged(false) when it completes
  updateStatus();
  if (changed) emit lodChanged(overview);
}

void CloudView::updateStatus() {
  std::size_t shown = 0, total = 0;
  for (const auto& c : d_->clouds)
    if (c.visible) {
      shown += c.large() ? c.data->overview_points : c.data->points;
      total += c.data->points;
    }
  const auto millions = [](std::size_t n) { return QString::number(n / 1e6, 'f', n < 10'000'000 ? 2 : 1); };
  QString text;
  if (total == 0 || !anyLargeShown() || lod_ == Lod::AlwaysFull)
    text = total ? tr("%1 M points").arg(millions(total)) : QString();
  else if (lod_ == Lod::Auto && d_->refiner->complete())
    text = tr("%1 M points").arg(millions(total));
  else if (lod_ == Lod::Auto && d_->refiner->running())
    text = tr("drawing the full cloud: %1 % of %2 M points")
               .arg(static_cast<int>(100 * d_->refiner->share()))
               .arg(millions(total));
  else
    text = tr("overview: %1 of %2 M points").arg(millions(shown), millions(total));
  d_->status->setText(text);
}

double CloudView::refinedShare() const {
  if (lod_ == Lod::AlwaysFull || !anyLargeShown()) return 1;
  return lod_ == Lod::Auto ? d_->refiner->share() : 0;
}

const CloudRefiner& CloudView::refiner() const { return *d_->refiner; }

void CloudView::setStillDelay(int ms) { d_->still.setInterval(ms); }

void CloudView::setLod(Lod lod) {
  lod_ = lod;
  d_->still.stop();
  placeActors();
  showOverview(lod == Lod::AlwaysOverview);
}

void CloudView::updateColoring() {
  const bool intensity = color_mode_ == ColorMode::Intensity;
  double range[2] = {INFINITY, -INFINITY};
  bool anyCloud = false, anyIntensity = false;
  for (const auto& c : d_->clouds) {
    if (!c.visible) continue;
    anyCloud = true;
    const bool useI = intensity && c.data->has_intensity;
    anyIntensity = anyIntensity || useI;
    const double* r = useI ? c.data->intensity_range : c.data->height_range;
    range[0] = std::min(range[0], r[0]);
    range[1] = std::max(range[1], r[1]);
  }
  if (!anyCloud) range[0] = 0, range[1] = 1;
  const bool byIntensity = intensity && anyIntensity;
  // Intensity is offered only when a shown cloud has it; otherwise the box says "Height",
  // which is what is drawn.
  if (auto* model = qobject_cast<QStandardItemModel*>(d_->colour->model())) {
    QStandardItem* item = model->item(1);
    item->setEnabled(hasIntensity());
    item->setToolTip(hasIntensity() ? QString() : tr("No cloud shown has an intensity field"));
  }
  {
    const QSignalBlocker block(d_->colour);
    d_->colour->setCurrentIndex(byIntensity ? 1 : 0);
  }
  vtkLookupTable* lut = byIntensity ? d_->intensityLut : d_->heightLut;
  for (auto& c : d_->clouds) {
    const char* array = byIntensity && c.data->has_intensity ? "intensity" : "height";
    for (auto& a : c.parts) actors::colourBy(a, array, lut, range);
    if (c.large()) actors::colourBy(c.overview, array, lut, range);
  }
  d_->cloudBar->SetLookupTable(lut);
  d_->cloudBar->SetTitle(byIntensity ? "intensity" : "height [m]");
  d_->cloudBar->SetLabelFormat(byIntensity && range[1] - range[0] > 100 ? "%.0f" : "%.1f");
  d_->cloudBar->SetVisibility(anyCloud);

  double t[2] = {INFINITY, -INFINITY};
  bool anyTraj = false;
  for (auto& tr : d_->trajs) {
    auto* mapper = vtkPolyDataMapper::SafeDownCast(tr.actor->GetMapper());
    mapper->SetScalarVisibility(time_coloring_);
    mapper->SetLookupTable(d_->timeLut);
    if (!tr.visible) continue;
    anyTraj = true;
    t[0] = std::min(t[0], tr.t_begin);
    t[1] = std::max(t[1], tr.t_end);
  }
  if (anyTraj) d_->timeLut->SetTableRange(t[0], std::max(t[1], t[0] + 1e-3));
  d_->timeBar->SetVisibility(anyTraj && time_coloring_);
  updateLegend();
}

void CloudView::updateLegend() {
  std::vector<const Impl::Traj*> shown;
  for (const auto& t : d_->trajs)
    if (t.visible) shown.push_back(&t);
  d_->legend->SetNumberOfEntries(static_cast<int>(shown.size()));
  auto symbol = vtkSmartPointer<vtkLineSource>::New();
  symbol->SetPoint1(-1, 0, 0);
  symbol->SetPoint2(1, 0, 0);
  symbol->Update();
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const QColor c = colorOf(shown[i]->kind);
    double rgb[3] = {c.redF(), c.greenF(), c.blueF()};
    d_->legend->SetEntry(static_cast<int>(i), symbol->GetOutput(), shown[i]->name.toUtf8().constData(), rgb);
  }
  d_->legend->SetPosition2(0.25, std::min(0.04 * static_cast<double>(shown.size()), 0.3));
  d_->legend->SetPosition(0.01, 0.98 - std::min(0.04 * static_cast<double>(shown.size()), 0.3));
  d_->legend->SetVisibility(!shown.empty() && !time_coloring_);
}

void CloudView::setColorMode(ColorMode mode) {
  color_mode_ = mode;
  const QSignalBlocker block(d_->colour);
  d_->colour->setCurrentIndex(mode == ColorMode::Height ? 0 : 1);
  updateColoring();
  render();
}

bool CloudView::hasIntensity() const {
  return std::any_of(d_->clouds.begin(), d_->clouds.end(),
                     [](const auto& c) { return c.visible && c.data->has_intensity; });
}

void CloudView::setTrajectoryTimeColoring(bool on) {
  time_coloring_ = on;
  updateColoring();
  render();
}

void CloudView::setPointSize(int px) {
  d_->point_size = px;
  for (auto& c : d_->clouds) {
    for (auto& a : c.parts) a->GetProperty()->SetPointSize(px);
    if (c.large()) c.overview->GetProperty()->SetPointSize(px + 1);
  }
  render();
}

void CloudView::setCamera(Camera preset) {
  double b[6];
  d_->renderer->ComputeVisiblePropBounds(b);
  if (b[0] > b[1]) b[0] = b[2] = b[4] = -1, b[1] = b[3] = b[5] = 1;
  const double c[3] = {(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  cam->SetFocalPoint(c);
  switch (preset) {
    case Camera::Top:
      cam->SetPosition(c[0], c[1], c[2] + 1);
      cam->SetViewUp(0, 1, 0);
      cam->ParallelProjectionOn();
      break;
    case Camera::Side:
      cam->SetPosition(c[0], c[1] - 1, c[2]);
      cam->SetViewUp(0, 0, 1);
      cam->ParallelProjectionOn();
      break;
    case Camera::Free:
      cam->SetPosition(c[0] - 0.6, c[1] - 1, c[2] + 0.7);
      cam->SetViewUp(0, 0, 1);
      cam->ParallelProjectionOff();
      break;
  }
  d_->renderer->ResetCamera(b);
  d_->renderer->ResetCameraClippingRange();
  render();
}

void CloudView::resetCamera() {
  d_->renderer->ResetCamera();
  d_->renderer->ResetCameraClippingRange();
  render();
}

void CloudView::setTool(Tool tool) {
  tool_ = tool;
  for (int i = 0; i < 3; ++i) d_->toolButtons[i]->setChecked(static_cast<int>(tool) == i);
  vtk_->setCursor(tool == Tool::Navigate ? Qt::ArrowCursor : Qt::CrossCursor);
  if (tool != Tool::Measure) picks_.clear();
}

bool CloudView::pickAt(const QPoint& viewPos, QVector3D& out) {
  d_->picker->InitializePickList();
  bool any = false;
  for (auto& c : d_->clouds) {
    if (!c.visible) continue;
    // On the full cloud, whatever the image shows now.
    for (auto& a : c.parts) d_->picker->AddPickList(a);
    any = true;
  }
  bool hit = false;
  if (any) {
    const double dpr = vtk_->devicePixelRatioF();
    const int* size = d_->window->GetSize();
    d_->picker->Pick(viewPos.x() * dpr, size[1] - 1 - viewPos.y() * dpr, 0, d_->renderer);
    if (d_->picker->GetPointId() >= 0 && d_->picker->GetDataSet()) {
      double p[3];
      vtkDataSet* data = d_->picker->GetDataSet();
      const vtkIdType id = d_->picker->GetPointId();
      d_->picker->GetPickPosition(p);  // the picked point where the view draws it (its layer's transform applied)
      out = QVector3D(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
      hit = true;
      // What the point is: its layer, and its intensity when the cloud has one.
      last_pick_ = {};
      for (const auto& c : d_->clouds)
        for (const auto& a : c.parts)
          if (a == d_->picker->GetActor()) last_pick_.layer = layers_->layerName(c.id);
      if (vtkDataArray* a = data->GetPointData()->GetArray("intensity")) last_pick_.intensity = a->GetTuple1(id);
    }
  }
  return hit;
}

void CloudView::onClick(const QPoint& pos) {
  QVector3D p;
  if (!pickAt(pos, p)) return;
  const double r = std::clamp(d_->sceneSize() / 400.0, 0.02, 1.0);
  if (tool_ == Tool::Pick) {
    clearPicks();
    d_->picks.push_back(actors::sphere(p, r, QColor(0, 220, 255)));
    d_->picks.push_back(
        actors::label(p, QString("%1, %2, %3 m").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2).arg(p.z(), 0, 'f', 2),
                      QColor(0, 230, 255)));
    for (auto& a : d_->picks) d_->renderer->AddViewProp(a);
    render();
    emit pointPicked(p);
    return;
  }
  if (picks_.size() >= 2) picks_.clear();
  picks_.push_back(p);
  if (picks_.size() == 1) {
    clearPicks();
    d_->picks.push_back(actors::sphere(p, r, QColor(0, 220, 255)));
    d_->renderer->AddViewProp(d_->picks.back());
    render();
    emit pointPicked(p);
    return;
  }
  const double dist = measure(picks_[0], picks_[1]);
  emit distanceMeasured(dist, picks_[0], picks_[1]);
}

double CloudView::measure(const QVector3D& a, const QVector3D& b) {
  clearPicks();
  const double r = std::clamp(d_->sceneSize() / 400.0, 0.02, 1.0);
  const double dist = static_cast<double>((b - a).length());
  d_->picks.push_back(actors::sphere(a, r, QColor(0, 220, 255)));
  d_->picks.push_back(actors::sphere(b, r, QColor(0, 220, 255)));
  d_->picks.push_back(actors::line(a, b, QColor(0, 220, 255)));
  d_->picks.push_back(actors::label((a + b) / 2, QString("%1 m").arg(dist, 0, 'f', 3), QColor(0, 230, 255)));
  for (auto& p : d_->picks) d_->renderer->AddViewProp(p);
  render();
  return dist;
}

void CloudView::clearPicks() {
  for (auto& p : d_->picks) d_->renderer->RemoveViewProp(p);
  d_->picks.clear();
}

void CloudView::render() { d_->window->Render(); }

QImage CloudView::grabImage() {
  render();
  return vtk_->grabFramebuffer();
}

vtkRenderWindow* CloudView::renderWindow() const { return d_->window; }
vtkRenderer* CloudView::renderer() const { return d_->renderer; }

QColor CloudView::colorOf(TrajectoryKind kind) {
  switch (kind) {
    case TrajectoryKind::Odometry: return QColor(255, 140, 0);
    case TrajectoryKind::Optimised: return QColor(60, 220, 90);
    case TrajectoryKind::Corrected: return QColor(40, 140, 255);
    case TrajectoryKind::GroundTruth: return QColor(245, 245, 245);
    case TrajectoryKind::Other: break;
  }
  return QColor(220, 80, 220);
}

QString CloudView::nameOf(TrajectoryKind kind) {
  switch (kind) {
    case TrajectoryKind::Odometry: return tr("odometry");
    case TrajectoryKind::Optimised: return tr("optimised");
    case TrajectoryKind::Corrected: return tr("corrected");
    case TrajectoryKind::GroundTruth: return tr("ground truth");
    case TrajectoryKind::Other: break;
  }
  return tr("trajectory");
}

}  // namespace adit::widgets
