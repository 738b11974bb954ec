# Helpers shared by the test programs: temporary folders and small fixtures.
adit_library(adit_test_support SOURCES fault_injection.cpp temp_dir.cpp DEPS adit_core)
include(${CMAKE_CURRENT_SOURCE_DIR}/ros.cmake)

# Simulated sample logs, cached in the build tree.
adit_library(adit_test_sample_logs SOURCES sample_logs.cpp DEPS adit_simulator)
target_compile_definitions(adit_test_sample_logs PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         ADIT_SAMPLE_CACHE_DIR="${PROJECT_BINARY_DIR}/sample_cache")
