include_guard()
# ROS1 bag tests (owned by the bag I/O work). adit_ros1 is linked so that tests can write
# hand-made (and broken) messages with the raw rosbag API.
adit_gtest(adit_io_ros_tests io
  DEPS adit_io_ros adit_test_bag_support adit_ros1
  SOURCES
    engine/io/bag_roundtrip_test.cpp
    engine/io/bag_bad_input_test.cpp
    engine/io/bag_cloud_layout_test.cpp
    engine/io/bag_ros_messages_test.cpp
    engine/io/bag_independent_reader_test.cpp
    engine/io/bag_sample_test.cpp
    engine/io/ros_wire_test.cpp
    engine/io/bag_format_test.cpp
    engine/io/ros_decode_test.cpp
    engine/io/bag_limits_test.cpp)
