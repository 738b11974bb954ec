#include "engine/report/localization_replay.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/run_folder.hpp"
#include "engine/io/trajectory_file.hpp"

namespace fs = std::filesystem;

namespace adit::report {
namespace {

/// The last element whose time is at or before t (nullptr when none).
template <class T, class TimeOf>
const T* lastAtOrBefore(const std::vector<T>& v, double t, TimeOf timeOf) {
  const auto it = std::upper_bound(v.begin(), v.end(), t, [&](double x, const T& e) { return x < timeOf(e); });
  return it == v.begin() ? nullptr : &*(it - 1);
}

}  // namespace

Ellipse covarianceEllipse(const Eigen::Matrix2d& cov, double probability) {
  // For two degrees of freedom the chi-square quantile has a closed form.
  const double k2 = -2.0 * std::log(1.0 - std::clamp(probability, 0.0, 0.999999));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (cov + cov.transpose()));
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(0.0);  // ascending
  const Eigen::Vector2d major = es.eigenvectors().col(1);
  return {std::sqrt(k2 * ev(1)), std::sqrt(k2 * ev(0)), std::atan2(major.y(), major.x())};
}

LocalizationReplay LocalizationReplay::load(const std::string& folder, const std::string& map,
                                            const std::string& truth) {
  LocalizationReplay r;
  const std::string csv = folder + "/covariance.csv";
  // One pass over the file: the numbers and the state of every scan.
  std::size_t line = 1;
  double t0 = NAN;
  forEachCsvRow(csv, {"time", "x", "y", "yaw_deg", "std_x", "std_y", "std_yaw_deg", "cov_xy", "particles", "state"},
                [&](const std::vector<std::string>& c) {
                  ++line;
                  const double time = csvNumber(c[0]);
                  if (r.rows_.empty()) t0 = time;
                  ReplayRow row;
                  row.t = time - t0;
                  if (!std::isfinite(row.t) || (!r.rows_.empty() && row.t < r.rows_.back().t))
                    throw core::Error(csv, "line " + std::to_string(line), "the time is missing or goes back");
                  row.pose = core::Pose2(csvNumber(c[1]), csvNumber(c[2]), csvNumber(c[3]) * core::kRadPerDeg);
                  const double sx = csvNumber(c[4]), sy = csvNumber(c[5]), sxy = csvNumber(c[7]);
                  row.cov_xy << sx * sx, sxy, sxy, sy * sy;
                  row.std_yaw_deg = csvNumber(c[6]);
                  const double n = csvNumber(c[8]);
                  row.particles = std::isfinite(n) && n > 0 ? static_cast<std::size_t>(n) : 0;
                  row.state = c[9];
                  r.rows_.push_back(row);
                });
  if (r.rows_.empty()) throw core::Error(csv, "", "has no rows: the run localized no scan");
  r.first_ = core::Stamp::fromSeconds(t0);
  r.events_ = readLocalizationEvents(folder, t0);

  const std::string jsonPath = folder + "/localize.json";
  nlohmann::json inputs, frames;
  try {
    const nlohmann::json j = nlohmann::json::parse(core::readFile(jsonPath));
    inputs = j.at("inputs"), frames = j.at("frames");
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(jsonPath, "inputs", std::string("could not be read: ") + e.what());
  }
  r.map_ = !map.empty() ? map : inputs.value("map", std::string());
  // Only the truth the run itself was given: it is the one its accuracy is measured against,
  // so it is in the map's frame as far as the run is concerned.
  const std::string given = !truth.empty() ? truth : inputs.value("truth", std::string());
  if (!given.empty()) {
    r.truth_path_ = io::truthTrajectoryFor(given, frames.value("body", std::string()), "(the replay's ground truth)");
    r.truth_ = io::readTrajectory(r.truth_path_);
  } else {
    r.note_ = "the run was given no ground truth (input 'truth')";
  }
  std::error_code ec;
  if (fs::exists(folder + "/replay.bin", ec)) {
    r.frames_ = amcl::readReplay(folder + "/replay.bin");
  } else {
    const std::string why = "the run recorded no particles (replay.bin: replay.rate_hz was 0, or an older run)";
    r.note_ = r.note_.empty() ? why : r.note_ + "; " + why;
  }
  return r;
}

double LocalizationReplay::frameTime(const amcl::ReplayFrame& f) const { return (f.stamp - first_).seconds(); }

LocalizationReplay::At LocalizationReplay::at(double t) const {
  At a;
  a.row = lastAtOrBefore(rows_, t, [](const ReplayRow& r) { return r.t; });
  a.frame = lastAtOrBefore(frames_, t, [this](const amcl::ReplayFrame& f) { return frameTime(f); });
  if (!truth_.empty())
    if (const auto p = truth_.at(first_ + core::Duration::fromSeconds(t))) a.truth = core::toPose2(*p);
  for (const auto& e : events_)
    if (e.t <= t) a.events.push_back(&e);
  return a;
}

}  // namespace adit::report
