adit_library(adit_core
  SOURCES atomic_file.cpp error.cpp params.cpp pose.cpp progress.cpp sensor_data.cpp stamp.cpp trajectory.cpp transform_tree.cpp
  DEPS Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS yaml-cpp)
