# engine/sim: mine worlds, vehicles and sensor models (adit_sim), and the simulator that
# runs a scenario into a ROS1 bag with ground truth (adit_simulator, which adds file I/O).
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
adit_library(adit_sim
  SOURCES imu_model.cpp lhd_motion.cpp lidar_model.cpp mesh.cpp motion_track.cpp noise.cpp plan_grid.cpp
          ray_caster.cpp room_and_pillar.cpp truth_map.cpp wheel_odometry.cpp
  DEPS adit_core
  PRIVATE_DEPS embree TBB::tbb)
include(${CMAKE_CURRENT_SOURCE_DIR}/roadway.cmake)

adit_library(adit_simulator
  SOURCES scenario.cpp simulation_cache.cpp simulation_products.cpp simulation_streams.cpp simulator.cpp
  DEPS adit_sim
  PRIVATE_DEPS adit_io_ros adit_io_files adit_io_pcl yaml-cpp nlohmann_json::nlohmann_json)
