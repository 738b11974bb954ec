#include "engine/project/provenance.hpp"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"

namespace adit::project {
namespace fs = std::filesystem;
namespace {

ProvenanceNode nodeOf(const Project& p, const std::string& absPath, const std::string& sha, int depth) {
  ProvenanceNode n;
  n.artifact = p.storedPath(absPath);
  std::error_code ec;
  n.sha256 = !sha.empty() ? sha : fs::exists(absPath, ec) ? p.hashOf(absPath) : "";
  // A run folder given as an input (a simulator run as ground truth) is a run's output
  // folder; a file is one of its outputs.
  const RunRecord* producer = nullptr;
  for (const RunRecord& r : p.runs())
    if (r.status == RunStatus::Succeeded && p.storedPath(p.outputFolder(r)) == n.artifact) producer = &r;
  if (!producer) producer = p.producerOf(absPath, n.sha256);
  n.is_log = p.logWithHash(n.sha256) != nullptr || (p.hasLog(absPath) && !n.sha256.empty());
  if (!producer) {
    n.external = !n.is_log;
    return n;
  }
  n.run = producer->id;
  n.step = producer->step;
  if (depth > 64) return n;  // a cycle can only come from a hand-edited project.json
  for (const RunInput& in : producer->inputs) {
    ProvenanceNode child;
    if (in.sha256.empty() && !fs::exists(p.absolutePath(in.value), ec)) {
      child.artifact = in.value;
      child.is_value = true;
    } else {
      child = nodeOf(p, p.absolutePath(in.value), in.sha256, depth + 1);
    }
    child.input = in.name;
    n.inputs.push_back(std::move(child));
  }
  return n;
}

void collectLogs(const ProvenanceNode& n, std::vector<std::string>& out) {
  if (n.is_log && std::find(out.begin(), out.end(), n.sha256) == out.end()) out.push_back(n.sha256);
  for (const ProvenanceNode& c : n.inputs) collectLogs(c, out);
}

void appendText(const ProvenanceNode& n, int depth, std::string& out) {
  out += std::string(static_cast<std::size_t>(2 * depth), ' ');
  if (!n.input.empty()) out += n.input + ": ";
  out += n.artifact;
  if (n.is_value) {
    out += " (value)\n";
    return;
  }
  if (!n.sha256.empty()) out += "  sha256 " + n.sha256.substr(0, 16);
  if (n.is_log) out += "  [log]";
  if (!n.run.empty()) out += "  <- run " + n.run + " (" + n.step + ")";
  if (n.external) out += "  [from outside the project]";
  out += "\n";
  for (const ProvenanceNode& c : n.inputs) appendText(c, depth + 1, out);
}

nlohmann::json toJson(const ProvenanceNode& n) {
  nlohmann::json j = {{"artifact", n.artifact}, {"sha256", n.sha256}, {"input", n.input},    {"run", n.run},
                      {"step", n.step},         {"log", n.is_log},    {"value", n.is_value}, {"external", n.external}};
  j["inputs"] = nlohmann::json::array();
  for (const ProvenanceNode& c : n.inputs) j["inputs"].push_back(toJson(c));
  return j;
}

}  // namespace

ProvenanceNode provenanceOf(const Project& project, const std::string& artifact) {
  std::string path = artifact;
  const auto at = artifact.find('@');
  std::error_code ec;
  if (at != std::string::npos && !fs::exists(artifact, ec)) {
    const std::string id = artifact.substr(0, at), vid = artifact.substr(at + 1);
    const MapRecord* m = project.map(id);
    if (!m) throw core::Error(project.file(), "map '" + id + "'", "no such map in the project");
    const MapVersion* v = m->version(vid);
    if (!v) throw core::Error(project.file(), "map '" + id + "'", "has no version " + vid);
    ProvenanceNode n = nodeOf(project, project.absolutePath(v->path), v->sha256, 0);
    n.artifact = artifact + " (" + v->operation + ", " + v->path + ")";
    return n;
  }
  if (!fs::exists(path, ec)) path = project.absolutePath(artifact);
  if (!fs::exists(path, ec)) throw core::Error(artifact, "", "no such file in the project or outside it");
  ProvenanceNode n = nodeOf(project, fs::absolute(path).lexically_normal().string(), "", 0);
  if (n.external)
    throw core::Error(artifact, "", "was neither written by a run of " + project.name() + " nor is a log of it");
  return n;
}

std::vector<std::string> logHashesOf(const ProvenanceNode& node) {
  std::vector<std::string> out;
  collectLogs(node, out);
  return out;
}

std::string provenanceText(const ProvenanceNode& node) {
  std::string out;
  appendText(node, 0, out);
  return out;
}

std::string provenanceJson(const ProvenanceNode& node) { return toJson(node).dump(2) + "\n"; }

}  // namespace adit::project
