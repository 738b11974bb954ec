#pragma once
// adit-studio's main window: wiring only. Docks: the project tree (left), the properties
// panel (right: a step's parameters or the selected item's properties), jobs and log
// messages (bottom); central tabs: welcome page, 3D view, grid map view. Every action of
// the menus is also a public function here, so that tests and --screenshot drive the
// window the way a user does, without dialogs (Options::interactive = false turns the
// dialogs into log messages and stderr lines).

#include <QMainWindow>
#include <QPointer>
#include <QSet>
#include <functional>
#include <memory>

#include "app/studio/page_host.hpp"
#include "engine/project/project.hpp"

class QLabel;
class QStackedWidget;
class QTabWidget;
class QUndoStack;

namespace adit::widgets {
class CloudView;
class GridMapView;
class Job;
class JobPanel;
class LogPanel;
class PlotView;
}  // namespace adit::widgets

namespace adit::project {
class FrameBook;
struct Step;
class StepParams;
class StepInputs;
}  // namespace adit::project

namespace adit::studio {
class ProjectTree;
class ViewFrames;

class InfoPage;
class ReplayPage;
class ResultsPage;
class ReviewPage;
class ZonesPage;
class BundlePage;
class MergePage;
class StepPage;
class WelcomePage;
struct LogContents;

class MainWindow : public QMainWindow, public PageHost {
  Q_OBJECT
 public:
  struct Options {
    bool interactive = true;      ///< dialogs for errors and questions
    bool persistSettings = true;  ///< restore / save layout and recent projects (QSettings)
  };
  enum class View { Welcome, Cloud, Grid, Results, Plots, Replay, Review, Zones, Merge, Bundle };

  explicit MainWindow(Options options);
  MainWindow() : MainWindow(Options{}) {}
  ~MainWindow() override;

  // Project
  bool newProject(const QString& folder, const QString& name);
  bool openProject(const QString& path);
  bool saveProject();
  /// False if the user kept it open (unsaved changes, running jobs).
  bool closeProject();
  project::Project* project() const { return project_.get(); }
  bool addLogToProject(const QString& path);
  /// Shows the project's current state (tree, title, step inputs) after it changed.
  void refreshProject();

  // Files: any log, map, cloud, trajectory, scenario, run folder or project.
  /// False if it could not be opened (the engine's message is reported). Slow loads run
  /// as jobs; their failures are reported when they end.
  bool openPath(const QString& path);
  bool openPaths(const QStringList& paths);
  bool openOverlayMap(const QString& path);

  // Views
  void showView(View v);
  View currentView() const;
  bool saveImage(const QString& path);  ///< the current view, as shown
  void setStatusCursor(const QString& text);

  // Steps and jobs
  void showStep(const QString& name);
  StepPage* stepPage() const { return stepPage_; }
  /// Runs the step shown in the properties panel; nullptr if it cannot start (reported).
  widgets::Job* runShownStep();
  /// Runs a step on a worker thread as a project run (begin, execute, finish, save), as the Run
  /// button does; `done` gets the finished record (succeeded or failed, not cancelled). The
  /// map versions its outputs declare go to `mapId` when given. nullptr if it cannot start (reported).
  widgets::Job* runStepJob(const project::Step& step, std::shared_ptr<project::StepParams> params,
                           project::StepInputs inputs, const RunDone& done, const QString& mapId = QString()) override;
  // PageHost, for the workflow pages (main_window_pages.cpp)
  project::Project* currentProject() const override { return project_.get(); }
  bool projectChanged() override;
  void say(const QString& message) override { info(message); }
  void fail(const QString& title, const QString& message) override { reportError(title, message); }
  bool showRun(const QString& runId) override;
  /// Simulates a sample scenario into the project (asks for a new project when none is
  /// open and the window is interactive).
  widgets::Job* simulateSample(const QString& scenarioPath);
  void rerun(const QString& runId);
  /// Waits, processing events, until no job runs; false on timeout.
  bool waitForJobs(int timeoutMs);
  /// Errors reported since the window opened (also in the log panel).
  int errorCount() const { return errors_; }

