#pragma once
// The registry of engine steps that the GUI (and later the CLI's `adit run`) can run on
// a project: each step has a name, a title, the inputs it reads, a factory for its
// parameters (visitable with core::ParamVisitor, so the GUI builds its panel from them,
// and convertible to and from YAML, so a run records exactly what it ran with), and a
// run function that writes everything into a new output folder while it reports through
// core::Progress. A new engine step plugs in by adding one entry in steps.cpp; the GUI
// needs no change.
//
// The run contract: `outDir` does not exist yet; the step creates it and leaves it
// complete or not at all; bad input throws core::Error with the engine's message; a
// cancel request makes it throw core::Cancelled at the next check.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/params.hpp"
#include "engine/core/progress.hpp"
#include "engine/project/artifacts.hpp"

namespace adit::project {

/// A step's parameters, type-erased.
class StepParams {
 public:
  virtual ~StepParams() = default;
  /// Every field, for editors (lists of structs are kept but not visited; see params.hpp).
  virtual void visit(core::ParamVisitor& v) = 0;
  /// The complete parameters as YAML (with units and help as comments).
  virtual std::string toYaml() const = 0;
  /// Replaces the parameters with a YAML document's. Throws core::Error naming `source`,
  /// the key and its line; the parameters are unchanged then.
  virtual void loadYaml(const std::string& yaml, const std::string& source) = 0;
  virtual std::unique_ptr<StepParams> clone() const = 0;
};

/// StepParams over a plain visitable aggregate with defaults (the engine's convention).
template <class P>
class ParamsOf final : public StepParams {
 public:
  P value{};
  void visit(core::ParamVisitor& v) override { value.visit(v); }
  std::string toYaml() const override { return core::paramsToYaml(value); }
  void loadYaml(const std::string& yaml, const std::string& source) override {
    value = core::loadParamsString<P>(yaml, source);
  }
  std::unique_ptr<StepParams> clone() const override { return std::make_unique<ParamsOf>(*this); }
};

struct InputSlot {
  std::string name;  ///< "log", "map A"
  ArtifactKind kind = ArtifactKind::Log;
  std::string help;
};

struct Step {
  std::string name;         ///< "simulate": the registry key and the run folder suffix
  std::string title;        ///< "Simulate", for menus
  std::string description;  ///< one sentence, for tool tips
  std::vector<InputSlot> inputs;
  std::function<std::unique_ptr<StepParams>()> makeParams;  ///< the defaults
  /// inputs: absolute paths, one per slot.
  std::function<void(const StepParams& params, const std::vector<std::string>& inputs, const std::string& outDir,
                     core::Progress& progress)>
      run;
};

/// Every registered step, in menu order.
const std::vector<Step>& steps();
/// nullptr if unknown.
const Step* findStep(const std::string& name);
/// Throws core::Error("", "step '<name>'", "unknown step (known: ...)").
const Step& stepNamed(const std::string& name);

}  // namespace adit::project
