// Fuzz target: Adit's decoder of ROS PointCloud2 (every field layout: the seeds hold Ouster, Velodyne and Hesai clouds)
// on its serialized bytes.
#include "tests/fuzz/fuzz_ros_message.hpp"

ADIT_FUZZ_ROS_MESSAGE(PointCloud2)
