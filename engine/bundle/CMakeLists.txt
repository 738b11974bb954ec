# engine/bundle: signed vehicle map bundles (tar + zstd, Ed25519) with the vehicle layers
# (keepout / speed zones as nav2 masks, target poses).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBARCHIVE REQUIRED IMPORTED_TARGET libarchive)
adit_library(adit_bundle
  SOURCES archive.cpp bundle_export.cpp bundle_verify.cpp keys.cpp manifest_fields.cpp masks.cpp zones.cpp
  DEPS adit_core
  PRIVATE_DEPS adit_io_files adit_io_pcl adit_lio PkgConfig::LIBARCHIVE PkgConfig::SODIUM opencv_core opencv_imgproc
               nlohmann_json::nlohmann_json)
target_include_directories(adit_bundle SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
