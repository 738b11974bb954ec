#pragma once
// What a file on disk is to Adit: a log (ROS1 bag), a point cloud, a grid map, a
// trajectory, a simulation scenario, a run's manifest, a project, or a folder of run
// outputs. The GUI decides how to open a file from this, and a project lists a run's
// outputs with it. Classification looks at the extension and, for YAML and folders, at
// the content's top-level keys; it never throws (unreadable files are classified by
// name, so that opening them reports the reader's own error).

#include <string>
#include <vector>

namespace adit::project {

enum class ArtifactKind { Log, Cloud, GridMap, Trajectory, Scenario, Manifest, Project, RunFolder, Bundle, Other };

/// "log", "cloud", "grid_map", "trajectory", "scenario", "manifest", "project", "run_folder", "bundle", "other".
const char* toString(ArtifactKind k);
/// The inverse of toString; Other for anything else.
ArtifactKind artifactKindNamed(const std::string& name);

struct Artifact {
  std::string path;  ///< absolute or as given
  ArtifactKind kind = ArtifactKind::Other;
};

/// .bag -> Log; .pcd / .ply -> Cloud; .tum / .kitti -> Trajectory; project.json or a folder
/// holding one -> Project; manifest.json -> Manifest; a folder holding manifest.json ->
/// RunFolder; .yaml / .yml with an `image` key (or not parseable) -> GridMap, with `name`
/// and `world` or `vehicle` keys -> Scenario; anything else -> Other.
ArtifactKind artifactKindOf(const std::string& path);

/// The artifacts directly inside a folder, sorted by file name; map images (.pgm / .png
/// next to their YAML), lock files and temporary files are left out. Empty if the folder
/// does not exist.
std::vector<Artifact> listArtifacts(const std::string& folder);

/// The files an artifact's content is: a grid map's YAML and the image it names (when it
/// exists), a folder's regular files (recursively, sorted; without the *.adit-index caches
/// Adit writes next to what it read), or the file itself.
std::vector<std::string> artifactFiles(const std::string& path);

}  // namespace adit::project
