#include "engine/project/step_registry.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/core/error.hpp"
#include "engine/project/correct_step.hpp"
#include "engine/project/edit_step.hpp"
#include "engine/project/eval_step.hpp"
#include "engine/project/grid_step.hpp"
#include "engine/project/localize_step.hpp"
#include "engine/project/mapcheck_step.hpp"
#include "engine/project/merge_step.hpp"
#include "engine/project/review_step.hpp"
#include "engine/project/simulate_step.hpp"
#include "engine/project/slam_step.hpp"

namespace adit::project {
namespace fs = std::filesystem;

bool StepInputs::has(const std::string& name) const {
  const auto it = values_.find(name);
  return it != values_.end() && !it->second.empty();
}

const std::string& StepInputs::get(const std::string& name) const {
  static const std::string kNone;
  const auto it = values_.find(name);
  return it == values_.end() ? kNone : it->second;
}

const StepInput* Step::input(const std::string& n) const {
  for (const StepInput& in : inputs)
    if (in.name == n) return &in;
  return nullptr;
}

StepInput* Step::input(const std::string& n) {
  return const_cast<StepInput*>(static_cast<const Step*>(this)->input(n));
}

const std::vector<Step>& steps() {
  static const std::vector<Step> registry = {makeSimulateStep(), makeSlamStep(),     makeCorrectStep(), makeGridStep(),
                                             makeMapcheckStep(), makeLocalizeStep(), makeMergeStep(),   makeEvalStep(),
                                             makeReviewStep(),   makeEditStep()};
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

void setParam(StepParams& params, const std::string& key, const std::string& value, const std::string& source) {
  if (key.empty()) throw core::Error(source, "", "an empty parameter name");
  // "a.b" = v becomes the YAML document {a: {b: v}}; the value is parsed as YAML, so
  // numbers, booleans, strings and flow lists ([1, 2, 3]) all work.
  std::vector<std::string> path;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw core::Error(source, "key '" + key + "'", "not a parameter name (an empty part)");
    path.push_back(part);
  }
  YAML::Node valueNode;
  try {
    valueNode = YAML::Load(value);
  } catch (const YAML::Exception&) {
    valueNode = YAML::Node(value);  // not YAML on its own: take it as a string
  }
  if (valueNode.IsNull()) valueNode = YAML::Node(value);  // "" and "~" stay text
  YAML::Node doc = valueNode;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    YAML::Node outer;
    outer[*it] = doc;
    doc = outer;
  }
  YAML::Emitter out;
  out << doc;
  params.overlayYaml(out.c_str(), source);
}

void applyOption(StepParams& params, const ParamOption& option, const std::string& value) {
  std::string v = option.takesValue() ? value : option.set_to;
  if (option.takesValue() && !option.choices.empty() &&
      std::find(option.choices.begin(), option.choices.end(), v) == option.choices.end()) {
    std::string all;
    for (const auto& c : option.choices) all += (all.empty() ? "" : ", ") + c;
    throw std::invalid_argument(option.flag + ": '" + v + "' is not one of " + all);
  }
  if (option.convert) v = option.convert(v);
  setParam(params, option.key, v, option.flag);
}

void checkInputs(const Step& step, const StepInputs& inputs) {
  for (const auto& [name, value] : inputs.values())
    if (!step.input(name)) {
      std::string known;
      for (const StepInput& in : step.inputs) known += (known.empty() ? "" : ", ") + in.name;
      throw core::Error("", "input '" + name + "'",
                        "step " + step.name + " has no such input (" + (known.empty() ? "it has none" : known) + ")");
    }
  for (const StepInput& in : step.inputs) {
    if (!inputs.has(in.name)) {
      if (in.required) throw core::Error("", "input '" + in.name + "'", "step " + step.name + " needs it: " + in.help);
      continue;
    }
    std::error_code ec;
    if (in.isFile() && !fs::exists(inputs.get(in.name), ec))
      throw core::Error(inputs.get(in.name), "input '" + in.name + "'", "no such file or folder");
    if (!in.isFile() && in.check) in.check(inputs.get(in.name));
  }
}

}  // namespace adit::project
