# engine/merge: map updates after blasting (align B to A by blurred-wall correlation, clean,
# merge, diff) and the version history of a map folder.
adit_library(adit_merge
  SOURCES align.cpp clean.cpp map_diff.cpp map_merger.cpp merge_history.cpp merge_report.cpp merge_rule.cpp merge_run.cpp regrid.cpp sparse_ecc.cpp state_image.cpp versions.cpp
  DEPS adit_core adit_grid
  PRIVATE_DEPS adit_io_files opencv_core opencv_imgproc opencv_imgcodecs opencv_video nlohmann_json::nlohmann_json)
target_include_directories(adit_merge SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
