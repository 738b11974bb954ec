# widgets/: the Qt + VTK widgets of adit-studio (one library). They show engine artifacts;
# the engine stays Qt-free. They see engine/core only: reading files (app/studio/documents)
# and what needs the project or the step registry (project tree, step page) live in
# app/studio.
include(AditGui)
find_package(Qt5 5.15 REQUIRED COMPONENTS PrintSupport)  # QCustomPlot links it
find_package(QCustomPlot REQUIRED)

adit_library(adit_widgets
  SOURCES
    cloud_data.cpp cloud_lod.cpp cloud_refiner.cpp cloud_view.cpp cloud_view_actors.cpp color_map.cpp
    grid_map_images.cpp grid_map_view.cpp icons.cpp job.cpp job_panel.cpp layer_list.cpp log_panel.cpp
    parameter_editors.cpp parameter_panel.cpp plot_view.cpp timeline_bar.cpp
    ${PROJECT_SOURCE_DIR}/resources/adit.qrc
  DEPS adit_core Qt5::Widgets Qt5::OpenGL QCustomPlot::QCustomPlot
       VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation
       VTK::InteractionStyle VTK::GUISupportQt VTK::FiltersSources VTK::RenderingFreeType
  )
vtk_module_autoinit(TARGETS adit_widgets MODULES ${ADIT_VTK_AUTOINIT_MODULES})
