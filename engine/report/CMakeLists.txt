# engine/report: a pipeline run's report: report.json (the numbers of every step's results,
# the map versions, reviews and bundles) and its HTML page from a mustache template (mstch).
find_package(mstch REQUIRED)
# The template is built into the program (the report works from an installed package too).
# report.html.mustache is the pipeline report's page, results.html.mustache one run's results
# page in the studio (Qt's rich text: a smaller HTML and CSS).
set(templates ${CMAKE_CURRENT_SOURCE_DIR}/report.html.mustache ${CMAKE_CURRENT_SOURCE_DIR}/results.html.mustache)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${templates})
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report.html.mustache ADIT_REPORT_TEMPLATE)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/results.html.mustache ADIT_RESULTS_TEMPLATE)
configure_file(report_template.hpp.in ${PROJECT_BINARY_DIR}/generated/engine/report/report_template.hpp @ONLY)

adit_library(adit_report
  SOURCES localization_replay.cpp report_data.cpp report_html.cpp run_results.cpp run_series.cpp
  DEPS adit_core adit_amcl adit_project adit_bundle adit_io_files nlohmann_json::nlohmann_json
  PRIVATE_DEPS mstch::mstch Boost::headers)
