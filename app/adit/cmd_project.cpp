// `adit project create DIR --name NAME | show PROJECT [--provenance ARTIFACT] [--json] |
// add-log PROJECT LOG [--copy]`: commissioning projects (engine/project/project.hpp).
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/project/project.hpp"
#include "engine/project/provenance.hpp"

namespace adit::cli {
namespace {

void show(const project::Project& p, Streams io) {
  io.out << "project " << p.name() << " (" << p.folder() << "), created " << p.created() << "\n";
  if (p.openedFormatVersion() < project::kProjectFormatVersion)
    io.out << "format version " << p.openedFormatVersion() << " (opening it for writing migrates it to "
           << project::kProjectFormatVersion << ")\n";
  io.out << "logs:\n";
  for (const project::LogEntry& l : p.logs())
    io.out << fmt::format("  {}  {:.1f} MB  sha256 {}\n", l.path, static_cast<double>(l.size) / 1e6,
                          l.sha256.substr(0, 16));
  io.out << "runs:\n";
  for (const project::RunRecord& r : p.runs())
    io.out << fmt::format("  {} {:<9} {:<11} {:>7.1f} s  {}{}\n", r.id, r.step, toString(r.status), r.duration_s,
                          r.output, r.error.empty() ? "" : "  " + r.error);
  io.out << "maps:\n";
  for (const project::MapRecord& m : p.maps()) {
    io.out << "  " << m.id << " (" << toString(m.kind) << ")\n";
    for (const project::MapVersion& v : m.versions)
      io.out << "    " << v.id << "  " << v.operation << (v.parent.empty() ? "" : " of " + v.parent) << "  " << v.path
             << (v.run.empty() ? "" : "  run " + v.run) << (&v == &m.versions.back() ? "  (current)" : "") << "\n";
  }
}

}  // namespace

void addProjectCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("project", "Commissioning projects: create, show, provenance, logs");
  cmd->require_subcommand(1);

  auto* create = cmd->add_subcommand("create", "Create a project folder DIR.adit");
  auto dir = std::make_shared<std::string>();
  auto name = std::make_shared<std::string>();
  create->add_option("DIR", *dir, "Project folder (.adit is added)")->required();
  create->add_option("--name", *name, "Project name (default: the folder's name)");
  create->callback([=] {
    const std::string n = name->empty() ? std::filesystem::path(*dir).filename().string() : *name;
    const project::Project p = project::Project::create(*dir, n);
    io.out << "project " << p.name() << " created: " << p.folder() << "\n";
  });

  auto* showCmd =
      cmd->add_subcommand("show", "What a project holds: logs, runs, map versions; or an artifact's provenance");
  auto folder = std::make_shared<std::string>();
  auto artifact = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  showCmd->add_option("PROJECT", *folder, "Project folder")->required();
  showCmd->add_option("--provenance", *artifact, "Where a file (or MAP@VERSION) came from, back to the logs' SHA-256");
  showCmd->add_flag("--json", *json, "As JSON (project.json, or the provenance tree)");
  showCmd->callback([=] {
    const project::Project p = project::Project::open(*folder, project::Project::Access::ReadOnly);
    if (!artifact->empty()) {
      const project::ProvenanceNode n = project::provenanceOf(p, *artifact);
      io.out << (*json ? project::provenanceJson(n) : project::provenanceText(n));
      if (!*json) {
        io.out << "logs:";
        for (const std::string& h : project::logHashesOf(n)) io.out << " " << h;
        io.out << "\n";
      }
      return;
    }
    if (*json)
      io.out << core::readFile(p.file());
    else
      show(p, io);
  });

  auto* addLog = cmd->add_subcommand("add-log", "Reference a log in the project (size and SHA-256 recorded)");
  auto log = std::make_shared<std::string>();
  auto copy = std::make_shared<bool>(false);
  addLog->add_option("PROJECT", *folder, "Project folder")->required();
  addLog->add_option("LOG", *log, "ROS1 bag")->required();
  addLog->add_flag("--copy", *copy, "Copy the log into the project's logs/ folder first");
  addLog->callback([=] {
    project::Project p = project::Project::open(*folder);
    const bool added = p.addLog(*log, *copy);
    p.save();
    io.out << (added ? "added " : "already in the project: ") << *log << "\n";
  });
}

}  // namespace adit::cli
