#include "app/adit/step_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <ostream>

#include "app/adit/progress_printer.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/project/project.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/step_registry.hpp"

namespace adit::cli {
namespace fs = std::filesystem;
namespace {

std::string inputHelp(const project::StepInput& in) {
  std::string h = in.help;
  if (!in.format.empty()) h += " [" + in.format + "]";
  return h;
}

// Options every step command and `adit run` share.
void addCommonOptions(CLI::App& cmd, const project::Step* step, StepRequest& r) {
  cmd.add_option("--out", r.out, "Output folder");
  cmd.add_option("--project", r.project,
                 "Record the run in this project (NAME.adit): its output goes to runs/<id>-<step>/");
  if (!step || std::any_of(step->outputs.begin(), step->outputs.end(),
                           [](const project::StepOutput& o) { return !o.map_operation.empty(); }))
    cmd.add_option("--map-id", r.map_id, "With --project: the map whose new version this run makes");
  if (!step || step->params_positional.empty())
    cmd.add_option("--params", r.params_file, "Parameter YAML (see --print-params)")->check(CLI::ExistingFile);
  cmd.add_option("--set", r.sets, "Set one parameter, KEY=VALUE (dots for groups, e.g. odometry.use_imu=false)")
      ->allow_extra_args(false);  // one per --set: repeat it, and a positional after it stays positional
  cmd.add_flag("--print-params", r.print_params, "Print the parameters as they would run, as YAML, and exit");
}

std::pair<std::string, std::string> splitPair(const std::string& s, const char* option) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0) throw CLI::ValidationError(option, "'" + s + "' is not NAME=VALUE");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

// Inputs as the engine wants them: files and folders absolute, values as typed.
project::StepInputs inputsOf(const project::Step& step, const StepRequest& r) {
  project::StepInputs inputs;
  for (const auto& [name, value] : r.inputs) {
    if (value.empty()) continue;
    const project::StepInput* in = step.input(name);
    if (in && in->check) {
      // A malformed value is a usage error, said before anything runs.
      try {
        in->check(value);
      } catch (const core::Error& e) {
        throw CLI::ValidationError(in->positional.empty() ? "--" + name : in->positional, e.reason());
      }
    }
    inputs.set(name, in && in->isFile() ? fs::absolute(value).lexically_normal().string() : value);
  }
  std::string missing;
  for (const project::StepInput& in : step.inputs)
    if (in.required && !inputs.has(in.name))
      missing += (missing.empty() ? "" : ", ") + (in.positional.empty() ? "--" + in.name : in.positional);
  if (!missing.empty()) throw CLI::RequiredError(missing);
  return inputs;
}

void printReport(const project::StepResult& res, Streams io) {
  io.out << res.report.summary;
  for (const std::string& w : res.report.warnings) io.err << "warning: " << w << "\n";
}

void fail(const core::Outcome& o, Streams io) {
  io.err << "adit: " << (o.kind == core::OutcomeKind::Failed ? "error: " : "") << o.message << "\n";
  throw CliExit{core::exitCodeOf(o.kind)};
}

}  // namespace

std::unique_ptr<project::StepParams> paramsOf(const project::Step& step, const StepRequest& r) {
  std::unique_ptr<project::StepParams> p = step.makeParams();
  if (!r.params_file.empty()) p->loadYaml(core::readFile(r.params_file), r.params_file);
  for (const project::ParamOption& o : step.options) {
    const auto value = r.option_values.find(o.flag);
    const bool flagged = std::find(r.flags_given.begin(), r.flags_given.end(), o.flag) != r.flags_given.end();
    if (o.takesValue() && value == r.option_values.end()) continue;
    if (!o.takesValue() && !flagged) continue;
    try {
      project::applyOption(*p, o, o.takesValue() ? value->second : "");
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(o.flag, e.what());
    }
  }
  for (const std::string& s : r.sets) {
    const auto [key, value] = splitPair(s, "--set");
    project::setParam(*p, key, value, "--set " + key);
  }
  return p;
}

