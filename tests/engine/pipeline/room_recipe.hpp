#pragma once
// A small recipe for pipeline and report tests: a synthetic room map (walls around free
// space), its check against itself, an edit that makes a map version, that version's check,
// review with sign-off, vehicle layers and a bundle signed with a demo key. Every step is
// fast (no logs), so a whole run takes well under a second.

#include <string>

#include "tests/support/temp_dir.hpp"

namespace adit::test {

/// Writes room.yaml/.pgm, truth.yaml, truth2.yaml, edits.json, zones.json and recipe.yaml into
/// `dir`; returns the recipe's path.
std::string writeRoomRecipe(const TempDir& dir);

/// A room map with the walls `shift` cells to the right (a changed input).
void writeRoomMap(const std::string& yamlPath, int shift = 0);

}  // namespace adit::test
