#include "engine/correct/jump_confirmation.hpp"

namespace adit::correct {

bool JumpConfirmation::confirms(const RegistrationResult& r, const core::Pose3& T_lio) {
  if (r.accepted || r.test != "jump" || distance_ <= 0) {
    pending_.reset();
    return false;
  }
  const bool agrees = pending_ && ((*pending_ * T_lio).translation() - r.proposed.translation()).norm() <= distance_;
  if (agrees) {
    pending_.reset();
    return true;
  }
  pending_ = r.proposed * T_lio.inverse();
  return false;
}

}  // namespace adit::correct
