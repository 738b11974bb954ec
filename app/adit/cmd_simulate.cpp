// `adit simulate SCENARIO --cache DIR`: the simulate step's results reused from (or put
// into) a cache folder keyed by the scenario's content (engine/sim/simulation_cache.hpp).
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "app/adit/cmd_extras.hpp"
#include "app/adit/progress_printer.hpp"
#include "engine/project/simulate_step.hpp"
#include "engine/project/step_registry.hpp"
#include "engine/sim/simulation_cache.hpp"

namespace adit::cli {

StepCommandExtras simulateExtras() {
  auto cache = std::make_shared<std::string>();
  StepCommandExtras e;
  e.add = [cache](CLI::App& cmd) {
    auto* c = cmd.add_option("--cache", *cache,
                             "Reuse or fill a cache folder instead: results go to CACHE/<name>-<key>, the key "
                             "hashing the scenario and the simulator version; prints that folder");
    c->excludes(cmd.get_option("--out"));
    c->excludes(cmd.get_option("--project"));
  };
  e.handle = [cache](const StepRequest& r, Streams io) {
    if (cache->empty() || r.print_params) return false;
    const auto params = paramsOf(project::stepNamed("simulate"), r);
    const sim::Scenario s = dynamic_cast<const project::SimulateParams&>(*params).resolved();
    core::Progress progress;
    std::string dir;
    {
      ProgressPrinter printer(progress);
      dir = sim::cachedSimulation(s, *cache, progress);
    }
    io.out << dir << "\n";
    return true;
  };
  return e;
}

}  // namespace adit::cli
