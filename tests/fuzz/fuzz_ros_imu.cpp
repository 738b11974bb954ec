// Fuzz target: Adit's decoder of ROS Imu on its serialized bytes.
#include "tests/fuzz/fuzz_ros_message.hpp"

ADIT_FUZZ_ROS_MESSAGE(Imu)