void runRequest(const project::Step& step, const StepRequest& r, Streams io) {
  const std::unique_ptr<project::StepParams> params = paramsOf(step, r);
  if (r.print_params) {
    io.out << params->toYaml();
    return;
  }
  const project::StepInputs inputs = inputsOf(step, r);
  if (!r.project.empty() && !r.out.empty()) throw CLI::ValidationError("--out", "give --out or --project, not both");
  if (!r.map_id.empty() && r.project.empty()) throw CLI::ValidationError("--map-id", "needs --project");
  core::Progress progress;
  project::StepResult res;
  if (!r.project.empty()) {
    project::Project p = project::Project::open(r.project);
    project::RunRecord rec;
    {
      ProgressPrinter printer(progress);
      rec = project::runStep(p, step, *params, inputs, progress, r.map_id, &res);
    }
    printReport(res, io);
    if (!res.outcome.ok()) fail(res.outcome, io);
    io.out << "run " << rec.id << " (" << step.name << ") recorded in " << p.file() << "; results in "
           << p.outputFolder(rec) << "\n";
    return;
  }
  if (r.out.empty()) throw CLI::RequiredError("--out or --project");
  {
    ProgressPrinter printer(progress);
    res = project::executeStep(step, *params, inputs, r.out, project::OutputMode::Plain, progress);
  }
  printReport(res, io);
  if (!res.outcome.ok()) fail(res.outcome, io);
  io.out << "results in " << r.out << "\n";
}

void addStepCommand(CLI::App& app, const project::Step& step, Streams io, const StepCommandExtras& extras) {
  auto* cmd = app.add_subcommand(step.name, step.description);
  auto r = std::make_shared<StepRequest>();
  if (!step.params_positional.empty())
    cmd->add_option(step.params_positional, r->params_file, "Parameter file of the step (for simulate: a scenario)")
        ->required();
  for (const project::StepInput& in : step.inputs) {
    std::string& target = r->inputs[in.name];
    // A missing file is bad input (exit 1, the message names it), not a usage error.
    if (in.positional.empty())
      cmd->add_option("--" + in.name, target, inputHelp(in));
    else
      cmd->add_option(in.positional, target, inputHelp(in));
  }
  for (const project::ParamOption& opt : step.options) {
    if (opt.takesValue()) {
      auto* o = cmd->add_option_function<std::string>(
          opt.flag, [r, flag = opt.flag](const std::string& v) { r->option_values[flag] = v; }, opt.help);
      if (!opt.choices.empty()) o->check(CLI::IsMember(opt.choices));
    } else {
      cmd->add_flag_callback(
          opt.flag, [r, flag = opt.flag] { r->flags_given.push_back(flag); }, opt.help);
    }
  }
  addCommonOptions(*cmd, &step, *r);
  if (extras.add) extras.add(*cmd);
  cmd->callback([&step, r, io, extras] {
    if (extras.handle && extras.handle(*r, io)) return;
    runRequest(step, *r, io);
  });
}

void addRunCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("run", "Run any registered step by name with named inputs (adit run --list)");
  auto r = std::make_shared<StepRequest>();
  auto name = std::make_shared<std::string>();
  auto list = std::make_shared<bool>(false);
  cmd->add_option("STEP", *name, "Step name (see --list)");
  cmd->add_option("--input", r->input_pairs, "An input, NAME=VALUE (a file, a folder or a value such as a pose)")
      ->allow_extra_args(false);
  cmd->add_flag("--list", *list, "List the steps with their inputs and exit");
  addCommonOptions(*cmd, nullptr, *r);
  cmd->callback([r, name, list, io] {
    if (*list || name->empty()) {
      for (const project::Step& s : project::steps()) {
        io.out << s.name << ": " << s.description << "\n";
        for (const project::StepInput& in : s.inputs)
          io.out << "  --input " << in.name << "=" << (in.isFile() ? "PATH" : in.format)
                 << (in.required ? "" : "  (optional)") << "  " << in.help << "\n";
      }
      if (!*list) throw CLI::RequiredError("STEP");
      return;
    }
    const project::Step& step = project::stepNamed(*name);
    StepRequest req = *r;
    for (const std::string& pair : r->input_pairs) {
      const auto [k, v] = splitPair(pair, "--input");
      if (!step.input(k)) {
        std::string known;
        for (const project::StepInput& in : step.inputs) known += (known.empty() ? "" : ", ") + in.name;
        throw CLI::ValidationError("--input", "step " + step.name + " has no input '" + k + "' (" + known + ")");
      }
      req.inputs[k] = v;
    }
    runRequest(step, req, io);
  });
}

}  // namespace adit::cli
