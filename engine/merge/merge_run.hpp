#pragma once
// The merge step's driver: read the base map A and the update B, merge B into A (MapMerger),
// and write the result, either into a plain folder that keeps the map's version history
// (engine/merge/versions.hpp: `adit merge --out zone/`) or into a fresh folder whose
// versions someone else keeps (a project run). A refused merge writes diff.json with the
// reason and throws core::Refused, unless the input accepts it (MergeInput::accept).
//
// A fresh folder holds map.yaml/.pgm (C), update.yaml/.pgm (B as merged), diff.json and
// changes.png; a history folder holds them in versions/vNNNN/ and the current map, the last
// diff.json and changes.png at its top.

#include <string>

#include "engine/core/pose.hpp"
#include "engine/core/progress.hpp"
#include "engine/merge/merge_params.hpp"

namespace adit::merge {

struct MergeInput {
  std::string base;     ///< map_server YAML; "" in a history folder: its current version
  std::string update;   ///< map_server YAML
  std::string truth;    ///< optional truth map to measure C against
  core::Pose2 initial;  ///< B in A's frame to start from (the localization at the update drive's start)
  /// Non-empty: merge even when the result is refused, for this reason (an engineer looked at
  /// it); the version records the reason, the refusal and its numbers.
  std::string accept;
  MergeParams params;
};

struct MergeOutcome {
  std::string summary;               ///< lines for a terminal
  std::string version_details_json;  ///< inputs, transform, correlation, overlap, diff in short, notes
};

MergeOutcome mergeIntoHistory(const MergeInput& in, const std::string& dir, core::Progress& progress);
MergeOutcome mergeIntoFolder(const MergeInput& in, const std::string& dir, core::Progress& progress);

}  // namespace adit::merge
