adit_library(adit_core
  SOURCES atomic_file.cpp error.cpp grid_map_reduce.cpp json_text.cpp markdown_table.cpp outcome.cpp params.cpp percentile.cpp pose.cpp progress.cpp
          report_header.cpp sensor_data.cpp sha256.cpp stamp.cpp temp_folder.cpp trajectory.cpp transform_tree.cpp utc_time.cpp
  DEPS Eigen3::Eigen Threads::Threads fmt::fmt
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json PkgConfig::SODIUM)
