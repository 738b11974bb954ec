# engine/review: the human consistency check of a map version: automatic findings, edits,
# sign-off (engine/review/review.hpp).
adit_library(adit_review
  SOURCES cell_masks.cpp detect_compare.cpp detect_structure.cpp edits.cpp findings.cpp review.cpp
  DEPS adit_core
  PRIVATE_DEPS opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
target_include_directories(adit_review SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
