#include "engine/amcl/localizer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/amcl/kld_sampling.hpp"
#include "engine/amcl/laser_model.hpp"
#include "engine/amcl/motion_model.hpp"
#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"

namespace adit::amcl {
namespace {

std::string fmt(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

Localizer::Localizer(const core::GridMap& map, const AmclParams& p)
    : p_(p),
      field_(map, p.laser),
      rng_(static_cast<std::uint64_t>(p.seed)),
      z_(kldZ(p.filter.kld_z, p.filter.kld_z_mode)) {}

const GlobalRelocalizer& Localizer::relocalizer() {
  if (!reloc_)
    reloc_ = std::make_unique<GlobalRelocalizer>(field_, p_.relocalizer,
                                                 std::max(p_.laser.sigma_hit, p_.relocalizer.resolution));
  return *reloc_;
}

void Localizer::initialize(const core::Pose2& pose, double stdXy, double stdYaw, core::Stamp t,
                           const std::string& source) {
  if (field_.state(pose.x, pose.y) != CellState::Free)
    throw core::Error(
        source, "initial pose",
        "(" + fmt(pose.x) + ", " + fmt(pose.y) + ") is not in free space of the map (" +
            (field_.state(pose.x, pose.y) == CellState::Occupied ? "occupied" : "unknown or off the map") + ")");
  seedAround({pose}, stdXy, stdYaw, static_cast<std::size_t>(p_.filter.max_particles));
  estimate_ = set_.estimate(p_.filter);
  estimate_.pose = pose;
  carried_pose_ = pose;
  emit(t, "initialized", "initial pose given");
}

void Localizer::seedAround(const std::vector<core::Pose2>& poses, double stdXy, double stdYaw, std::size_t n) {
  auto& ps = set_.particles();
  ps.clear();
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Pose2& c = poses[i % poses.size()];
    ps.push_back({c.x + stdXy * g(rng_), c.y + stdXy * g(rng_), core::wrapAngle(c.yaw + stdYaw * g(rng_)), 0});
  }
  set_.setUniform();
  initialized_ = true;
  force_update_ = true;
  w_slow_ = w_fast_ = 0;
  updates_since_resample_ = 0;
}

core::Pose2 Localizer::randomFreePose() {
  const auto& cells = field_.freeCells();
  const std::uint32_t i = cells[std::uniform_int_distribution<std::size_t>(0, cells.size() - 1)(rng_)];
  const int cx = static_cast<int>(i % static_cast<std::uint32_t>(field_.width()));
  const int cy = static_cast<int>(i / static_cast<std::uint32_t>(field_.width()));
  std::uniform_real_distribution<double> u(-0.5, 0.5), a(-M_PI, M_PI);
  const Eigen::Vector2d c = field_.cellCentre(cx, cy);
  return {c.x() + u(rng_) * field_.resolution(), c.y() + u(rng_) * field_.resolution(), a(rng_)};
}

void Localizer::seedUniform(std::size_t n) {
  auto& ps = set_.particles();
  ps.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const core::Pose2 q = randomFreePose();
    ps.push_back({q.x, q.y, q.yaw, 0});
  }
  set_.setUniform();
  initialized_ = true;
  force_update_ = true;
  w_slow_ = w_fast_ = 0;
}

void Localizer::setMode(core::Stamp t, const std::string& mode) {
  const bool loading = mode == p_.loading.loading_mode;
  if (loading == loading_) return;
  loading_ = loading;
  if (loading) {
    emit(t, "loading_start", "odometry alpha3 " + fmt(p_.motion.alpha3) + " -> " + fmt(p_.loading.loading_alpha3));
  } else {
    emit(t, "loading_end",
         "re-initialising around the estimate (" + fmt(p_.loading.reinit_std_xy) + " m, " +
             fmt(p_.loading.reinit_std_yaw_deg, 0) + " deg)");
    reinit_pending_ = initialized_;
  }
}

void Localizer::emit(core::Stamp t, const std::string& kind, const std::string& reason) {
  LocalizerEvent e;
  e.stamp = t, e.kind = kind, e.reason = reason, e.pose = carried_pose_;
  e.agreement = agreement_, e.std_xy = estimate_.stdXy(), e.std_yaw = estimate_.stdYaw();
  events_.push_back(e);
}

bool Localizer::wantsBeams(const core::Pose2& odom) const {
  if (!initialized_ || reinit_pending_ || force_update_ || !have_odom_) return true;
  const core::Pose2 d = core::between(last_update_odom_, odom);
  return std::hypot(d.x, d.y) >= p_.filter.update_min_d || std::abs(d.yaw) >= p_.filter.update_min_a;
}

LocalizerStep Localizer::step(core::Stamp t, const core::Pose2& odom, const BeamSet& beams, bool acrossGap) {
  if (!initialized_) {
    last_update_odom_ = last_step_odom_ = odom, have_odom_ = true;
    if (!tryRelocalize(t, beams, "no initial pose", true)) {
      seedUniform(static_cast<std::size_t>(p_.filter.max_particles));
      emit(t, "global_localization", "no initial pose and no clear match: particles over all free space");
    }
  }
  if (!have_odom_) last_update_odom_ = last_step_odom_ = odom, have_odom_ = true;
  if (reinit_pending_) {
    reinit_pending_ = false;
    const core::Pose2 here = carried_pose_ * core::between(last_step_odom_, odom);
    seedAround({here}, p_.loading.reinit_std_xy, p_.loading.reinit_std_yaw_deg * core::kRadPerDeg,
               static_cast<std::size_t>(p_.filter.max_particles));
    // The particles now live at `odom`.
    last_update_odom_ = odom;
  }
  LocalizerStep out;
  out.stamp = t;
  if (wantsBeams(odom) && beams.size() > 0) {
    filterUpdate(t, odom, beams, acrossGap);
    monitor(t, beams);
    carried_pose_ = estimate_.pose;
    out.updated = true;
  } else {
    carried_pose_ = carried_pose_ * core::between(last_step_odom_, odom);
  }
  last_step_odom_ = odom;
  out.pose = carried_pose_;
  out.cov = estimate_.cov;
  out.particles = set_.size();
  out.agreement = agreement_;
  out.state = state_;
  return out;
}

void Localizer::filterUpdate(core::Stamp, const core::Pose2& odom, const BeamSet& beams, bool acrossGap) {
  auto& ps = set_.particles();
  const double alpha3 = loading_ ? p_.loading.loading_alpha3 : p_.motion.alpha3;
  const double gain = acrossGap ? p_.motion.gap_noise_gain : 1.0;
  if (acrossGap) ++counts_.gap_updates;
  Alphas alphas = alphasOf(p_.motion, alpha3, gain);
  if (loading_) alphas.slip = p_.loading.max_slip;
  applyMotion(p_.motion.model, alphas, last_update_odom_, odom, ps, rng_);
  last_update_odom_ = odom;
  force_update_ = false;
  ++counts_.updates;

  // The fit of the best particle per beam (the beam count varies from update to update).
  const double wAvg = p_.laser.model == "beam" ? weighBeamModel(field_, beams, p_.laser, ps)
                                               : weighLikelihoodField(field_, beams, p_.laser, ps);
  const double total = set_.normalize();
  if (p_.filter.recovery_alpha_slow > 0 && p_.filter.recovery_alpha_fast > 0 && total > 0 && wAvg > 0) {
    w_slow_ = w_slow_ == 0 ? wAvg : w_slow_ + p_.filter.recovery_alpha_slow * (wAvg - w_slow_);
    w_fast_ = w_fast_ == 0 ? wAvg : w_fast_ + p_.filter.recovery_alpha_fast * (wAvg - w_fast_);
  }
  estimate_ = set_.estimate(p_.filter);

  const bool resample = p_.filter.selective_resampling
                            ? set_.effectiveSampleSize() < p_.filter.ess_threshold * static_cast<double>(set_.size())
                            : ++updates_since_resample_ >= p_.filter.resample_interval;
  if (!resample) return;
  updates_since_resample_ = 0;
  ++counts_.resamples;
  set_.resample(set_.kldCount(p_.filter, z_), rng_);
  const double injectShare =
      w_slow_ > 0 && suspect_lost_ ? std::clamp(1.0 - w_fast_ / w_slow_, 0.0, p_.filter.max_random_share) : 0.0;
  if (injectShare > 0 && !field_.freeCells().empty()) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto& q : ps)
      if (u(rng_) < injectShare) {
        const core::Pose2 r = randomFreePose();
        q.x = r.x, q.y = r.y, q.yaw = r.yaw;
        ++counts_.random_particles;
      }
  }
}

