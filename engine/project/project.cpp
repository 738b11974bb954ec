#include "engine/project/project.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/project/project_json.hpp"

namespace adit::project {
namespace fs = std::filesystem;

const char* toString(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Succeeded: return "succeeded";
    case RunStatus::Failed: return "failed";
    case RunStatus::Cancelled: return "cancelled";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "running";
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Project Project::create(const std::string& folder, const std::string& name) {
  const fs::path dir = fs::weakly_canonical(fs::absolute(folder));
  std::error_code ec;
  if (fs::exists(dir / kProjectFileName, ec))
    throw core::Error(dir.string(), "", "holds a project already; open it instead");
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    throw core::Error(dir.string(), "", "exists and is not an empty folder; a new project needs a new or empty folder");
  if (name.empty()) throw core::Error(dir.string(), "", "a project needs a name");
  fs::create_directories(dir / "runs", ec);
  if (ec) throw core::Error(dir.string(), "", "cannot create the folder: " + ec.message());
  Project p;
  p.folder_ = dir.string();
  p.name_ = name;
  p.created_ = utcNow();
  p.save();
  return p;
}

Project Project::open(const std::string& folderOrFile) {
  fs::path file = fs::absolute(folderOrFile);
  std::error_code ec;
  if (fs::is_directory(file, ec)) file /= kProjectFileName;
  if (!fs::exists(file, ec)) throw core::Error(file.string(), "", "no such project file");
  Project p;
  p.folder_ = fs::weakly_canonical(file.parent_path()).string();
  ProjectJson::read(p, core::readFile(file.string()), file.string());
  for (RunRecord& r : p.runs_)
    if (r.status == RunStatus::Running) {
      r.status = RunStatus::Interrupted;
      r.error = "the program that ran it stopped before the run finished";
    }
  return p;
}

void Project::save() {
  core::writeFileAtomic(file(), ProjectJson::write(*this));
  modified_ = false;
}

std::string Project::file() const { return (fs::path(folder_) / kProjectFileName).string(); }

std::string Project::absolutePath(const std::string& stored) const {
  const fs::path p(stored);
  return (p.is_absolute() ? p : fs::path(folder_) / p).lexically_normal().string();
}

std::string Project::storedPath(const std::string& path) const {
  const fs::path abs = fs::weakly_canonical(fs::absolute(path));
  const fs::path rel = abs.lexically_relative(folder_);
  if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  return abs.string();
}

bool Project::hasLog(const std::string& path) const {
  const std::string stored = storedPath(path);
  return std::any_of(logs_.begin(), logs_.end(), [&](const LogEntry& l) { return l.path == stored; });
}

bool Project::addLog(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw core::Error(path, "", "no such log file");
  if (hasLog(path)) return false;
  logs_.push_back({storedPath(path), utcNow()});
  modified_ = true;
  return true;
}

bool Project::removeLog(const std::string& path) {
  const std::string stored = storedPath(path);
  const auto it = std::find_if(logs_.begin(), logs_.end(), [&](const LogEntry& l) { return l.path == stored; });
  if (it == logs_.end()) return false;
  logs_.erase(it);
  modified_ = true;
  return true;
}

const RunRecord* Project::run(const std::string& id) const {
  const auto it = std::find_if(runs_.begin(), runs_.end(), [&](const RunRecord& r) { return r.id == id; });
  return it == runs_.end() ? nullptr : &*it;
}

RunRecord Project::beginRun(const std::string& step, const std::string& paramsYaml,
                            const std::vector<std::string>& inputs) {
  int next = 1;
  for (const RunRecord& r : runs_) next = std::max(next, std::atoi(r.id.c_str()) + 1);
  char id[16];
  std::snprintf(id, sizeof id, "%04d", next);
  RunRecord r;
  r.id = id;
  r.step = step;
  r.params = paramsYaml;
  for (const std::string& in : inputs) r.inputs.push_back(storedPath(in));
  r.output = "runs/" + r.id + "-" + step;
  // Never reuse a folder that something else left behind.
  for (int k = 2; fs::exists(absolutePath(r.output)); ++k)
    r.output = "runs/" + r.id + "-" + step + "-" + std::to_string(k);
  r.started = utcNow();
  r.status = RunStatus::Running;
  runs_.push_back(r);
  modified_ = true;
  return r;
}

void Project::finishRun(const std::string& id, const RunOutcome& outcome) {
  const auto it = std::find_if(runs_.begin(), runs_.end(), [&](const RunRecord& r) { return r.id == id; });
  if (it == runs_.end()) throw core::Error(file(), "run " + id, "no such run");
  if (it->status != RunStatus::Running) throw core::Error(file(), "run " + id, "has finished already");
  if (outcome.status == RunStatus::Running) throw core::Error(file(), "run " + id, "a run cannot finish as running");
  it->status = outcome.status;
  it->error = outcome.error;
  it->finished = utcNow();
  modified_ = true;
  if (outcome.status != RunStatus::Succeeded) return;
  for (const Artifact& a : outputs(*it))
    if (a.kind == ArtifactKind::Log) addLog(a.path);
}

std::vector<Artifact> Project::outputs(const RunRecord& run) const {
  if (run.status != RunStatus::Succeeded) return {};
  return listArtifacts(outputFolder(run));
}

}  // namespace adit::project
