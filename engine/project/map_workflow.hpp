#pragma once
// What the project does with a map version beyond running steps on it: finding its review's
// inputs through the project (the previous version, the update's changed regions, the 3D map
// the grid was made beside), reviewing it, editing it into a new version, and exporting it
// as a vehicle bundle. `adit review`, `adit bundle export` and the studio call these.

#include <string>
#include <utility>
#include <vector>

#include "engine/bundle/bundle.hpp"
#include "engine/core/progress.hpp"
#include "engine/project/project.hpp"
#include "engine/project/step.hpp"

namespace adit::project {

/// "zone@v0002", or "v0002" / "" with `mapId` ("" and one map: that map's current version;
/// "zone": its current version). Throws core::Error naming what is unknown.
std::pair<std::string, std::string> mapVersionRef(const Project& p, const std::string& ref, const std::string& mapId);

/// The review step's inputs for a version, with a line per input saying where it came from.
struct ReviewPlan {
  StepInputs inputs;
  std::vector<std::string> notes;
};
ReviewPlan planReview(const Project& p, const std::string& mapId, const std::string& version);

/// The version's review: the one the project has, or (refresh, or none yet) a new one from a
/// run of the review step. Throws core::Error when the step fails, or when refreshing a signed
/// review. Saves the project.
const review::Review& reviewVersion(Project& p, const std::string& mapId, const std::string& version,
                                    core::Progress& progress, bool refresh = false);

/// The review of a version from a finished run of the review step on it (planReview's inputs;
/// the studio runs the step as a job, then calls this): stored in the project (replacing an
/// unsigned one) and saved. Throws core::Error when the run failed or the review is signed.
const review::Review& adoptReviewRun(Project& p, const std::string& mapId, const std::string& version,
                                     const RunRecord& run);

/// The edits of EDITS.json applied by a run of the edit step: the result is the map's next
/// version (operation "edit", parent `version`); the findings the edits name are marked fixed
/// in `version`'s review. Returns the new version's id. Saves the project.
std::string editVersion(Project& p, const std::string& mapId, const std::string& version, const std::string& editsFile,
                        core::Progress& progress);

struct ExportOptions {
  bool force = false;        ///< without a signed review
  std::string force_reason;  ///< why it was forced (recorded in the manifest and the project)
  bool demo_key = false;     ///< the key is a demo key made in the project (the manifest says so)
  std::string amcl_params;   ///< a parameter file; "" for Adit's defaults (the paper's Table 3)
  std::string cloud;         ///< a drone bundle: the global map (file or MAP@VERSION), "" for none
  double cloud_voxel = 0.2;  ///< [m]
  std::string correct_params;
};

/// The version as a signed bundle: the map, its layers, the AMCL parameters, its review and
/// provenance. Records the bundle in the project and saves it.
bundle::BundleSummary exportVersion(Project& p, const std::string& mapId, const std::string& version,
                                    const bundle::KeyPair& key, const std::string& outFile, const ExportOptions& o);

}  // namespace adit::project
