#pragma once
// CloudRefiner (internal to the 3D view): draws large clouds at full resolution without one
// long frame. The view's image starts as the main renderer's frame (the clouds' overviews,
// trajectories, labels); then each step draws a few more parts of the full clouds (CloudData
// parts) on top of that image, keeping its colour and depth, in a second renderer layer that
// shares the camera; a last step draws the main renderer's props once more so that labels
// and bars stay on top. Steps run from the event loop, so input is handled between them; their
// size adapts to keep each under the step budget. A render the refiner did not start (a camera
// move, a resize, a change) redraws the main frame and so ends the accumulation (invalidated).

#include <vtkSmartPointer.h>

#include <QObject>
#include <QTimer>
#include <vector>

class vtkActor;
class vtkCallbackCommand;
class vtkRenderer;
class vtkRenderWindow;

namespace adit::widgets {

class CloudRefiner : public QObject {
  Q_OBJECT
 public:
  CloudRefiner(vtkRenderWindow* window, vtkRenderer* main);
  ~CloudRefiner() override;

  /// The parts to draw, with their point counts.
  void setParts(std::vector<vtkActor*> parts, std::vector<std::size_t> points);
  /// Renders the main frame, then adds the parts step by step.
  void start();
  /// Stops adding parts (the image stays as it is).
  void stop();
  bool running() const { return timer_.isActive(); }
  /// The image holds every part.
  bool complete() const { return complete_; }
  /// Share of the parts' points in the image.
  double share() const;
  /// Each step draws about this many milliseconds' worth of parts.
  void setStepBudgetMs(double ms) { budget_ms_ = ms; }
  /// The longest step of the last refinement [ms] (the main frame included).
  double longestStepMs() const { return longest_ms_; }
  int steps() const { return steps_; }
  /// Each step's time in the last refinement [ms]: the main frame first, the props on top last.
  const std::vector<double>& stepTimes() const { return step_ms_; }

 signals:
  void progressed(double share, bool complete);
  /// A render not started here replaced the accumulated image by the main frame.
  void invalidated();

 private:
  void step();
  double renderOurs();
  vtkRenderWindow* window_;
  vtkRenderer* main_;
  vtkSmartPointer<vtkRenderer> layer_;
  vtkSmartPointer<vtkCallbackCommand> onStart_;
  QTimer timer_;
  std::vector<vtkActor*> parts_;
  std::vector<std::size_t> points_;
  std::size_t next_ = 0, per_step_ = 1, drawn_ = 0, total_ = 0;
  bool ours_ = false, complete_ = false, accumulated_ = false;
  double budget_ms_ = 60, longest_ms_ = 0;
  std::vector<double> step_ms_;
  int steps_ = 0;
};

}  // namespace adit::widgets
