#include "app/report/report_figures.hpp"

#include <QApplication>
#include <cmath>
#include <filesystem>

#include "app/report/cloud_figures.hpp"
#include "app/report/plot_figures.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/report/run_series.hpp"

namespace adit::report {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// QCustomPlot draws with QWidgets: a process without a Qt application gets an offscreen one.
void ensureApplication() {
  if (QCoreApplication::instance()) return;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "adit";
  static char* argv[] = {name, nullptr};
  static QApplication app(argc, argv);
}

bool exists(const std::string& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

core::Trajectory trajectoryOrEmpty(const std::string& path) {
  return exists(path) ? io::readTrajectory(path) : core::Trajectory();
}

Polyline trajectoryLine(const core::Trajectory& t, const std::string& name) {
  Polyline l;
  l.name = name;
  for (const core::StampedPose& p : t.poses())
    l.points.emplace_back(p.pose.translation().x(), p.pose.translation().y());
  return l;
}

class Drawer {
 public:
  Drawer(const std::string& dir, FigureSet& out, bool views3d = true)
      : dir_(dir), out_(out), views3d_(views3d), display_(views3d && hasDisplay()) {}

  /// Runs one figure; a failure becomes a note, the report goes on.
  template <class F>
  void figure(const std::string& key, const std::string& file, const std::string& caption, F&& draw) {
    try {
      draw(dir_ + "/" + file);
      out_.figures.push_back({key, file, caption});
    } catch (const std::exception& e) {
      out_.notes.push_back("figure " + file + " was not drawn: " + e.what());
    }
  }

  void slam(const json& item) {
    const std::string task = item.at("task"), dir = item.at("folder");
    if (!exists(dir + "/map.pcd")) return;
    if (!display_) {
      noDisplay(task);
      return;
    }
    const core::PointCloud cloud = io::readPointCloud(dir + "/map.pcd");
    core::Trajectory t = trajectoryOrEmpty(dir + "/optimised.tum");
    if (t.empty()) t = trajectoryOrEmpty(dir + "/odometry.tum");
    figure("slam:" + task, task + "-top.png",
           "3D map of " + task +
               " from above, coloured by height; the roof (more than 1 m above the trajectory) "
               "left out so that floor and walls show; black: the loop-closed trajectory.",
           [&](const std::string& png) { renderCloudView(png, cloud, t, CloudView::Top, task + ": top view"); });
    figure("slam:" + task, task + "-side.png",
           "3D map of " + task + " from the side (looking along +y), coloured by height.",
           [&](const std::string& png) { renderCloudView(png, cloud, t, CloudView::Side, task + ": side view"); });
  }

  void grid(const json& item) {
    const std::string task = item.at("task"), dir = item.at("folder");
    figure("grid:" + task, task + ".png",
           "Grid map " + item.value("output", std::string()) +
               " with the trajectory it was built from (1 m across = 1 m up).",
           [&](const std::string& png) {
             const core::GridMap map = io::readGridMap(dir + "/map.yaml").map;
             std::vector<Polyline> lines;
             const core::Trajectory t = trajectoryOrEmpty(dir + "/trajectory.tum");
             if (!t.empty()) lines.push_back(trajectoryLine(t, "trajectory (flattened)"));
             plotGridMap(png, map, lines, task + ": " + item.value("output", std::string("grid map")));
           });
  }

  void localize(const json& item) {
    const std::string task = item.at("task"), dir = item.at("folder");
    if (exists(dir + "/covariance.csv"))
      figure("localize:" + task, task + "-std.png",
             "Standard deviation of the particle cloud over the replay: position (left axis) and heading (right axis); "
             "dashed lines are the events (red: delocalized).",
             [&](const std::string& png) {
               const LocalizationSeries series = readLocalizationSeries(dir);
               std::vector<Mark> marks;
               for (const auto& e : series.events) marks.push_back({e.t, e.kind, e.kind == "delocalized"});
               plotTimeSeries(png,
                              {{"position std [m]", series.t, series.position_std_m, false},
                               {"heading std [deg]", series.t, series.heading_std_deg, true}},
                              marks, "time since the first scan [s]", "position std [m]", "heading std [deg]",
                              task + ": localization uncertainty");
             });
    const json& n = item.at("localize");
    if (n.is_object() && n.contains("histograms"))
      figure("localize:" + task, task + "-histograms.png",
             "The room-and-pillar paper's histograms: time spent at each speed, position and heading standard "
             "deviation, and distance to the nearest wall.",
             [&](const std::string& png) {
               std::vector<Histogram> hs;
               for (const json& h : n.at("histograms"))
                 hs.push_back({h.at("quantity"), h.at("unit"), h.at("bin_start"), h.at("bin_width"),
                               h.at("seconds").get<std::vector<double>>()});
               plotHistograms(png, hs, task + ": histograms over the replay");
             });
  }

  void correct(const json& item) {
    const std::string task = item.at("task"), dir = item.at("folder");
    const json& a = item.value("accuracy", json());
    if (a.is_object() && !a.at("markers").empty())
      figure("correct:" + task, task + "-markers.png",
             "Distance to the true position at each marker: the odometry alone and after the correction; the dashed "
             "line is the 0.10 m target.",
             [&](const std::string& png) {
               std::vector<std::string> labels;
               std::vector<double> odo, cor;
               for (const json& m : a.at("markers")) {
                 labels.push_back(m.at("id"));
                 odo.push_back(m.at("odometry_m").is_number() ? m.at("odometry_m").get<double>() : 0.0);
                 cor.push_back(m.at("corrected_m"));
               }
               plotGroupedBars(png, labels, {{"odometry only", odo}, {"corrected", cor}}, "error [m]",
                               task + ": error at the markers", 0.10, "target 0.10 m");
             });
    const std::string map = item.value("map", std::string());
    if (display_ && exists(map) && exists(dir + "/corrected.tum")) {
      const core::PointCloud cloud = io::readPointCloud(map);
      const core::Trajectory t = io::readTrajectory(dir + "/corrected.tum");
      figure("correct:" + task, task + "-top.png",
             "The prior map from above (roof left out), coloured by height, with the corrected trajectory (black).",
             [&](const std::string& png) {
               renderCloudView(png, cropTo(cloud, t, 15.0), t, CloudView::Top, task + ": top view");
             });
    } else if (!display_) {
      noDisplay(task);
    }
  }

  void merge(const json& item) {
    const std::string task = item.at("task"), dir = item.at("folder");
    figure("merge:" + task, task + ".png",
           "The merged map " + item.value("output", std::string()) +
               " with the regions the update changed outlined (dashed), as in the room-and-pillar paper's figures.",
           [&](const std::string& png) {
             const core::GridMap map = io::readGridMap(dir + "/map.yaml").map;
             std::vector<Polyline> lines;
             const json d = json::parse(core::readFile(dir + "/diff.json"));
             int i = 0;
             for (const json& r : d.at("diff").at("regions")) {
               Polyline l;
               l.dashed = true, l.closed = true;
               l.name = i++ == 0 ? "changed regions" : "";
               for (const json& p : r.at("polygon"))
                 l.points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
               lines.push_back(l);
             }
             plotGridMap(png, map, lines, task + ": merged map and changed regions");
           });
  }

 private:
  /// The part of a long map near the trajectory (a 1000 m survey seen whole shows nothing).
  static core::PointCloud cropTo(const core::PointCloud& c, const core::Trajectory& t, double margin) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e18), hi = -lo;
    for (const core::StampedPose& p : t.poses())
      lo = lo.cwiseMin(p.pose.translation()), hi = hi.cwiseMax(p.pose.translation());
    core::PointCloud out;
    for (const Eigen::Vector3f& p : c.points)
      if (p.x() >= lo.x() - margin && p.x() <= hi.x() + margin && p.y() >= lo.y() - margin && p.y() <= hi.y() + margin)
        out.points.push_back(p);
    return out;
  }

