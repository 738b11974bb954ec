#include "tests/studio/project_runs.hpp"

#include "engine/core/progress.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/step_registry.hpp"
#include "tests/support/sample_logs.hpp"

namespace adit::test {

project::RunRecord runInProject(project::Project& p, const std::string& step, const project::StepInputs& inputs,
                                const std::string& paramsYaml) {
  const project::Step& s = project::stepNamed(step);
  auto params = s.makeParams();
  if (!paramsYaml.empty()) params->overlayYaml(paramsYaml, "test");
  core::Progress progress;
  return project::runStep(p, s, *params, inputs, progress);
}

project::RunRecord runKidnappedLocalization(project::Project& p) {
  const std::string kid = sampleLog("rp_kidnap");
  return runInProject(
      p, "localize",
      {{"log", kid + "/log.bag"}, {"map", kid + "/truth_map.yaml"}, {"initial-pose-from", kid}, {"truth", kid}});
}

}  // namespace adit::test
