#pragma once
// What the workflow pages (Review, Zones, Merge, Bundle) need of the main window: the open
// project, running a step as a project run on a worker thread, saying that the project changed
// (saved and shown again), and the log. MainWindow implements it; tests drive the pages
// through the window.

#include <QString>
#include <functional>
#include <memory>

namespace adit::project {
class Project;
struct RunRecord;
struct Step;
class StepInputs;
class StepParams;
}  // namespace adit::project
namespace adit::widgets {
class Job;
}

namespace adit::studio {

class PageHost {
 public:
  using RunDone = std::function<void(const project::RunRecord&)>;
  virtual ~PageHost() = default;
  /// nullptr when no project is open.
  virtual project::Project* currentProject() const = 0;
  /// As MainWindow::runStepJob.
  virtual widgets::Job* runStepJob(const project::Step& step, std::shared_ptr<project::StepParams> params,
                                   project::StepInputs inputs, const RunDone& done, const QString& mapId) = 0;
  /// Saves the project (a failure is reported) and shows its new state; false if it could not be saved.
  virtual bool projectChanged() = 0;
  virtual void say(const QString& message) = 0;
  virtual void fail(const QString& title, const QString& message) = 0;
  /// Shows a run's results (and its replay, for a localize run), as choosing it in the project tree does.
  virtual bool showRun(const QString& runId) = 0;
};

}  // namespace adit::studio
