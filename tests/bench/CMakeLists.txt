# Google Benchmark programs: run by hand (or by `adit bench` later), never as timed tests.
find_package(benchmark REQUIRED)

function(adit_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} adit_test_support benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  adit_warnings(${name})
endfunction()

adit_bench(adit_bench_io SOURCES io_bench.cpp DEPS adit_io_ros adit_io_files)
adit_bench(adit_bench_sim SOURCES sim_bench.cpp DEPS adit_sim)
adit_bench(adit_bench_eval SOURCES eval_bench.cpp DEPS adit_eval)
adit_bench(adit_bench_bundle SOURCES bundle_bench.cpp DEPS adit_bundle)

# The LIO benchmark with PCL's GICP odometry as the baseline (PCL registration stays in
# pcl_gicp_odometry.cpp, its own library).
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search filters registration)
# A baseline library around PCL's registration templates (one translation unit each).
function(adit_bench_pcl_library name source)
  add_library(${name} STATIC ${source})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(${name} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen PRIVATE pcl_common pcl_filters pcl_registration)
  adit_warnings(${name})
  # GCC 12 reports a false -Warray-bounds inside Eigen's Umeyama as PCL instantiates it.
  target_compile_options(${name} PRIVATE -Wno-array-bounds)
endfunction()
adit_bench_pcl_library(adit_bench_pcl_gicp pcl_gicp_odometry.cpp)
adit_bench(adit_bench_lio SOURCES lio_bench.cpp DEPS adit_lio adit_sim adit_bench_pcl_gicp)
if(ADIT_BUILD_GUI)
  include(AditGui)
  adit_bench(adit_bench_studio SOURCES studio_bench.cpp DEPS adit_widgets adit_io_pcl)
  vtk_module_autoinit(TARGETS adit_bench_studio MODULES ${ADIT_VTK_AUTOINIT_MODULES})
endif()
adit_bench(adit_bench_grid SOURCES grid_bench.cpp DEPS adit_grid adit_io_ros adit_io_files adit_test_sample_logs)
adit_bench(adit_bench_amcl SOURCES amcl_bench.cpp DEPS adit_amcl adit_grid adit_io_ros adit_io_files adit_test_sample_logs)
# PCL's two-step correction (VoxelGrid + ICP, then ICP / GICP / NDT) in its own library.
adit_bench_pcl_library(adit_bench_pcl_two_step pcl_two_step.cpp)
adit_bench(adit_bench_correct SOURCES correct_bench.cpp
  DEPS adit_correct adit_io_ros adit_io_pcl adit_io_files adit_test_sample_logs adit_bench_pcl_two_step)
adit_bench(adit_bench_merge SOURCES merge_bench.cpp DEPS adit_merge)
# The merge matrix (update kinds x guesses x seeds, one table): a plain program on the merge
# tests' fixtures.
add_executable(adit_merge_matrix merge_matrix.cpp ${PROJECT_SOURCE_DIR}/tests/engine/merge/test_zone.cpp)
target_link_libraries(adit_merge_matrix PRIVATE adit_merge adit_sim adit_io_files)
target_include_directories(adit_merge_matrix PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(adit_merge_matrix PRIVATE ADIT_MERGE_CACHE_DIR="${PROJECT_BINARY_DIR}/sample_cache/merge_zone")
adit_warnings(adit_merge_matrix)
