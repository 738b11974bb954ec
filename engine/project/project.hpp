#pragma once
// A commissioning project on disk: a folder with project.json that references the logs
// the engineers work on and records every run of an engine step (its parameters as
// YAML, inputs, output folder, times, status and error message). Runs write into
// <project>/runs/<id>-<step>/. Paths inside the project folder are stored relative to
// it, so a project folder can be moved or copied as a whole. Saving is atomic.
//
// project.json, format version 1:
//   { "format": "adit-project", "format_version": 1, "name": "...", "created": "<UTC>",
//     "logs": [ { "path": "runs/0001-simulate/log.bag", "added": "<UTC>" } ],
//     "runs": [ { "id": "0001", "step": "simulate", "params": "<YAML>", "inputs": [..],
//                 "output": "runs/0001-simulate", "started": "<UTC>", "finished": "<UTC>",
//                 "status": "succeeded", "error": "" } ] }
// Times are ISO 8601 UTC ("2026-01-12T08:30:12Z"). A later format version adds map
// versions, reviews and bundles; a file from a newer version is refused, not misread.

#include <string>
#include <vector>

#include "engine/project/artifacts.hpp"

namespace adit::project {

constexpr int kProjectFormatVersion = 1;
constexpr const char* kProjectFileName = "project.json";

enum class RunStatus { Running, Succeeded, Failed, Cancelled, Interrupted };
/// "running", "succeeded", "failed", "cancelled", "interrupted".
const char* toString(RunStatus s);

struct LogEntry {
  std::string path;   ///< as stored: relative to the project folder when inside it
  std::string added;  ///< UTC
};

struct RunRecord {
  std::string id;                   ///< "0001", "0002", ... in start order
  std::string step;                 ///< step name in the registry ("simulate")
  std::string params;               ///< the step's parameters as YAML
  std::vector<std::string> inputs;  ///< as stored (relative when inside the project)
  std::string output;               ///< output folder, relative to the project folder
  std::string started, finished;    ///< UTC; finished is "" while running
  RunStatus status = RunStatus::Running;
  std::string error;  ///< the engine's message when failed
};

/// How a run ended, as the step runner reports it.
struct RunOutcome {
  RunStatus status = RunStatus::Succeeded;
  std::string error;
};

class Project {
 public:
  /// Creates the folder (or uses an empty one) with project.json and runs/. Throws
  /// core::Error if the folder holds a project already or is a non-empty folder.
  static Project create(const std::string& folder, const std::string& name);
  /// Opens a project folder or its project.json. Throws core::Error naming the file and
  /// key for a missing file, bad JSON, a missing or mistyped key, or a newer format. Runs
  /// left "running" by a process that died are reported as "interrupted".
  static Project open(const std::string& folderOrFile);

  /// Writes project.json atomically; clears modified().
  void save();
  bool modified() const { return modified_; }

  const std::string& folder() const { return folder_; }  ///< absolute
  std::string file() const;                              ///< folder/project.json
  const std::string& name() const { return name_; }
  const std::string& created() const { return created_; }

  /// A stored path resolved against the project folder.
  std::string absolutePath(const std::string& stored) const;
  /// How a path is stored: relative when inside the project folder, absolute otherwise.
  std::string storedPath(const std::string& path) const;

  const std::vector<LogEntry>& logs() const { return logs_; }
  /// Adds a log (no-op returning false if already there). Throws core::Error if the file
  /// does not exist.
  bool addLog(const std::string& path);
  /// Removes a log reference (never the file). False if it was not there.
  bool removeLog(const std::string& path);
  bool hasLog(const std::string& path) const;

  const std::vector<RunRecord>& runs() const { return runs_; }
  const RunRecord* run(const std::string& id) const;  ///< nullptr if unknown
  /// Records a new running run: assigns the next id and the output folder (not created).
  RunRecord beginRun(const std::string& step, const std::string& paramsYaml, const std::vector<std::string>& inputs);
  /// Records how the run ended; when it succeeded, the logs among its outputs are added to
  /// the project's logs. Throws core::Error for an unknown id or a run already finished.
  void finishRun(const std::string& id, const RunOutcome& outcome);
  /// The files and folders a run wrote (empty while running or when it failed).
  std::vector<Artifact> outputs(const RunRecord& run) const;
  std::string outputFolder(const RunRecord& run) const { return absolutePath(run.output); }

 private:
  Project() = default;
  friend struct ProjectJson;
  std::string folder_;
  std::string name_;
  std::string created_;
  std::vector<LogEntry> logs_;
  std::vector<RunRecord> runs_;
  bool modified_ = false;
};

/// Now as ISO 8601 UTC, to the second.
std::string utcNow();

}  // namespace adit::project
