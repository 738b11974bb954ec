// `adit review PROJECT [--version MAP@V]`: the human consistency check of a map version. Runs
// the automatic findings once (recorded as a run) and lists them; `--set ID STATUS [--note]`
// records a decision, `--apply-edits EDITS.json` makes the next version from edits (and marks
// the findings they fix), `--sign --name --role --statement` signs the review off, `--report
// DIR` writes review.json and review.md (engine/project/map_workflow.hpp).
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "app/adit/commands.hpp"
#include "app/adit/progress_printer.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/project/map_workflow.hpp"

namespace adit::cli {
namespace {

struct ReviewOptions {
  std::string project, version, map, set_id, set_status, note, edits, report;
  bool refresh = false, sign = false, json = false;
  std::string name, role, statement;
};

void printReview(const review::Review& r, Streams io) {
  io.out << "review of " << r.map_id << "@" << r.version << " (" << r.state() << "), findings run " << r.findings_run
         << "\n";
  for (const review::Finding& f : r.findings)
    io.out << "  " << f.id << "  " << f.severity << "  " << f.kind << "  " << f.status << "  " << f.summary
           << (f.note.empty() ? "" : "  [" + f.note + "]") << "\n";
  if (r.findings.empty()) io.out << "  no findings\n";
  if (r.signoff)
    io.out << "signed by " << r.signoff->name << " (" << r.signoff->role << ") on " << r.signoff->time << ": "
           << r.signoff->statement << "\n";
  else if (!r.openBlocking().empty())
    io.out << r.openBlocking().size() << " blocking finding(s) open: the review cannot be signed yet\n";
}

void run(const ReviewOptions& o, Streams io) {
  project::Project p = project::Project::open(o.project);
  const auto [mapId, version] = project::mapVersionRef(p, o.version, o.map);
  core::Progress progress;
  {
    ProgressPrinter printer(progress);
    const auto plan = project::planReview(p, mapId, version);
    if (!p.reviewOf(mapId, version) || o.refresh)
      for (const std::string& n : plan.notes) (o.json ? io.err : io.out) << n << "\n";  // stdout stays JSON
    project::reviewVersion(p, mapId, version, progress, o.refresh);
  }
  review::Review& r = *p.reviewOf(mapId, version);
  if (!o.set_id.empty()) {
    review::setStatus(r, o.set_id, o.set_status, o.note);
    p.save();
  }
  if (!o.edits.empty()) {
    const std::string v = project::editVersion(p, mapId, version, o.edits, progress);
    io.out << "edited: new version " << mapId << "@" << v << " (review it with --version " << mapId << "@" << v
           << ")\n";
  }
  review::Review& current = *p.reviewOf(mapId, version);
  if (o.sign) {
    review::sign(current, {o.name, o.role, "", o.statement, ""}, p.map(mapId)->version(version)->sha256);
    p.save();
  }
  if (!o.report.empty()) {
    core::createFolder(o.report);
    core::writeFileAtomic(o.report + "/review.json", review::reviewJson(current) + "\n");
    core::writeFileAtomic(o.report + "/review.md", review::reviewMarkdown(current));
  }
  if (o.json)
    io.out << review::reviewJson(current) << "\n";
  else
    printReview(current, io);
}

}  // namespace

void addReviewCommand(CLI::App& app, Streams io) {
  auto* cmd =
      app.add_subcommand("review", "The consistency check of a map version: findings, decisions, edits, sign-off");
  auto o = std::make_shared<ReviewOptions>();
  cmd->add_option("PROJECT", o->project, "Project folder")->required();
  cmd->add_option("--version", o->version, "MAP@VERSION (default: the current version of --map, or of the only map)");
  cmd->add_option("--map", o->map, "The map id");
  cmd->add_flag("--refresh", o->refresh, "Find again (an unsigned review's decisions are dropped)");
  auto* set =
      cmd->add_option("--set", o->set_id, "A finding to decide about (with STATUS: open, accepted, fixed, noted)");
  cmd->add_option("STATUS", o->set_status, "With --set: open, accepted, fixed or noted (noted needs --note)")
      ->needs(set);
  cmd->add_option("--note", o->note, "With --set: why")->needs(set);
  cmd->add_option("--apply-edits", o->edits, "EDITS.json: the next version, made from these edits");
  auto* sign = cmd->add_flag("--sign", o->sign, "Sign the review off (refused while blocking findings are open)");
  cmd->add_option("--name", o->name, "With --sign: the reviewer's name")->needs(sign);
  cmd->add_option("--role", o->role, "With --sign: the reviewer's role")->needs(sign);
  cmd->add_option("--statement", o->statement, "With --sign: what the reviewer states")->needs(sign);
  cmd->add_option("--report", o->report, "Write review.json and review.md into this folder");
  cmd->add_flag("--json", o->json, "Print the review as JSON");
  cmd->callback([o, io] {
    if (!o->set_id.empty() && o->set_status.empty()) throw CLI::RequiredError("STATUS (with --set)");
    run(*o, io);
  });
}

}  // namespace adit::cli
