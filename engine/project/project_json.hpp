#pragma once
// project.json <-> Project (internal to engine/project). Reading names the file and the
// key of whatever is missing, mistyped or from a newer format; it reads format 1 (logs and
// runs only) as well, leaving the hashes and map versions to Project::open's migration.

#include <string>

#include "engine/project/project.hpp"

namespace adit::project {

struct ProjectJson {
  static std::string write(const Project& p);
  /// Fills `p` (whose folder_ is set) from the text of `file`; returns the format version.
  static int read(Project& p, const std::string& text, const std::string& file);
};

RunStatus runStatusOf(const std::string& s, const std::string& file, const std::string& key);

}  // namespace adit::project
