include_guard()
# ROS1 bags: reading and writing through rosbag_storage and the Debian message headers.
# adit_ros1 is PRIVATE: the public headers (bag_reader.hpp, bag_writer.hpp) carry no ROS
# types, so the rest of the engine never compiles rosbag headers.
adit_library(adit_io_ros
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bag_format.cpp ${CMAKE_CURRENT_LIST_DIR}/bag_handle.cpp
          ${CMAKE_CURRENT_LIST_DIR}/bag_message_kind.cpp
          ${CMAKE_CURRENT_LIST_DIR}/bag_reader.cpp ${CMAKE_CURRENT_LIST_DIR}/bag_topic_info.cpp
          ${CMAKE_CURRENT_LIST_DIR}/bag_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/log_topics.cpp
          ${CMAKE_CURRENT_LIST_DIR}/ros_decode.cpp ${CMAKE_CURRENT_LIST_DIR}/ros_wire.cpp
          ${CMAKE_CURRENT_LIST_DIR}/ros_messages.cpp ${CMAKE_CURRENT_LIST_DIR}/ros_pointcloud2.cpp
  DEPS adit_core
  PRIVATE_DEPS adit_ros1 BZip2::BZip2)
