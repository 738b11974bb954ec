#include "engine/project/frames.hpp"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <queue>
#include <set>

#include "engine/core/atomic_file.hpp"
#include "engine/project/project.hpp"

namespace fs = std::filesystem;

namespace adit::project {
namespace {

constexpr int kMaxDepth = 16;  // runs built on runs built on runs ...

bool isSimulatorFolder(const fs::path& dir) {
  std::error_code ec;
  const fs::path manifest = dir / "manifest.json";
  if (!fs::is_regular_file(manifest, ec)) return false;
  try {
    const auto j = nlohmann::json::parse(core::readFile(manifest.string()));
    return j.value("format", std::string()).rfind("adit-simulation-manifest", 0) == 0;
  } catch (const std::exception&) {
    return false;
  }
}

std::string normal(const std::string& p) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(p), ec);
  return (ec ? fs::path(p) : a).lexically_normal().string();
}

/// True when the normalised `path` is the normalised `folder` or inside it.
bool inside(const std::string& p, const std::string& f) {
  return p == f || (p.size() > f.size() && p.compare(0, f.size(), f) == 0 && p[f.size()] == '/');
}

std::optional<nlohmann::json> readJson(const std::string& path) {
  try {
    return nlohmann::json::parse(core::readFile(path));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

FrameBook::FrameBook(const Project* project) : project_(project) {
  if (!project_) return;
  // The run folders, normalised once (each file's frame is looked up among them).
  for (const RunRecord& r : project_->runs())
    if (!r.output.empty()) run_folders_.push_back({normal(project_->outputFolder(r)), r.id});
  for (const RunRecord& r : project_->runs()) {
    if (r.status != RunStatus::Succeeded) continue;
    const std::string out = project_->outputFolder(r);
    const auto path = [&](const char* input) {
      const RunInput* in = r.input(input);
      return in && !in->value.empty() ? project_->absolutePath(in->value) : std::string();
    };
    if (r.step == "eval") {
      const auto j = readJson(out + "/eval.json");
      if (!j || !j->contains("alignment") || path("est").empty() || path("ref").empty()) continue;
      try {
        const auto& a = j->at("alignment");
        if (std::abs(a.value("scale", 1.0) - 1.0) > 1e-9) continue;  // a similarity is not a frame change
        core::Pose3 T = core::Pose3::Identity();
        for (int i = 0; i < 3; ++i) {
          for (int k = 0; k < 3; ++k) T.linear()(i, k) = a.at("rotation").at(i).at(k).get<double>();
          T.translation()(i) = a.at("translation").at(i).get<double>();
        }
        links_.push_back({frameOfPath(path("est"), 0), frameOfPath(path("ref"), 0), T,
                          "eval run " + r.id + " (" + a.value("mode", std::string("?")) + " alignment)"});
      } catch (const nlohmann::json::exception&) {
      }
    } else if (r.step == "grid" && !path("align-to").empty() && !path("trajectory").empty()) {
      const auto j = readJson(out + "/grid.json");
      if (!j || !j->contains("alignment") || !j->at("alignment").is_object()) continue;
      const auto& a = j->at("alignment");
      const core::Pose2 A(a.value("x", 0.0), a.value("y", 0.0), a.value("yaw", 0.0));
      links_.push_back({frameOfPath(path("trajectory"), 0), frameOfPath(path("align-to"), 0), core::toPose3(A),
                        "grid run " + r.id + " (planar alignment to the truth)"});
    }
  }
}

std::string FrameBook::frameOf(const std::string& path) const { return frameOfPath(path, 0); }

std::string FrameBook::frameOfPath(const std::string& path, int depth) const {
  if (project_ && depth < kMaxDepth) {
    const std::string p = normal(path);
    for (const auto& [folder, run] : run_folders_)
      if (inside(p, folder)) return frameOfRunOutput(run, depth + 1);
  }
  std::error_code ec;
  const fs::path p = fs::absolute(path);
  const fs::path dir = fs::is_directory(p, ec) ? p : p.parent_path();
  if (isSimulatorFolder(dir)) return "world";
  return "folder:" + normal(dir.string());
}

std::string FrameBook::frameOfRunOutput(const std::string& runId, int depth) const {
  const RunRecord* r = project_->run(runId);
  const auto from = [&](const char* input) -> std::string {
    const RunInput* in = r->input(input);
    if (!in || in->value.empty()) return "run:" + runId;  // its own, unknown
    return frameOfPath(project_->absolutePath(in->value), depth);
  };
  if (r->step == "slam") return "slam:" + runId;
  if (r->step == "simulate") return "world";
  if (r->step == "grid") return r->input("align-to") ? from("align-to") : from("trajectory");
  if (r->step == "correct") return from("map");
  if (r->step == "localize") return r->input("map") ? from("map") : "run:" + runId;  // a bundle's map
  if (r->step == "merge") return from("base");
  if (r->step == "edit") return from("map");
  return "run:" + runId;
}

std::optional<core::Pose3> FrameBook::transform(const std::string& a, const std::string& b, std::string* how) const {
  if (a == b) {
    if (how) *how = "same frame";
    return core::Pose3::Identity();
  }
  // Breadth first over the links, each usable both ways.
  std::map<std::string, std::pair<core::Pose3, std::string>> reached{{a, {core::Pose3::Identity(), ""}}};
  std::queue<std::string> frontier;
  frontier.push(a);
  while (!frontier.empty()) {
    const std::string f = frontier.front();
    frontier.pop();
    const auto [f_T_a, via] = reached.at(f);
    for (const FrameLink& l : links_) {
      const bool forward = l.from == f, backward = l.to == f;
      if (!forward && !backward) continue;
      const std::string g = forward ? l.to : l.from;
      if (reached.count(g)) continue;
      const core::Pose3 g_T_f = forward ? l.to_T_from : l.to_T_from.inverse();
      reached[g] = {g_T_f * f_T_a, via.empty() ? l.source : via + ", " + l.source};
      if (g == b) {
        if (how) *how = reached[g].second;
        return reached[g].first;
      }
      frontier.push(g);
    }
  }
  return std::nullopt;
}

std::string FrameBook::describe(const std::string& frame) {
  if (frame == "world") return "the simulator's world";
  if (frame.rfind("slam:", 0) == 0) return "the SLAM map of run " + frame.substr(5);
  if (frame.rfind("run:", 0) == 0) return "the frame of run " + frame.substr(4);
  if (frame.rfind("folder:", 0) == 0) return "the frame of folder " + frame.substr(7);
  return frame;
}

}  // namespace adit::project
