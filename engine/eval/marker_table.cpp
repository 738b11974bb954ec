#include "engine/eval/marker_table.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/core/error.hpp"

namespace adit::eval {
namespace {

/// The reference's planar path with its arc length, for closest approaches.
class PlanarPath {
 public:
  explicit PlanarPath(const core::Trajectory& t) {
    for (const auto& p : t.poses()) {
      const Eigen::Vector2d xy = p.pose.translation().head<2>();
      s_.push_back(xy_.empty() ? 0.0 : s_.back() + (xy - xy_.back()).norm());
      xy_.push_back(xy);
    }
  }

  struct Closest {
    std::size_t segment = 0;
    double fraction = 0, distance = 0, arc = 0;
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
  };

  Closest closest(const Eigen::Vector2d& m) const {
    Closest best;
    best.point = xy_.front();
    best.distance = (m - xy_.front()).norm();
    for (std::size_t k = 0; k + 1 < xy_.size(); ++k) {
      const Eigen::Vector2d a = xy_[k], d = xy_[k + 1] - a;
      const double len2 = d.squaredNorm();
      const double f = len2 > 0 ? std::clamp((m - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      const Eigen::Vector2d c = a + f * d;
      const double dist = (m - c).norm();
      if (dist < best.distance) best = {k, f, dist, s_[k] + f * (s_[k + 1] - s_[k]), c};
    }
    return best;
  }

  Eigen::Vector2d at(double s) const {
    s = std::clamp(s, 0.0, s_.back());
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
    if (k == 0) return xy_.front();
    if (k >= s_.size()) return xy_.back();
    const double len = s_[k] - s_[k - 1];
    return len > 0 ? xy_[k - 1] + (s - s_[k - 1]) / len * (xy_[k] - xy_[k - 1]) : xy_[k];
  }

  /// Unit direction of travel around arc length s; +x when the path does not move.
  Eigen::Vector2d direction(double s, double window) const {
    Eigen::Vector2d d = at(s + window) - at(s - window);
    if (d.norm() < 1e-9) d = xy_.back() - xy_.front();
    return d.norm() < 1e-9 ? Eigen::Vector2d::UnitX() : Eigen::Vector2d(d.normalized());
  }

 private:
  std::vector<Eigen::Vector2d> xy_;
  std::vector<double> s_;
};

std::string idList(const std::vector<Marker>& markers) {
  std::string s;
  for (std::size_t i = 0; i < markers.size() && i < 12; ++i) s += (i ? ", " : "") + markers[i].id;
  if (markers.size() > 12) s += ", ...";
  return s;
}

/// The estimate on the reference's clock (stamps + offset) and, with origin_align, in its
/// frame: moved so that its first pose inside the reference's span lies on the reference.
core::Trajectory placedEstimate(const core::Trajectory& ref, const core::Trajectory& est, const MarkerTableParams& p,
                                const std::string& est_name) {
  const core::Duration offset = core::Duration::fromSeconds(p.offset);
  std::optional<core::Pose3> T;
  if (p.origin_align) {
    for (const auto& q : est.poses())
      if (const auto r = ref.at(q.stamp + offset)) {
        T = *r * q.pose.inverse(Eigen::Isometry);
        break;
      }
    if (!T)
      throw core::Error(est_name, "",
                        "does not overlap in time with the reference, so its first pose cannot be placed on it");
  }
  if (!T && offset.ns == 0) return est;
  std::vector<core::StampedPose> out;
  out.reserve(est.size());
  for (const auto& q : est.poses()) out.push_back({q.stamp + offset, T ? *T * q.pose : q.pose});
  return core::Trajectory(std::move(out));
}

}  // namespace

const MarkerRow* MarkerTable::last() const {
  for (auto it = rows.rbegin(); it != rows.rend(); ++it)
    if (it->reached && it->estimated) return &*it;
  return nullptr;
}

MarkerTable buildMarkerTable(const core::Trajectory& ref, const core::Trajectory& est,
                             const std::vector<Marker>& markers, const std::string& takeoff_id,
                             const MarkerTableParams& params, const std::string& markers_name,
                             const std::string& est_name) {
  if (markers.empty()) throw core::Error(markers_name, "", "has no markers");
  if (ref.empty()) throw core::Error("", "", "the reference trajectory has no poses");
  if (est.empty()) throw core::Error(est_name, "", "the estimated trajectory has no poses");
  const PlanarPath path(ref);
  const Eigen::Vector2d start = ref[0].pose.translation().head<2>();

  const Marker* takeoff = nullptr;
  for (const auto& m : markers) {
    if (takeoff_id.empty()) {
      if (!takeoff || (m.position.head<2>() - start).norm() < (takeoff->position.head<2>() - start).norm())
        takeoff = &m;
    } else if (m.id == takeoff_id) {
      takeoff = &m;
    }
  }
  if (!takeoff)
    throw core::Error(markers_name, "", "has no take-off marker '" + takeoff_id + "' (it has " + idList(markers) + ")");

  MarkerTable table;
  table.takeoff_id = takeoff->id;
  table.takeoff_distance_m = takeoff->distance_m;
  table.takeoff_offset_m = (takeoff->position.head<2>() - start).norm();
  table.origin_aligned = params.origin_align;

  std::vector<const Marker*> ahead;
  for (const auto& m : markers)
    if (m.distance_m > takeoff->distance_m) ahead.push_back(&m);
  std::stable_sort(ahead.begin(), ahead.end(),
                   [](const Marker* a, const Marker* b) { return a->distance_m < b->distance_m; });
  if (ahead.empty()) throw core::Error(markers_name, "", "has no marker ahead of the take-off marker " + takeoff->id);

  const core::Trajectory placed = placedEstimate(ref, est, params, est_name);
  for (const Marker* m : ahead) {
    MarkerRow row;
    row.id = m->id;
    row.distance_m = m->distance_m;
    row.from_takeoff_m = m->distance_m - takeoff->distance_m;
    row.marker_true = m->position;
    const auto c = path.closest(m->position.head<2>());
    const Eigen::Vector2d dir = path.direction(c.arc, params.direction_window);
    row.pass_offset_m = c.distance;
    row.reached = c.distance <= params.max_pass_distance &&
                  std::abs((m->position.head<2>() - c.point).dot(dir)) <= params.end_tolerance;
    if (row.reached) {
      const std::size_t k = c.segment;
      const std::int64_t t0 = ref[k].stamp.ns;
      const std::int64_t t1 = k + 1 < ref.size() ? ref[k + 1].stamp.ns : t0;
      row.pass_time = core::Stamp{t0 + std::llround(c.fraction * static_cast<double>(t1 - t0))};
      const core::Pose3 Tr = *ref.at(row.pass_time);
      row.ref_position = Tr.translation();
      if (const auto Te = placed.at(row.pass_time)) {
        row.estimated = true;
        row.est_position = Te->translation();
        const Eigen::Vector3d e = row.est_position - row.ref_position;
        const Eigen::Vector3d along(dir.x(), dir.y(), 0), left(-dir.y(), dir.x(), 0);
        row.along = e.dot(along);
        row.lateral = e.dot(left);
        row.vertical = e.z();
        row.norm = e.norm();
        row.marker_estimated = *Te * (Tr.inverse(Eigen::Isometry) * m->position);
      }
    }
    table.rows.push_back(row);
  }
  return table;
}

}  // namespace adit::eval
