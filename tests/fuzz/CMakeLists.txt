# libFuzzer targets, one per reader (docs/fuzzing.md); only with ADIT_BUILD_FUZZ and clang,
# which instruments the whole build (top-level CMakeLists.txt). `adit_fuzz` builds them all
# and the seed writer; tests/fuzz/run.sh builds, seeds and runs them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZ_SODIUM REQUIRED IMPORTED_TARGET libsodium)

adit_library(adit_fuzz_support SOURCES fuzz_support.cpp DEPS adit_core)
adit_library(adit_fuzz_bundle_sample SOURCES bundle_sample.cpp
             DEPS adit_fuzz_support adit_bundle PRIVATE_DEPS nlohmann_json::nlohmann_json PkgConfig::FUZZ_SODIUM)

add_custom_target(adit_fuzz)

# adit_fuzz_target(NAME DEPS ...): adit_fuzz_NAME from fuzz_NAME.cpp.
function(adit_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(adit_fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(adit_fuzz_${name} PRIVATE adit_fuzz_support ${ARG_DEPS})
  target_link_options(adit_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  adit_warnings(adit_fuzz_${name})
  add_dependencies(adit_fuzz adit_fuzz_${name})
endfunction()

foreach(message pointcloud2 laserscan imu odometry tf jointstate)
  adit_fuzz_target(ros_${message} DEPS adit_io_ros adit_ros1)
endforeach()
adit_fuzz_target(bag DEPS adit_io_ros)
adit_fuzz_target(map_yaml DEPS adit_io_files)
adit_fuzz_target(map_pgm DEPS adit_io_files)
adit_fuzz_target(map_png DEPS adit_io_files)
adit_fuzz_target(pcd DEPS adit_io_pcl)
adit_fuzz_target(ply DEPS adit_io_pcl)
adit_fuzz_target(tum DEPS adit_io_files)
adit_fuzz_target(kitti DEPS adit_io_files)
adit_fuzz_target(scenario DEPS adit_simulator)
adit_fuzz_target(recipe DEPS adit_pipeline)
adit_fuzz_target(params DEPS adit_project)
adit_fuzz_target(project_json DEPS adit_project)
adit_fuzz_target(review DEPS adit_review)
adit_fuzz_target(zones DEPS adit_bundle)
adit_fuzz_target(bundle_manifest DEPS adit_fuzz_bundle_sample adit_bundle)
adit_fuzz_target(bundle_archive DEPS adit_fuzz_bundle_sample adit_bundle)

add_executable(adit_fuzz_make_seeds make_seeds.cpp)
target_link_libraries(adit_fuzz_make_seeds PRIVATE adit_fuzz_bundle_sample adit_io_ros adit_ros1 adit_io_files adit_io_pcl
                                                   adit_project adit_review adit_bundle)
adit_warnings(adit_fuzz_make_seeds)
add_dependencies(adit_fuzz adit_fuzz_make_seeds)
