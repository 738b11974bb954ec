// Running engine steps from the main window: the step shown in the properties panel runs
// through the step registry on a worker thread (a Job) between Project::beginRun and
// Project::finishRun, exactly as `adit <step> --project` runs it; its summary goes to the
// log panel and its outputs open in the views when it succeeds, its error message is
// reported when it fails.
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QStackedWidget>

#include "app/studio/main_window.hpp"
#include "app/studio/step_page.hpp"
#include "engine/core/error.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/step_registry.hpp"
#include "widgets/job_panel.hpp"

namespace adit::studio {
namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

void MainWindow::showStep(const QString& name) {
  const project::Step* step = project::findStep(name.toStdString());
  if (!step) return reportError(tr("Run"), tr("unknown step '%1'").arg(name));
  if (stepPage_->step() != step) stepPage_->setStep(step);
  properties_->setCurrentWidget(stepPage_);
  refreshProject();
}

widgets::Job* MainWindow::runShownStep() {
  const project::Step* step = stepPage_->step();
  if (!step) {
    reportError(tr("Run"), tr("choose a step in the Run menu first"));
    return nullptr;
  }
  return runStepJob(*step, stepPage_->params()->clone(), stepPage_->stepInputs(), [this](const project::RunRecord& r) {
    if (r.status == project::RunStatus::Succeeded) openRunFolder(q(project_->outputFolder(r)));
  });
}

widgets::Job* MainWindow::runStepJob(const project::Step& stepRef, std::shared_ptr<project::StepParams> params,
                                     project::StepInputs given, const RunDone& done, const QString& mapId) {
  const project::Step* step = &stepRef;
  if (!project_) {
    if (options_.interactive) newProjectDialog();
    if (!project_) {
      reportError(tr("Run %1").arg(q(step->title)), tr("runs are recorded in a project: create or open one first"));
      return nullptr;
    }
  }
  const project::StepInputs inputs = project::withParentMap(*project_, *step, std::move(given), mapId.toStdString());
  project::RunRecord run;
  try {
    project::checkInputs(*step, inputs);  // a missing input is said here, not recorded as a failed run
    std::vector<std::string> files;
    run = project_->beginRun(step->name, params->toYaml(), project::recordedInputs(*step, inputs, &files), files);
    project_->save();
  } catch (const core::Error& e) {
    reportError(tr("Run %1").arg(q(step->title)), q(e.what()));
    return nullptr;
  }
  refreshProject();
  const std::string outDir = project_->outputFolder(run);
  auto result = std::make_shared<project::StepResult>();
  const QString title = tr("%1 (run %2)").arg(q(step->title), q(run.id));
  // The job ends as the step did (executeStep's outcome); the step's report is kept for
  // when it has.
  widgets::Job* job = jobs_->runOutcome(title, [step, params, inputs, outDir, result](core::Progress& progress) {
    *result = project::executeStep(*step, *params, inputs, outDir, project::OutputMode::ProjectRun, progress);
    return result->outcome;
  });
  info(tr("started %1 into %2").arg(title, q(outDir)));
  const int generation = project_generation_;
  const QString id = q(run.id);
  connect(job, &widgets::Job::finished, this,
          [this, job, result, generation, id, title, done, mapId](widgets::Job::State) {
            if (generation != project_generation_ || !project_) return;  // its project was closed meanwhile
            const project::RunOutcome outcome = project::runOutcomeOf(*result);
            try {
              project_->finishRun(id.toStdString(), outcome, mapId.toStdString());
              project_->save();
            } catch (const core::Error& e) {
              reportError(title, q(e.what()));
            }
            refreshProject();
            for (const std::string& w : result->report.warnings) info(tr("%1: warning: %2").arg(title, q(w)));
            const project::RunRecord* r = project_->run(id.toStdString());
            if (outcome.status == project::RunStatus::Failed) reportError(title, q(outcome.error));
            if (outcome.status == project::RunStatus::Cancelled)
              info(tr("%1 cancelled; nothing was written").arg(title));
            if (outcome.status == project::RunStatus::Succeeded) {
              for (const QString& line : q(result->report.summary).split('\n', Qt::SkipEmptyParts)) info(line);
              info(tr("%1 done in %2").arg(title, widgets::Job::formatDuration(job->elapsed())));
            }
            // The caller sees every ending (a refused merge is a failed run with its files kept).
            if (r && done && (outcome.status != project::RunStatus::Cancelled)) done(*r);
          });
  return job;
}

widgets::Job* MainWindow::simulateSample(const QString& scenarioPath) {
  if (!project_ && options_.interactive) {
    const QString base =
        QFileDialog::getExistingDirectory(this, tr("Folder for a new project (the sample is simulated into it)"));
    if (base.isEmpty()) return nullptr;
    const QString name = QFileInfo(scenarioPath).completeBaseName();
    if (!newProject(base + "/" + name, name)) return nullptr;
  }
  if (!openScenario(scenarioPath)) return nullptr;
  return runShownStep();
}

void MainWindow::rerun(const QString& runId) {
  if (!project_) return;
  const project::RunRecord* r = project_->run(runId.toStdString());
  if (!r) return;
  showStep(q(r->step));
  QString error;
  if (!stepPage_->loadParamsYaml(q(r->params), tr("run %1").arg(runId), &error))
    return reportError(tr("Run again"), error);
  info(tr("parameters of run %1 loaded; press Run to run them again").arg(runId));
}

}  // namespace adit::studio
