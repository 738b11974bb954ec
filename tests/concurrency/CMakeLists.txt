# adit_concurrency_tests: what Adit runs on more than one thread at once, in one program —
# studio jobs (widgets::Job running project steps, several at once, the project touched only
# on the GUI thread), the project lock raced by threads, and, in a ThreadSanitizer build
# (ADIT_SANITIZE_THREAD, packaging/sanitize.sh), also the correction worker's and
# core::Progress's own tests. widgets/job.cpp is compiled in (it needs only QtCore), so
# the program builds without the GUI's VTK.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
find_package(TBB REQUIRED)
set(sources main.cpp studio_jobs_test.cpp ${PROJECT_SOURCE_DIR}/widgets/job.cpp)
if(ADIT_SANITIZE_THREAD)
  list(APPEND sources ${PROJECT_SOURCE_DIR}/tests/engine/correct/correction_worker_test.cpp
       ${PROJECT_SOURCE_DIR}/tests/engine/project/project_lock_test.cpp
       ${PROJECT_SOURCE_DIR}/tests/engine/core/progress_test.cpp)
endif()
add_executable(adit_concurrency_tests ${sources})
set_target_properties(adit_concurrency_tests PROPERTIES AUTOMOC ON)
target_link_libraries(adit_concurrency_tests PRIVATE adit_project adit_correct adit_test_support Qt5::Core TBB::tbb
                      GTest::gtest GTest::gmock)
target_compile_definitions(adit_concurrency_tests PRIVATE ADIT_TEST_DATA_DIR="${ADIT_TEST_DATA_DIR}")
adit_warnings(adit_concurrency_tests)
gtest_discover_tests(adit_concurrency_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
