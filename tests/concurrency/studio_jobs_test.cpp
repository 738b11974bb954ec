// Studio jobs as adit-studio runs them (app/studio/main_window_run.cpp): the project is
// touched only on the GUI thread (beginRun before, finishRun + save after), each step runs
// in a widgets::Job on its own worker thread, several at once, while the GUI thread polls
// their progress and cancels one midway. Built and run under ThreadSanitizer by
// packaging/sanitize.sh; in the ordinary build it checks the same endings without it.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <filesystem>
#include <memory>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/step_registry.hpp"
#include "tests/support/temp_dir.hpp"
#include "widgets/job.hpp"

using namespace adit;
using project::RunStatus;
using widgets::Job;
namespace fs = std::filesystem;

namespace {

const std::string kTiny = std::string(ADIT_TEST_DATA_DIR) + "/scenarios/tiny_lhd.yaml";

std::shared_ptr<project::StepParams> paramsOf(const std::string& step, const std::string& yaml = "") {
  std::shared_ptr<project::StepParams> p = project::stepNamed(step).makeParams();
  if (!yaml.empty()) p->loadYaml(yaml, step + ".yaml");
  return p;
}

// One run as the studio starts it: recorded on this thread, executed on the job's.
struct StudioRun {
  std::string id;
  Job* job = nullptr;
  std::shared_ptr<project::StepResult> result = std::make_shared<project::StepResult>();
  bool recorded = false;
};

StudioRun start(project::Project& proj, const std::string& stepName, std::shared_ptr<project::StepParams> params,
                const project::StepInputs& inputs, QObject* parent) {
  const project::Step& step = project::stepNamed(stepName);
  std::vector<std::string> files;
  StudioRun run;
  const project::RunRecord r =
      proj.beginRun(step.name, params->toYaml(), project::recordedInputs(step, inputs, &files), files);
  proj.save();
  run.id = r.id;
  const std::string out = proj.outputFolder(r);
  auto result = run.result;
  run.job = new Job(QString::fromStdString(step.title),
                    Job::OutcomeWork([&step, params, inputs, out, result](core::Progress& progress) {
                      *result =
                          project::executeStep(step, *params, inputs, out, project::OutputMode::ProjectRun, progress);
                      return result->outcome;
                    }),
                    parent);
  run.job->setPollInterval(20);
  run.job->start();
  return run;
}

}  // namespace

TEST(StudioJobs, StepsRunAsConcurrentJobsWhileTheGuiThreadPollsRecordsAndCancelsThem) {
  test::TempDir dir;
  auto proj = project::Project::create(dir.file("proj"), "p");
  core::Progress setup;
  const auto sim =
      project::runStep(proj, project::stepNamed("simulate"), *paramsOf("simulate", core::readFile(kTiny)), {}, setup);
  ASSERT_EQ(sim.status, RunStatus::Succeeded) << sim.error;
  const std::string log = proj.outputFolder(sim) + "/log.bag", simDir = proj.outputFolder(sim);

  QObject owner;
  std::vector<StudioRun> runs;
  runs.push_back(start(proj, "slam", paramsOf("slam"), {{"log", log}}, &owner));
  runs.push_back(
      start(proj, "grid", paramsOf("grid"), {{"log", log}, {"trajectory", simDir + "/truth_front_body.tum"}}, &owner));
  runs.push_back(start(proj, "localize", paramsOf("localize"),
                       {{"log", log}, {"map", simDir + "/truth_map.yaml"}, {"initial-pose-from", simDir}}, &owner));
  auto reseeded = paramsOf("simulate", core::readFile(kTiny));
  project::setParam(*reseeded, "seed", "6", "test");
  runs.push_back(start(proj, "simulate", reseeded, {}, &owner));
  // The one the user cancels once it is under way.
  runs.push_back(start(proj, "simulate", paramsOf("simulate", core::readFile(kTiny)), {}, &owner));
  StudioRun& cancelled = runs.back();

  QElapsedTimer clock;
  clock.start();
  std::size_t finished = 0;
  while (finished < runs.size() && clock.elapsed() < 600'000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    // What the job panel reads while the workers run.
    for (StudioRun& r : runs) {
      const core::Progress::Snapshot s = r.job->snapshot();
      (void)r.job->eta();
      if (&r == &cancelled && !r.job->isFinished() && s.fraction > 0.02) r.job->cancel();
      if (r.job->isFinished() && !r.recorded) {
        proj.finishRun(r.id, project::runOutcomeOf(*r.result));
        proj.save();
        r.recorded = true;
        ++finished;
      }
    }
  }
  ASSERT_EQ(finished, runs.size()) << "jobs still running after 10 minutes";
  for (std::size_t i = 0; i + 1 < runs.size(); ++i)
    EXPECT_EQ(runs[i].job->state(), Job::State::Succeeded)
        << runs[i].job->title().toStdString() << ": " << runs[i].job->error().toStdString();
  EXPECT_EQ(cancelled.job->state(), Job::State::Cancelled);

  const auto reopened = project::Project::open(dir.file("proj"), project::Project::Access::ReadOnly);
  ASSERT_EQ(reopened.runs().size(), 1 + runs.size());
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    const project::RunRecord* r = reopened.run(runs[i].id);
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->status, RunStatus::Succeeded) << r->id << ": " << r->error;
    EXPECT_TRUE(fs::is_directory(reopened.outputFolder(*r))) << r->id;
  }
  EXPECT_EQ(reopened.run(cancelled.id)->status, RunStatus::Cancelled);
  EXPECT_FALSE(fs::exists(reopened.outputFolder(*reopened.run(cancelled.id))));
  EXPECT_TRUE(fs::exists(reopened.outputFolder(*reopened.run(runs[0].id)) + "/optimised.tum"));
  EXPECT_TRUE(fs::exists(reopened.outputFolder(*reopened.run(runs[1].id)) + "/map.yaml"));
}
