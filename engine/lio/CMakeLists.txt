# engine/lio: LiDAR-inertial odometry (IEKF, deskew, incremental voxel map), loop closure
# with a Ceres pose graph, and the `adit slam` pipeline over a log.
find_package(Ceres REQUIRED)
adit_library(adit_lio
  SOURCES imu_propagation.cpp log_odometry.cpp loop_closure.cpp odometry.cpp plane_map.cpp plane_update.cpp pose_graph.cpp slam.cpp voxel_map.cpp
  DEPS adit_core
  PRIVATE_DEPS adit_io_ros adit_io_files adit_io_pcl Ceres::ceres nlohmann_json::nlohmann_json)
