#include "engine/project/correct_step.hpp"

#include <stdexcept>

#include "engine/correct/correct_report.hpp"
#include "engine/correct/correct_run.hpp"
#include "engine/io/text_lines.hpp"

namespace adit::project {
namespace {

// `--rate HZ|scan`: corrections per second of log time, or every scan (rate_hz 0).
std::string rateValue(const std::string& v) {
  if (v == "scan") return "0";
  const auto n = io::text::parseNumberList(v);
  if (!n || n->size() != 1 || !((*n)[0] > 0))
    throw std::invalid_argument("--rate: '" + v + "' must be above 0 Hz, or 'scan' for every scan");
  return v;
}

}  // namespace

Step makeCorrectStep() {
  Step s;
  s.name = "correct";
  s.title = "Prior-map correction";
  s.description =
      "LiDAR-inertial odometry corrected against a prior global point-cloud map every 1/rate_hz s (the drone "
      "paper's Algorithm 1)";
  s.inputs = {
      {"log", {ArtifactKind::Log}, true, "ROS1 bag with a PointCloud2 topic, an Imu topic and /tf_static", "LOG", ""},
      {"map", {ArtifactKind::Cloud}, true, "Global (survey) map: .pcd or .ply, in metres", "", ""},
      {"initial-pose", {}, false, "Start pose in the map (default: searched)", "", "x,y,z,yaw_deg"},
      {"initial-marker",
       {},
       false,
       "Start at this marker (searches the heading around it)",
       "",
       "marker id, e.g. M200"},
      {"markers",
       {ArtifactKind::Manifest, ArtifactKind::Other},
       false,
       "Markers for initial-marker: manifest.json or CSV (id,distance_m,x,y,z)",
       "",
       ""},
      {"truth",
       {ArtifactKind::Trajectory, ArtifactKind::RunFolder},
       false,
       "Ground truth (TUM or a simulator run folder): writes accuracy.md / .json",
       "",
       ""},
      {"takeoff", {}, false, "Take-off marker of the tables (default: nearest to the truth's start)", "", "marker id"}};
  s.input("initial-pose")->check = [](const std::string& v) {
    io::text::parseFiniteNumbers(v, 4, "x,y,z,yaw_deg", "", "initial-pose");
  };
  s.input("map")->prefer = {"world_survey.pcd"};
  s.outputs = {
      {"corrected.tum", ArtifactKind::Trajectory, "every odometry pose re-composed with the corrections", "", ""},
      {"live.tum", ArtifactKind::Trajectory, "the poses as they went out", "", ""},
      {"odometry.tum", ArtifactKind::Trajectory, "odometry only, from the initial alignment", "", ""},
      {"corrections.json", ArtifactKind::Other, "the initial alignment and every correction", "", ""},
      {"accuracy.json", ArtifactKind::Other, "with truth: the paper's marker tables", "", ""}};
  s.options = {{"--rate",
                "rate_hz",
                "",
                "Corrections per second of log time, or 'scan' for every scan (default 1)",
                {},
                rateValue},
               {"--clock",
                "clock",
                "",
                "replay: a correction lands when its computing time has passed in log time; immediate: at the next "
                "scan",
                {"replay", "immediate"},
                {}},
               {"--no-imu", "odometry.use_imu", "false", "LiDAR-only odometry", {}, {}},
               {"--no-map-cache",
                "map_cache",
                "false",
                "Neither read nor write the map's index cache (MAP.adit-index)",
                {},
                {}}};
  s.makeParams = [] { return std::make_unique<ParamsOf<correct::CorrectParams>>(); };
  s.run = [](const StepContext& c) {
    const StepInputs& in = c.inputs;
    correct::CorrectInput input;
    input.log = in.get("log");
    input.map = in.get("map");
    input.params = paramsAs<correct::CorrectParams>(c.params);
    input.guess =
        correct::initialGuessOf(in.get("initial-pose"), in.get("initial-marker"), in.get("markers"), in.get("truth"));
    const correct::CorrectionResult r = correct::runCorrection(input, c.progress);
    correct::writeCorrectionOutputs(r, input, c.out_dir);
    StepReport report{correct::correctionSummaryText(r), {}, ""};
    if (!r.map.warning.empty()) report.warnings.push_back(input.map + ": " + r.map.warning);
    if (in.has("truth")) {
      const correct::MarkerAccuracy a = correct::evaluateCorrection(r, in.get("truth"), in.get("takeoff"));
      correct::writeAccuracy(c.out_dir, a);
      report.summary += correct::accuracySummaryText(a);
    }
    return report;
  };
  return s;
}

}  // namespace adit::project
