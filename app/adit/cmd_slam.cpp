// `adit slam LOG --out DIR [--params FILE]`: LiDAR-inertial SLAM over a log
// (engine/lio/slam.hpp says what DIR holds).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <ostream>

#include "app/adit/commands.hpp"
#include "app/adit/progress_printer.hpp"
#include "engine/core/params.hpp"
#include "engine/lio/slam.hpp"

namespace adit::cli {

void addSlamCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("slam", "LiDAR-inertial odometry with loop closure over a ROS1 bag");
  auto log = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto params = std::make_shared<std::string>();
  auto noImu = std::make_shared<bool>(false);
  auto noLoops = std::make_shared<bool>(false);
  auto printDefaults = std::make_shared<bool>(false);
  cmd->add_option("LOG", *log, "ROS1 bag with a PointCloud2 topic (and an Imu topic)");
  cmd->add_option("--out", *out, "Output folder");
  cmd->add_option("--params", *params, "Parameter YAML (see --print-params)")->check(CLI::ExistingFile);
  cmd->add_flag("--no-imu", *noImu, "LiDAR-only odometry (constant-velocity prediction)");
  cmd->add_flag("--no-loops", *noLoops, "Disable loop closure");
  cmd->add_flag("--print-params", *printDefaults, "Print the parameters with their defaults as YAML and exit");
  cmd->callback([=] {
    lio::SlamParams p = params->empty() ? lio::SlamParams{} : core::loadParamsFile<lio::SlamParams>(*params);
    if (*printDefaults) {
      io.out << core::paramsToYaml(p);
      return;
    }
    if (log->empty() || out->empty()) throw CLI::RequiredError("LOG and --out");
    if (*noImu) p.odometry.use_imu = false;
    if (*noLoops) p.loop_closure.enabled = false;
    core::Progress progress;
    lio::SlamSummary s;
    {
      ProgressPrinter printer(progress);
      s = lio::runSlam(*log, p, *out, progress);
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "slam: %zu scans (%zu skipped), %.1f m, %zu keyframes, %zu loops, %zu degenerate scans, "
                  "median %.2f ms / p95 %.2f ms per scan, peak memory %.0f MB\n",
                  s.scans, s.skipped, s.length_m, s.keyframes, s.loops, s.degenerate_scans, s.median_ms, s.p95_ms,
                  s.peak_rss_mb);
    io.out << line << "results in " << *out << "\n";
  });
}

}  // namespace adit::cli
