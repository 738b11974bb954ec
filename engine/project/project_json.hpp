#pragma once
// project.json <-> Project (internal to engine/project). Reading names the file and the
// key of whatever is missing, mistyped or from a newer format.

#include <string>

#include "engine/project/project.hpp"

namespace adit::project {

struct ProjectJson {
  static std::string write(const Project& p);
  /// Fills `p` (whose folder_ is set) from the text of `file`.
  static void read(Project& p, const std::string& text, const std::string& file);
};

RunStatus runStatusOf(const std::string& s, const std::string& file, const std::string& key);

}  // namespace adit::project
