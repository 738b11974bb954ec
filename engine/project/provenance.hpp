#pragma once
// Where an artifact of a project came from: the run that wrote it, that run's inputs,
// and so on back to the logs (by their SHA-256) and the values typed in. This is what
// `adit project show PROJECT --provenance ARTIFACT` prints and what a bundle will sign.

#include <string>
#include <vector>

#include "engine/project/project.hpp"

namespace adit::project {

struct ProvenanceNode {
  std::string artifact;  ///< stored path, or the value text
  std::string sha256;    ///< "" for a value
  std::string input;     ///< the input name this fed in its parent's run ("" at the root)
  std::string run;       ///< the run that wrote it, "" for a log or a file from outside
  std::string step;      ///< that run's step
  bool is_log = false;   ///< a log of the project (by hash)
  bool is_value = false;
  bool external = false;  ///< neither a log nor written by a run of the project
  std::vector<ProvenanceNode> inputs;
};

/// The provenance of a file or folder (a path, or "MAP@VERSION" for a map version, e.g.
/// "zone@v0002"). Throws core::Error for an artifact the project neither wrote nor knows.
ProvenanceNode provenanceOf(const Project& project, const std::string& artifact);

/// The SHA-256 of every log the artifact comes from, each once, in the order met.
std::vector<std::string> logHashesOf(const ProvenanceNode& node);

/// The tree as indented text, one artifact per line.
std::string provenanceText(const ProvenanceNode& node);
/// The tree as a JSON object's text.
std::string provenanceJson(const ProvenanceNode& node);

}  // namespace adit::project
