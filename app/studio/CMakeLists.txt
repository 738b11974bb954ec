# app/studio: adit-studio, the Qt + VTK main window over the engine (wiring only). The
# window is a library so that the end-to-end GUI tests drive the same code.
include(AditGui)

adit_library(adit_studio
  SOURCES documents.cpp info_page.cpp main_window.cpp main_window_menus.cpp main_window_frames.cpp main_window_open.cpp main_window_pages.cpp main_window_run.cpp map_edit_tools.cpp map_version_box.cpp merge_page.cpp bundle_page.cpp review_page.cpp zone_editor.cpp zones_page.cpp
          project_tree.cpp replay_items.cpp replay_page.cpp results_page.cpp run_plots.cpp screenshot.cpp step_page.cpp tool_column.cpp undo_commands.cpp user_guide.cpp view_frames.cpp welcome_page.cpp
          ${PROJECT_SOURCE_DIR}/docs/guide.qrc
  DEPS adit_widgets adit_project adit_report_writer adit_io_ros adit_io_files adit_io_pcl adit_simulator Qt5::Widgets VTK::GUISupportQt
       VTK::RenderingOpenGL2)
target_compile_definitions(adit_studio PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS adit_studio MODULES ${ADIT_VTK_AUTOINIT_MODULES})

add_executable(adit-studio main.cpp)
target_link_libraries(adit-studio PRIVATE adit_studio)
adit_warnings(adit-studio)
vtk_module_autoinit(TARGETS adit-studio MODULES ${ADIT_VTK_AUTOINIT_MODULES})
install(TARGETS adit-studio RUNTIME DESTINATION bin)
