// Fuzz target: Adit's decoder of ROS TFMessage on its serialized bytes.
#include "tests/fuzz/fuzz_ros_message.hpp"

ADIT_FUZZ_ROS_MESSAGE(Tf)
