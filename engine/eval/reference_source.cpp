#include "engine/eval/reference_source.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::eval {

ReferenceSource resolveReference(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return {path, ""};
  const std::string manifest = (fs::path(path) / "manifest.json").string();
  if (!fs::exists(manifest, ec))
    throw core::Error(path, "", "is a folder without manifest.json (not a simulator run folder)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(core::readFile(manifest));
  } catch (const nlohmann::json::exception& e) {  // syntax, or a number no double holds
    throw core::Error(manifest, "", std::string("is not valid JSON: ") + e.what());
  }
  ReferenceSource out;
  const auto gt = j.is_object() && j.contains("ground_truth") ? j["ground_truth"] : nlohmann::json();
  if (gt.is_object() && gt.contains("files") && gt["files"].is_array())
    for (const auto& f : gt["files"])
      if (f.is_string() && fs::exists(fs::path(path) / f.get<std::string>(), ec)) {
        out.trajectory = (fs::path(path) / f.get<std::string>()).string();
        break;
      }
  if (out.trajectory.empty())
    for (const char* f : {"truth_base_link.tum", "truth_front_body.tum"})
      if (fs::exists(fs::path(path) / f, ec)) {
        out.trajectory = (fs::path(path) / f).string();
        break;
      }
  if (out.trajectory.empty())
    throw core::Error(manifest, "ground_truth", "names no ground-truth trajectory that exists in " + path);
  if (j.contains("markers") && j["markers"].is_array() && !j["markers"].empty()) out.markers = manifest;
  return out;
}

std::string resolveEstimate(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return path;
  for (const char* f : {"optimised.tum", "odometry.tum"})
    if (fs::exists(fs::path(path) / f, ec)) return (fs::path(path) / f).string();
  throw core::Error(path, "", "is a folder without optimised.tum or odometry.tum (not an `adit slam` output folder)");
}

}  // namespace adit::eval
