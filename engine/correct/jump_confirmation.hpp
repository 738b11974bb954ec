#pragma once
// When a correction refused only for its size (accept.max_jump) is taken anyway: after a long
// stretch the scan cannot place along the roadway, the odometry may have drifted farther than
// max_jump; one large correction may be a fluke, but two consecutive ones that propose the
// same T_GM (compared at the vehicle's pose) are taken.

#include <optional>

#include "engine/correct/registration.hpp"

namespace adit::correct {

class JumpConfirmation {
 public:
  /// distance [m]: how close the two proposals must agree; 0 never confirms.
  explicit JumpConfirmation(double distance) : distance_(distance) {}

  /// Feed every correction in order, with the odometry pose of its scan (odometry world <-
  /// body). True when this one was refused for its size and the previous one (refused for
  /// the same reason) proposed the same pose. Any other outcome restarts the wait.
  bool confirms(const RegistrationResult& r, const core::Pose3& T_lio);

 private:
  double distance_;
  std::optional<core::Pose3> pending_;  ///< the T_GM the last size-refused correction proposed
};

}  // namespace adit::correct
