#include "engine/amcl/laser_model.hpp"

#include <algorithm>
#include <cmath>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/beam_set.hpp"
#include "engine/amcl/likelihood_field.hpp"
#include "engine/amcl/particle_set.hpp"

namespace adit::amcl {
namespace {

// Multiplies score-derived factors into the weights. cubic_sum: the score is p = 1 + sum(pz^3)
// itself; log_product: the score is sum(log pz), applied as exp(beam_weight * (score - best))
// (shifted by the best so that nothing underflows; the common factor cancels on normalising).
double applyScores(const std::vector<double>& score, bool logProduct, double beamWeight, std::size_t beams,
                   std::vector<Particle>& particles) {
  if (particles.empty() || beams == 0) return 0;
  const double best = *std::max_element(score.begin(), score.end());
  const double n = static_cast<double>(beams);
  for (std::size_t i = 0; i < particles.size(); ++i)
    particles[i].w *= logProduct ? std::exp(beamWeight * (score[i] - best)) : score[i];
  return logProduct ? std::exp(best / n) : (best - 1) / n;
}

}  // namespace

double weighLikelihoodField(const LikelihoodField& field, const BeamSet& beams, const LaserParams& p,
                            std::vector<Particle>& particles) {
  // The hot loop: beam ends in cell units, gathered once, so that each particle-beam pair is
  // a rotation, a truncation, a bounds check and one load.
  const float inv = static_cast<float>(1.0 / field.resolution());
  std::vector<float> bx, by;
  bx.reserve(beams.size()), by.reserve(beams.size());
  for (std::size_t i = 0; i < beams.size(); ++i)
    if (!beams.max_reading[i])
      bx.push_back(static_cast<float>(beams.ends[i].x()) * inv),
          by.push_back(static_cast<float>(beams.ends[i].y()) * inv);
  const bool logProduct = p.combination == "log_product";
  const std::uint8_t* cells = field.codes();
  const float* table = logProduct ? field.logPzTable() : field.pzCubedTable();
  const std::uint8_t off = 255;
  const auto w = static_cast<unsigned>(field.width()), h = static_cast<unsigned>(field.height());
  const Eigen::Vector2d origin = field.origin();
  std::vector<double> score(particles.size());
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Particle& q = particles[k];
    const float c = static_cast<float>(std::cos(q.yaw)), s = static_cast<float>(std::sin(q.yaw));
    const float px = static_cast<float>((q.x - origin.x()) * inv), py = static_cast<float>((q.y - origin.y()) * inv);
    float sum = logProduct ? 0.f : 1.f;
    for (std::size_t i = 0; i < bx.size(); ++i) {
      // Truncation toward zero, then one unsigned compare per axis: negative cells wrap to huge
      // values and fail it (a point less than one cell below the map's edge counts as cell 0).
      const auto ix = static_cast<unsigned>(static_cast<int>(px + c * bx[i] - s * by[i]));
      const auto iy = static_cast<unsigned>(static_cast<int>(py + s * bx[i] + c * by[i]));
      sum += table[(ix < w && iy < h) ? cells[static_cast<std::size_t>(iy) * w + ix] : off];
    }
    score[k] = sum;
  }
  return applyScores(score, logProduct, p.beam_weight, bx.size(), particles);
}

double weighBeamModel(const LikelihoodField& field, const BeamSet& beams, const LaserParams& p,
                      std::vector<Particle>& particles) {
  const double denom = 2 * p.sigma_hit * p.sigma_hit;
  const bool logProduct = p.combination == "log_product";
  std::vector<double> score(particles.size());
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Particle& q = particles[k];
    const core::Pose2 body(q.x, q.y, q.yaw);
    double sum = logProduct ? 0 : 1;
    for (std::size_t i = 0; i < beams.size(); ++i) {
      const Eigen::Vector2d o = body * beams.origins[i];
      const double maxRange = beams.max_reading[i] ? beams.ranges[i] : p.max_range;
      const double expected = field.castRay(o.x(), o.y(), beams.angles[i] + q.yaw, maxRange);
      const double z = beams.ranges[i], d = z - expected;
      double pz = p.z_hit * std::exp(-d * d / denom);
      if (z < expected) pz += p.z_short * p.lambda_short * std::exp(-p.lambda_short * z);
      pz += beams.max_reading[i] ? p.z_max : p.z_rand / maxRange;
      sum += logProduct ? std::log(pz) : pz * pz * pz;
    }
    score[k] = sum;
  }
  return applyScores(score, logProduct, p.beam_weight, beams.size(), particles);
}

Agreement scanAgreement(const LikelihoodField& field, const BeamSet& beams, const core::Pose2& pose, double nearWall) {
  Agreement a;
  std::size_t n = 0, near = 0, off = 0, unjudged = 0;
  for (std::size_t i = 0; i < beams.size(); ++i) {
    if (beams.max_reading[i]) continue;
    const Eigen::Vector2d e = pose * beams.ends[i];
    ++n;
    if (field.distance(e.x(), e.y()) <= nearWall) {
      ++near;
    } else if (field.state(e.x(), e.y()) == CellState::Unknown) {
      ++off;
      // Into the unknown through a mapped wall: still evidence against the pose.
      const Eigen::Vector2d o = pose * beams.origins[i];
      const double z = beams.ranges[i];
      if (!(field.castRay(o.x(), o.y(), beams.angles[i] + pose.yaw, z) < z - nearWall)) ++unjudged;
    }
  }
  if (n == 0) return a;
  a.share = static_cast<double>(near) / static_cast<double>(n);
  a.off_map = static_cast<double>(off) / static_cast<double>(n);
  const std::size_t judged = n - unjudged;
  a.judged = judged == 0 || unjudged > judged ? 0.0 : static_cast<double>(near) / static_cast<double>(judged);
  return a;
}

double throughWallShare(const LikelihoodField& field, const BeamSet& beams, const core::Pose2& pose, double margin) {
  std::size_t n = 0, through = 0;
  for (std::size_t i = 0; i < beams.size(); ++i) {
    if (beams.max_reading[i]) continue;
    ++n;
    const Eigen::Vector2d o = pose * beams.origins[i];
    const double z = beams.ranges[i];
    if (field.castRay(o.x(), o.y(), beams.angles[i] + pose.yaw, z + margin) < z - margin) ++through;
  }
  return n ? static_cast<double>(through) / static_cast<double>(n) : 0.0;
}

}  // namespace adit::amcl
