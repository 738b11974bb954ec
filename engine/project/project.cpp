// Project: creating, opening (with the lock and the migration of older files), saving,
// paths, logs and content hashes. Runs are in project_runs.cpp, map versions in
// project_maps.cpp, the file format in project_json.cpp.
#include "engine/project/project.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/sha256.hpp"
#include "engine/core/utc_time.hpp"
#include "engine/project/project_json.hpp"
#include "engine/project/project_lock.hpp"
#include "engine/project/step_registry.hpp"

namespace adit::project {
namespace fs = std::filesystem;

// Hashes by path, remembered while the file's size and modification time stay the same.
struct Project::HashCache {
  struct Entry {
    std::uint64_t size = 0;
    std::int64_t mtime_ns = 0;
    std::string hash;
  };
  std::mutex mutex;
  std::map<std::string, Entry> files;
};

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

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

Project::Project() : hashes_(std::make_unique<HashCache>()) {}
Project::Project(Project&&) noexcept = default;
Project& Project::operator=(Project&&) noexcept = default;
Project::~Project() = default;

Project Project::create(const std::string& folder, const std::string& name) {
  fs::path dir = fs::weakly_canonical(fs::absolute(folder));
  std::error_code ec;
  // An empty folder the user made for the project is used as it is; otherwise NAME.adit.
  const bool emptyFolder = fs::is_directory(dir, ec) && fs::is_empty(dir, ec);
  if (!emptyFolder && !endsWith(dir.filename().string(), kProjectSuffix)) dir += kProjectSuffix;
  if (fs::exists(dir / kProjectFileName, ec))
    throw core::Error(dir.string(), "", "holds a project already; open it instead");
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    throw core::Error(dir.string(), "", "exists and is not an empty folder; a new project needs a new or empty folder");
  if (name.empty()) throw core::Error(dir.string(), "", "a project needs a name");
  core::createFolder((dir / "runs").string());
  Project p;
  p.folder_ = dir.string();
  p.lock_ = ProjectLock::acquire(p.folder_);
  p.name_ = name;
  p.created_ = core::utcNow();
  p.save();
  return p;
}

Project Project::open(const std::string& folderOrFile, Access access) {
  fs::path file = fs::absolute(folderOrFile);
  std::error_code ec;
  if (!fs::exists(file, ec) && fs::is_directory(file.string() + kProjectSuffix, ec)) file += kProjectSuffix;
  if (fs::is_directory(file, ec)) file /= kProjectFileName;
  if (!fs::exists(file, ec)) throw core::Error(file.string(), "", "no such project file");
  Project p;
  p.folder_ = fs::weakly_canonical(file.parent_path()).string();
  if (access == Access::ReadWrite) {
    p.lock_ = ProjectLock::acquire(p.folder_);
    // A writer killed mid-save leaves its temporary file; holding the lock, we are the only
    // writer, so any such file is stale.
    for (const auto& e : fs::directory_iterator(p.folder_, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("project.tmp-", 0) == 0) fs::remove(e.path(), ec);
    }
  }
  const std::string text = core::readFile(file.string());
  p.opened_version_ = ProjectJson::read(p, text, file.string());
  if (p.opened_version_ == 1) p.migrateFromVersion1();
  for (RunRecord& r : p.runs_)
    if (r.status == RunStatus::Running) {
      r.status = RunStatus::Interrupted;
      r.error = "the program that ran it stopped before the run finished";
      p.modified_ = true;
    }
  if (p.opened_version_ < kProjectFormatVersion && access == Access::ReadWrite) {
    // Keep the file as the older Adit wrote it, then write the current format.
    const std::string backup = p.folder_ + "/project.v" + std::to_string(p.opened_version_) + ".json";
    if (!fs::exists(backup, ec)) core::writeFileAtomic(backup, text);
    p.save();
  }
  return p;
}

void Project::migrateFromVersion1() {
  // Format 1 had neither hashes nor map versions: hash what is still there, and make the
  // map outputs of the runs that succeeded their maps' first versions, in run order.
  std::error_code ec;
  for (LogEntry& l : logs_)
    if (fs::is_regular_file(absolutePath(l.path), ec)) {
      l.size = fs::file_size(absolutePath(l.path), ec);
      l.sha256 = hashOf(absolutePath(l.path));
    }
  for (RunRecord& r : runs_) {
    for (RunInput& in : r.inputs)
      if (fs::exists(absolutePath(in.value), ec)) in.sha256 = hashOf(absolutePath(in.value));
    if (r.status != RunStatus::Succeeded) continue;
    for (const Artifact& a : listArtifacts(outputFolder(r)))
      r.outputs.push_back({storedPath(a.path), a.kind, hashOf(a.path)});
    const Step* step = findStep(r.step);
    for (const StepOutput& out : step ? step->outputs : std::vector<StepOutput>{}) {
      const std::string path = outputFolder(r) + "/" + out.file;
      if (out.map_operation != "mapping" || !fs::exists(path, ec)) continue;
      MapVersion v;
      v.operation = "mapping";
      v.path = storedPath(path);
      v.sha256 = hashOf(path);
      v.run = r.id;
      v.created = r.finished;
      addMapVersion(r.step + "-" + r.id, out.kind, std::move(v));
    }
  }
  modified_ = true;
}

void Project::save() {
  if (readOnly()) throw core::Error(file(), "", "was opened read-only; nothing was saved");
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

const LogEntry* Project::logWithHash(const std::string& sha256) const {
  for (const LogEntry& l : logs_)
    if (!sha256.empty() && l.sha256 == sha256) return &l;
  return nullptr;
}

bool Project::addLog(const std::string& path, bool copy) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw core::Error(path, "", "no such log file");
  std::string file = path;
  if (copy) {
    const fs::path target = fs::path(folder_) / "logs" / fs::path(path).filename();
    if (fs::exists(target, ec)) throw core::Error(target.string(), "", "exists already in the project; not copied");
    fs::create_directories(target.parent_path(), ec);
    core::writeViaTempPath(target.string(), [&](const std::string& tmp) {
      fs::copy_file(path, tmp, ec);
      if (ec) throw core::Error(path, "", "cannot be copied into the project: " + ec.message());
    });
    file = target.string();
  }
  if (hasLog(file)) return false;
  LogEntry e;
  e.path = storedPath(file);
  e.size = fs::file_size(file, ec);
  e.sha256 = hashOf(file);
  e.added = core::utcNow();
  logs_.push_back(std::move(e));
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

std::string Project::hashOf(const std::string& path) const {
  const auto fileHash = [this](const std::string& f) {
    struct stat st {};
    if (::stat(f.c_str(), &st) != 0) throw core::Error(f, "", "cannot be read (no such file)");
    const std::int64_t mtime = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    const std::string key = fs::absolute(f).lexically_normal().string();
    {
      std::lock_guard<std::mutex> lock(hashes_->mutex);
      const auto it = hashes_->files.find(key);
      if (it != hashes_->files.end() && it->second.size == static_cast<std::uint64_t>(st.st_size) &&
          it->second.mtime_ns == mtime)
        return it->second.hash;
    }
    const std::string h = core::sha256OfFile(f);
    std::lock_guard<std::mutex> lock(hashes_->mutex);
    hashes_->files[key] = {static_cast<std::uint64_t>(st.st_size), mtime, h};
    return h;
  };
  std::error_code ec;
  const std::vector<std::string> files = artifactFiles(path);
  if (!fs::is_directory(path, ec) && files.size() == 1) return fileHash(files.front());
  // Several files (a map and its image, a folder): the hash of "name hash" lines.
  const fs::path base = fs::is_directory(path, ec) ? fs::path(path) : fs::path(path).parent_path();
  std::string lines;
  for (const std::string& f : files)
    lines += fs::path(f).lexically_relative(base).generic_string() + " " + fileHash(f) + "\n";
  return core::sha256Hex(lines);
}

}  // namespace adit::project
