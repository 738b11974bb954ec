#pragma once
// A commissioning project on disk: a folder NAME.adit/ with project.json, which
// references the logs the engineers work on (path, size, SHA-256; never copied unless
// asked), records every run of an engine step (its parameters as YAML, named inputs and
// outputs with their hashes, the tool version, times, status and the error message),
// and keeps the versions of every map (2D grids and 3D maps: parent, the operation that
// made it, the merge's transform and metrics), the review of each map version (findings,
// statuses, sign-off), the vehicle layers of each map id (zone-set versions) and the
// bundles exported. docs/architecture.md describes the format.
//
// Runs write into <project>/runs/<id>-<step>/ and are never rewritten; a map version
// points at a run's output, so nothing the user made is overwritten. Paths inside the
// project folder are stored relative to it, so a project folder can be moved or copied
// as a whole. Saving is atomic. A project opened for writing is locked (project.lock):
// a second process gets "locked by PID on HOST since TIME". An older project.json is
// migrated when opened for writing (the old file is kept as project.v<N>.json); a newer
// one is refused with its version named.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/project/artifacts.hpp"
#include "engine/review/review.hpp"

namespace adit::project {

constexpr int kProjectFormatVersion = 2;
constexpr const char* kProjectFileName = "project.json";
constexpr const char* kProjectSuffix = ".adit";

enum class RunStatus { Running, Succeeded, Failed, Cancelled, Interrupted };
/// "running", "succeeded", "failed", "cancelled", "interrupted".
const char* toString(RunStatus s);

struct LogEntry {
  std::string path;  ///< as stored: relative to the project folder when inside it
  std::uint64_t size = 0;
  std::string sha256;  ///< of the file's bytes
  std::string added;   ///< UTC
};

/// A run's input as recorded: a file (path and hash when it was read) or a value.
struct RunInput {
  std::string name;    ///< the step's input name ("log")
  std::string value;   ///< stored path (relative when inside the project) or the value text
  std::string sha256;  ///< of the file or folder; "" for a value
};

struct RunOutput {
  std::string path;  ///< stored path
  ArtifactKind kind = ArtifactKind::Other;
  std::string sha256;
};

struct RunRecord {
  std::string id;      ///< "0001", "0002", ... in start order
  std::string step;    ///< step name in the registry ("simulate")
  std::string params;  ///< the step's parameters as YAML
  std::vector<RunInput> inputs;
  std::string output;              ///< output folder, relative to the project folder
  std::vector<RunOutput> outputs;  ///< filled when the run succeeded
  std::string tool;                ///< "adit 0.1.0"
  std::string started, finished;   ///< UTC; finished is "" while running
  double duration_s = 0;
  RunStatus status = RunStatus::Running;
  std::string error;    ///< the engine's message when failed
  std::string summary;  ///< the step's summary lines when it ended
  const RunInput* input(const std::string& name) const;
};

/// One version of one map: a file inside the project (a run's output) with where it came from.
struct MapVersion {
  std::string id;         ///< "v0001"
  std::string operation;  ///< mapping | merge | edit | restore | remap | import
  std::string parent;     ///< "" for the first version of a chain
  std::string path;       ///< stored path of the map file (map.yaml or map.pcd)
  std::string sha256;
  std::string run;      ///< the run that made it ("" for restore and import)
  std::string created;  ///< UTC
  std::string details;  ///< JSON object text: a merge's transform and metrics, a restore's source
};

struct MapRecord {
  std::string id;                             ///< "zone", "rp_mapping-grid"
  ArtifactKind kind = ArtifactKind::GridMap;  ///< GridMap or Cloud
  std::vector<MapVersion> versions;           ///< oldest first; the last is the current one
  const MapVersion* version(const std::string& id) const;
  const MapVersion& current() const { return versions.back(); }
};

/// One version of the vehicle layers of a map (zones and target poses, engine/bundle/zones.hpp).
struct ZoneSetVersion {
  std::string id;       ///< "z0001"
  std::string created;  ///< UTC
  std::string json;     ///< the zone set as a JSON object's text
};

struct ZoneSetRecord {
  std::string map_id;
  std::vector<ZoneSetVersion> versions;  ///< the last is the current one
};

/// A bundle exported from the project.
struct BundleRecord {
  std::string file;  ///< absolute (bundles leave the project)
  std::string sha256, map_id, version, key_id, created;
  bool forced = false;
  std::string force_reason;  ///< when forced: why ("" when not said)
};

/// How a run ended, as the step runner reports it.
struct RunOutcome {
  RunStatus status = RunStatus::Succeeded;
  std::string error;
  std::string summary;
  double duration_s = 0;
  std::string map_details;  ///< JSON object text for the map versions the run made
};

class ProjectLock;

class Project {
 public:
  enum class Access { ReadWrite, ReadOnly };

  /// Creates NAME.adit/ (".adit" is added to `folder` when it lacks it; an empty existing
  /// folder is used as it is) with project.json and runs/, locked for writing. Throws
  /// core::Error if the folder holds a project already or is a non-empty folder.
  static Project create(const std::string& folder, const std::string& name);
  /// Opens a project folder (with or without its .adit suffix) or its project.json.
  /// Throws core::Error naming the file and key for a missing file, bad JSON, a missing or
  /// mistyped key, or a newer format; for writing, also when another process holds the
  /// lock. Runs left "running" by a process that died are reported as "interrupted".
  static Project open(const std::string& folderOrFile, Access access = Access::ReadWrite);

