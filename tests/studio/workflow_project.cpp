#include "tests/studio/workflow_project.hpp"

#include <filesystem>

#include "engine/io/grid_map_file.hpp"

namespace adit::test {

core::GridMap defectiveRoom() {
  core::GridMap m(260, 220, 0.05, core::Pose2(-1.0, -1.0, 0.0), core::GridMap::kUnknown);
  for (int y = 20; y <= 180; ++y)
    for (int x = 20; x <= 220; ++x) m.at(x, y) = (y == 20 || y == 180 || x == 20 || x == 220) ? 100 : 0;
  m.at(60, 140) = 100;
  for (int y = 60; y < 90; ++y)
    for (int x = 120; x < 160; ++x) m.at(x, y) = core::GridMap::kUnknown;
  return m;
}

void writeRoomUpdate(const std::string& yamlPath, double dx, double dy) {
  core::GridMap m(330, 220, 0.05, core::Pose2(-1.0 - dx, -1.0 - dy, 0.0), core::GridMap::kUnknown);
  for (int y = 20; y <= 180; ++y)
    for (int x = 20; x <= 220; ++x) m.at(x, y) = (y == 20 || y == 180 || x == 20 || x == 220) ? 100 : 0;
  // The corridor the blast opened: x 10 .. 13.5 m, y 3 .. 5 m.
  for (int y = 80; y <= 120; ++y)
    for (int x = 220; x <= 290; ++x) m.at(x, y) = (y == 80 || y == 120 || x == 290) ? 100 : 0;
  io::writeGridMap(yamlPath, m);
}

project::Project makeWorkflowProject(const TempDir& dir, const std::string& name) {
  io::writeGridMap(dir.file("room.yaml"), defectiveRoom());
  project::Project p = project::Project::create(dir.file(name + ".adit"), name);
  p.importMap("room", dir.file("room.yaml"));
  p.save();
  return p;
}

std::string copyProject(const std::string& folder, const TempDir& dir) {
  const std::string copy = dir.file(std::filesystem::path(folder).filename().string());
  std::filesystem::copy(folder, copy, std::filesystem::copy_options::recursive);
  std::filesystem::remove(copy + "/project.lock");  // the copy is a project of its own, not locked
  return copy;
}

}  // namespace adit::test
