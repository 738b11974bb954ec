#include "tests/support/sample_logs.hpp"

#include "engine/core/progress.hpp"
#include "engine/sim/simulation_cache.hpp"

namespace adit::test {

std::string sampleLog(const std::string& scenarioName) {
  const sim::Scenario s = sim::loadScenario(std::string(ADIT_SOURCE_DIR) + "/sample_logs/" + scenarioName + ".yaml");
  core::Progress progress;
  return sim::cachedSimulation(s, ADIT_SAMPLE_CACHE_DIR, progress);
}

}  // namespace adit::test
