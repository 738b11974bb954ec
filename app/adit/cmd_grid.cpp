// `adit grid LOG --trajectory TRAJ --out DIR [--method flattened|slice|scan-matching]`: a 2D
// occupancy grid from the log's 2D LiDARs (engine/grid/grid_pipeline.hpp says what DIR holds).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <ostream>

#include "app/adit/commands.hpp"
#include "app/adit/progress_printer.hpp"
#include "engine/core/params.hpp"
#include "engine/grid/grid_pipeline.hpp"

namespace adit::cli {

void addGridCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("grid", "2D occupancy grid map from a log's 2D LiDARs and a trajectory");
  auto in = std::make_shared<grid::GridInputs>();
  auto out = std::make_shared<std::string>();
  auto params = std::make_shared<std::string>();
  auto method = std::make_shared<std::string>();
  auto resolution = std::make_shared<double>(0);
  auto partial = std::make_shared<bool>(false);
  auto printDefaults = std::make_shared<bool>(false);
  cmd->add_option("LOG", in->log, "ROS1 bag with LaserScan topics (and /tf_static, joint states, odometry)");
  cmd->add_option("--trajectory", in->trajectory, "3D trajectory (.tum .kitti), e.g. adit slam's optimised.tum")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Output folder");
  cmd->add_option("--method", *method, "flattened (the paper's), slice or scan-matching (baselines)")
      ->check(CLI::IsMember({"flattened", "slice", "scan-matching"}));
  cmd->add_option("--align-to", in->align_to,
                  "Bring the map into this trajectory's frame (or a simulator run folder's truth_<frame>.tum)")
      ->check(CLI::ExistingPath);
  cmd->add_option("--resolution", *resolution, "Cell size [m] (default 0.05)")->check(CLI::PositiveNumber);
  cmd->add_flag("--partial", *partial, "Map the part of the log the trajectory covers, however small");
  cmd->add_option("--params", *params, "Parameter YAML (see --print-params)")->check(CLI::ExistingFile);
  cmd->add_flag("--print-params", *printDefaults, "Print the parameters with their defaults as YAML and exit");
  cmd->callback([=] {
    grid::GridParams p = params->empty() ? grid::GridParams{} : core::loadParamsFile<grid::GridParams>(*params);
    if (!method->empty()) p.method = *method;
    if (*resolution > 0) p.mapping.resolution = *resolution;
    if (*partial) p.chain.min_coverage = 0;
    if (*printDefaults) {
      io.out << core::paramsToYaml(p);
      return;
    }
    if (in->log.empty() || out->empty()) throw CLI::RequiredError("LOG and --out");
    if (p.method != "scan-matching" && in->trajectory.empty()) throw CLI::RequiredError("--trajectory");
    core::Progress progress;
    grid::GridSummary s;
    {
      ProgressPrinter printer(progress);
      s = grid::runGrid(*in, p, *out, progress);
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "grid (%s, frame %s): %zu of %zu scans mapped (%zu outside the trajectory), %zu returns, %zu "
                  "max-range, %zu NaN/-Inf skipped; %d x %d cells; %.2f s mapping, %.2f M beams/s\n",
                  s.method.c_str(), s.base_frame.c_str(), s.scans_mapped, s.scans_total, s.scans_uncovered,
                  s.beams.hits, s.beams.max_range, s.beams.non_finite, s.width, s.height, s.mapping_s,
                  s.beams_per_s * 1e-6);
    io.out << line;
    if (s.align_rmse >= 0) io.out << "aligned to " << in->align_to << " (rmse " << s.align_rmse << " m)\n";
    io.out << "results in " << *out << "\n";
  });
}

}  // namespace adit::cli
