#pragma once
// Runs a recipe into a project. Engine steps go through the step registry (project::runStep),
// the review, zones and bundle tasks through the project's map workflows. A step whose inputs
// (by content hash) and parameters are those of a run the project already finished is not run
// again: the task says so and points at that run. So a second run of an unchanged recipe
// skips every task, and after a failure or a cancel the next run resumes at the first task
// that did not finish. `force` names tasks (by id or step name) to run again anyway.
//
// What happened is written to <project>/pipeline/<recipe>.json (atomically, after every
// task): each task's status (ran, skipped, failed, cancelled), its run, its seconds, why it
// was skipped or how it failed. The report reads it.

#include <functional>
#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/pipeline/recipe.hpp"
#include "engine/project/project.hpp"

namespace adit::pipeline {

enum class TaskStatus { Ran, Skipped, Failed, Cancelled, NotReached };
/// "ran", "skipped", "failed", "cancelled", "not reached".
const char* toString(TaskStatus s);

struct TaskOutcome {
  std::string id;
  std::string what;  ///< the step name, or review / zones / bundle
  TaskStatus status = TaskStatus::NotReached;
  std::string run;      ///< the project run it ran or reused ("" for none)
  std::string output;   ///< its output: the run folder, the map version (zone@v0002) or the bundle file
  std::string message;  ///< why skipped, the error, or the summary's first line
  double seconds = 0;   ///< this time (0 when skipped)
};

struct PipelineOptions {
  std::string cache_dir;           ///< where scenario logs are simulated (cached by content)
  std::vector<std::string> force;  ///< task ids or step names run again even if unchanged
};

/// A log as the run used it.
struct LogOutcome {
  std::string name;
  std::string folder;  ///< its folder (a scenario's simulation in the cache)
  std::string bag;
  bool simulated = false;  ///< simulated by this run (not found in the cache)
  double seconds = 0;
};

struct PipelineResult {
  std::string recipe;  ///< the recipe file
  std::vector<LogOutcome> logs;
  std::vector<TaskOutcome> tasks;
  std::string state_file;  ///< <project>/pipeline/<recipe>.json
  std::string started, finished;
  bool ok() const;
};

/// Called before and after each task, on the calling thread. `progress` is the task's own.
struct PipelineObserver {
  std::function<void(const RecipeTask&, std::size_t index, std::size_t count, core::Progress& progress)> started;
  std::function<void(const TaskOutcome&)> finished;
  /// Before the tasks, each log is made available (a scenario simulated unless cached):
  /// called before and after, `progress` being the simulation's.
  std::function<void(const RecipeLog&, core::Progress& progress)> log_started;
  std::function<void(const LogOutcome&)> log_finished;
};

/// Runs the recipe's tasks in order and stops at the first that fails or is cancelled (the
/// rest are "not reached"; the observer may cancel a task through its progress). Bad input
/// that is the recipe's (a reference to a task that made no map) fails that task with the
/// message. Never throws for a task's failure; throws core::Error when the state file
/// cannot be written.
PipelineResult runPipeline(project::Project& project, const Recipe& recipe, const PipelineOptions& options,
                           const PipelineObserver& observer = {});

/// The state file's path for a recipe in a project.
std::string pipelineStateFile(const project::Project& project, const std::string& recipeName);

}  // namespace adit::pipeline
