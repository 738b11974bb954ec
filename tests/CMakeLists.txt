find_package(GTest REQUIRED)
include(GoogleTest)

set(ADIT_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# adit_gtest(NAME DIR DEPS ...): one GoogleTest program per engine module, made of every
# *_test.cpp in tests/engine/DIR (tests are picked up by glob, as in small_gicp).
function(adit_gtest name dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/${dir}/*_test.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} adit_test_support GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE ADIT_TEST_DATA_DIR="${ADIT_TEST_DATA_DIR}")
  adit_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(support)
adit_gtest(adit_core_tests core DEPS adit_core yaml-cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/engine/io/tests.cmake)
add_subdirectory(e2e)
if(ADIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
