#include "widgets/cloud_refiner.hpp"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <QElapsedTimer>
#include <algorithm>

namespace adit::widgets {

CloudRefiner::CloudRefiner(vtkRenderWindow* window, vtkRenderer* main)
    : window_(window), main_(main), layer_(vtkSmartPointer<vtkRenderer>::New()) {
  // Layer 1 draws over layer 0's image without clearing it; with the depth kept too, a part
  // is hidden where nearer points were drawn before.
  window_->SetNumberOfLayers(std::max(2, window_->GetNumberOfLayers()));
  layer_->SetLayer(1);
  layer_->SetPreserveColorBuffer(1);
  layer_->SetPreserveDepthBuffer(1);
  layer_->InteractiveOff();
  layer_->SetActiveCamera(main_->GetActiveCamera());
  layer_->DrawOff();
  window_->AddRenderer(layer_);
  onStart_ = vtkSmartPointer<vtkCallbackCommand>::New();
  onStart_->SetClientData(this);
  onStart_->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* r = static_cast<CloudRefiner*>(self);
    if (!r || r->ours_) return;
    const bool had = r->accumulated_ || r->running();
    r->timer_.stop();
    r->accumulated_ = r->complete_ = false;
    r->drawn_ = 0;
    if (had) emit r->invalidated();
  });
  window_->AddObserver(vtkCommand::StartEvent, onStart_);
  timer_.setSingleShot(true);
  timer_.setInterval(0);
  connect(&timer_, &QTimer::timeout, this, &CloudRefiner::step);
}

CloudRefiner::~CloudRefiner() {
  onStart_->SetClientData(nullptr);
  window_->RemoveObserver(onStart_);
  window_->RemoveRenderer(layer_);
}

void CloudRefiner::setParts(std::vector<vtkActor*> parts, std::vector<std::size_t> points) {
  stop();
  parts_ = std::move(parts);
  points_ = std::move(points);
  total_ = 0;
  for (std::size_t n : points_) total_ += n;
}

double CloudRefiner::share() const { return total_ ? static_cast<double>(drawn_) / static_cast<double>(total_) : 1; }

double CloudRefiner::renderOurs() {
  QElapsedTimer t;
  t.start();
  ours_ = true;
  window_->Render();
  ours_ = false;
  const double ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  longest_ms_ = std::max(longest_ms_, ms);
  step_ms_.push_back(ms);
  ++steps_;
  return ms;
}

void CloudRefiner::start() {
  timer_.stop();
  longest_ms_ = 0;
  steps_ = 0;
  step_ms_.clear();
  next_ = drawn_ = 0;
  complete_ = false;
  renderOurs();  // the main frame
  accumulated_ = true;
  if (parts_.empty()) {
    complete_ = true;
    emit progressed(1, true);
    return;
  }
  timer_.start();
}

void CloudRefiner::stop() { timer_.stop(); }

void CloudRefiner::step() {
  const std::size_t end = std::min(parts_.size(), next_ + per_step_);
  layer_->RemoveAllViewProps();
  for (std::size_t i = next_; i < end; ++i) layer_->AddActor(parts_[i]);
  main_->DrawOff();
  layer_->DrawOn();
  const double ms = renderOurs();
  layer_->DrawOff();
  main_->DrawOn();
  layer_->RemoveAllViewProps();
  for (std::size_t i = next_; i < end; ++i) drawn_ += points_[i];
  const std::size_t did = end - next_;
  next_ = end;
  // One part more when a step was quick, half as many when it was slow (software OpenGL's
  // times are uneven: a doubling overshoots).
  if (ms < 0.25 * budget_ms_ && did == per_step_)
    ++per_step_;
  else if (ms > budget_ms_ && per_step_ > 1)
    per_step_ /= 2;
  if (next_ < parts_.size()) {
    emit progressed(share(), false);
    timer_.start();
    return;
  }
  // The main frame's props once more, over the parts (bars, legend, labels on top).
  main_->SetPreserveColorBuffer(1);
  main_->SetPreserveDepthBuffer(1);
  renderOurs();
  main_->SetPreserveColorBuffer(0);
  main_->SetPreserveDepthBuffer(0);
  complete_ = true;
  emit progressed(1, true);
}

}  // namespace adit::widgets
