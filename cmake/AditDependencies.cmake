# Every third-party package comes from Debian (packaging/install-deps.sh).

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs video)
find_package(Threads REQUIRED)
# libsodium: SHA-256 of logs and artifacts (projects), Ed25519 (bundles). Its pkg-config
# file is sound; Debian ships no CMake config for it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# ROS1 bag storage. Its pkg-config file is broken and its CMake config drags in ROS 2
# ament machinery, so we locate the libraries and headers directly (docs/building.md).
find_library(ROSBAG_STORAGE_LIB rosbag_storage REQUIRED)
find_library(ROSLZ4_LIB roslz4 REQUIRED)
find_package(BZip2 REQUIRED)  # the bag layout check opens BZ2 chunks as rosbag will
find_library(CONSOLE_BRIDGE_LIB console_bridge REQUIRED)
find_library(ROSTIME_LIB rostime REQUIRED)
find_library(CPP_COMMON_LIB cpp_common REQUIRED)
find_library(ROSCPP_SERIALIZATION_LIB roscpp_serialization REQUIRED)
find_package(Boost REQUIRED COMPONENTS filesystem)
add_library(adit_ros1 INTERFACE)
target_include_directories(adit_ros1 SYSTEM INTERFACE
  /usr/include/pluginlib /usr/include/class_loader /usr/include/ament_index_cpp
  /usr/include/rcpputils /usr/include/rcutils)
target_link_libraries(adit_ros1 INTERFACE
  ${ROSBAG_STORAGE_LIB} ${ROSLZ4_LIB} ${CONSOLE_BRIDGE_LIB} ${ROSTIME_LIB} ${CPP_COMMON_LIB}
  ${ROSCPP_SERIALIZATION_LIB} Boost::filesystem)
