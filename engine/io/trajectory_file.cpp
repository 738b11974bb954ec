#include "engine/io/trajectory_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/text_lines.hpp"

namespace adit::io {
namespace {

constexpr double kUnitTolerance = 1e-3;
constexpr const char* kTumColumns[] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};

// Messages print numbers with 6 significant digits; files use text::formatDouble(v) (exact).
std::string lineRecord(int n) { return "line " + std::to_string(n); }

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// The number in `field` or an Error naming the file, the line and the column.
double number(const std::string& path, int line, std::string_view field, const std::string& column) {
  const auto v = text::parseDouble(field);
  if (!v) throw core::Error(path, lineRecord(line), column + ": '" + std::string(field) + "' is not a number");
  if (!std::isfinite(*v))
    throw core::Error(path, lineRecord(line), column + ": non-finite value '" + std::string(field) + "'");
  return *v;
}

void checkIncreasing(const std::string& path, int line, const std::vector<core::StampedPose>& poses,
                     core::Stamp stamp) {
  if (!poses.empty() && !(poses.back().stamp < stamp))
    throw core::Error(path, lineRecord(line),
                      "timestamp " + core::formatSeconds(stamp) + " is not after the previous one (" +
                          core::formatSeconds(poses.back().stamp) + "); stamps must be strictly increasing");
}

// Number of fields on the first data line; nullopt if the text has none.
std::optional<std::size_t> firstDataLineColumns(const std::string& text) {
  std::optional<std::size_t> columns;
  text::forEachDataLine(text, [&](int, const std::vector<std::string_view>& fields) {
    if (!columns) columns = fields.size();
  });
  return columns;
}

std::string num(double v) { return text::formatDouble(v, 6); }
std::string exact(double v) { return text::formatDouble(v); }

}  // namespace

TrajectoryFormat trajectoryFormatOf(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".tum") return TrajectoryFormat::Tum;
  if (ext == ".kitti") return TrajectoryFormat::Kitti;
  if (ext == ".txt") {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return TrajectoryFormat::Tum;
    return firstDataLineColumns(core::readFile(path)) == std::optional<std::size_t>(12) ? TrajectoryFormat::Kitti
                                                                                        : TrajectoryFormat::Tum;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw core::Error(path, "",
                      "cannot tell the trajectory format: extension '" + ext +
                          "' is neither .tum, .txt nor .kitti and there is no file to look into");
  const auto columns = firstDataLineColumns(core::readFile(path));
  if (!columns) throw core::Error(path, "", "cannot tell the trajectory format: the file has no data lines");
  if (*columns == 8) return TrajectoryFormat::Tum;
  if (*columns == 12) return TrajectoryFormat::Kitti;
  throw core::Error(path, "",
                    "cannot tell the trajectory format: the first data line has " + std::to_string(*columns) +
                        " columns (TUM has 8, KITTI 12)");
}

core::Trajectory readTum(const std::string& path) {
  const std::string text = core::readFile(path);
  std::vector<core::StampedPose> poses;
  text::forEachDataLine(text, [&](int line, const std::vector<std::string_view>& f) {
    if (f.size() != 8)
      throw core::Error(path, lineRecord(line),
                        "expected 8 columns (timestamp tx ty tz qx qy qz qw), found " + std::to_string(f.size()));
    double v[8];
    for (int i = 1; i < 8; ++i) v[i] = number(path, line, f[i], kTumColumns[i]);
    const auto stamp = text::parseSeconds(f[0]);
    if (!stamp) {
      number(path, line, f[0], kTumColumns[0]);  // names non-numeric / non-finite precisely
      throw core::Error(path, lineRecord(line), "timestamp '" + std::string(f[0]) + "' is out of range");
    }
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > kUnitTolerance)
      throw core::Error(path, lineRecord(line),
                        "quaternion (qx qy qz qw) has norm " + num(norm) + ", not 1 (tolerance 1e-3)");
    checkIncreasing(path, line, poses, *stamp);
    poses.push_back({*stamp, core::makePose3(Eigen::Vector3d(v[1], v[2], v[3]), q)});
  });
  return core::Trajectory(std::move(poses));
}

