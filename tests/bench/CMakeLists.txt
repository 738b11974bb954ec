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