void Localizer::monitor(core::Stamp t, const BeamSet& beams) {
  const Agreement a = scanAgreement(field_, beams, estimate_.pose, p_.monitor.near_wall);
  agreement_ = a.share;
  if (off_map_checks_ < 20) {
    off_map_sum_ += a.off_map;
    if (++off_map_checks_ == 20 && off_map_sum_ / 20 > 0.5)
      emit(t, "off_map",
           fmt(100 * off_map_sum_ / 20, 0) +
               " % of the beams land off the map or in unknown space: are the map and the log in "
               "the same frame?");
  }
  // Shortly after a global seed the estimate is a guess among look-alike places: it must agree
  // better than a tracked pose has to. Judged as the relocalizer judges candidates: returns into
  // space the map never surveyed are no disagreement (Agreement::judged).
  const bool verifying = seeded_at_ && (t - *seeded_at_).seconds() < p_.monitor.verify_window;
  const double judged = a.judged;
  const bool disagree = judged < (verifying ? p_.monitor.verify_agreement : p_.monitor.min_agreement);
  const bool uncertain =
      estimate_.stdXy() > p_.monitor.max_std_xy || estimate_.stdYaw() > p_.monitor.max_std_yaw_deg * core::kRadPerDeg;
  if (!disagree && !uncertain) {
    if (lost_since_) {
      emit(t, "recovered", "scan agrees with the map again after " + fmt((t - *lost_since_).seconds(), 1) + " s");
      lost_since_.reset();
    }
    bad_since_.reset();
    suspect_lost_ = false;
    state_ = "localized";
    map_event_sent_ = uncertain_event_sent_ = false;
    return;
  }
  if (!bad_since_) bad_since_ = t;
  if ((t - *bad_since_).seconds() < p_.monitor.lost_after) return;
  // Lost or the map changed? Beams that are only short of mapped walls say "something new is in
  // front of them"; beams that pass through mapped walls say "this is not where we are".
  const double through = disagree ? throughWallShare(field_, beams, estimate_.pose, p_.monitor.near_wall) : 1.0;
  suspect_lost_ = through > p_.monitor.max_through || (disagree && verifying);
  if (p_.relocalizer.enabled && suspect_lost_ &&
      (!last_search_ || (t - *last_search_).seconds() >= (verifying ? 0.5 : 1.0) * p_.monitor.relocalize_every)) {
    last_search_ = t;
    const std::string why = disagree ? "only " + fmt(100 * judged, 0) + " % of the beams end on walls and " +
                                           fmt(100 * through, 0) + " % pass through mapped walls"
                                     : "covariance too large (std " + fmt(estimate_.stdXy()) + " m, " +
                                           fmt(estimate_.stdYaw() / core::kRadPerDeg, 1) + " deg)";
    if (tryRelocalize(t, beams, why, false)) return;
  }
  if (lost_since_) return;  // still recovering from a delocalization
  if (disagree) {
    state_ = "map_disagreement";
    if (!map_event_sent_)
      emit(t, "map_disagreement",
           "only " + fmt(100 * judged, 0) + " % of the beams end on walls and " + fmt(100 * through, 0) +
               " % pass through mapped walls (no other place explains the scan clearly better): the map may have "
               "changed here, or something stands in front of the walls");
    map_event_sent_ = true;
  } else {
    state_ = "uncertain";
    if (!uncertain_event_sent_)
      emit(t, "uncertain",
           "covariance above the thresholds (std " + fmt(estimate_.stdXy()) + " m, " +
               fmt(estimate_.stdYaw() / core::kRadPerDeg, 1) + " deg)");
    uncertain_event_sent_ = true;
  }
}

