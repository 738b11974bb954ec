#include "engine/correct/jump_confirmation.hpp"

#include <gtest/gtest.h>

namespace adit::correct {
namespace {

core::Pose3 at(double x) {
  core::Pose3 T = core::Pose3::Identity();
  T.translation().x() = x;
  return T;
}

// A correction refused for its size that would put the vehicle at `x`.
RegistrationResult tooLarge(double x) {
  RegistrationResult r;
  r.test = "jump";
  r.proposed = at(x);
  return r;
}

}  // namespace

TEST(JumpConfirmation, TakesALargeCorrectionWhenTheNextOneAgrees) {
  JumpConfirmation c(0.2);
  // Odometry 100 m and 101.5 m; both registrations put the vehicle 1.6 m ahead of it.
  EXPECT_FALSE(c.confirms(tooLarge(101.6), at(100)));
  EXPECT_TRUE(c.confirms(tooLarge(103.15), at(101.5)));
  EXPECT_FALSE(c.confirms(tooLarge(104.6), at(103)));  // a confirmation starts a new wait
}

TEST(JumpConfirmation, RefusesDisagreeingOrInterruptedProposals) {
  JumpConfirmation c(0.2);
  EXPECT_FALSE(c.confirms(tooLarge(101.6), at(100)));
  EXPECT_FALSE(c.confirms(tooLarge(102.0), at(101.5)));  // 1.1 m apart: not the same place
  RegistrationResult accepted;
  accepted.accepted = true;
  EXPECT_FALSE(c.confirms(accepted, at(102)));
  EXPECT_FALSE(c.confirms(tooLarge(104.1), at(102.5)));  // the accepted one restarted the wait
  RegistrationResult residual = tooLarge(105.6);
  residual.test = "residual";
  EXPECT_FALSE(c.confirms(residual, at(104)));
  EXPECT_FALSE(c.confirms(tooLarge(105.6), at(104)));
  EXPECT_FALSE(JumpConfirmation(0).confirms(tooLarge(1), at(0)));
}

}  // namespace adit::correct
