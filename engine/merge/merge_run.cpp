#include "engine/merge/merge_run.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/merge/map_merger.hpp"
#include "engine/merge/merge_report.hpp"
#include "engine/merge/versions.hpp"

namespace adit::merge {
namespace {

using Json = nlohmann::json;

// A merge computed and measured, before anything is written.
struct Merged {
  std::string a_name;
  core::GridMap a;
  io::LoadedMap b;
  MergeResult result;
  MergeReport report;
};

void merge(Merged& m, const MergeInput& in, core::Progress& progress) {
  m.b = io::readGridMap(in.update);
  progress.begin("aligning and merging the update");
  m.result = MapMerger(in.params).merge(m.a, m.b.map, in.initial, m.a_name, in.update, &progress, !in.accept.empty());
  m.report.base_name = m.a_name;
  m.report.update_name = in.update;
  m.report.base = &m.a;
  m.report.update = &m.b.map;
  m.report.params = in.params;
  m.report.result = &m.result;
}

// A refusal is a result: diff.json says why, nothing is merged.
[[noreturn]] void refuse(const Merged& m, const std::string& dir, const std::string& update) {
  core::createFolder(dir);
  core::writeFileAtomic(dir + "/diff.json", mergeJson(m.report));
  throw core::Refused(update, "",
                      "merge refused: " + m.result.reason + "; nothing was merged (" + dir +
                          "/diff.json has the details; align by hand and pass --initial, or look at it and "
                          "pass --accept REASON)");
}

/// Refused and not accepted: stop here.
void refuseUnlessAccepted(const Merged& m, const MergeInput& in, const std::string& dir) {
  if (!m.result.refused) return;
  if (in.accept.empty()) refuse(m, dir, in.update);
  if (m.result.c.cells.empty())
    throw core::Error(in.update, "", "merge refused (" + m.result.reason + ") and there is no result to accept");
}

std::string acceptedNote(const Merged& m, const MergeInput& in) {
  return m.result.refused ? "accepted although refused (" + m.result.reason + "): " + in.accept + "\n" : "";
}

void measure(Merged& m, const MergeInput& in) {
  if (in.truth.empty()) return;
  m.report.truth_name = in.truth;
  m.report.truth = grid::compareMaps(m.result.c, io::readGridMap(in.truth).map, grid::MetricsParams{}, "merged map");
}

// What a version records of its merge: the inputs, the transform, the metrics and the diff
// in short (diff.json next to it has everything).
std::string versionDetails(const Merged& m, const std::string& updatePath, const std::string& accept) {
  const Json full = Json::parse(mergeJson(m.report));
  Json details = {{"inputs",
                   {{"base", {{"path", m.a_name}, {"map_hash", mapHash(m.a)}}},
                    {"update", {{"path", updatePath}, {"map_hash", mapHash(m.b.map)}, {"copy", "update.yaml"}}}}},
                  {"transform", full["alignment"]["transform"]},
                  {"initial", full["alignment"]["initial"]},
                  {"correlation", full["alignment"]["correlation"]},
                  {"overlap", full["overlap"]},
                  {"diff",
                   {{"regions", full["diff"]["regions"].size()},
                    {"changed_area_m2", full["diff"]["changed_area_m2"]},
                    {"file", "diff.json"},
                    {"png", "changes.png"}}},
                  {"notes", full["notes"]}};
  if (full.contains("truth")) details["truth"] = full["truth"];
  if (m.result.refused) {
    // Accepted by an engineer: what was refused, why, and the numbers they looked at.
    const Alignment& al = m.result.alignment;
    details["accepted_refusal"] = {{"reason_accepted", accept},
                                   {"refusal", m.result.reason},
                                   {"correlation", al.correlation},
                                   {"overlap", al.overlap},
                                   {"shift_m", al.shift},
                                   {"turn_deg", al.turn_deg},
                                   {"wall_omega", m.result.diff.wall_omega},
                                   {"overlap_omega", m.result.diff.overlap_omega}};
  }
  return details.dump();
}

// C, B as merged, diff.json and changes.png into a folder.
void writeMergeFiles(const Merged& m, const std::string& folder) {
  io::writeGridMap(folder + "/map.yaml", m.result.c);
  io::writeGridMap(folder + "/update.yaml", m.b.map);
  core::writeFileAtomic(folder + "/diff.json", mergeJson(m.report));
  renderChanges(folder + "/changes.png", m.result);
}

}  // namespace

MergeOutcome mergeIntoFolder(const MergeInput& in, const std::string& dir, core::Progress& progress) {
  if (in.base.empty()) throw core::Error("", "input 'base'", "a merge into a new folder needs the base map A");
  Merged m;
  m.a_name = in.base;
  m.a = io::readGridMap(in.base).map;
  merge(m, in, progress);
  refuseUnlessAccepted(m, in, dir);
  measure(m, in);
  core::createFolder(dir);
  progress.begin("writing the merged map");
  writeMergeFiles(m, dir);
  return {acceptedNote(m, in) + mergeSummary(m.report), versionDetails(m, in.update, in.accept)};
}

MergeOutcome mergeIntoHistory(const MergeInput& in, const std::string& dir, core::Progress& progress) {
  VersionStore store(dir);
  const auto cur = store.current();
  // The base: the folder's current version, or the given base for a new history.
  Merged m;
  if (cur) {
    m.a = store.loadMap(*cur);
    m.a_name = cur->folder + "/map.yaml";
    if (!in.base.empty() && mapHash(io::readGridMap(in.base).map) != cur->map_hash)
      throw core::Error(in.base, "",
                        "is not the current version " + cur->id + " of " + dir +
                            " (leave --base out to update the current version, use a new --out folder, or --remap)");
  } else {
    if (in.base.empty()) throw core::Error(dir, "", "has no versions yet: give the base map A (--base)");
    m.a = io::readGridMap(in.base).map;
    m.a_name = in.base;
  }
  merge(m, in, progress);
  refuseUnlessAccepted(m, in, dir);
  measure(m, in);
  progress.begin("writing the new version");
  std::string parent = cur ? cur->id : "";
  if (!cur) parent = store.add("base", "", m.a, Json({{"input", in.base}, {"map_hash", mapHash(m.a)}}).dump()).id;
  m.report.parent = parent;
  const std::string details = versionDetails(m, in.update, in.accept);
  const VersionInfo v =
      store.add("merge", parent, m.result.c, details, [&](const std::string& folder, const VersionInfo& info) {
        m.report.version = info.id;
        io::writeGridMap(folder + "/update.yaml", m.b.map);
        core::writeFileAtomic(folder + "/diff.json", mergeJson(m.report));
        renderChanges(folder + "/changes.png", m.result);
      });
  store.publish();
  core::writeFileAtomic(dir + "/diff.json", core::readFile(v.folder + "/diff.json"));
  core::writeFileAtomic(dir + "/changes.png", core::readFile(v.folder + "/changes.png"));
  return {acceptedNote(m, in) + mergeSummary(m.report) + "current map " + dir + "/map.yaml, " + dir + "/diff.json, " +
              dir + "/changes.png\n",
          details};
}

}  // namespace adit::merge
