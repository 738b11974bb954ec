# Test fixtures that need ROS bags: the deterministic sample log and its command-line maker.
adit_library(adit_test_bag_support SOURCES ${CMAKE_CURRENT_LIST_DIR}/sample_bag.cpp DEPS adit_io_ros)
add_executable(adit_make_test_bag ${CMAKE_CURRENT_LIST_DIR}/make_test_bag.cpp)
target_link_libraries(adit_make_test_bag PRIVATE adit_test_bag_support)
adit_warnings(adit_make_test_bag)
