# engine/eval: trajectory evaluation (APE/RPE as evo defines them, Umeyama alignment,
# time association), the drone paper's distance-marker tables, JSON/Markdown reports.
adit_library(adit_eval
  SOURCES alignment.cpp association.cpp evaluation.cpp eval_report.cpp map_accuracy.cpp marker_file.cpp marker_table.cpp
          eval_run.cpp reference_source.cpp statistics.cpp trajectory_metrics.cpp
  DEPS adit_core adit_io_files
  PRIVATE_DEPS adit_io_pcl nlohmann_json::nlohmann_json)
