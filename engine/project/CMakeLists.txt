# engine/project: the step registry (one *_step.cpp per engine step) and the commissioning
# project on disk (project.json: logs, runs, map versions; the lock; provenance).
adit_library(adit_project
  SOURCES artifacts.cpp correct_step.cpp edit_step.cpp eval_step.cpp grid_step.cpp localize_step.cpp mapcheck_step.cpp
          merge_step.cpp project.cpp project_json.cpp project_lock.cpp project_maps.cpp project_reviews.cpp
          frames.cpp map_workflow.cpp project_runs.cpp provenance.cpp review_step.cpp run_step.cpp simulate_step.cpp slam_step.cpp
          step_registry.cpp
          versions.cpp
  DEPS adit_core adit_simulator adit_lio adit_correct adit_grid adit_amcl adit_merge adit_eval adit_review adit_bundle
       adit_io_files adit_io_pcl
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp Boost::headers)
# versions.cpp reads the version headers of the libraries the engine links.
target_include_directories(adit_project SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
