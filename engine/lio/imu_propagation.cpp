#include "engine/lio/imu_propagation.hpp"

#include <algorithm>

namespace adit::lio {
namespace {

void step(LioState& s, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt, const OdometryParams& q,
          MotionSample& out) {
  const Eigen::Vector3d w = gyro - s.bg;
  const Eigen::Vector3d a = accel - s.ba;
  const Eigen::Vector3d accWorld = s.R * a + s.g;
  out.omega = w;
  out.acc = accWorld;

  // Error-state transition (right-perturbed rotation).
  Matrix18 F = Matrix18::Identity();
  F.block<3, 3>(0, 0) = expSO3(-w * dt);
  F.block<3, 3>(0, 9) = -rightJacobian(w * dt) * dt;
  F.block<3, 3>(3, 6) = Eigen::Matrix3d::Identity() * dt;
  F.block<3, 3>(6, 0) = -s.R * skew(a) * dt;
  F.block<3, 3>(6, 12) = -s.R * dt;
  F.block<3, 3>(6, 15) = Eigen::Matrix3d::Identity() * dt;
  Matrix18 Q = Matrix18::Zero();
  Q.block<3, 3>(0, 0).diagonal().setConstant(q.gyro_noise * q.gyro_noise * dt * dt);
  Q.block<3, 3>(6, 6).diagonal().setConstant(q.accel_noise * q.accel_noise * dt * dt);
  Q.block<3, 3>(9, 9).diagonal().setConstant(q.gyro_bias_noise * q.gyro_bias_noise * dt);
  Q.block<3, 3>(12, 12).diagonal().setConstant(q.accel_bias_noise * q.accel_bias_noise * dt);
  s.P = F * s.P * F.transpose() + Q;

  s.p += s.v * dt + 0.5 * accWorld * dt * dt;
  s.v += accWorld * dt;
  s.R = s.R * expSO3(w * dt);
}

}  // namespace

std::size_t propagate(LioState& state, const std::vector<core::ImuSample>& imu, core::Stamp until,
                      const OdometryParams& params, core::Stamp reference, std::vector<MotionSample>& motion) {
  const auto record = [&](const LioState& s, const MotionSample& m) {
    MotionSample out = m;
    out.t = (s.stamp - reference).seconds();
    out.R = s.R;
    out.p = s.p;
    out.v = s.v;
    motion.push_back(out);
  };
  // The sample at or before the state's time drives the first step.
  auto it = std::upper_bound(imu.begin(), imu.end(), state.stamp,
                             [](core::Stamp t, const core::ImuSample& m) { return t < m.stamp; });
  const core::ImuSample* current = it == imu.begin() ? (imu.empty() ? nullptr : &imu.front()) : &*(it - 1);
  if (!current) return 0;
  std::size_t used = 0;
  while (state.stamp < until) {
    const core::Stamp next = (it != imu.end() && it->stamp < until) ? it->stamp : until;
    const double dt = (next - state.stamp).seconds();
    if (dt > 0) {
      MotionSample m;
      const LioState before = state;
      step(state, current->angular_velocity, current->linear_acceleration, dt, params, m);
      record(before, m);
      state.stamp = next;
      ++used;
    }
    if (it != imu.end() && it->stamp <= next)
      current = &*it++;
    else if (next == until)
      break;
  }
  MotionSample last;
  last.omega = current->angular_velocity - state.bg;
  last.acc = state.R * (current->linear_acceleration - state.ba) + state.g;
  record(state, last);
  return used;
}

void poseAt(const std::vector<MotionSample>& motion, double t, Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  auto it = std::upper_bound(motion.begin(), motion.end(), t, [](double x, const MotionSample& m) { return x < m.t; });
  const MotionSample& m = it == motion.begin() ? motion.front() : *(it - 1);
  const double dt = t - m.t;
  R = m.R * expSO3(m.omega * dt);
  p = m.p + m.v * dt + 0.5 * m.acc * dt * dt;
}

}  // namespace adit::lio
