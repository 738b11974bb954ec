# engine/project: the commissioning project on disk (project.json: logs, runs) and the
# registry of engine steps that the GUI runs on it.
adit_library(adit_project
  SOURCES artifacts.cpp correct_step.cpp grid_step.cpp localize_step.cpp project.cpp project_json.cpp run_step.cpp simulate_step.cpp slam_step.cpp steps.cpp versions.cpp
  DEPS adit_core adit_simulator adit_lio adit_correct adit_grid adit_amcl
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp Boost::headers)
# versions.cpp reads the version headers of the libraries the engine links.
target_include_directories(adit_project SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
