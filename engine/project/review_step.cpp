#include "engine/project/review_step.hpp"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/text_lines.hpp"
#include "engine/review/findings.hpp"
#include "engine/review/review.hpp"

namespace adit::project {
namespace {

// The outlines of the regions a merge changed (its diff.json).
std::vector<std::vector<Eigen::Vector2d>> changedRegions(const std::string& diffJson) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(core::readFile(diffJson));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(diffJson, "", std::string("is not a merge's diff.json: ") + e.what());
  }
  if (!j.contains("diff") || !j["diff"].contains("regions") || !j["diff"]["regions"].is_array())
    throw core::Error(diffJson, "key 'diff.regions'", "missing: not a merge's diff.json");
  for (const auto& r : j["diff"]["regions"]) {
    std::vector<Eigen::Vector2d> poly;
    for (const auto& p : r.value("polygon", nlohmann::json::array()))
      if (p.is_array() && p.size() == 2) poly.emplace_back(p[0].get<double>(), p[1].get<double>());
    out.push_back(std::move(poly));
  }
  return out;
}

std::string countsText(const std::vector<review::Finding>& f) {
  std::map<std::string, int> kinds, severities;
  for (const auto& x : f) ++kinds[x.kind], ++severities[x.severity];
  std::string out = fmt::format("review: {} finding(s), {} blocking, {} warning(s)", f.size(), severities["blocking"],
                                severities["warning"]);
  std::string list;
  for (const auto& [k, n] : kinds) list += (list.empty() ? "" : ", ") + fmt::format("{} {}", n, k);
  return out + (list.empty() ? "" : " (" + list + ")") + "\n";
}

}  // namespace

Step makeReviewStep() {
  Step s;
  s.name = "review";
  s.title = "Review a map (findings)";
  s.description =
      "The automatic findings of a grid map's consistency check: double walls, unknown holes, see-through, "
      "speckle, the 3D map's walls, the previous version";
  s.inputs = {
      {"map", {ArtifactKind::GridMap}, true, "The map version to review (map_server YAML)", "MAP"},
      {"previous", {ArtifactKind::GridMap}, false, "The version it follows, to compare outside the change"},
      {"changes", {ArtifactKind::Other}, false, "The update's diff.json: its changed regions are not compared"},
      {"cloud", {ArtifactKind::Cloud}, false, "The 3D map, for the grid against its wall band"},
      {"cloud-placement", {}, false, "The 3D map's placement on the grid (default 0,0,0)", "", "x,y,yaw_deg"},
      {"lidar-height", {}, false, "The 2D LiDARs' height in the 3D map's frame (needed with cloud)", "", "metres"}};
  s.input("cloud-placement")->check = [](const std::string& v) { io::text::parsePose2Deg(v, "cloud-placement"); };
  s.input("lidar-height")->check = [](const std::string& v) {
    io::text::parseFiniteNumbers(v, 1, "a height in metres", "", "lidar-height");
  };
  s.outputs = {{"findings.json", ArtifactKind::Other, "every finding: kind, outline, severity, evidence", "", ""},
               {"review.md", ArtifactKind::Other, "the findings table", "", ""}};
  s.cli_command = false;  // `adit review PROJECT` is the workflow over it
  s.makeParams = [] { return std::make_unique<ParamsOf<review::ReviewParams>>(); };
  s.run = [](const StepContext& c) {
    const StepInputs& in = c.inputs;
    review::ReviewInput input;
    input.params = paramsAs<review::ReviewParams>(c.params);
    c.progress.begin("reading the map");
    const core::GridMap map = io::readGridMap(in.get("map")).map;
    input.map = &map;
    core::GridMap previous;
    if (in.has("previous")) {
      previous = io::readGridMap(in.get("previous")).map;
      input.previous = &previous;
    }
    if (in.has("changes")) input.changed = changedRegions(in.get("changes"));
    core::PointCloud cloud;
    if (in.has("cloud")) {
      if (!in.has("lidar-height"))
        throw core::Error("", "input 'lidar-height'", "the 2D LiDARs' height is needed to compare with a 3D map");
      cloud = io::readPointCloud(in.get("cloud"));
      input.cloud = &cloud;
      input.lidar_height =
          io::text::parseFiniteNumbers(in.get("lidar-height"), 1, "a height in metres", "", "lidar-height")[0];
      if (in.has("cloud-placement"))
        input.cloud_to_map = io::text::parsePose2Deg(in.get("cloud-placement"), "cloud-placement");
    }
    c.progress.begin("finding");
    review::Review r;
    r.findings = review::findFindings(input);
    core::createFolder(c.out_dir);
    core::writeFileAtomic(c.out_dir + "/findings.json", review::reviewJson(r) + "\n");
    core::writeFileAtomic(c.out_dir + "/review.md", review::reviewMarkdown(r));
    return StepReport{countsText(r.findings), {}, ""};
  };
  return s;
}

}  // namespace adit::project
