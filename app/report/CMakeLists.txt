# app/report: a pipeline run's report folder (report.json, figures, index.html). The figures
# need Qt (QCustomPlot) and VTK (offscreen); without the GUI libraries the report keeps its
# tables and says why the figures are missing.
if(ADIT_BUILD_GUI)
  include(AditGui)
  set(CMAKE_AUTOMOC OFF)  # no QObject here
  find_package(Qt5 5.15 REQUIRED COMPONENTS PrintSupport)  # QCustomPlot links it
  find_package(QCustomPlot REQUIRED)
  find_package(X11 REQUIRED)
  adit_library(adit_report_writer
    SOURCES write_report.cpp report_figures.cpp plot_figures.cpp cloud_figures.cpp
    DEPS adit_report adit_io_files adit_io_pcl
    PRIVATE_DEPS QCustomPlot::QCustomPlot Qt5::Widgets X11::X11
                 VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation
                 VTK::RenderingFreeType VTK::IOImage)
  vtk_module_autoinit(TARGETS adit_report_writer MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
else()
  adit_library(adit_report_writer SOURCES write_report.cpp no_figures.cpp DEPS adit_report)
endif()
