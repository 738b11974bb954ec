#include "engine/project/localize_step.hpp"

#include "engine/amcl/localize_pipeline.hpp"
#include "engine/bundle/bundle.hpp"
#include "engine/core/error.hpp"
#include "engine/core/params.hpp"
#include "engine/io/text_lines.hpp"

namespace adit::project {

Step makeLocalizeStep() {
  Step s;
  s.name = "localize";
  s.title = "Localization replay";
  s.description = "AMCL localization of a log's 2D LiDARs and wheel odometry on a grid map";
  s.inputs = {
      {"log", {ArtifactKind::Log}, true, "ROS1 bag with LaserScan topics, wheel odometry and /tf_static", "LOG", ""},
      {"map", {ArtifactKind::GridMap}, false, "map_server map (YAML), e.g. a grid run's map.yaml (or a bundle)"},
      {"bundle",
       {ArtifactKind::Bundle},
       false,
       "A vehicle map bundle: its map and AMCL parameters, verified first (replays what the vehicle gets)"},
      {"bundle-key",
       {},
       false,
       "The public key the bundle must be signed with (name or .pub file)",
       "",
       "key name or .pub path"},
      {"initial-pose",
       {},
       false,
       "Start pose (default: filter.initial_pose; none: global localization)",
       "",
       "x,y,yaw_deg"},
      {"initial-pose-from",
       {ArtifactKind::Trajectory, ArtifactKind::RunFolder},
       false,
       "Start pose from a trajectory (or a simulator run folder's truth) at the first scan",
       "",
       ""},
      {"truth",
       {ArtifactKind::Trajectory, ArtifactKind::RunFolder},
       false,
       "Ground truth (TUM or a simulator run folder) for the accuracy report",
       "",
       ""}};
  s.outputs = {{"poses.tum", ArtifactKind::Trajectory, "the body's pose in the map frame at every scan", "", ""},
               {"covariance.csv", ArtifactKind::Other, "per scan: pose, standard deviations, particles, state", "", ""},
               {"events.json", ArtifactKind::Other, "initialisation, loading, delocalization, recovery", "", ""},
               {"localize.json", ArtifactKind::Other, "summary, statistics, accuracy", "", ""},
               {"localize.md", ArtifactKind::Other, "the same for people", "", ""},
               {"replay.bin", ArtifactKind::Other, "particles and scans for the studio's replay (replay.rate_hz)", "", ""}};
  s.input("initial-pose")->check = [](const std::string& v) { io::text::parsePose2Deg(v, "initial-pose"); };
  s.options = {{"--seed", "seed", "", "Random seed of the particle filter", {}, {}}};
  s.makeParams = [] { return std::make_unique<ParamsOf<amcl::AmclParams>>(); };
  s.run = [](const StepContext& c) {
    amcl::LocalizeInput input{c.inputs.get("log"), c.inputs.get("map"), c.inputs.get("initial-pose-from"),
                              c.inputs.get("truth"), paramsAs<amcl::AmclParams>(c.params)};
    std::string fromBundle;
    if (c.inputs.has("bundle")) {
      // Exactly what the vehicle gets: verified, then its map and its AMCL parameters.
      if (c.inputs.has("map")) throw core::Error("", "input 'map'", "give the map or the bundle, not both");
      if (!c.inputs.has("bundle-key"))
        throw core::Error("", "input 'bundle-key'", "a bundle is replayed only once verified: give its public key");
      const bundle::BundleSummary b = bundle::extractBundle(
          c.inputs.get("bundle"), bundle::loadPublicKey(c.inputs.get("bundle-key")), c.out_dir + "/bundle");
      input.map = c.out_dir + "/bundle/map.yaml";
      const auto seed = input.params.seed;
      input.params = core::loadParamsFile<amcl::AmclParams>(c.out_dir + "/bundle/amcl.yaml");
      input.params.seed = seed;
      fromBundle = "map and AMCL parameters from bundle " + c.inputs.get("bundle") + " (" + b.map_id + "@" +
                   b.map_version + ", key " + b.key_id + ")\n";
    } else if (!c.inputs.has("map")) {
      throw core::Error("", "input 'map'", "step localize needs a map or a bundle");
    }
    if (c.inputs.has("initial-pose")) input.params.filter.initial_pose = c.inputs.get("initial-pose");
    const amcl::LocalizeResult r = amcl::runLocalize(input, c.progress);
    amcl::writeLocalizeOutputs(r, c.out_dir);
    StepReport report{fromBundle + amcl::localizeSummaryText(r), {}, ""};
    if (!r.summary.warning.empty()) report.warnings.push_back(r.summary.warning);
    return report;
  };
  return s;
}

}  // namespace adit::project
