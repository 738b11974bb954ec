# engine/io: file formats. Three libraries so that each heavy dependency stays in one
# place: ROS1 bags (rosbag storage), PCL (PCD/PLY; its targets drag VTK include paths),
# and the plain formats (TUM/KITTI trajectories, map_server grid maps).
include(${CMAKE_CURRENT_SOURCE_DIR}/ros.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/files.cmake)
