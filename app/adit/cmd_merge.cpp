// `adit merge ... --list | --restore VERSION | --remap MAP.yaml`: the version history of a
// merge folder (engine/merge/merge_history.hpp), or with --project of the project's map
// --map-id. The merge itself is the registered step.
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "app/adit/cmd_extras.hpp"
#include "engine/merge/merge_history.hpp"
#include "engine/project/project.hpp"

namespace adit::cli {
namespace {

struct HistoryActions {
  bool list = false;
  std::string restore, remap;
};

bool projectHistory(const HistoryActions& a, const StepRequest& r, Streams io) {
  project::Project p = project::Project::open(
      r.project, a.list ? project::Project::Access::ReadOnly : project::Project::Access::ReadWrite);
  if (a.list) {
    for (const project::MapRecord& m : p.maps())
      if (r.map_id.empty() || m.id == r.map_id)
        for (const project::MapVersion& v : m.versions)
          io.out << m.id << "@" << v.id << "  " << v.operation << (v.parent.empty() ? "" : " of " + v.parent) << "  "
                 << v.created << "  " << v.path << (&v == &m.versions.back() ? "  (current)" : "") << "\n";
    return true;
  }
  if (r.map_id.empty()) throw CLI::RequiredError("--map-id (the project map to restore or remap)");
  const project::MapVersion& v =
      !a.restore.empty() ? p.restoreMapVersion(r.map_id, a.restore) : p.importMap(r.map_id, a.remap);
  p.save();
  io.out << "new version " << r.map_id << "@" << v.id << " (" << v.operation << "): " << p.absolutePath(v.path) << "\n";
  return true;
}

}  // namespace

StepCommandExtras mergeExtras() {
  auto a = std::make_shared<HistoryActions>();
  StepCommandExtras e;
  e.add = [a](CLI::App& cmd) {
    cmd.add_flag("--list", a->list, "List the folder's (or project map's) versions and exit");
    auto* restore = cmd.add_option("--restore", a->restore, "Make a new version that restores VERSION (e.g. v0002)");
    auto* remap = cmd.add_option("--remap", a->remap, "Start a fresh chain from a full remap (map_server YAML)");
    restore->excludes(remap);
  };
  e.handle = [a](const StepRequest& r, Streams io) {
    if (!a->list && a->restore.empty() && a->remap.empty()) {
      // A merge into a plain folder without history needs its base, as a usage matter.
      if (r.project.empty() && !r.out.empty() && !r.print_params && r.inputs.count("base") &&
          r.inputs.at("base").empty() && !merge::VersionStore(r.out).current())
        throw CLI::RequiredError("--base (" + r.out + " has no versions yet)");
      return false;
    }
    if (!r.project.empty()) return projectHistory(*a, r, io);
    if (r.out.empty()) throw CLI::RequiredError("--out");
    merge::VersionStore store(r.out);
    if (a->list) {
      io.out << merge::versionListText(store);
      return true;
    }
    const merge::VersionInfo v =
        !a->restore.empty() ? merge::restoreVersion(store, a->restore) : merge::remapVersion(store, a->remap);
    io.out << "new version " << v.id << " (" << v.kind << "); current map " << r.out << "/map.yaml\n";
    return true;
  };
  return e;
}

}  // namespace adit::cli
