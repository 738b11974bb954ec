# app/: thin front ends over the engine.
adit_library(adit_cli
  SOURCES adit/cli.cpp adit/cmd_convert.cpp adit/cmd_correct.cpp adit/cmd_export.cpp adit/cmd_info.cpp adit/cmd_simulate.cpp adit/cmd_slam.cpp adit/cmd_eval.cpp adit/cmd_grid.cpp adit/cmd_localize.cpp adit/cmd_mapcheck.cpp adit/cmd_merge.cpp adit/progress_printer.cpp
  DEPS adit_core adit_io_ros adit_io_files adit_io_pcl adit_simulator adit_lio adit_eval adit_grid adit_amcl adit_correct adit_merge CLI11::CLI11
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_executable(adit adit/main.cpp)
target_link_libraries(adit PRIVATE adit_cli)
adit_warnings(adit)
install(TARGETS adit RUNTIME DESTINATION bin)

if(ADIT_BUILD_GUI)
  add_subdirectory(studio)
endif()