  widgets::CloudView* cloudView() const { return cloud_; }
  widgets::GridMapView* gridView() const { return grid_; }
  ResultsPage* resultsPage() const { return results_; }
  widgets::PlotView* plotView() const { return plots_; }
  ReplayPage* replayPage() const { return replay_; }
  ReviewPage* reviewPage() const { return review_; }
  ZonesPage* zonesPage() const { return zones_; }
  BundlePage* bundlePage() const { return bundle_; }
  MergePage* mergePage() const { return merge_; }
  /// The Review tab on a map version (its current one when `version` is empty).
  bool reviewMapVersion(const QString& mapId, const QString& version = QString());
  /// A map version in a workflow tab: "review", "zones", "merge" (as base A) or "bundle"
  /// (the project tree's context menu).
  bool openWorkflow(const QString& page, const QString& mapId, const QString& version);
  /// A workflow tab as --page shows it: review, zones or bundle of `ref` (MAP or MAP@VERSION;
  /// "" for the first grid map's current version), merge of run `ref` ("" for the newest merge
  /// run). False and *error when the project has nothing to show there.
  bool showWorkflowPage(const QString& page, const QString& ref, QString* error);
  /// A project run's results, plots and (localize) replay, as selecting it in the project tree shows them.
  bool showRunResults(const QString& runId);
  widgets::JobPanel* jobPanel() const { return jobs_; }
  widgets::LogPanel* logPanel() const { return log_; }
  ProjectTree* projectTree() const { return tree_; }
  QUndoStack* undoStack() const { return undo_; }
  QAction* action(const QString& objectName) const;

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void buildDocks();
  void buildPages();  // the workflow tabs (main_window_pages.cpp)
  void refreshPages();
  void buildMenus();
  void buildStepMenu(class QMenu* menu);
  void refreshRecent();
  void rememberRecent(const QString& path);
  void reportError(const QString& title, const QString& message);
  void info(const QString& message);
  bool ask(const QString& title, const QString& question);
  void updateTitle();
  void showItem(const QString& path, const QString& kind, const QString& runId);
  // Opening, by kind (main_window_open.cpp)
  bool openProjectOrAsk(const QString& path);
  void openCloud(const QString& path, bool visible = true);
  void openLog(const QString& path);
  void showLog(const LogContents& log, bool addToProject);
  bool openTrajectory(const QString& path);
  bool openMap(const QString& path);
  bool openScenario(const QString& path);
  bool openRunFolder(const QString& folder);
  /// A start pose chosen on a map: into the shown form's initial-pose (the Localize form, with
  /// `mapPath` as its map, when it comes from the replay).
  void useStartPose(double x, double y, double yawDeg, const QString& mapPath);
  // Frames (main_window_frames.cpp): each layer in its frame, aligned or drawn apart.
  std::string frameOfFile(const QString& path) const;
  /// Frame of a log's trajectory: the truth topics of a simulator log are in its world, the
  /// odometry topics in the log's own odometry frame.
  std::string frameOfLogTrajectory(const QString& logPath, bool groundTruth) const;
  void placeCloudLayer(const QString& id, const std::string& frame, bool anchor);
  void placeGridLayer(const QString& id, const std::string& frame, bool anchor);
  void refreshFrames();
  /// Logs how a layer is placed (aligned by which runs, or why apart) when that changed.
  void sayPlacement(const QString& view, const QString& id, const QString& name, const QString& how, bool hidden);
  void showPlaced(const QString& key, bool hide, const std::function<void(bool)>& setVisible);
  /// The pipeline report (index.html) in the system browser.
  void openReport(const QString& indexHtml);
  // Dialog-backed actions (main_window_menus.cpp)
  void newProjectDialog();
  void openProjectDialog();
  void openFileDialog();
  void addLogDialog();
  void saveImageDialog();
  void compareMapDialog();
  void about();

  Options options_;
  std::unique_ptr<project::Project> project_;
  int project_generation_ = 0;
  widgets::CloudView* cloud_;
  widgets::GridMapView* grid_;
  WelcomePage* welcome_;
  ResultsPage* results_;
  widgets::PlotView* plots_;
  ReplayPage* replay_;
  ReviewPage* review_ = nullptr;
  ZonesPage* zones_ = nullptr;
  BundlePage* bundle_ = nullptr;
  MergePage* merge_ = nullptr;
  QTabWidget* tabs_;
  ProjectTree* tree_;
  QStackedWidget* properties_;
  StepPage* stepPage_;
  InfoPage* infoPage_;
  widgets::JobPanel* jobs_;
  widgets::LogPanel* log_;
  QUndoStack* undo_;
  QLabel* cursor_;
  class QMenu* recentMenu_ = nullptr;
  QByteArray defaultState_;
  int errors_ = 0;
  QHash<QString, std::shared_ptr<LogContents>> logs_;  // opened logs, by path
  std::unique_ptr<project::FrameBook> frames_;
  std::unique_ptr<ViewFrames> cloudFrames_, gridFrames_;
  QHash<QString, QString> placementSaid_;  // the placement last logged, per layer
  QSet<QString> hiddenApart_;              // layers hidden because they are drawn apart
};

}  // namespace adit::studio
