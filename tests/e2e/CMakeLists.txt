# End-to-end tests: run the built `adit` CLI and the main job as a user would.
add_executable(adit_e2e_tests cli_test.cpp correct_cli_test.cpp damaged_input_cli_test.cpp eval_cli_test.cpp
                              localize_cli_test.cpp merge_cli_test.cpp project_cli_test.cpp review_bundle_cli_test.cpp
                              run_command.cpp)
target_link_libraries(adit_e2e_tests PRIVATE adit_test_bag_support adit_test_support adit_test_sample_logs adit_io_files
                                             adit_io_pcl adit_eval adit_merge adit_project nlohmann_json::nlohmann_json GTest::gtest
                                             GTest::gtest_main)
target_compile_definitions(adit_e2e_tests PRIVATE ADIT_CLI="$<TARGET_FILE:adit>" ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  ADIT_TEST_DATA_DIR="${ADIT_TEST_DATA_DIR}")
add_dependencies(adit_e2e_tests adit)
adit_warnings(adit_e2e_tests)
gtest_discover_tests(adit_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)

add_test(NAME MainJob.RunsOnTheSampleLogsAndRoundTripsEveryFormat
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/main_job_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/main-job)
add_test(NAME Localize.RecoversFromKidnappingAndGlobalStartAndStaysLocalizedWhileLoading
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/localize_recovery_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/localize-recovery)
add_test(NAME Readme.TestCommandIsWhatCiRuns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_ci_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(MainJob.RunsOnTheSampleLogsAndRoundTripsEveryFormat Readme.TestCommandIsWhatCiRuns
                     Localize.RecoversFromKidnappingAndGlobalStartAndStaysLocalizedWhileLoading PROPERTIES LABELS e2e)
# The main job's project (a SLAM run, a grid made from its trajectory, a merge) is what the
# studio's review of a map with a 3D map behind it is tested on.
set_tests_properties(MainJob.RunsOnTheSampleLogsAndRoundTripsEveryFormat PROPERTIES FIXTURES_SETUP main_job_project)
