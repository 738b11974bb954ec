#pragma once
// The "simulate" step: a sim::Scenario as parameters, sim::simulate as the run (internal
// to engine/project; step_registry.cpp registers it). Its parameters remember the
// scenario file they came from, so that an unchanged scenario (its seed aside) runs with
// its own text and error messages name that file's lines.

#include <string>

#include "engine/project/step.hpp"
#include "engine/sim/scenario.hpp"

namespace adit::project {

class SimulateParams final : public StepParams {
 public:
  SimulateParams();
  sim::Scenario scenario;

  void visit(core::ParamVisitor& v) override { scenario.visit(v); }
  std::string toYaml() const override;
  void loadYaml(const std::string& yaml, const std::string& source) override;
  void overlayYaml(const std::string& yaml, const std::string& source) override;
  std::unique_ptr<StepParams> clone() const override { return std::make_unique<SimulateParams>(*this); }

  /// The scenario to simulate: the original file's text (with the seed now set) when
  /// nothing else changed since loadYaml.
  sim::Scenario resolved() const;

 private:
  std::string loaded_as_;  // toYaml() right after loadYaml
  int loaded_seed_ = 0;
};

Step makeSimulateStep();

}  // namespace adit::project
