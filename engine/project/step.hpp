#pragma once
// What an engine step is to the rest of Adit: a name, the inputs it reads (files of
// given kinds, or values such as a start pose), its parameters (a visitable struct,
// convertible to and from YAML), the files it writes, the parameter options the CLI
// offers as flags, and one function that runs it. `adit <step>`, `adit run`, the
// studio's Run menu (and later `adit pipeline`) are all built from this description;
// a step exists once (steps are registered in step_registry.cpp, one *_step.cpp each).
//
// The run contract: `out_dir` does not exist yet (plain mode may also give an existing
// folder that the step knows how to extend, as merge's version history); the step
// creates it and leaves it complete or not at all; bad input throws core::Error with the
// engine's message; a cancel request makes it throw core::Cancelled at its next check; a
// step that ran to the end and refused its result (a merge that would not align) throws
// core::Refused after writing the files that say why.

#include <functional>
#include <initializer_list>
#include <map>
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
  /// Replaces the parameters with a YAML document's (keys it leaves out get their
  /// defaults). Throws core::Error naming `source`, the key and its line; the parameters
  /// are unchanged then.
  virtual void loadYaml(const std::string& yaml, const std::string& source) = 0;
  /// Changes only the keys a YAML document gives (for `--set key=value` and CLI flags).
  /// Throws like loadYaml; the parameters are unchanged then.
  virtual void overlayYaml(const std::string& yaml, const std::string& source) = 0;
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
  void overlayYaml(const std::string& yaml, const std::string& source) override {
    P p = value;
    core::YamlReader::fromString(yaml, source).load(p);
    value = std::move(p);
  }
  std::unique_ptr<StepParams> clone() const override { return std::make_unique<ParamsOf>(*this); }
};

/// The parameters of a step run as P (they always are: the registry made them).
template <class P>
const P& paramsAs(const StepParams& p) {
  return dynamic_cast<const ParamsOf<P>&>(p).value;
}

/// One input of a step: a file (or folder) of the listed kinds, or a value typed in.
struct StepInput {
  StepInput(std::string name_, std::vector<ArtifactKind> kinds_, bool required_, std::string help_,
            std::string positional_ = "", std::string format_ = "")
      : name(std::move(name_)),
        kinds(std::move(kinds_)),
        required(required_),
        help(std::move(help_)),
        positional(std::move(positional_)),
        format(std::move(format_)) {}
  std::string name;                 ///< "log", "map", "initial-pose": the CLI's --name and the record's key
  std::vector<ArtifactKind> kinds;  ///< what it accepts; empty: a value (see `format`)
  bool required = true;
  std::string help;
  std::string positional;  ///< the CLI takes it as this positional argument ("LOG"); "" for --name
  std::string format;      ///< for values: what to type ("x,y,yaw_deg")
  /// For values: throws core::Error with a sentence when the text is not of the format (so
  /// the CLI and the studio refuse a typo before anything runs); empty: any text.
  std::function<void(const std::string& value)> check;
  /// For files: the names to offer first, best first (the grid's trajectory: optimised.tum
  /// before odometry.tum); an optional input with such names starts on the best one.
  std::vector<std::string> prefer;
  bool isFile() const { return !kinds.empty(); }
};

/// A file a step writes into its output folder.
struct StepOutput {
  std::string file;  ///< "map.yaml"
  ArtifactKind kind = ArtifactKind::Other;
  std::string help;
  /// A map that becomes a map version in a project: "mapping" or "merge" (the operation
  /// that made it); "" for other outputs.
  std::string map_operation;
  /// For a merge: the input that holds the version this one follows ("base").
  std::string parent_input;
};

/// A CLI flag that sets one parameter: `--no-imu` sets odometry.use_imu to false, `--rate
/// HZ` sets rate_hz to the value given (through `convert`, which may map "scan" to 0 and
/// throws std::invalid_argument with a sentence for a bad value).
struct ParamOption {
  std::string flag;    ///< "--no-imu"
  std::string key;     ///< "odometry.use_imu" (dots for groups)
  std::string set_to;  ///< a flag's fixed value; "" for an option that takes a value
  std::string help;
  std::vector<std::string> choices;  ///< allowed values, empty for any
  std::function<std::string(const std::string&)> convert;
  bool takesValue() const { return set_to.empty(); }
};

/// The inputs of one run: name -> absolute path or value text. Optional inputs left out
/// are absent.
class StepInputs {
 public:
  StepInputs() = default;
  StepInputs(std::initializer_list<std::pair<const std::string, std::string>> values) : values_(values) {}
  bool has(const std::string& name) const;
  /// "" when absent.
  const std::string& get(const std::string& name) const;
  void set(const std::string& name, std::string value) { values_[name] = std::move(value); }
  const std::map<std::string, std::string>& values() const { return values_; }

 private:
  std::map<std::string, std::string> values_;
};

/// Where a run writes: a plain output folder (`adit slam --out DIR`), or a run folder of a
/// project (whose map versions the project records, so the step must not keep a history
/// of its own).
enum class OutputMode { Plain, ProjectRun };

struct StepContext {
  const StepParams& params;
  const StepInputs& inputs;
  std::string out_dir;
  core::Progress& progress;
  OutputMode mode = OutputMode::Plain;
};

/// What a run says when it is done: lines for the console and the log panel, warnings,
/// and for map outputs the details a map version records (a merge's transform and
/// metrics, as a JSON object's text).
struct StepReport {
  std::string summary;  ///< whole lines, each ending in '\n'
  std::vector<std::string> warnings;
  std::string map_details_json;
};

struct Step {
  std::string name;         ///< "slam": the CLI command, the registry key, the run folder suffix
  std::string title;        ///< "SLAM", for menus
  std::string description;  ///< one sentence, for tool tips and --help
  std::vector<StepInput> inputs;
  std::vector<StepOutput> outputs;
  std::vector<ParamOption> options;
  /// The parameters come from a file given as this positional argument (simulate's
  /// SCENARIO); "" when they come from --params.
  std::string params_positional;
  /// False for a step whose `adit <name>` is a project workflow built on it (review): it is
  /// reached as `adit run <name>` and from the studio.
  bool cli_command = true;
  std::function<std::unique_ptr<StepParams>()> makeParams;  ///< the defaults
  std::function<StepReport(const StepContext&)> run;

  const StepInput* input(const std::string& name) const;
  StepInput* input(const std::string& name);
};

}  // namespace adit::project
