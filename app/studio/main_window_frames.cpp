// MainWindow: the frame of each layer of the 3D and grid views (ViewFrames over the
// project's FrameBook), so that a layer is drawn where it is, or apart with a warning.
#include <QFileInfo>
#include <QTransform>
#include <cmath>

#include "app/studio/main_window.hpp"
#include "app/studio/view_frames.hpp"
#include "engine/project/frames.hpp"
#include "widgets/cloud_view.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/layer_list.hpp"

namespace adit::studio {
namespace {

QTransform planar(const core::Pose3& T) {
  const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
  const double c = std::cos(yaw), s = std::sin(yaw);
  return QTransform(c, s, -s, c, T.translation().x(), T.translation().y());
}

}  // namespace

std::string MainWindow::frameOfFile(const QString& path) const {
  return frames_ ? frames_->frameOf(path.toStdString()) : project::FrameBook(nullptr).frameOf(path.toStdString());
}

std::string MainWindow::frameOfLogTrajectory(const QString& logPath, bool groundTruth) const {
  if (groundTruth) return frameOfFile(logPath);  // a simulator log: its world
  return "odom:" + QFileInfo(logPath).absoluteFilePath().toStdString();
}

void MainWindow::refreshFrames() {
  frames_ = std::make_unique<project::FrameBook>(project_.get());
  if (!cloudFrames_) {
    cloudFrames_ = std::make_unique<ViewFrames>([this](const QString& id) { return cloud_->layerIds().contains(id); });
    gridFrames_ = std::make_unique<ViewFrames>([this](const QString& id) { return grid_->layers().contains(id); });
  }
  cloudFrames_->setBook(frames_.get());
  gridFrames_->setBook(frames_.get());
  if (!cloud_->isEmpty()) cloud_->render();
}

void MainWindow::sayPlacement(const QString& view, const QString& id, const QString& name, const QString& how,
                              bool hidden) {
  // Once per change: a refresh that places a layer where it was says nothing.
  const QString said = how + (hidden ? tr(" (hidden)") : QString());
  const QString key = view + ":" + id;
  if (!how.isEmpty() && placementSaid_.value(key) != said) info(tr("%1: %2 %3").arg(view, name, said));
  placementSaid_.insert(key, said);
}

void MainWindow::showPlaced(const QString& key, bool hide, const std::function<void(bool)>& setVisible) {
  // Hidden because it is apart; shown again once it is aligned (a layer the user hid stays so).
  if (hide) {
    if (!hiddenApart_.contains(key)) setVisible(false);
    hiddenApart_.insert(key);
  } else if (hiddenApart_.remove(key)) {
    setVisible(true);
  }
}

void MainWindow::placeCloudLayer(const QString& id, const std::string& frame, bool anchor) {
  cloudFrames_->add(id, frame, anchor, [this, id](const ViewFrames::Placement& p) {
    cloud_->setLayerTransform(id, p.view_T_layer.value_or(core::Pose3::Identity()));
    cloud_->layerList()->setLayerWarning(id, p.view_T_layer ? QString() : p.warning);
    showPlaced("3d:" + id, p.hide, [this, id](bool on) { cloud_->setLayerVisible(id, on); });
    sayPlacement(tr("3D view"), id, cloud_->layerList()->layerName(id), p.warning, p.hide);
  });
  cloud_->render();  // once, after every layer the addition moved
}

void MainWindow::placeGridLayer(const QString& id, const std::string& frame, bool anchor) {
  gridFrames_->add(id, frame, anchor, [this, id](const ViewFrames::Placement& p) {
    if (id.startsWith("trajectory:"))
      grid_->setLayerPlacement(id, planar(p.view_T_layer.value_or(core::Pose3::Identity())));
    grid_->layerList()->setLayerWarning(id, p.view_T_layer ? QString() : p.warning);
    showPlaced("grid:" + id, p.hide, [this, id](bool on) { grid_->setLayerVisible(id, on); });
    sayPlacement(tr("grid view"), id, grid_->layerList()->layerName(id), p.warning, p.hide);
  });
}

}  // namespace adit::studio
