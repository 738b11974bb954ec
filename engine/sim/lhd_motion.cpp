#include "engine/sim/lhd_motion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"

namespace adit::sim {
namespace {

constexpr double kDt = 1e-3;                                          // [s] integration and sample period
constexpr double kStraightSpeed = 8.5 / 3.6, kTurnSpeed = 4.0 / 3.6;  // the paper's speeds [m/s]
constexpr double kAccel = 0.5, kDecel = 0.6;                          // [m/s^2]
constexpr double kSteerLag = 0.4;                                     // [s] articulation actuator

Eigen::Vector2d unit(double a) { return {std::cos(a), std::sin(a)}; }

std::string num(double v) { return fmt::format("{:.2f}", v); }

std::string where(const Eigen::Vector2d& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ")"; }

// A polyline with arc lengths, and the bends that slow the vehicle down.
struct Polyline {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> s;  // arc length at each vertex
  double length() const { return s.back(); }
  Eigen::Vector2d at(double d) const {
    d = std::clamp(d, 0.0, length());
    const auto it = std::upper_bound(s.begin(), s.end(), d);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - s.begin()), p.size() - 1);
    if (i == 0) return p.front();
    const double seg = s[i] - s[i - 1];
    return seg <= 0 ? p[i] : p[i - 1] + (p[i] - p[i - 1]) * ((d - s[i - 1]) / seg);
  }
  // Sum of turn angles at vertices in (from, from + ahead].
  double bendAhead(double from, double ahead) const {
    double total = 0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      if (s[i] <= from || s[i] > from + ahead) continue;
      const Eigen::Vector2d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
      total += std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    }
    return total;
  }
  // Closest arc length to q, searching forward from `hint` (progress never goes back).
  double project(const Eigen::Vector2d& q, double hint) const {
    double best = hint, bestD = (at(hint) - q).squaredNorm();
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (s[i] < hint) continue;
      const Eigen::Vector2d a = p[i - 1], ab = p[i] - p[i - 1];
      const double len2 = ab.squaredNorm();
      double t = len2 > 0 ? (q - a).dot(ab) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double d = s[i - 1] + t * (s[i] - s[i - 1]);
      if (d < hint) continue;
      const double dist = (a + t * ab - q).squaredNorm();
      if (dist < bestD) {
        bestD = dist;
        best = d;
      }
      if (s[i - 1] > hint + 20.0) break;
    }
    return best;
  }
};

// Rounds every corner of the route with an arc of `radius` (smaller where the segments
// are short), sampled every 0.25 m: the path an operator or a guidance system drives.
std::vector<Eigen::Vector2d> filleted(const std::vector<Eigen::Vector2d>& p, double radius) {
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> out{p.front()};
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Eigen::Vector2d a = (p[i - 1] - p[i]), b = (p[i + 1] - p[i]);
    const double la = a.norm(), lb = b.norm();
    if (la < 1e-6 || lb < 1e-6) continue;
    const Eigen::Vector2d ua = a / la, ub = b / lb;
    const double turn = M_PI - std::acos(std::clamp(ua.dot(ub), -1.0, 1.0));  // heading change
    if (turn < 1e-3) {
      out.push_back(p[i]);
      continue;
    }
    double d = radius * std::tan(turn / 2);
    d = std::min({d, 0.45 * la, 0.45 * lb});
    const double r = d / std::tan(turn / 2);
    const Eigen::Vector2d start = p[i] + ua * d, end = p[i] + ub * d;
    const Eigen::Vector2d bisector = (ua + ub).normalized();
    const Eigen::Vector2d centre = p[i] + bisector * std::sqrt(d * d + r * r);
    const double a0 = std::atan2(start.y() - centre.y(), start.x() - centre.x());
    double a1 = std::atan2(end.y() - centre.y(), end.x() - centre.x());
    double sweep = core::wrapAngle(a1 - a0);
    const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(sweep) * r / 0.25)));
    for (int k = 0; k <= steps; ++k) out.push_back(centre + r * unit(a0 + sweep * k / steps));
  }
  out.push_back(p.back());
  return out;
}

class Driver {
 public:
  Driver(const LhdGeometry& g, const World& w, const std::function<double(double, double)>& ground,
         const std::string& source, core::Stamp start)
      : g_(g), world_(w), ground_(ground), source_(source), start_(start) {}

  void place(double x, double y, double yaw) {
    thetaF_ = thetaR_ = yaw;
    F_ = {x, y};
    R_ = F_ - (g_.front_length + g_.rear_length) * unit(yaw);
  }

  void stand(double seconds, const std::string& mode) {
    setMode(mode);
    const auto n = static_cast<std::size_t>(std::lround(seconds / kDt));
    for (std::size_t i = 0; i < n; ++i) record(0.0);
  }

  void drive(const LegSpec& leg, std::size_t legIndex) {
    const core::Stamp legStart = now();
    driveLeg(leg, legIndex);
    legs_.push_back({legStart, now()});
  }