bool Localizer::tryRelocalize(core::Stamp t, const BeamSet& beams, const std::string& why, bool global) {
  if (!p_.relocalizer.enabled || field_.freeCells().empty()) return false;
  ++counts_.relocalizations;
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < beams.size(); ++i)
    if (!beams.max_reading[i]) pts.push_back(beams.ends[i]);
  const std::vector<Candidate> cands = relocalizer().search(pts);
  // Keep the candidates that explain the scan well and (when tracking) clearly better than the
  // estimate, compared with the stricter verify_wall distance.
  const double strict = p_.monitor.verify_wall;
  double best = 0;
  std::vector<std::pair<double, core::Pose2>> scored;
  // Judged on the returns the map can judge (Agreement::judged).
  for (const Candidate& c : cands) {
    const double share = scanAgreement(field_, beams, c.pose, strict).judged;
    scored.emplace_back(share, c.pose);
    best = std::max(best, share);
  }
  const double now = global ? 0.0 : scanAgreement(field_, beams, estimate_.pose, strict).judged;
  // Inside the verify window the estimate is itself a guess: a candidate need only be a little better.
  const bool verifying = seeded_at_ && (t - *seeded_at_).seconds() < p_.monitor.verify_window;
  const double margin = verifying ? 0.4 * p_.monitor.better_by : p_.monitor.better_by;
  const double need = global ? p_.monitor.min_agreement : std::max(p_.monitor.min_agreement, now + margin);
  if (best < need) return false;
  std::vector<core::Pose2> seeds;
  for (const auto& [share, pose] : scored)
    if (share >= need && share >= best - 0.15) seeds.push_back(pose);
  const auto n = static_cast<std::size_t>(p_.filter.max_particles);
  const std::vector<Particle> old = set_.particles();
  seedAround(seeds, p_.relocalizer.candidate_std_xy, p_.relocalizer.candidate_std_yaw_deg * core::kRadPerDeg, n);
  if (!global && !old.empty()) {
    // Some particles stay where the filter was: if the alarm was false, they win again.
    auto& ps = set_.particles();
    const auto keep = static_cast<std::size_t>(p_.monitor.keep_share * static_cast<double>(n));
    std::uniform_int_distribution<std::size_t> pick(0, old.size() - 1);
    for (std::size_t i = 0; i < keep && i < ps.size(); ++i) ps[ps.size() - 1 - i] = old[pick(rng_)];
    set_.setUniform();
  }
  estimate_ = set_.estimate(p_.filter);
  carried_pose_ = seeds.front();
  const std::string what =
      std::to_string(seeds.size()) + " candidate pose(s), best agreement " + fmt(100 * best, 0) + " %";
  // A better seed shortly after a global start still belongs to the global localization.
  const bool refining = !global && verifying && seed_was_global_;
  seeded_at_ = t;
  seed_was_global_ = global || refining;
  if (global || refining) {
    emit(t, "global_localization",
         why + (refining ? ": the start-up guess was a look-alike place; re-seeded on " : ": seeded on ") + what);
  } else {
    emit(t, "delocalized", why + "; relocalized: seeded on " + what);
    state_ = "lost";
    if (!lost_since_) lost_since_ = t;
  }
  bad_since_.reset();
  return true;
}

}  // namespace adit::amcl