  void noDisplay(const std::string& task) {
    if (!views3d_) return;  // not asked for
    out_.notes.push_back("3D views of " + task +
                         " were not drawn: VTK needs an X display (run adit under xvfb-run on a machine without one)");
  }

  std::string dir_;
  FigureSet& out_;
  bool views3d_;
  bool display_;
};

}  // namespace

FigureSet drawRunFigures(const std::string& section, const json& item, const std::string& dir, bool views3d) {
  ensureApplication();
  FigureSet out;
  Drawer d(dir, out, views3d);
  try {
    if (section == "slam") d.slam(item);
    if (section == "grids") d.grid(item);
    if (section == "localization") d.localize(item);
    if (section == "corrections") d.correct(item);
    if (section == "merges") d.merge(item);
  } catch (const std::exception& e) {
    out.notes.push_back("figures of " + item.value("task", std::string("?")) + " were not drawn: " + e.what());
  }
  return out;
}

FigureSet drawReportFigures(const json& report, const std::string& dir) {
  ensureApplication();
  FigureSet out;
  Drawer d(dir, out);
  // Reading a task's files may fail (a cloud that cannot be read): a note, and on to the next.
  const auto each = [&](const char* key, void (Drawer::*draw)(const json&)) {
    for (const json& item : report.at(key)) {
      try {
        (d.*draw)(item);
      } catch (const std::exception& e) {
        out.notes.push_back("figures of " + item.value("task", std::string("?")) + " were not drawn: " + e.what());
      }
    }
  };
  each("slam", &Drawer::slam);
  each("grids", &Drawer::grid);
  each("localization", &Drawer::localize);
  each("corrections", &Drawer::correct);
  each("merges", &Drawer::merge);
  return out;
}

}  // namespace adit::report