  LhdMotion finish() {
    LhdMotion m;
    m.front = MotionTrack(start_, kDt, std::move(front_), jumps_);
    m.rear = MotionTrack(start_, kDt, std::move(rear_), jumps_);
    m.articulation = std::move(articulation_);
    m.wheel_speed = std::move(wheel_);
    m.modes = std::move(modes_);
    m.legs = std::move(legs_);
    m.teleports = std::move(teleports_);
    m.distance = distance_;
    return m;
  }

 private:
  void driveLeg(const LegSpec& leg, std::size_t legIndex) {
    setMode(leg.mode);
    legName_ = "key 'vehicle.mission.legs[" + std::to_string(legIndex) + "]'";
    for (std::size_t i = 0; i < leg.waypoints.size(); ++i)
      if (leg.waypoints[i].size() != 2)
        throw core::Error(source_, "key 'vehicle.mission.legs[" + std::to_string(legIndex) + "].waypoints'",
                          "waypoint " + std::to_string(i) + " is not [x, y]");
    if (leg.teleport) teleport(leg, legIndex);
    if (leg.waypoints.size() <= (leg.teleport ? 1u : 0u)) {
      stand(leg.dwell, leg.mode);
      return;
    }
    Polyline path;
    path.p.push_back(leg.reverse ? R_ : F_);
    for (std::size_t i = leg.teleport ? 1 : 0; i < leg.waypoints.size(); ++i)
      path.p.emplace_back(leg.waypoints[i][0], leg.waypoints[i][1]);
    path.p = filleted(path.p, g_.turn_radius);
    path.s.push_back(0);
    for (std::size_t i = 1; i < path.p.size(); ++i)
      path.s.push_back(path.s.back() + (path.p[i] - path.p[i - 1]).norm());

    const double kappaMax =
        std::sin(g_.max_articulation_deg * core::kRadPerDeg * 0.95) /
        (g_.front_length * std::cos(g_.max_articulation_deg * core::kRadPerDeg * 0.95) + g_.rear_length);
    double v = 0, kappa = 0, progress = 0;
    double phi = leg.reverse ? thetaR_ + M_PI : thetaF_;  // direction of motion of the leading axle
    const double limit =
        60.0 + 10.0 * path.length() / std::min(kTurnSpeed, leg.speed_kmh > 0 ? leg.speed_kmh / 3.6 : kTurnSpeed);
    for (double t = 0;; t += kDt) {
      if (t > limit)
        throw core::Error(
            source_, legName_,
            "the vehicle did not reach the leg's last waypoint (it is " + num(path.length() - progress) + " m short)");
      Eigen::Vector2d lead = leg.reverse ? R_ : F_;
      progress = path.project(lead, progress);
      const double remaining = path.length() - progress;
      if (remaining < 0.05 && v < 0.05) break;

      // Pure pursuit on a look-ahead point, through the lagged articulation.
      const double lookahead = 2.0 + 0.3 * v;
      const Eigen::Vector2d target = path.at(progress + lookahead);
      const Eigen::Vector2d toTarget = target - lead;
      double kappaCmd = 0;
      if (toTarget.norm() > 0.3) {
        const double alpha = std::atan2(toTarget.y(), toTarget.x()) - phi;
        kappaCmd = 2.0 * std::sin(alpha) / std::max(toTarget.norm(), 1.0);
      }
      kappaCmd = std::clamp(kappaCmd, -kappaMax, kappaMax);
      kappa += (kappaCmd - kappa) * kDt / kSteerLag;

      double vTarget = leg.speed_kmh > 0 ? leg.speed_kmh / 3.6 : kStraightSpeed;
      if (leg.speed_kmh <= 0 &&
          (std::abs(kappaCmd) > 1.0 / 40.0 || path.bendAhead(progress, 12.0) > 15 * core::kRadPerDeg))
        vTarget = kTurnSpeed;
      vTarget = std::min(vTarget, std::sqrt(2.0 * kDecel * std::max(remaining - 0.03, 0.0)));
      v = vTarget > v ? std::min(vTarget, v + kAccel * kDt) : std::max(vTarget, v - kDecel * kDt);

      const double vTrue = v * (1.0 - leg.slip);
      phi += vTrue * kappa * kDt;
      lead += vTrue * kDt * unit(phi);
      if (leg.reverse) {
        R_ = lead;
        thetaR_ = phi - M_PI;
        const Eigen::Vector2d J = R_ + g_.rear_length * unit(thetaR_);
        F_ = J + g_.front_length * (F_ - J).normalized();
        thetaF_ = std::atan2(F_.y() - J.y(), F_.x() - J.x());
      } else {
        F_ = lead;
        thetaF_ = phi;
        const Eigen::Vector2d J = F_ - g_.front_length * unit(thetaF_);
        R_ = J + g_.rear_length * (R_ - J).normalized();
        thetaR_ = std::atan2(J.y() - R_.y(), J.x() - R_.x());
      }
      distance_ += std::abs(vTrue) * kDt;
      record(leg.reverse ? -v : v);
    }
    stand(leg.dwell, leg.mode);
  }

