cmake_minimum_required(VERSION 3.22)
# C must be enabled: VTK's config (pulled in by PCL) needs MPI::MPI_C.
project(Adit VERSION 0.1.0 DESCRIPTION "Commissioning and mapping workstation for underground mines"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ADIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ADIT_SANITIZE_THREAD "Build with ThreadSanitizer (tests/concurrency; not with ADIT_SANITIZE)" OFF)
option(ADIT_BUILD_TESTS "Build the GoogleTest suites and end-to-end tests" ON)
option(ADIT_BUILD_BENCH "Build the Google Benchmark programs in tests/bench" ON)
option(ADIT_BUILD_GUI "Build adit-studio (Qt 5 + VTK 9) and its widgets" ON)
option(ADIT_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments the whole build)" OFF)

find_program(ADIT_CCACHE ccache)
if(ADIT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${ADIT_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ADIT_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AditTargets)
include(AditDependencies)

if(ADIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC's flow warnings see through the sanitizers' instrumentation into libstdc++ (std::regex,
  # std::function) and warn of what cannot happen; the sanitizers check it at run time instead.
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
endif()

if(ADIT_SANITIZE_THREAD)
  if(ADIT_SANITIZE)
    message(FATAL_ERROR "ADIT_SANITIZE_THREAD and ADIT_SANITIZE exclude each other (use two build folders)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  # GCC 12 warns that TSan does not model std::atomic_thread_fence (Eigen, PCL headers use it).
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-tsan>)
  add_link_options(-fsanitize=thread)
endif()

# Fuzzing: every library is built with libFuzzer's coverage and ASan + UBSan (a UB report
# aborts, so the fuzzer counts it); the targets in tests/fuzz add libFuzzer's main.
set(ADIT_FUZZ OFF)
if(ADIT_BUILD_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(ADIT_FUZZ ON)
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
  else()
    message(WARNING "ADIT_BUILD_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++); no fuzz targets")
  endif()
endif()

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/adit_version.hpp @ONLY)

add_subdirectory(engine)
if(ADIT_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
include(AditPackaging)

if(ADIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ADIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
