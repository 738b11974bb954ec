#include "engine/project/steps.hpp"

#include "engine/core/error.hpp"
#include "engine/project/correct_step.hpp"
#include "engine/project/grid_step.hpp"
#include "engine/project/localize_step.hpp"
#include "engine/project/simulate_step.hpp"
#include "engine/project/slam_step.hpp"

namespace adit::project {

const std::vector<Step>& steps() {
  // merge runs as `adit merge` (its versions live in their own folder); not a project step yet.
  static const std::vector<Step> registry = {makeSimulateStep(), makeSlamStep(), makeCorrectStep(), makeGridStep(),
                                             makeLocalizeStep()};
  return registry;
}

const Step* findStep(const std::string& name) {
  for (const Step& s : steps())
    if (s.name == name) return &s;
  return nullptr;
}

const Step& stepNamed(const std::string& name) {
  if (const Step* s = findStep(name)) return *s;
  std::string known;
  for (const Step& s : steps()) known += (known.empty() ? "" : ", ") + s.name;
  throw core::Error("", "step '" + name + "'", "unknown step (known: " + known + ")");
}

}  // namespace adit::project
