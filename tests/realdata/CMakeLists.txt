# Real logs: MRPT's rawlogs (Debian's mrpt-common, read with libmrpt-obs-dev) turned into
# bags, so that Adit's steps run on data no simulator made. Built when MRPT is installed
# (packaging/install-deps.sh installs it); tests/bench/mrpt_localization.sh compares
# `adit localize` with MRPT's pf-localization on them.
find_package(mrpt-obs QUIET)
if(NOT mrpt-obs_FOUND)
  message(STATUS "MRPT (libmrpt-obs-dev) not found: the real-log tests are not built")
  return()
endif()

add_executable(adit_rawlog_to_bag rawlog_to_bag.cpp)
target_link_libraries(adit_rawlog_to_bag PRIVATE adit_io_ros adit_io_files mrpt::obs)
adit_warnings(adit_rawlog_to_bag)

add_test(NAME RealLog.MalagaLogIsTrackedAndFoundFromAGlobalStartWithin10cmRmseOfIcpSlam
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realdata_localize_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/malaga)
set_tests_properties(RealLog.MalagaLogIsTrackedAndFoundFromAGlobalStartWithin10cmRmseOfIcpSlam PROPERTIES LABELS e2e
                     TIMEOUT 300)
