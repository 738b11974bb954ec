#pragma once
// A project for the workflow pages' tests: map "room" imported from a 10 m x 8 m room whose
// free space has a defect of each kind an engineer fixes by hand: a lone occupied speckle and
// an unknown hole of 3 m² (blocking) inside free space.

#include <string>

#include "engine/core/grid_map.hpp"
#include "engine/project/project.hpp"
#include "tests/support/temp_dir.hpp"

namespace adit::test {

/// The room with its defects (260 x 220 cells of 5 cm, origin (-1, -1)): walls at cells 20 and
/// 220 (x) and 20 and 180 (y); a speckle at cell (60, 140) = (2.0, 6.0) m; unknown cells
/// x 120..159, y 60..89 = the hole from (5.0, 2.0) to (7.0, 3.5) m.
core::GridMap defectiveRoom();
/// The hole's centre [m].
constexpr double kHoleX = 6.0, kHoleY = 2.75;

/// The room after a blast, mapped on the update drive in the drive's own frame: the right wall
/// opened between y 3 and 5 m into a new 3.5 m corridor, every cell at (x - dx, y - dy), so
/// that B lies in A at (dx, dy, 0). Written as a map_server map; no defects.
void writeRoomUpdate(const std::string& yamlPath, double dx, double dy);

/// NAME.adit in `dir` with map "room" imported from defectiveRoom() (version v0001).
project::Project makeWorkflowProject(const TempDir& dir, const std::string& name = "workflow");

/// A copy of a project folder in `dir` (so that a test may change it); returns the copy's path.
std::string copyProject(const std::string& folder, const TempDir& dir);

}  // namespace adit::test