  // The kidnapped vehicle: lifted while at rest and put down at the leg's first waypoint,
  // bodies aligned towards the second. The tracks jump; the wheels turn not at all.
  void teleport(const LegSpec& leg, std::size_t legIndex) {
    if (leg.waypoints.size() < 2)
      throw core::Error(source_, legName_,
                        "a teleport needs two waypoints: where the front axle is put down and where it heads");
    if (leg.reverse)
      throw core::Error(source_, legName_, "a teleport leg drives forward from where the front axle is put down");
    const Eigen::Vector2d to(leg.waypoints[0][0], leg.waypoints[0][1]), next(leg.waypoints[1][0], leg.waypoints[1][1]);
    if ((next - to).norm() < 0.5)
      throw core::Error(source_, legName_, "the first two waypoints of a teleport are too close to give a heading");
    const core::Pose3 from = front_.back();
    place(to.x(), to.y(), std::atan2(next.y() - to.y(), next.x() - to.x()));
    checkClearance("the teleport puts the vehicle on rock");
    jumps_.push_back(front_.size());
    record(0.0);
    teleports_.push_back({now() - core::Duration::fromSeconds(kDt), legIndex, from, front_.back()});
  }

  void setMode(const std::string& mode) {
    if (modes_.empty() || modes_.back().mode != mode) modes_.push_back({now(), mode});
  }

  core::Stamp now() const { return start_ + core::Duration::fromSeconds(kDt * static_cast<double>(front_.size())); }

  core::Pose3 bodyPose(const Eigen::Vector2d& axle, double yaw, const Eigen::Vector2d& joint, double length,
                       bool front) const {
    const Eigen::Vector2d left = unit(yaw + M_PI / 2) * (0.5 * g_.track);
    const double z = ground_(axle.x(), axle.y());
    const double zJ = ground_(joint.x(), joint.y());
    const double zl = ground_(axle.x() + left.x(), axle.y() + left.y());
    const double zr = ground_(axle.x() - left.x(), axle.y() - left.y());
    const double rise = front ? z - zJ : zJ - z;  // along the body's x axis
    return core::makePose3(axle.x(), axle.y(), z, std::atan2(zl - zr, g_.track), -std::atan2(rise, length), yaw);
  }

  void record(double wheelSpeed) {
    const Eigen::Vector2d J = F_ - g_.front_length * unit(thetaF_);
    const double q = core::wrapAngle(thetaR_ - thetaF_);
    if (std::abs(q) > g_.max_articulation_deg * core::kRadPerDeg + 1e-6)
      throw core::Error(source_, legName_,
                        "the route turns more sharply than the articulation allows near " + where(F_));
    if (front_.size() % 50 == 0) checkClearance("the route leaves free space");
    front_.push_back(bodyPose(F_, thetaF_, J, g_.front_length, true));
    rear_.push_back(bodyPose(R_, thetaR_, J, g_.rear_length, false));
    articulation_.push_back(q);
    wheel_.push_back(wheelSpeed);
  }

  void checkClearance(const std::string& what) const {
    const Eigen::Vector2d J = F_ - g_.front_length * unit(thetaF_);
    const Eigen::Vector2d points[] = {F_ + g_.front_overhang * unit(thetaF_), F_, J, R_,
                                      R_ - g_.rear_overhang * unit(thetaR_)};
    for (const auto& p : points)
      if (!world_.isFree(p.x(), p.y(), 0.5 * g_.width))
        throw core::Error(source_, legName_.empty() ? "key 'vehicle.mission.start'" : legName_,
                          what + ": the vehicle (" + num(g_.width) + " m wide) touches rock near " + where(p));
  }

  const LhdGeometry& g_;
  const World& world_;
  const std::function<double(double, double)>& ground_;
  std::string source_;
  core::Stamp start_;
  std::string legName_;
  Eigen::Vector2d F_ = Eigen::Vector2d::Zero(), R_ = Eigen::Vector2d::Zero();
  double thetaF_ = 0, thetaR_ = 0;
  double distance_ = 0;
  std::vector<core::Pose3> front_, rear_;
  std::vector<double> articulation_, wheel_;
  std::vector<LhdMotion::ModeChange> modes_;
  std::vector<LhdMotion::LegSpan> legs_;
  std::vector<LhdMotion::Teleport> teleports_;
  std::vector<std::size_t> jumps_;
};

}  // namespace

LhdMotion simulateLhd(const LhdGeometry& geometry, const MissionSpec& mission, const World& world,
                      const std::function<double(double, double)>& ground, core::Stamp start,
                      const std::string& source) {
  if (mission.start.size() != 3) throw core::Error(source, "key 'vehicle.mission.start'", "expected [x, y, yaw_deg]");
  Driver d(geometry, world, ground, source, start);
  d.place(mission.start[0], mission.start[1], mission.start[2] * core::kRadPerDeg);
  d.stand(std::max(mission.initial_dwell, 3 * kDt), mission.legs.empty() ? "navigating" : mission.legs.front().mode);
  for (std::size_t i = 0; i < mission.legs.size(); ++i) d.drive(mission.legs[i], i);
  d.stand(0.5, mission.legs.empty() ? "navigating" : mission.legs.back().mode);
  return d.finish();
}

}  // namespace adit::sim
