// `adit correct LOG --map GLOBAL.pcd --out DIR [--rate HZ] [--initial-pose x,y,z,yaw_deg |
// --initial-marker ID]`: LiDAR-inertial odometry corrected against a prior global map (the
// drone paper's Algorithm 1; engine/correct/correct_run.hpp says what DIR holds). With
// --truth, also the paper's marker tables (accuracy.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "app/adit/commands.hpp"
#include "app/adit/progress_printer.hpp"
#include "engine/core/error.hpp"
#include "engine/core/params.hpp"
#include "engine/correct/correct_report.hpp"
#include "engine/eval/marker_file.hpp"
#include "engine/eval/reference_source.hpp"
#include "engine/io/text_lines.hpp"

namespace adit::cli {
namespace {

struct CorrectOptions {
  std::string log, map, out, params, rate, initial_pose, initial_marker, markers, truth, takeoff, clock;
  bool no_imu = false, no_map_cache = false, print_params = false;
};

std::vector<double> numbers(const std::string& text, const char* option, std::size_t count) {
  const auto v = io::text::parseNumberList(text);
  if (!v || v->size() != count || !std::all_of(v->begin(), v->end(), [](double d) { return std::isfinite(d); }))
    throw CLI::ValidationError(option, "expected " + std::to_string(count) + " numbers: " + text);
  return *v;
}

correct::InitialGuess guessOf(const CorrectOptions& o) {
  correct::InitialGuess g;
  if (!o.initial_pose.empty() && !o.initial_marker.empty())
    throw CLI::ValidationError("--initial-pose", "give --initial-pose or --initial-marker, not both");
  if (!o.initial_pose.empty()) {
    const auto v = numbers(o.initial_pose, "--initial-pose", 4);
    g.kind = correct::InitialGuess::Kind::Pose;
    g.position = {v[0], v[1], v[2]};
    g.yaw = v[3] * M_PI / 180;
  } else if (!o.initial_marker.empty()) {
    std::string file = o.markers;
    if (file.empty() && !o.truth.empty()) file = eval::resolveReference(o.truth).markers;
    if (file.empty()) throw CLI::ValidationError("--initial-marker", "needs --markers (manifest.json or CSV)");
    g.kind = correct::InitialGuess::Kind::Marker;
    g.marker = o.initial_marker;
    bool found = false;
    for (const auto& m : eval::readMarkers(file))
      if (m.id == o.initial_marker) g.position = m.position, found = true;
    if (!found) throw core::Error(file, "", "has no marker " + o.initial_marker);
  }
  return g;
}

void run(const CorrectOptions& o, Streams io) {
  correct::CorrectParams p =
      o.params.empty() ? correct::CorrectParams{} : core::loadParamsFile<correct::CorrectParams>(o.params);
  if (o.no_imu) p.odometry.use_imu = false;
  if (o.no_map_cache) p.map_cache = false;
  if (!o.clock.empty()) p.clock = o.clock;
  if (o.rate == "scan") {
    p.rate_hz = 0;
  } else if (!o.rate.empty()) {
    p.rate_hz = numbers(o.rate, "--rate", 1)[0];
    if (!(p.rate_hz > 0)) throw CLI::ValidationError("--rate", "must be above 0 Hz, or 'scan' for every scan");
  }
  if (o.print_params) {
    io.out << core::paramsToYaml(p);
    return;
  }
  if (o.log.empty() || o.map.empty() || o.out.empty()) throw CLI::RequiredError("LOG, --map and --out");
  const correct::InitialGuess guess = guessOf(o);
  core::Progress progress;
  correct::CorrectionSummary s;
  {
    ProgressPrinter printer(progress);
    s = correct::runCorrection(o.log, o.map, p, guess, o.out, progress);
  }
  if (!s.map.warning.empty()) io.err << "warning: " << o.map << ": " << s.map.warning << "\n";
  char line[512];
  const Eigen::Vector3d t = s.initial.pose.translation();
  std::snprintf(
      line, sizeof line,
      "map %zu points (%zu non-finite dropped), index %.2f s (cache %s); start by %s at (%.2f, %.2f, %.2f) yaw "
      "%.1f deg, %.0f %% of the scan on map planes (%.2f s)\n",
      s.map.points, s.map.non_finite, s.map_load_s, s.map_cache.c_str(), s.initial.method.c_str(), t.x(), t.y(), t.z(),
      core::yawOf(s.initial.pose) * 180 / M_PI, 100 * s.initial.score, s.initial.seconds);
  io.out << line;
  std::snprintf(line, sizeof line, "%zu poses out (odometry %zu), %zu corrections: %zu accepted, %zu rejected\n",
                s.live.size(), s.odometry.size(), s.events.size(), s.accepted, s.rejected);
  io.out << line;
  if (!o.truth.empty()) {
    const correct::AccuracyReport a = correct::evaluateCorrection(s, o.truth, o.takeoff);
    correct::writeAccuracy(o.out, a);
    std::snprintf(line, sizeof line,
                  "position error (RMSE / max, no alignment): odometry only %.3f / %.3f m, live %.3f / %.3f m, "
                  "corrected %.3f / %.3f m\n",
                  a.odometry.rmse, a.odometry.max, a.live.rmse, a.live.max, a.corrected.rmse, a.corrected.max);
    io.out << line;
    if (a.corrected_markers)
      if (const eval::MarkerRow* last = a.corrected_markers->last()) {
        const eval::MarkerRow* odo = a.odometry_markers->last();
        std::snprintf(line, sizeof line, "at the last marker %s: odometry only %.3f m, corrected %.3f m\n",
                      last->id.c_str(), odo ? odo->norm : 0.0, last->norm);
        io.out << line;
      }
  }
  io.out << "results in " << o.out << "\n";
}

}  // namespace

void addCorrectCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("correct", "LiDAR-inertial odometry corrected against a prior global point-cloud map");
  auto o = std::make_shared<CorrectOptions>();
  cmd->add_option("LOG", o->log, "ROS1 bag with a PointCloud2 topic, an Imu topic and /tf_static");
  cmd->add_option("--map", o->map, "Global (survey) map: .pcd or .ply, in metres")->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder");
  cmd->add_option("--rate", o->rate, "Corrections per second of log time, or 'scan' for every scan (default 1)");
  cmd->add_option("--initial-pose", o->initial_pose, "Start pose in the map: x,y,z,yaw (yaw in degrees)");
  cmd->add_option("--initial-marker", o->initial_marker, "Start at this marker (searches the heading around it)");
  cmd->add_option("--markers", o->markers, "Markers for --initial-marker: manifest.json or CSV (id,distance_m,x,y,z)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--truth", o->truth, "Ground truth (TUM or a simulator run folder): writes accuracy.md / .json")
      ->check(CLI::ExistingPath);
  cmd->add_option("--takeoff", o->takeoff, "Take-off marker of the tables (default: nearest to the truth's start)");
  cmd->add_option("--clock", o->clock,
                  "replay: a correction lands when its computing time has passed in log "
                  "time; immediate: at the next scan")
      ->check(CLI::IsMember({"replay", "immediate"}));
  cmd->add_flag("--no-imu", o->no_imu, "LiDAR-only odometry");
  cmd->add_flag("--no-map-cache", o->no_map_cache, "Neither read nor write the map's index cache (MAP.adit-index)");
  cmd->add_option("--params", o->params, "Parameter YAML (see --print-params)")->check(CLI::ExistingFile);
  cmd->add_flag("--print-params", o->print_params, "Print the parameters with their defaults as YAML and exit");
  cmd->callback([o, io] { run(*o, io); });
}

}  // namespace adit::cli
