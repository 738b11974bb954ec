#include "engine/amcl/motion_model.hpp"

#include <cmath>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/particle_set.hpp"

namespace adit::amcl {
namespace {

// One standard normal source per motion step: a distribution object makes its samples in
// pairs, so a fresh one per draw would waste half of them.
struct Gauss {
  std::mt19937_64& rng;
  std::normal_distribution<double> n01{0.0, 1.0};
  double operator()(double sigma) { return sigma > 0 ? sigma * n01(rng) : 0.0; }
};

void diffMotion(const Alphas& a, const core::Pose2& before, const core::Pose2& after, std::vector<Particle>& ps,
                std::mt19937_64& rng) {
  const double dx = after.x - before.x, dy = after.y - before.y;
  const double trans = std::hypot(dx, dy);
  // Standing still (or turning on the spot) has no direction of travel.
  const double rot1 = trans < 0.01 ? 0.0 : core::wrapAngle(std::atan2(dy, dx) - before.yaw);
  const double rot2 = core::wrapAngle(after.yaw - before.yaw - rot1);
  // Reverse driving: rot1 near pi is a straight move backwards, not a half turn.
  const double rot1Noise = std::min(std::abs(rot1), std::abs(core::wrapAngle(rot1 - M_PI)));
  const double rot2Noise = std::min(std::abs(rot2), std::abs(core::wrapAngle(rot2 - M_PI)));
  const double sRot1 = std::sqrt(a.a1 * rot1Noise * rot1Noise + a.a2 * trans * trans);
  const double sTrans = std::sqrt(a.a3 * trans * trans + a.a4 * (rot1Noise * rot1Noise + rot2Noise * rot2Noise));
  const double sRot2 = std::sqrt(a.a1 * rot2Noise * rot2Noise + a.a2 * trans * trans);
  Gauss gauss{rng};
  std::uniform_real_distribution<double> slip(1.0 - a.slip, 1.0);
  for (Particle& q : ps) {
    const double r1 = rot1 - gauss(sRot1);
    const double t = (a.slip > 0 ? trans * slip(rng) : trans) - gauss(sTrans);
    const double r2 = rot2 - gauss(sRot2);
    q.x += t * std::cos(q.yaw + r1);
    q.y += t * std::sin(q.yaw + r1);
    q.yaw = core::wrapAngle(q.yaw + r1 + r2);
  }
}

void omniMotion(const Alphas& a, const core::Pose2& before, const core::Pose2& after, std::vector<Particle>& ps,
                std::mt19937_64& rng) {
  const double dx = after.x - before.x, dy = after.y - before.y;
  const double trans = std::hypot(dx, dy), rot = core::wrapAngle(after.yaw - before.yaw);
  const double sTrans = std::sqrt(a.a3 * trans * trans + a.a1 * rot * rot);
  const double sRot = std::sqrt(a.a4 * rot * rot + a.a2 * trans * trans);
  const double sStrafe = std::sqrt(a.a1 * rot * rot + a.a5 * trans * trans);
  const double bearing = core::wrapAngle(std::atan2(dy, dx) - before.yaw);
  Gauss gauss{rng};
  std::uniform_real_distribution<double> slip(1.0 - a.slip, 1.0);
  for (Particle& q : ps) {
    const double b = bearing + q.yaw, c = std::cos(b), s = std::sin(b);
    const double t = (a.slip > 0 ? trans * slip(rng) : trans) + gauss(sTrans), st = gauss(sStrafe);
    q.x += t * c + st * s;
    q.y += t * s - st * c;
    q.yaw = core::wrapAngle(q.yaw + rot + gauss(sRot));
  }
}

}  // namespace

Alphas alphasOf(const MotionParams& p, double alpha3, double gain) {
  return {p.alpha1 * gain, p.alpha2 * gain, alpha3 * gain, p.alpha4 * gain, p.alpha5 * gain};
}

void applyMotion(const std::string& model, const Alphas& a, const core::Pose2& before, const core::Pose2& after,
                 std::vector<Particle>& particles, std::mt19937_64& rng) {
  if (model == "omni")
    omniMotion(a, before, after, particles, rng);
  else
    diffMotion(a, before, after, particles, rng);
}

}  // namespace adit::amcl
