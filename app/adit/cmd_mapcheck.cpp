// `adit mapcheck MAP --truth TRUTH --out DIR`: quality of a grid map against a truth map
// (or another map): precision / recall of walls, wall distance, double walls and the
// Birk-Carpin index; writes DIR/mapcheck.json, DIR/mapcheck.md and DIR/comparison.png.
#include <CLI/CLI.hpp>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/core/params.hpp"
#include "engine/grid/map_report.hpp"
#include "engine/io/grid_map_file.hpp"

namespace adit::cli {

void addMapcheckCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("mapcheck", "Check a grid map against a truth map (walls, double walls, omega)");
  auto map = std::make_shared<std::string>();
  auto truth = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto params = std::make_shared<std::string>();
  auto region = std::make_shared<std::string>();
  cmd->add_option("MAP", *map, "Grid map (map_server YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--truth", *truth, "Truth (or reference) map (map_server YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Output folder for mapcheck.json, mapcheck.md and comparison.png")->required();
  cmd->add_option("--region", *region, "observed: truth walls next to cells the map knows; all: every truth wall")
      ->check(CLI::IsMember({"observed", "all"}));
  cmd->add_option("--params", *params, "Metric parameters (YAML)")->check(CLI::ExistingFile);
  cmd->callback([=] {
    grid::MapCheckReport r;
    if (!params->empty()) r.params = core::loadParamsFile<grid::MetricsParams>(*params);
    if (!region->empty()) r.params.region = *region;
    r.map_name = *map;
    r.truth_name = *truth;
    const io::LoadedMap m = io::readGridMap(*map), t = io::readGridMap(*truth);
    r.metrics = grid::compareMaps(m.map, t.map, r.params, *map);
    grid::writeMapCheck(*out, r, m.map, t.map);
    io.out << grid::mapCheckSummary(r) << "reports in " << *out << "/mapcheck.json and " << *out << "/mapcheck.md\n";
  });
}

}  // namespace adit::cli
