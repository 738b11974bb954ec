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
}

sim::Scenario SimulateParams::resolved() const {
  const std::string yaml = toYaml();
  if (!loaded_as_.empty() && yaml == loaded_as_) return sim::parseScenario(scenario.text, scenario.source);
  return sim::parseScenario(yaml, scenario.source + " (as edited)");
}

Step makeSimulateStep() {
  Step s;
  s.name = "simulate";
  s.title = "Simulate";
  s.description = "Simulate a mine scenario into a ROS1 log with ground truth (trajectories, world clouds, true map)";
  s.makeParams = [] { return std::make_unique<SimulateParams>(); };
  s.run = [](const StepParams& params, const std::vector<std::string>&, const std::string& outDir,
             core::Progress& progress) {
    const auto& p = dynamic_cast<const SimulateParams&>(params);
    sim::simulate(p.resolved(), outDir, progress);
  };
  return s;
}

}  // namespace adit::project
