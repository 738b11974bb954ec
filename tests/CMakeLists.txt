find_package(GTest REQUIRED)
include(GoogleTest)

set(ADIT_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# adit_gtest(NAME DIR DEPS ... [SOURCES ...]): one GoogleTest program per engine module,
# made of every *_test.cpp in tests/engine/DIR (picked up by glob, as in small_gicp), or
# of the SOURCES given (paths relative to tests/).
function(adit_gtest name dir)
  cmake_parse_arguments(ARG "" "" "DEPS;SOURCES" ${ARGN})
  if(ARG_SOURCES)
    list(TRANSFORM ARG_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/tests/ OUTPUT_VARIABLE sources)
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/engine/${dir}/*_test.cpp)
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} adit_test_support GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE ADIT_TEST_DATA_DIR="${ADIT_TEST_DATA_DIR}")
  adit_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(support)
adit_gtest(adit_core_tests core DEPS adit_core yaml-cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/engine/io/ros_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/engine/io/files_tests.cmake)
adit_gtest(adit_sim_tests sim DEPS adit_sim SOURCES engine/sim/ray_caster_test.cpp engine/sim/room_and_pillar_test.cpp engine/sim/truth_map_test.cpp
                                           engine/sim/sensor_models_test.cpp engine/sim/lhd_motion_test.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/engine/sim/roadway_tests.cmake)
adit_gtest(adit_simulator_tests sim DEPS adit_simulator adit_io_ros adit_io_files nlohmann_json::nlohmann_json
           SOURCES engine/sim/scenario_test.cpp engine/sim/simulator_test.cpp
                   engine/sim/localization_log_test.cpp)
target_compile_definitions(adit_simulator_tests PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
adit_gtest(adit_cli_tests app DEPS adit_cli SOURCES app/progress_printer_test.cpp app/bench_table_test.cpp)
add_subdirectory(e2e)
add_subdirectory(concurrency)
add_subdirectory(realdata)
if(ADIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
adit_gtest(adit_project_tests project DEPS adit_project)
target_compile_definitions(adit_project_tests PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
adit_gtest(adit_eval_tests eval DEPS adit_eval nlohmann_json::nlohmann_json)
adit_gtest(adit_lio_tests lio DEPS adit_lio adit_sim adit_simulator adit_io_ros adit_io_files)
if(ADIT_BUILD_GUI)
  add_subdirectory(widgets)
endif()
file(GLOB amcl_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS engine/amcl/*_test.cpp)
adit_gtest(adit_amcl_tests amcl DEPS adit_amcl adit_test_sample_logs SOURCES ${amcl_tests} engine/amcl/test_world.cpp)
adit_gtest(adit_correct_tests correct DEPS adit_correct adit_io_files)
adit_gtest(adit_review_tests review DEPS adit_review adit_io_files adit_test_sample_logs)
adit_gtest(adit_bundle_tests bundle DEPS adit_bundle adit_io_files adit_io_pcl nlohmann_json::nlohmann_json)
adit_gtest(adit_grid_tests grid DEPS adit_grid adit_io_ros adit_io_files adit_test_sample_logs)
file(GLOB merge_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS engine/merge/*_test.cpp)
adit_gtest(adit_merge_tests merge DEPS adit_merge adit_sim adit_io_files nlohmann_json::nlohmann_json
           SOURCES ${merge_tests} engine/merge/test_zone.cpp)
target_compile_definitions(adit_merge_tests PRIVATE ADIT_MERGE_CACHE_DIR="${PROJECT_BINARY_DIR}/sample_cache/merge_zone")
target_include_directories(adit_merge_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(adit_merge_tests PRIVATE opencv_core opencv_imgproc)
adit_gtest(adit_pipeline_tests pipeline DEPS adit_pipeline adit_bundle adit_io_files
           SOURCES engine/pipeline/recipe_test.cpp engine/pipeline/pipeline_run_test.cpp engine/pipeline/room_recipe.cpp)
target_compile_definitions(adit_pipeline_tests PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
adit_gtest(adit_report_tests report DEPS adit_report adit_pipeline adit_io_files nlohmann_json::nlohmann_json
           SOURCES engine/report/localization_replay_test.cpp engine/report/report_test.cpp engine/pipeline/room_recipe.cpp)
