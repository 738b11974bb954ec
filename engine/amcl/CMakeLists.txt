# engine/amcl: Monte Carlo localization on a 2D grid (KLD-sampling, likelihood field and
# beam models, loading mode, delocalization detection, augmented MCL and branch-and-bound
# global relocalization) and the `adit localize` pipeline over a log.
adit_library(adit_amcl
  SOURCES beam_set.cpp beam_tilt.cpp global_relocalizer.cpp kld_sampling.cpp laser_model.cpp likelihood_field.cpp
          localize_pipeline.cpp localize_report.cpp localize_stats.cpp replay_record.cpp localizer.cpp motion_model.cpp particle_set.cpp tilt_filter.cpp
  DEPS adit_core
  PRIVATE_DEPS adit_grid adit_io_ros adit_io_files opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
target_include_directories(adit_amcl SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
