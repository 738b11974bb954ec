# app/: thin front ends over the engine.
add_subdirectory(report)
adit_library(adit_cli
  SOURCES adit/bench_table.cpp adit/cli.cpp adit/cmd_bench.cpp adit/cmd_convert.cpp adit/cmd_export.cpp adit/cmd_info.cpp adit/cmd_bundle.cpp adit/cmd_merge.cpp adit/cmd_pipeline.cpp adit/cmd_project.cpp adit/cmd_review.cpp
          adit/cmd_simulate.cpp adit/cmd_steps.cpp adit/cmd_zones.cpp adit/progress_printer.cpp adit/step_command.cpp
  DEPS adit_core adit_io_ros adit_io_files adit_io_pcl adit_project adit_pipeline adit_report_writer CLI11::CLI11
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_executable(adit adit/main.cpp)
target_link_libraries(adit PRIVATE adit_cli)
adit_warnings(adit)
install(TARGETS adit RUNTIME DESTINATION bin)

if(ADIT_BUILD_GUI)
  add_subdirectory(studio)
endif()
