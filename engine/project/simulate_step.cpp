#include "engine/project/simulate_step.hpp"

#include "engine/sim/simulator.hpp"

namespace adit::project {

SimulateParams::SimulateParams() : scenario(sim::defaultScenario("lhd")) {
  scenario.name = "simulation";
  scenario.source = "<simulate parameters>";
}

std::string SimulateParams::toYaml() const { return core::paramsToYaml(scenario); }

void SimulateParams::loadYaml(const std::string& yaml, const std::string& source) {
  scenario = sim::parseScenario(yaml, source);
  loaded_as_ = toYaml();
  loaded_seed_ = scenario.seed;
}

void SimulateParams::overlayYaml(const std::string& yaml, const std::string& source) {
  sim::Scenario s = scenario;
  core::YamlReader::fromString(yaml, source).load(s);
  scenario = std::move(s);
}

sim::Scenario SimulateParams::resolved() const {
  sim::Scenario asLoaded = scenario;
  asLoaded.seed = loaded_seed_;
  if (!loaded_as_.empty() && core::paramsToYaml(asLoaded) == loaded_as_) {
    sim::Scenario s = sim::parseScenario(scenario.text, scenario.source);
    s.seed = scenario.seed;  // `--seed` changes the seed only (the cache key includes it)
    return s;
  }
  return sim::parseScenario(toYaml(), scenario.source + " (as edited)");
}

Step makeSimulateStep() {
  Step s;
  s.name = "simulate";
  s.title = "Simulate";
  s.description = "Simulate a mine scenario into a ROS1 log with ground truth (trajectories, world clouds, true map)";
  s.params_positional = "SCENARIO";
  s.outputs = {
      {"log.bag", ArtifactKind::Log, "ROS1 bag with every sensor topic, /tf_static and the ground truth", "", ""},
      {"manifest.json", ArtifactKind::Manifest, "scenario, seed, simulator version, markers, sensor setup", "", ""},
      {"truth_map.yaml", ArtifactKind::GridMap, "the true 2D occupancy map at the 2D LiDARs' height", "", ""},
      {"world_truth.pcd", ArtifactKind::Cloud, "the true 3D surface", "", ""},
      {"world_survey.pcd", ArtifactKind::Cloud, "a survey of it (the drone's prior map)", "", ""}};
  s.options = {{"--seed",
                "seed",
                "",
                "Seed instead of the scenario's: the same mission and zone layout with other sensor noise and wall, "
                "floor and ceiling detail (the cache key includes it)",
                {},
                {}}};
  s.makeParams = [] { return std::make_unique<SimulateParams>(); };
  s.run = [](const StepContext& c) {
    const sim::Scenario scenario = dynamic_cast<const SimulateParams&>(c.params).resolved();
    const sim::SimulationSummary r = sim::simulate(scenario, c.out_dir, c.progress);
    return StepReport{sim::simulationSummaryText(scenario, r), {}, ""};
  };
  return s;
}

}  // namespace adit::project
