// `adit pipeline RECIPE.yaml --project DIR [--cache DIR] [--force TASK ...] [--no-report]`: the
// commissioning day in one command (engine/pipeline): every task of the recipe into the
// project, unchanged ones skipped, then the report (<project>/report/index.html). `adit report
// PROJECT [--recipe NAME] [--out DIR]` writes the report of the last run again.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>

#include "app/adit/commands.hpp"
#include "app/adit/progress_printer.hpp"
#include "app/report/write_report.hpp"
#include "engine/core/error.hpp"
#include "engine/pipeline/pipeline_run.hpp"
#include "engine/pipeline/recipe.hpp"
#include "engine/project/project.hpp"

namespace adit::cli {
namespace fs = std::filesystem;

namespace {

project::Project openOrCreate(const std::string& folder, const std::string& name) {
  std::error_code ec;
  std::string dir = folder;
  if (!fs::exists(dir + "/" + project::kProjectFileName, ec) &&
      fs::exists(dir + project::kProjectSuffix + "/" + project::kProjectFileName, ec))
    dir += project::kProjectSuffix;
  if (fs::exists(dir + "/" + project::kProjectFileName, ec)) return project::Project::open(dir);
  return project::Project::create(dir, name);
}

void printReport(const report::ReportFiles& f, Streams io) {
  for (const std::string& n : f.notes) io.err << "note: " << n << "\n";
  io.out << "report: " << f.html << " (" << f.figures << " figures; numbers in " << f.json << ")\n";
}

}  // namespace

void addPipelineCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand(
      "pipeline",
      "Run a recipe (logs -> SLAM -> grid -> review -> merge -> replay -> bundle) into a project, then its report");
  struct Args {
    std::string recipe, project, cache;
    std::vector<std::string> force;
    bool no_report = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("RECIPE", a->recipe, "The recipe (YAML; sample_logs/recipes/demo.yaml)")->required();
  cmd->add_option("--project", a->project, "Project folder (created when it does not exist)")->required();
  cmd->add_option("--cache", a->cache,
                  "Where scenario logs are simulated, cached by content (default: PROJECT/simulated)");
  cmd->add_option("--force", a->force, "Run this task (id or step name) again even if unchanged; repeatable");
  cmd->add_flag("--no-report", a->no_report, "Do not write the report");
  cmd->callback([a, io] {
    const pipeline::Recipe recipe = pipeline::loadRecipe(a->recipe);  // checked whole before anything runs
    for (const std::string& f : a->force)
      if (!recipe.task(f) && std::none_of(recipe.tasks.begin(), recipe.tasks.end(),
                                          [&](const pipeline::RecipeTask& t) { return pipeline::taskWhat(t) == f; }))
        throw core::Error(recipe.file, "--force " + f, "no task has this id or step");
    project::Project p = openOrCreate(a->project, recipe.name);
    io.out << "project " << p.name() << " in " << p.folder() << "; recipe " << recipe.name << " ("
           << recipe.tasks.size() << " tasks)\n";
    std::optional<ProgressPrinter> printer;
    pipeline::PipelineObserver obs;
    obs.log_started = [&](const pipeline::RecipeLog& log, core::Progress& progress) {
      io.out << "-- log " << log.name << ": " << log.path << "\n" << std::flush;
      printer.emplace(progress);
    };
    obs.log_finished = [&](const pipeline::LogOutcome& l) {
      printer.reset();
      io.out << "   " << (l.simulated ? "simulated into " : "") << l.folder << "\n";
    };
    obs.started = [&](const pipeline::RecipeTask& t, std::size_t i, std::size_t n, core::Progress& progress) {
      printer.reset();
      io.out << "\n== [" << i + 1 << "/" << n << "] " << t.id << " (" << pipeline::taskWhat(t) << ")\n" << std::flush;
      printer.emplace(progress);
    };
    obs.finished = [&](const pipeline::TaskOutcome& o) {
      printer.reset();
      io.out << "   " << pipeline::toString(o.status) << (o.seconds > 0 ? " in " + formatDuration(o.seconds) : "")
             << (o.run.empty() ? "" : ", run " + o.run) << (o.output.empty() ? "" : ": " + o.output) << "\n";
      if (!o.message.empty())
        (o.status == pipeline::TaskStatus::Failed ? io.err : io.out) << "   " << o.message << "\n";
    };
    pipeline::PipelineOptions options;
    options.cache_dir = a->cache.empty() ? "" : fs::absolute(a->cache).string();
    options.force = a->force;
    const pipeline::PipelineResult r = pipeline::runPipeline(p, recipe, options, obs);
    printer.reset();
    int ran = 0, skipped = 0;
    for (const pipeline::TaskOutcome& o : r.tasks)
      ran += o.status == pipeline::TaskStatus::Ran, skipped += o.status == pipeline::TaskStatus::Skipped;
    io.out << "\n" << ran << " task(s) ran, " << skipped << " skipped (unchanged); state in " << r.state_file << "\n";
    if (!a->no_report) printReport(report::writeReport(p, r.state_file), io);
    for (const pipeline::TaskOutcome& o : r.tasks)
      if (o.what == "bundle" && (o.status == pipeline::TaskStatus::Ran || o.status == pipeline::TaskStatus::Skipped))
        io.out << "bundle: " << o.output << "\n";
    if (!r.ok()) {
      for (const pipeline::TaskOutcome& o : r.tasks)
        if (o.status == pipeline::TaskStatus::Failed || o.status == pipeline::TaskStatus::Cancelled)
          io.err << "task " << o.id << " " << pipeline::toString(o.status) << ": " << o.message
                 << "\n(run the same command again to resume from it)\n";
      throw CliExit{1};
    }
  });

  auto* rep =
      app.add_subcommand("report", "Write a project's pipeline report again (report.json, figures, index.html)");
  auto project = std::make_shared<std::string>();
  auto recipeName = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  rep->add_option("PROJECT", *project, "Project folder")->required();
  rep->add_option("--recipe", *recipeName, "The recipe's name (default: the project's only one)");
  rep->add_option("--out", *out, "Report folder (default: PROJECT/report)");
  rep->callback([project, recipeName, out, io] {
    const project::Project p = project::Project::open(*project, project::Project::Access::ReadOnly);
    std::string name = *recipeName;
    if (name.empty()) {
      std::vector<std::string> names;
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(p.folder() + "/pipeline", ec))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
      if (names.size() != 1)
        throw core::Error(p.folder() + "/pipeline", "",
                          names.empty() ? "no pipeline has run in this project" : "several recipes ran: give --recipe");
      name = names.front();
    }
    printReport(report::writeReport(p, pipeline::pipelineStateFile(p, name), *out), io);
  });
}

}  // namespace adit::cli