  Project(Project&&) noexcept;
  Project& operator=(Project&&) noexcept;
  ~Project();

  /// Writes project.json atomically; clears modified(). Throws core::Error when opened
  /// read-only.
  void save();
  bool modified() const { return modified_; }
  bool readOnly() const { return lock_ == nullptr; }
  /// The format version the file had when opened (below kProjectFormatVersion: migrated).
  int openedFormatVersion() const { return opened_version_; }

  const std::string& folder() const { return folder_; }  ///< absolute
  std::string file() const;                              ///< folder/project.json
  const std::string& name() const { return name_; }
  const std::string& created() const { return created_; }

  /// A stored path resolved against the project folder.
  std::string absolutePath(const std::string& stored) const;
  /// How a path is stored: relative when inside the project folder, absolute otherwise.
  std::string storedPath(const std::string& path) const;

  const std::vector<LogEntry>& logs() const { return logs_; }
  /// Adds a log with its size and SHA-256 (no-op returning false if already there); with
  /// `copy`, the file is first copied into <project>/logs/. Throws core::Error if the file
  /// does not exist or cannot be read.
  bool addLog(const std::string& path, bool copy = false);
  /// Removes a log reference (never the file). False if it was not there.
  bool removeLog(const std::string& path);
  bool hasLog(const std::string& path) const;
  const LogEntry* logWithHash(const std::string& sha256) const;

  const std::vector<RunRecord>& runs() const { return runs_; }
  const RunRecord* run(const std::string& id) const;  ///< nullptr if unknown
  /// Records a new running run: assigns the next id and the output folder (not created),
  /// hashes the file inputs and adds the logs among them to the project's logs. inputs: name -> absolute path or value;
  /// `fileInputs` names those that are files.
  RunRecord beginRun(const std::string& step, const std::string& paramsYaml,
                     const std::vector<std::pair<std::string, std::string>>& inputs,
                     const std::vector<std::string>& fileInputs);
  /// Records how the run ended; when it succeeded, hashes its outputs, adds the logs among
  /// them to the project's logs and records the map versions the step's outputs declare
  /// (under `mapId` when given). Throws core::Error for an unknown id or a finished run.
  void finishRun(const std::string& id, const RunOutcome& outcome, const std::string& mapId = "");
  /// The files and folders a run wrote (empty while running or when it failed).
  std::vector<Artifact> outputs(const RunRecord& run) const;
  std::string outputFolder(const RunRecord& run) const { return absolutePath(run.output); }
  /// The run that wrote a file or folder (by path, else by content hash); nullptr if none.
  const RunRecord* producerOf(const std::string& path, const std::string& sha256) const;

  const std::vector<MapRecord>& maps() const { return maps_; }
  const MapRecord* map(const std::string& id) const;
  /// The map and version a file is (by path, else by hash); nullopt if none.
  std::optional<std::pair<const MapRecord*, const MapVersion*>> mapVersionOf(const std::string& path) const;
  /// A new version of map `id` that is a copy of its version `versionId` (never a rewind:
  /// the restored one becomes the current version). Returns it.
  const MapVersion& restoreMapVersion(const std::string& id, const std::string& versionId);
  /// Brings a map file made outside the project in as a new map (or a remap of `id`).
  const MapVersion& importMap(const std::string& id, const std::string& path);

  const std::vector<review::Review>& reviews() const { return reviews_; }
  /// The review of a map version; nullptr when it has none.
  const review::Review* reviewOf(const std::string& mapId, const std::string& version) const;
  review::Review* reviewOf(const std::string& mapId, const std::string& version);
  /// Adds a review, or replaces the unsigned one of its version. Throws core::Error for an
  /// unknown map version and when the version's review is signed (a signed review stays).
  review::Review& putReview(review::Review r);

  /// The zone sets of a map id (nullptr when none).
  const ZoneSetRecord* zoneSets(const std::string& mapId) const;
  /// A new zone-set version for map `mapId` (the JSON text of a zone set, already checked);
  /// the current one when the content is the same.
  const ZoneSetVersion& addZoneSet(const std::string& mapId, const std::string& json);

  const std::vector<BundleRecord>& bundles() const { return bundles_; }
  void addBundle(BundleRecord b);

  /// The content hash Adit records for a file or folder (a grid map's YAML with its image;
  /// a folder's files by relative path). Remembered by path, size and time, so that a
  /// log is hashed once per process.
  std::string hashOf(const std::string& path) const;

 private:
  Project();
  friend struct ProjectJson;
  const MapVersion& addMapVersion(const std::string& id, ArtifactKind kind, MapVersion v);
  void migrateFromVersion1();
  std::string folder_;
  std::string name_;
  std::string created_;
  std::vector<LogEntry> logs_;
  std::vector<RunRecord> runs_;
  std::vector<MapRecord> maps_;
  std::vector<review::Review> reviews_;
  std::vector<ZoneSetRecord> zones_;
  std::vector<BundleRecord> bundles_;
  bool modified_ = false;
  int opened_version_ = kProjectFormatVersion;
  std::unique_ptr<ProjectLock> lock_;
  struct HashCache;
  std::unique_ptr<HashCache> hashes_;
};

}  // namespace adit::project
