// `adit localize LOG --map MAP.yaml [--initial-pose x,y,yaw_deg] --out DIR`: AMCL replay of a
// log's 2D LiDARs and wheel odometry on a grid map (engine/amcl/localize_pipeline.hpp says
// what DIR holds).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <ostream>

#include "app/adit/commands.hpp"
#include "app/adit/progress_printer.hpp"
#include "engine/amcl/localize_pipeline.hpp"
#include "engine/core/params.hpp"

namespace adit::cli {

void addLocalizeCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("localize", "AMCL localization of a log's 2D LiDARs on a grid map");
  auto in = std::make_shared<amcl::LocalizeInputs>();
  auto out = std::make_shared<std::string>();
  auto params = std::make_shared<std::string>();
  auto initial = std::make_shared<std::string>();
  auto seed = std::make_shared<int>(1);
  auto printDefaults = std::make_shared<bool>(false);
  cmd->add_option("LOG", in->log, "ROS1 bag with LaserScan topics, wheel odometry and /tf_static");
  cmd->add_option("--map", in->map, "map_server map (YAML), e.g. adit grid's map.yaml")->check(CLI::ExistingFile);
  cmd->add_option("--initial-pose", *initial, "Start pose x,y,yaw (yaw in degrees); none: global localization");
  cmd->add_option("--initial-pose-from", in->initial_pose_from,
                  "Start pose from a trajectory (or a simulator run folder's truth) at the first scan")
      ->check(CLI::ExistingPath);
  cmd->add_option("--truth", in->truth, "Ground truth (TUM or a simulator run folder) for the accuracy report")
      ->check(CLI::ExistingPath);
  cmd->add_option("--out", *out, "Output folder");
  cmd->add_option("--seed", *seed, "Random seed of the particle filter")->check(CLI::NonNegativeNumber);
  cmd->add_option("--params", *params, "Parameter YAML (see --print-params)")->check(CLI::ExistingFile);
  cmd->add_flag("--print-params", *printDefaults, "Print the parameters with their defaults as YAML and exit");
  cmd->callback([=] {
    amcl::AmclParams p = params->empty() ? amcl::AmclParams{} : core::loadParamsFile<amcl::AmclParams>(*params);
    if (!initial->empty()) p.filter.initial_pose = *initial;
    p.seed = static_cast<std::uint64_t>(*seed);
    if (*printDefaults) {
      io.out << core::paramsToYaml(p);
      return;
    }
    if (in->log.empty() || in->map.empty() || out->empty()) throw CLI::RequiredError("LOG, --map and --out");
    core::Progress progress;
    amcl::LocalizeSummary s;
    {
      ProgressPrinter printer(progress);
      s = amcl::runLocalize(*in, p, *out, progress);
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "localize (body %s): %zu scans, %zu filter updates (median %.3f ms, p95 %.3f ms), %zu events (%zu "
                  "delocalized, %zu recovered); %.1f s for %.1f s of log\n",
                  s.body_frame.c_str(), s.scans, s.updates, s.update_ms_median, s.update_ms_p95, s.events,
                  s.delocalizations, s.recoveries, s.replay_s, s.log_s);
    io.out << line;
    if (s.position_rmse >= 0) {
      std::snprintf(line, sizeof line,
                    "accuracy: position RMSE %.4f m, heading RMSE %.3f deg, longest error > 0.5 m: %.2f s\n",
                    s.position_rmse, s.heading_rmse_deg, s.longest_error_episode);
      io.out << line;
    }
    if (!s.warning.empty()) io.err << "warning: " << s.warning << "\n";
    io.out << "results in " << *out << "\n";
  });
}

}  // namespace adit::cli
