// `adit merge --base A.yaml --update B.yaml [--initial x,y,yaw_deg] --out DIR`: a map update
// after blasting (engine/merge/map_merger.hpp). DIR keeps the version history
// (engine/merge/versions.hpp): DIR/map.yaml is the current map C, DIR/diff.json and
// DIR/changes.png describe the last merge, DIR/versions/vNNNN/ hold every version. Once DIR
// has a history, --base may be left out (the current version is the base); --restore
// VERSION and --remap MAP.yaml add versions without merging; --list prints the history.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/params.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/text_lines.hpp"
#include "engine/merge/map_merger.hpp"
#include "engine/merge/merge_report.hpp"
#include "engine/merge/versions.hpp"

namespace adit::cli {
namespace {

core::Pose2 parseInitial(const std::string& s) {
  const auto v = io::text::parseNumberList(s);
  if (!v || v->size() != 3 || !std::isfinite((*v)[0]) || !std::isfinite((*v)[1]) || !std::isfinite((*v)[2]))
    throw CLI::ValidationError("--initial", "'" + s + "' is not x,y,yaw_deg (three numbers)");
  return core::Pose2((*v)[0], (*v)[1], (*v)[2] * M_PI / 180);
}

std::string inputJson(const std::string& path, const core::GridMap& m) {
  return nlohmann::json({{"input", path}, {"map_hash", merge::mapHash(m)}}).dump();
}

void listVersions(const merge::VersionStore& store, std::ostream& out) {
  const auto all = store.list();
  if (all.empty()) out << store.dir() << ": no versions\n";
  for (const auto& v : all)
    out << v.id << "  " << v.kind << (v.parent.empty() ? "" : " of " + v.parent) << "  " << v.created << "  "
        << v.folder << "/map.yaml" << (&v == &all.back() ? "  (current)" : "") << "\n";
}

}  // namespace

void addMergeCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("merge", "Map update after blasting: align, clean and merge B into A, with versions");
  auto base = std::make_shared<std::string>();
  auto update = std::make_shared<std::string>();
  auto initial = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto params = std::make_shared<std::string>();
  auto truth = std::make_shared<std::string>();
  auto restore = std::make_shared<std::string>();
  auto remap = std::make_shared<std::string>();
  auto list = std::make_shared<bool>(false);
  auto printDefaults = std::make_shared<bool>(false);
  cmd->add_option("--base", *base, "Current map A (map_server YAML); default: DIR's current version");
  cmd->add_option("--update", *update, "Update map B of the changed area (map_server YAML)");
  cmd->add_option("--initial", *initial,
                  "Initial guess of B in A's frame, x,y,yaw_deg (the localization at the start of the update drive; "
                  "default 0,0,0)");
  cmd->add_option("--out", *out, "Map folder: the current map, diff.json, changes.png and versions/");
  cmd->add_option("--truth", *truth, "Truth map (map_server YAML): report the merged map's quality against it");
  cmd->add_option("--restore", *restore, "Make a new version that restores VERSION (e.g. v0002) and exit");
  cmd->add_option("--remap", *remap, "Start a fresh chain from a full remap (map_server YAML) and exit");
  cmd->add_flag("--list", *list, "List DIR's versions and exit");
  cmd->add_option("--params", *params, "Parameter YAML (see --print-params)")->check(CLI::ExistingFile);
  cmd->add_flag("--print-params", *printDefaults, "Print the parameters with their defaults as YAML and exit");
  cmd->callback([=] {
    const merge::MergeParams p =
        params->empty() ? merge::MergeParams{} : core::loadParamsFile<merge::MergeParams>(*params);
    if (*printDefaults) {
      io.out << core::paramsToYaml(p);
      return;
    }
    if (out->empty()) throw CLI::RequiredError("--out");
    merge::VersionStore store(*out);
    if (*list) {
      listVersions(store, io.out);
      return;
    }
    const auto cur = store.current();
    if (!restore->empty() || !remap->empty()) {
      if (!restore->empty() && !remap->empty()) throw CLI::ValidationError("--restore and --remap exclude each other");
      merge::VersionInfo v;
      if (!restore->empty()) {
        if (!cur) throw core::Error(*out, "", "has no versions to restore");
        const merge::VersionInfo from = store.find(*restore);
        v = store.add("restore", cur->id, store.loadMap(from), nlohmann::json({{"restored_from", from.id}}).dump());
      } else {
        const io::LoadedMap m = io::readGridMap(*remap);
        auto details = nlohmann::json::parse(inputJson(*remap, m.map));
        details["replaces"] = cur ? cur->id : "";
        v = store.add("remap", "", m.map, details.dump());
      }
      store.publish();
      io.out << "new version " << v.id << " (" << v.kind << "); current map " << *out << "/map.yaml\n";
      return;
    }
    if (update->empty()) throw CLI::RequiredError("--update");
    const core::Pose2 guess = initial->empty() ? core::Pose2() : parseInitial(*initial);

    // The base: DIR's current version, or --base for a new history.
    core::GridMap a;
    std::string aName;
    if (cur) {
      a = store.loadMap(*cur);
      aName = cur->folder + "/map.yaml";
      if (!base->empty() && merge::mapHash(io::readGridMap(*base).map) != cur->map_hash)
        throw core::Error(*base, "",
                          "is not the current version " + cur->id + " of " + *out +
                              " (leave --base out to update the current version, use a new --out folder, or "
                              "--remap)");
    } else {
      if (base->empty()) throw CLI::RequiredError("--base (" + *out + " has no versions yet)");
      a = io::readGridMap(*base).map;
      aName = *base;
    }
    const io::LoadedMap b = io::readGridMap(*update);

    core::Progress progress;
    const merge::MergeResult r = merge::MapMerger(p).merge(a, b.map, guess, aName, *update, &progress);
    merge::MergeReport rep;
    rep.base_name = aName;
    rep.update_name = *update;
    rep.base = &a;
    rep.update = &b.map;
    rep.params = p;
    rep.result = &r;
    if (r.refused) {
      std::error_code ec;
      std::filesystem::create_directories(*out, ec);
      core::writeFileAtomic(*out + "/diff.json", merge::mergeJson(rep));
      io.out << merge::mergeSummary(rep);
      throw core::Error(*update, "",
                        "merge refused: " + r.reason + "; nothing was merged (" + *out +
                            "/diff.json has the details; align by hand and pass --initial)");
    }
    if (!truth->empty()) {
      rep.truth_name = *truth;
      rep.truth = grid::compareMaps(r.c, io::readGridMap(*truth).map, grid::MetricsParams{}, "merged map");
    }
    std::string parent = cur ? cur->id : "";
    if (!cur) parent = store.add("base", "", a, inputJson(*base, a)).id;
    rep.parent = parent;
    // version.json's details: the inputs, the transform, the metrics and the diff in short
    // (diff.json next to it has everything).
    const auto full = nlohmann::json::parse(merge::mergeJson(rep));
    nlohmann::json details = {
        {"inputs",
         {{"base", {{"path", aName}, {"map_hash", merge::mapHash(a)}}},
          {"update", {{"path", *update}, {"map_hash", merge::mapHash(b.map)}, {"copy", "update.yaml"}}}}},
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
    const merge::VersionInfo v =
        store.add("merge", parent, r.c, details.dump(), [&](const std::string& folder, const merge::VersionInfo& info) {
          rep.version = info.id;
          io::writeGridMap(folder + "/update.yaml", b.map);
          core::writeFileAtomic(folder + "/diff.json", merge::mergeJson(rep));
          merge::renderChanges(folder + "/changes.png", r);
        });
    store.publish();
    core::writeFileAtomic(*out + "/diff.json", core::readFile(v.folder + "/diff.json"));
    core::writeFileAtomic(*out + "/changes.png", core::readFile(v.folder + "/changes.png"));
    io.out << merge::mergeSummary(rep) << "current map " << *out << "/map.yaml, " << *out << "/diff.json, " << *out
           << "/changes.png\n";
  });
}

}  // namespace adit::cli
