# engine/correct: prior-map correction (the drone paper's Algorithm 1): the global map's
# plane index at two resolutions, the degeneracy-aware two-step registration, the initial
# alignment, and the time-based pipeline (T_GM * T_lio at the odometry rate, corrections
# on a worker thread).
adit_library(adit_correct
  SOURCES correct_report.cpp correct_run.cpp correction_worker.cpp drift_timeline.cpp initial_alignment.cpp jump_confirmation.cpp map_index.cpp
          map_index_cache.cpp registration.cpp survey_points.cpp
  DEPS adit_core adit_lio adit_eval
  PRIVATE_DEPS adit_io_files adit_io_pcl nlohmann_json::nlohmann_json Threads::Threads)
