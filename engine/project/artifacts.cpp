#include "engine/project/artifacts.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace adit::project {
namespace fs = std::filesystem;
namespace {

std::string lowerExtension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

ArtifactKind yamlKind(const fs::path& p) {
  try {
    const YAML::Node n = YAML::LoadFile(p.string());
    if (!n.IsMap()) return ArtifactKind::Other;
    if (n["image"]) return ArtifactKind::GridMap;
    if (n["name"] && (n["world"] || n["vehicle"])) return ArtifactKind::Scenario;
    return ArtifactKind::Other;
  } catch (const YAML::Exception&) {
    // Unreadable or broken YAML: opening it as a map gives the reader's message with its line.
    return ArtifactKind::GridMap;
  }
}

}  // namespace

const char* toString(ArtifactKind k) {
  switch (k) {
    case ArtifactKind::Log: return "log";
    case ArtifactKind::Cloud: return "cloud";
    case ArtifactKind::GridMap: return "grid_map";
    case ArtifactKind::Trajectory: return "trajectory";
    case ArtifactKind::Scenario: return "scenario";
    case ArtifactKind::Manifest: return "manifest";
    case ArtifactKind::Project: return "project";
    case ArtifactKind::RunFolder: return "run_folder";
    case ArtifactKind::Bundle: return "bundle";
    case ArtifactKind::Other: break;
  }
  return "other";
}

ArtifactKind artifactKindNamed(const std::string& name) {
  for (ArtifactKind k :
       {ArtifactKind::Log, ArtifactKind::Cloud, ArtifactKind::GridMap, ArtifactKind::Trajectory, ArtifactKind::Scenario,
        ArtifactKind::Manifest, ArtifactKind::Project, ArtifactKind::RunFolder, ArtifactKind::Bundle})
    if (name == toString(k)) return k;
  return ArtifactKind::Other;
}

ArtifactKind artifactKindOf(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    if (fs::exists(p / "project.json", ec)) return ArtifactKind::Project;
    if (fs::exists(p / "manifest.json", ec)) return ArtifactKind::RunFolder;
    return ArtifactKind::Other;
  }
  const std::string ext = lowerExtension(p);
  if (ext == ".bag") return ArtifactKind::Log;
  if (ext == ".pcd" || ext == ".ply") return ArtifactKind::Cloud;
  if (ext == ".tum" || ext == ".kitti") return ArtifactKind::Trajectory;
  if (ext == ".aditbundle") return ArtifactKind::Bundle;
  if (p.filename() == "project.json") return ArtifactKind::Project;
  if (p.filename() == "manifest.json") return ArtifactKind::Manifest;
  if (ext == ".yaml" || ext == ".yml") return yamlKind(p);
  return ArtifactKind::Other;
}

std::vector<Artifact> listArtifacts(const std::string& folder) {
  std::vector<Artifact> out;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return out;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const fs::path& p = entry.path();
    const std::string name = p.filename().string();
    const std::string ext = lowerExtension(p);
    if (name.empty() || name[0] == '.' || ext == ".lock" || ext == ".tmp" || name.find(".tmp") != std::string::npos)
      continue;
    if (ext == ".pgm" || ext == ".png") {
      // A map's image: listed through its YAML.
      fs::path yaml = p;
      if (fs::exists(yaml.replace_extension(".yaml"), ec) || fs::exists(yaml.replace_extension(".yml"), ec)) continue;
    }
    out.push_back({p.string(), artifactKindOf(p.string())});
  }
  std::sort(out.begin(), out.end(), [](const Artifact& a, const Artifact& b) { return a.path < b.path; });
  return out;
}

std::vector<std::string> artifactFiles(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<std::string> files;
    // A cache Adit writes next to a file it read (the correction's MAP.adit-index) is derived
    // from that file: not content, or a folder read once would change by being read.
    for (const auto& e : fs::recursive_directory_iterator(path, ec))
      if (e.is_regular_file(ec) && e.path().extension() != ".adit-index") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
  }
  const std::string ext = lowerExtension(path);
  if (ext == ".yaml" || ext == ".yml") {
    try {
      const YAML::Node n = YAML::LoadFile(path);
      if (n.IsMap() && n["image"] && n["image"].IsScalar()) {
        fs::path image(n["image"].as<std::string>());
        if (image.is_relative()) image = fs::path(path).parent_path() / image;
        if (fs::is_regular_file(image, ec)) return {path, image.string()};
      }
    } catch (const YAML::Exception&) {
      // Not a map we can read: its own bytes are its content.
    }
  }
  return {path};
}

}  // namespace adit::project
