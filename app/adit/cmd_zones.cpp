// `adit zones PROJECT --map ID --import ZONES.json | --export FILE | --masks DIR | --list`: the
// vehicle layers of a map id (keepout and speed zones, target poses; engine/bundle/zones.hpp):
// each import that changes them is a new zone-set version; --masks writes the nav2 masks on the
// map's current version.
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/bundle/masks.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/project/project.hpp"

namespace adit::cli {

void addZonesCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("zones", "The vehicle layers of a map: keepout and speed zones, target poses");
  struct Args {
    std::string project, map, import, exportTo, masks;
    bool list = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("PROJECT", a->project, "Project folder")->required();
  cmd->add_option("--map", a->map, "The map id")->required();
  cmd->add_option("--import", a->import, "ZONES.json: the map's next zone-set version")->check(CLI::ExistingFile);
  cmd->add_option("--export", a->exportTo, "Write the current zone set as ZONES.json");
  cmd->add_option("--masks", a->masks, "Write the nav2 masks of the current zone set on the map's current version");
  cmd->add_flag("--list", a->list, "List the zone-set versions");
  cmd->callback([a, io] {
    project::Project p = project::Project::open(
        a->project, a->import.empty() ? project::Project::Access::ReadOnly : project::Project::Access::ReadWrite);
    const project::MapRecord* m = p.map(a->map);
    if (!m) throw core::Error(p.file(), "map '" + a->map + "'", "no such map in the project");
    if (!a->import.empty()) {
      const bundle::ZoneSet z = bundle::readZoneSet(core::readFile(a->import), a->import);
      const project::ZoneSetVersion& v = p.addZoneSet(a->map, bundle::zoneSetJson(z));
      p.save();
      io.out << "zone set " << a->map << "/" << v.id << ": " << z.zones.size() << " zone(s), " << z.targets.size()
             << " target pose(s)\n";
    }
    const project::ZoneSetRecord* sets = p.zoneSets(a->map);
    if (a->list) {
      for (const auto& v : sets ? sets->versions : std::vector<project::ZoneSetVersion>{})
        io.out << v.id << "  " << v.created << (&v == &sets->versions.back() ? "  (current)" : "") << "\n";
      if (!sets) io.out << a->map << ": no zones\n";
    }
    if (!sets && (!a->exportTo.empty() || !a->masks.empty()))
      throw core::Error(p.file(), "map '" + a->map + "'", "has no zones");
    if (!a->exportTo.empty()) core::writeFileAtomic(a->exportTo, sets->versions.back().json + "\n");
    if (!a->masks.empty()) {
      const bundle::ZoneSet z = bundle::readZoneSet(sets->versions.back().json, p.file());
      const core::GridMap map = io::readGridMap(p.absolutePath(m->current().path)).map;
      core::createFolder(a->masks);
      for (const std::string& f : bundle::writeMasks(a->masks, bundle::rasterise(z, map)))
        io.out << a->masks << "/" << f << "\n";
    }
  });
}

}  // namespace adit::cli
