include_guard()
# The plain file formats of engine/io (namespace adit::io): TUM/KITTI trajectories,
# nav2 map_server grid maps (YAML + PGM/PNG) and PGM images in adit_io_files; PCD/PLY
# point clouds in adit_io_pcl, which keeps PCL (and the VTK include paths it drags in)
# private so that no PCL header reaches its users.

adit_library(adit_io_files
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/text_lines.cpp
    ${CMAKE_CURRENT_LIST_DIR}/trajectory_file.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pgm.cpp
    ${CMAKE_CURRENT_LIST_DIR}/map_image.cpp
    ${CMAKE_CURRENT_LIST_DIR}/grid_map_file.cpp
    ${CMAKE_CURRENT_LIST_DIR}/run_folder.cpp
  DEPS adit_core
  PRIVATE_DEPS yaml-cpp opencv_imgcodecs opencv_core)
target_include_directories(adit_io_files SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

adit_library(adit_io_pcl
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/point_cloud_file.cpp ${CMAKE_CURRENT_LIST_DIR}/ply_write.cpp
  DEPS adit_core
  PRIVATE_DEPS pcl_common pcl_io)
target_include_directories(adit_io_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
