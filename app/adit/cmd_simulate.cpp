// `adit simulate SCENARIO.yaml --out DIR [--seed N]`: a simulated vehicle log with ground
// truth (engine/sim/simulator.hpp says what DIR holds).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <ostream>

#include "app/adit/commands.hpp"
#include "app/adit/progress_printer.hpp"
#include "engine/sim/simulation_cache.hpp"
#include "engine/sim/simulator.hpp"

namespace adit::cli {

void addSimulateCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("simulate", "Simulate a mine scenario into a ROS1 bag with ground truth");
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto cache = std::make_shared<std::string>();
  auto seed = std::make_shared<int>(-1);
  cmd->add_option("SCENARIO", *scenario, "Scenario YAML (see sample_logs/)")->required();
  auto* outOpt = cmd->add_option("--out", *out, "Output folder (must not exist or be empty)");
  auto* cacheOpt = cmd->add_option("--cache", *cache,
                                   "Reuse or fill a cache folder instead: results go to CACHE/<name>-<key>, the key "
                                   "hashing the scenario and the simulator version; prints that folder");
  outOpt->excludes(cacheOpt);
  auto* seedOpt = cmd->add_option("--seed", *seed,
                                  "Seed instead of the scenario's: the same mission and zone layout with other sensor "
                                  "noise and wall, floor and ceiling detail (the cache key includes it)")
                      ->check(CLI::Range(0, 2147483647));
  cmd->callback([=] {
    if (out->empty() && cache->empty()) throw CLI::RequiredError("--out or --cache");
    sim::Scenario s = sim::loadScenario(*scenario);
    if (*seedOpt) s.seed = *seed;
    core::Progress progress;
    if (!cache->empty()) {
      std::string dir;
      {
        ProgressPrinter printer(progress);
        dir = sim::cachedSimulation(s, *cache, progress);
      }
      io.out << dir << "\n";
      return;
    }
    sim::SimulationSummary r;
    {
      ProgressPrinter printer(progress);
      r = sim::simulate(s, *out, progress);
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "simulated %s: %.1f s, %.1f m, %zu LiDAR scans, %zu 2D scans, %zu IMU samples, %.3g rays, "
                  "%zu triangles, %.1f s wall time (%.1fx real time)\n",
                  s.name.c_str(), r.duration_s, r.distance_m, r.lidar_scans, r.laser_scans, r.imu_samples, r.rays_cast,
                  r.triangles, r.wall_time_s, r.duration_s / std::max(r.wall_time_s, 1e-9));
    io.out << line << "results in " << r.out_dir << "\n";
  });
}

}  // namespace adit::cli
