# engine/grid: 2D occupancy grids from the 2D LiDARs with poses from a 3D trajectory
# (the room-and-pillar paper's flattening), the slice and 2D scan-matching baselines, and
# map quality metrics against a truth map.
adit_library(adit_grid
  SOURCES correlative_matcher.cpp frame_alignment.cpp grid_pipeline.cpp map_metrics.cpp map_render.cpp map_report.cpp
          occupancy_mapper.cpp pose_chain.cpp scan_matching_baseline.cpp scan_rays.cpp slice_baseline.cpp
  DEPS adit_core
  PRIVATE_DEPS adit_io_ros adit_io_files adit_io_pcl opencv_core opencv_imgproc opencv_imgcodecs
               nlohmann_json::nlohmann_json)
target_include_directories(adit_grid SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
