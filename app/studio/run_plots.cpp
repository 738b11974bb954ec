#include "app/studio/run_plots.hpp"

#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/report/run_series.hpp"

namespace adit::studio {
namespace {
using nlohmann::json;
using widgets::Plot;
using widgets::PlotMark;
using widgets::PlotSeries;

json readJson(const QString& path) { return json::parse(core::readFile(path.toStdString())); }

void localizePlots(const QString& dir, RunPlots& out) {
  const report::LocalizationSeries series = report::readLocalizationSeries(dir.toStdString());
  if (series.t.empty()) return;
  PlotSeries pos{QObject::tr("position std [m]"), series.t, series.position_std_m};
  PlotSeries yaw{QObject::tr("heading std [deg]"), series.t, series.heading_std_deg, true};
  PlotSeries agree{QObject::tr("scan agreement with the map"), series.t, series.agreement};
  std::vector<PlotMark> marks;
  for (const auto& e : series.events) marks.push_back({e.t, QString::fromStdString(e.kind), e.kind == "delocalized"});
  const QString t = QObject::tr("time since the first scan [s]");
  out.plots.push_back({QObject::tr("Localization: standard deviation over time, events"),
                       t,
                       QObject::tr("position std [m]"),
                       QObject::tr("heading std [deg]"),
                       {pos, yaw},
                       marks});
  out.plots.push_back({QObject::tr("Localization: the scan's agreement with the map"),
                       t,
                       QObject::tr("share of beams"),
                       QString(),
                       {agree},
                       marks});
  if (!QFileInfo::exists(dir + "/localize.json")) return;
  const json report = readJson(dir + "/localize.json");  // kept: the loop below reads into it
  for (const json& h : report.at("histograms")) {
    PlotSeries bars{QObject::tr("time [s]"), {}, {}};
    bars.bars = true;
    bars.bar_width = h.at("bin_width");
    const auto seconds = h.at("seconds").get<std::vector<double>>();
    for (std::size_t b = 0; b < seconds.size(); ++b)
      bars.x.push_back(h.at("bin_start").get<double>() + bars.bar_width * (b + 0.5)), bars.y.push_back(seconds[b]);
    const QString q = QString::fromStdString(h.at("quantity").get<std::string>());
    const QString unit = QString::fromStdString(h.at("unit").get<std::string>());
    out.plots.push_back({QObject::tr("Histogram: %1").arg(q),
                         QString("%1 [%2]").arg(q, unit),
                         QObject::tr("time [s]"),
                         QString(),
                         {bars},
                         {}});
  }
}

void slamPlots(const QString& dir, RunPlots& out) {
  const auto c =
      report::readCsvColumns((dir + "/scans.csv").toStdString(), {"stamp", "time_ms", "used_points", "degenerate"});
  if (c[0].empty()) return;
  PlotSeries time{QObject::tr("time per scan [ms]"), {}, {}}, used{QObject::tr("points used"), {}, {}, true};
  std::vector<PlotMark> marks;
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    const double t = c[0][i] - c[0].front();
    time.x.push_back(t), time.y.push_back(c[1][i]);
    used.x.push_back(t), used.y.push_back(c[2][i]);
    if (c[3][i] > 0) marks.push_back({t, QObject::tr("degenerate"), false});
  }
  out.plots.push_back({QObject::tr("LIO: time and points per scan"),
                       QObject::tr("time since the first scan [s]"),
                       QObject::tr("time per scan [ms]"),
                       QObject::tr("points used"),
                       {time, used},
                       marks});
}

void correctPlots(const QString& dir, RunPlots& out) {
  const json j = readJson(dir + "/corrections.json");
  PlotSeries accepted{QObject::tr("accepted: jump [m]"), {}, {}}, rejected{QObject::tr("rejected: jump [m]"), {}, {}};
  accepted.points = rejected.points = true;
  PlotSeries compute{QObject::tr("compute time [ms]"), {}, {}, true};
  double t0 = NAN;
  for (const json& e : j.at("events")) {
    const double t = e.at("time").get<double>();
    if (std::isnan(t0)) t0 = t;
    PlotSeries& s = e.value("accepted", false) ? accepted : rejected;
    s.x.push_back(t - t0), s.y.push_back(e.value("jump_m", 0.0));
    compute.x.push_back(t - t0), compute.y.push_back(e.value("compute_ms", 0.0));
  }
  out.plots.push_back({QObject::tr("Correction: each correction's jump, accepted and rejected"),
                       QObject::tr("time since the first correction [s]"),
                       QObject::tr("jump of the pose [m]"),
                       QObject::tr("compute time [ms]"),
                       {accepted, rejected, compute},
                       {}});
}

void evalPlots(const QString& dir, RunPlots& out) {
  const json j = readJson(dir + "/eval.json");
  if (!j.contains("per_pose")) {
    out.note = QObject::tr("Trajectory error over time needs the per-pose errors: run eval with per_pose: true.");
    return;
  }
  const json& p = j["per_pose"];
  const auto stamps = p.at("stamps").get<std::vector<double>>();
  const auto ape = p.at("ape_translation_m").get<std::vector<double>>();
  const auto rot = p.at("ape_rotation_deg").get<std::vector<double>>();
  if (stamps.empty()) return;
  PlotSeries e{QObject::tr("APE translation [m]"), {}, {}}, r{QObject::tr("APE rotation [deg]"), {}, {}, true};
  for (std::size_t i = 0; i < stamps.size() && i < ape.size(); ++i) {
    e.x.push_back(stamps[i] - stamps.front()), e.y.push_back(ape[i]);
    if (i < rot.size()) r.x.push_back(stamps[i] - stamps.front()), r.y.push_back(rot[i]);
  }
  out.plots.push_back({QObject::tr("Trajectory error over time"),
                       QObject::tr("time [s]"),
                       QObject::tr("error [m]"),
                       QObject::tr("error [deg]"),
                       {e, r},
                       {}});
  // Over distance: travelled along the reference up to each pose.
  const std::string ref = j.at("reference").value("file", std::string());
  if (ref.empty() || !QFileInfo::exists(QString::fromStdString(ref))) return;
  const core::Trajectory t = io::readTrajectory(ref);
  std::vector<double> times, dist;
  double d = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0) d += (t[i].pose.translation() - t[i - 1].pose.translation()).norm();
    times.push_back(t[i].stamp.seconds()), dist.push_back(d);
  }
  PlotSeries byDistance{QObject::tr("APE translation [m]"), {}, {}};
  for (std::size_t i = 0; i < stamps.size() && i < ape.size(); ++i) {
    const auto it = std::lower_bound(times.begin(), times.end(), stamps[i]);
    if (it == times.end()) break;
    byDistance.x.push_back(dist[static_cast<std::size_t>(it - times.begin())]), byDistance.y.push_back(ape[i]);
  }
  out.plots.push_back({QObject::tr("Trajectory error over distance"),
                       QObject::tr("distance along the reference [m]"),
                       QObject::tr("error [m]"),
                       QString(),
                       {byDistance},
                       {}});
}

}  // namespace

RunPlots runPlots(const std::string& step, const QString& folder) {
  RunPlots out;
  try {
    if (step == "localize") localizePlots(folder, out);
    if (step == "slam") slamPlots(folder, out);
    if (step == "correct") correctPlots(folder, out);
    if (step == "eval") evalPlots(folder, out);
  } catch (const std::exception& e) {
    out.note = QObject::tr("Some plots could not be drawn: %1").arg(QString::fromUtf8(e.what()));
  }
  if (out.plots.empty() && out.note.isEmpty())
    out.note = QObject::tr("This step has no plots (the Results tab has its numbers).");
  return out;
}

}  // namespace adit::studio
