#pragma once
// The one registry of engine steps: simulate, slam, correct, grid, mapcheck, localize,
// merge, eval, review, edit (in the order menus show them). The CLI builds `adit <step>` and `adit run`
// from it, the studio its Run menu and step forms; nothing else lists steps.

#include <string>
#include <vector>

#include "engine/project/step.hpp"

namespace adit::project {

/// Every registered step, in menu order.
const std::vector<Step>& steps();
/// nullptr if unknown.
const Step* findStep(const std::string& name);
/// Throws core::Error("", "step '<name>'", "unknown step (known: ...)").
const Step& stepNamed(const std::string& name);

/// Sets one parameter from text: key "odometry.use_imu", value "false" (YAML scalar or
/// flow list). Throws core::Error naming `source` and the key for an unknown key or a bad
/// value; the parameters are unchanged then.
void setParam(StepParams& params, const std::string& key, const std::string& value, const std::string& source);

/// Applies a CLI parameter option (its fixed value, or `value` through its conversion).
/// Throws std::invalid_argument with a sentence for a value the option refuses, and
/// core::Error as setParam.
void applyOption(StepParams& params, const ParamOption& option, const std::string& value);

/// Checks a run's inputs against the step: every required input given, no unknown names,
/// files and folders exist. Throws core::Error naming the input.
void checkInputs(const Step& step, const StepInputs& inputs);

}  // namespace adit::project