void writeTum(const std::string& path, const core::Trajectory& t) {
  core::writeFileAtomic(path, [&](std::ostream& out) {
    out << "# timestamp tx ty tz qx qy qz qw\n";
    for (const auto& p : t.poses()) {
      Eigen::Quaterniond q(p.pose.linear());
      if (q.w() < 0) q.coeffs() = -q.coeffs();  // same rotation, canonical sign
      const Eigen::Vector3d x = p.pose.translation();
      out << core::formatSeconds(p.stamp) << ' ' << exact(x.x()) << ' ' << exact(x.y()) << ' ' << exact(x.z()) << ' '
          << exact(q.x()) << ' ' << exact(q.y()) << ' ' << exact(q.z()) << ' ' << exact(q.w()) << '\n';
    }
  });
}

core::Trajectory readKitti(const std::string& path, const std::string& timesPath, double period_s) {
  if (!(period_s > 0) || !std::isfinite(period_s))
    throw core::Error(path, "", "the KITTI period must be a positive number of seconds, got " + num(period_s));
  const std::string text = core::readFile(path);
  std::vector<std::pair<int, core::Pose3>> rows;  // (line, pose)
  text::forEachDataLine(text, [&](int line, const std::vector<std::string_view>& f) {
    if (f.size() != 12)
      throw core::Error(path, lineRecord(line),
                        "expected 12 numbers (row-major 3x4 [R|t]), found " + std::to_string(f.size()));
    Eigen::Matrix<double, 3, 4> m;
    for (int i = 0; i < 12; ++i) m(i / 4, i % 4) = number(path, line, f[i], "column " + std::to_string(i + 1));
    const Eigen::Matrix3d R = m.leftCols<3>();
    const double offOrtho = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (offOrtho > kUnitTolerance || R.determinant() < 0)
      throw core::Error(path, lineRecord(line),
                        R.determinant() < 0
                            ? "rotation is a reflection (determinant < 0)"
                            : "rotation is not orthonormal (|R^T R - I| = " + num(offOrtho) + ", tolerance 1e-3)");
    rows.emplace_back(line, core::makePose3(m.col(3), Eigen::Quaterniond(R)));
  });

  std::vector<core::StampedPose> poses;
  poses.reserve(rows.size());
  if (timesPath.empty()) {
    const core::Duration period = core::Duration::fromSeconds(period_s);
    for (std::size_t i = 0; i < rows.size(); ++i)
      poses.push_back({core::Stamp::fromNanoseconds(static_cast<std::int64_t>(i) * period.ns), rows[i].second});
    return core::Trajectory(std::move(poses));
  }
  const std::string times = core::readFile(timesPath);
  std::size_t i = 0;
  text::forEachDataLine(times, [&](int line, const std::vector<std::string_view>& f) {
    if (f.size() != 1)
      throw core::Error(timesPath, lineRecord(line),
                        "expected one seconds value per line, found " + std::to_string(f.size()) + " columns");
    const auto stamp = text::parseSeconds(f[0]);
    if (!stamp) {
      number(timesPath, line, f[0], "time");
      throw core::Error(timesPath, lineRecord(line), "time '" + std::string(f[0]) + "' is out of range");
    }
    if (i >= rows.size())
      throw core::Error(timesPath, lineRecord(line),
                        "more times than poses (" + path + " has " + std::to_string(rows.size()) + " poses)");
    checkIncreasing(timesPath, line, poses, *stamp);
    poses.push_back({*stamp, rows[i++].second});
  });
  if (i != rows.size())
    throw core::Error(
        timesPath, "",
        "has " + std::to_string(i) + " times but " + path + " has " + std::to_string(rows.size()) + " poses");
  return core::Trajectory(std::move(poses));
}

void writeKitti(const std::string& path, const core::Trajectory& t, const std::string& timesPath) {
  if (!timesPath.empty()) {
    core::writeFileAtomic(timesPath, [&](std::ostream& out) {
      for (const auto& p : t.poses()) out << core::formatSeconds(p.stamp) << '\n';
    });
  }
  core::writeFileAtomic(path, [&](std::ostream& out) {
    for (const auto& p : t.poses()) {
      const Eigen::Matrix<double, 3, 4> m = p.pose.matrix().topRows<3>();
      for (int i = 0; i < 12; ++i) out << (i ? " " : "") << exact(m(i / 4, i % 4));
      out << '\n';
    }
  });
}

core::Trajectory readTrajectory(const std::string& path) {
  return trajectoryFormatOf(path) == TrajectoryFormat::Tum ? readTum(path) : readKitti(path);
}

void writeTrajectory(const std::string& path, const core::Trajectory& t, TrajectoryFormat f) {
  if (f == TrajectoryFormat::Tum)
    writeTum(path, t);
  else
    writeKitti(path, t);
}

}  // namespace adit::io
