#pragma once
// Which coordinate frame each file of a project is in, and the transforms between frames
// that the project's own runs establish, so that the studio draws layers from different
// frames together only when it knows how (aligned), and otherwise says so.
//
// Frames (ids):
//   "world"          a simulator run folder's files (truth, survey, truth map) and what was
//                    placed in it: a grid aligned to its truth, a correction on its survey
//   "slam:<run>"     a SLAM run's map and trajectories (its origin: the body at the start)
//   "folder:<dir>"   a file the project knows nothing about: the files of one folder are
//                    taken to share a frame (an `adit slam --out DIR` folder), nothing else
// A grid map, a localization, a merge or an edit is in the frame of the input it was built
// on. Transforms come from an eval run (its alignment of the estimate onto the reference) and
// from a grid run aligned to a truth (its planar alignment of the trajectory).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/pose.hpp"

namespace adit::project {

class Project;

struct FrameLink {
  std::string from, to;  ///< to_T_from maps coordinates in `from` into `to`
  core::Pose3 to_T_from = core::Pose3::Identity();
  std::string source;  ///< "eval run 0002 (se3 alignment)"
};

class FrameBook {
 public:
  /// Reads the project's runs (and their result files for the alignments). Never throws: a
  /// run whose files cannot be read adds no link.
  explicit FrameBook(const Project* project);

  /// The frame of a file or folder.
  std::string frameOf(const std::string& path) const;
  /// b_T_a when the frames are the same (identity) or linked (directly, inversely, or through
  /// other frames); `how` says through which runs.
  std::optional<core::Pose3> transform(const std::string& a, const std::string& b, std::string* how = nullptr) const;
  const std::vector<FrameLink>& links() const { return links_; }

  /// "the SLAM map of run 0001", "the simulator's world", "the frame of folder out/".
  static std::string describe(const std::string& frame);

 private:
  std::string frameOfRunOutput(const std::string& runId, int depth) const;
  std::string frameOfPath(const std::string& path, int depth) const;
  const Project* project_;
  std::vector<std::pair<std::string, std::string>> run_folders_;  ///< normalised output folder, run id
  std::vector<FrameLink> links_;
};

}  // namespace adit::project
