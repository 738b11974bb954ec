#include "engine/project/map_workflow.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/amcl/amcl_params.hpp"
#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/params.hpp"
#include "engine/core/sha256.hpp"
#include "engine/core/utc_time.hpp"
#include "engine/correct/correct_params.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/project/provenance.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/step_registry.hpp"

namespace adit::project {
namespace fs = std::filesystem;
namespace {

const MapVersion& versionOf(const Project& p, const std::string& mapId, const std::string& version) {
  const MapRecord* m = p.map(mapId);
  if (!m) throw core::Error(p.file(), "map '" + mapId + "'", "no such map in the project");
  const MapVersion* v = m->version(version);
  if (!v) throw core::Error(p.file(), "map '" + mapId + "'", "has no version " + version);
  return *v;
}

// The grid run a version goes back to (through merges, edits and restores), or nullptr.
const RunRecord* gridRunBehind(const Project& p, const MapRecord& m, const MapVersion* v) {
  for (int guard = 0; v && guard < 1000; ++guard) {
    if (const RunRecord* r = v->run.empty() ? nullptr : p.run(v->run); r && r->step == "grid") return r;
    std::string next = v->parent;
    if (v->operation == "restore") next = nlohmann::json::parse(v->details).value("restored_from", next);
    v = next.empty() ? nullptr : m.version(next);
  }
  return nullptr;
}

void runOrThrow(const RunRecord& r) {
  if (r.status != RunStatus::Succeeded)
    throw core::Error("", "run " + r.id + " (" + r.step + ")", r.error.empty() ? toString(r.status) : r.error);
}

}  // namespace

std::pair<std::string, std::string> mapVersionRef(const Project& p, const std::string& ref, const std::string& mapId) {
  std::string id = mapId, version;
  if (const auto at = ref.find('@'); at != std::string::npos) {
    id = ref.substr(0, at), version = ref.substr(at + 1);
  } else if (!ref.empty() && ref[0] == 'v' && !mapId.empty()) {
    version = ref;
  } else if (!ref.empty()) {
    id = ref;
  }
  if (id.empty()) {
    if (p.maps().size() != 1) {
      std::string known;
      for (const MapRecord& m : p.maps()) known += (known.empty() ? "" : ", ") + m.id;
      throw core::Error(p.file(), "", "give the map as MAP@VERSION (maps: " + (known.empty() ? "none" : known) + ")");
    }
    id = p.maps().front().id;
  }
  const MapRecord* m = p.map(id);
  if (!m) throw core::Error(p.file(), "map '" + id + "'", "no such map in the project");
  if (version.empty()) version = m->current().id;
  versionOf(p, id, version);
  return {id, version};
}

ReviewPlan planReview(const Project& p, const std::string& mapId, const std::string& version) {
  const MapVersion& v = versionOf(p, mapId, version);
  const MapRecord& m = *p.map(mapId);
  ReviewPlan plan;
  plan.inputs.set("map", p.absolutePath(v.path));
  plan.notes.push_back("map: " + v.path + " (" + mapId + "@" + version + ", " + v.operation + ")");
  if (!v.parent.empty()) {
    plan.inputs.set("previous", p.absolutePath(m.version(v.parent)->path));
    plan.notes.push_back("previous version: " + v.parent + " (compared outside the update's change)");
  }
  std::error_code ec;
  if (v.operation == "merge" && !v.run.empty())
    if (const RunRecord* r = p.run(v.run); r && fs::exists(p.outputFolder(*r) + "/diff.json", ec)) {
      plan.inputs.set("changes", p.outputFolder(*r) + "/diff.json");
      plan.notes.push_back("changed regions: run " + r->id + "'s diff.json");
    }
  // The 3D map: the SLAM run whose trajectory the grid was made from.
  const RunRecord* grid = gridRunBehind(p, m, &v);
  const RunInput* traj = grid ? grid->input("trajectory") : nullptr;
  const RunRecord* slam = traj ? p.producerOf(p.absolutePath(traj->value), traj->sha256) : nullptr;
  if (slam && slam->step == "slam" && fs::exists(p.outputFolder(*slam) + "/map.pcd", ec)) {
    const nlohmann::json g = nlohmann::json::parse(core::readFile(p.outputFolder(*grid) + "/grid.json"));
    if (g.contains("laser_height_m") && g["laser_height_m"].is_number()) {
      plan.inputs.set("cloud", p.outputFolder(*slam) + "/map.pcd");
      plan.inputs.set("lidar-height", std::to_string(g["laser_height_m"].get<double>()));
      if (g.contains("alignment") && g["alignment"].is_object()) {
        const auto& a = g["alignment"];
        plan.inputs.set("cloud-placement", std::to_string(a.value("x", 0.0)) + "," + std::to_string(a.value("y", 0.0)) +
                                               "," + std::to_string(core::rad2deg(a.value("yaw", 0.0))));
      }
      plan.notes.push_back("3D map: run " + slam->id + "'s map.pcd (the trajectory of grid run " + grid->id + ")");
    }
  }
  if (!plan.inputs.has("cloud")) plan.notes.push_back("3D map: none behind this version (no 2D-vs-3D check)");
  return plan;
}

const review::Review& reviewVersion(Project& p, const std::string& mapId, const std::string& version,
                                    core::Progress& progress, bool refresh) {
  if (const review::Review* r = p.reviewOf(mapId, version); r && !refresh) return *r;
  const ReviewPlan plan = planReview(p, mapId, version);
  const Step& step = stepNamed("review");
  return adoptReviewRun(p, mapId, version, runStep(p, step, *step.makeParams(), plan.inputs, progress));
}

const review::Review& adoptReviewRun(Project& p, const std::string& mapId, const std::string& version,
                                     const RunRecord& run) {
  const MapVersion v = versionOf(p, mapId, version);
  runOrThrow(run);
  review::Review r = review::reviewFromJson(core::readFile(p.outputFolder(run) + "/findings.json"),
                                            p.outputFolder(run) + "/findings.json");
  r.map_id = mapId, r.version = version, r.map_sha256 = v.sha256, r.created = core::utcNow(), r.findings_run = run.id;
  const review::Review& stored = p.putReview(std::move(r));
  p.save();
  return stored;
}

std::string editVersion(Project& p, const std::string& mapId, const std::string& version, const std::string& editsFile,
                        core::Progress& progress) {
  const MapVersion v = versionOf(p, mapId, version);
  const Step& step = stepNamed("edit");
  const RunRecord run = runStep(
      p, step, *step.makeParams(),
      StepInputs({{"map", p.absolutePath(v.path)}, {"edits", fs::absolute(editsFile).string()}}), progress, mapId);
  runOrThrow(run);
  const std::string newVersion = p.map(mapId)->current().id;
  // The findings the edits name are fixed in the reviewed version's (unsigned) review.
  if (review::Review* r = p.reviewOf(mapId, version); r && !r->signoff) {
    const auto edits = nlohmann::json::parse(core::readFile(p.outputFolder(run) + "/edits.json"));
    for (const auto& e : edits["edits"])
      for (const auto& id : e.value("fixes", nlohmann::json::array()))
        if (r->finding(id.get<std::string>()))
          review::setStatus(*r, id.get<std::string>(), "fixed", "fixed in " + newVersion + " by edit run " + run.id);
  }
  p.save();
  return newVersion;
}

bundle::BundleSummary exportVersion(Project& p, const std::string& mapId, const std::string& version,
                                    const bundle::KeyPair& key, const std::string& outFile, const ExportOptions& o) {
  const MapVersion v = versionOf(p, mapId, version);
  if (p.map(mapId)->kind != ArtifactKind::GridMap)
    throw core::Error(p.file(), "map '" + mapId + "'",
                      "is a 3D map; a bundle's map is a grid (add the 3D map as its cloud)");
  bundle::BundleContents c;
  c.map_id = mapId, c.map_version = version, c.parent = v.parent, c.map_sha256 = v.sha256;
  c.map = io::readGridMap(p.absolutePath(v.path)).map;
  const ProvenanceNode prov = provenanceOf(p, mapId + "@" + version);
  c.provenance_json = provenanceJson(prov);
  // The runs behind the map, each with the parameters it ran with.
  nlohmann::json runs = nlohmann::json::array();
  std::vector<const ProvenanceNode*> todo = {&prov};
  std::vector<std::string> seen;
  while (!todo.empty()) {
    const ProvenanceNode* n = todo.back();
    todo.pop_back();
    for (const ProvenanceNode& child : n->inputs) todo.push_back(&child);
    if (n->run.empty() || std::find(seen.begin(), seen.end(), n->run) != seen.end()) continue;
    seen.push_back(n->run);
    if (const RunRecord* r = p.run(n->run))
      runs.push_back({{"id", r->id}, {"step", r->step}, {"tool", r->tool}, {"params", r->params}});
  }
  c.runs_json = runs.dump();
  for (const std::string& h : logHashesOf(prov)) {
    const LogEntry* l = p.logWithHash(h);
    c.logs.emplace_back(l ? l->path : "", h);
  }
  if (const review::Review* r = p.reviewOf(mapId, version)) {
    c.review_json = review::reviewJson(*r);
    c.review_signed = r->signoff && r->signoff->map_sha256 == v.sha256;
  }
  c.forced = o.force && !c.review_signed;
  if (c.forced) c.force_reason = o.force_reason;
  c.demo_key = o.demo_key;
  if (const ZoneSetRecord* z = p.zoneSets(mapId); z && !z->versions.empty()) {
    c.zones = bundle::readZoneSet(z->versions.back().json, p.file() + ": zones of " + mapId);
    c.zone_set = z->versions.back().id;
  }
  if (o.amcl_params.empty()) {
    c.amcl_yaml = core::paramsToYaml(amcl::AmclParams{});
    c.amcl_source = "Adit's defaults (the room-and-pillar paper's Table 3)";
  } else {
    c.amcl_yaml = core::paramsToYaml(core::loadParamsFile<amcl::AmclParams>(o.amcl_params));
    c.amcl_source = fs::absolute(o.amcl_params).string();
  }
  core::PointCloud cloud;
  if (!o.cloud.empty()) {
    std::string path = o.cloud;
    if (!fs::exists(path) && o.cloud.find('@') != std::string::npos) {
      const auto [cid, cv] = mapVersionRef(p, o.cloud, "");
      path = p.absolutePath(p.map(cid)->version(cv)->path);
    }
    cloud = io::readPointCloud(path);
    c.cloud = &cloud;
    c.cloud_voxel = o.cloud_voxel;
    c.correct_yaml =
        core::paramsToYaml(o.correct_params.empty() ? correct::CorrectParams{}
                                                    : core::loadParamsFile<correct::CorrectParams>(o.correct_params));
  }
  bundle::BundleSummary s = bundle::exportBundle(c, key, outFile);
  p.addBundle({fs::absolute(outFile).lexically_normal().string(), core::sha256OfFile(outFile), mapId, version,
               key.pub.id(), s.created, c.forced, c.force_reason});
  p.save();
  return s;
}

}  // namespace adit::project
