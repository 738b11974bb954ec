# Qt 5 and VTK 9 for the workstation (widgets/, app/studio/, tests/widgets/). Included by
# each of those folders: imported targets are folder-scoped. Their headers come in as
# SYSTEM includes (imported targets), so our warnings-as-errors stay on our own code.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets OpenGL Test)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonTransforms RenderingCore RenderingOpenGL2 RenderingAnnotation
  RenderingFreeType InteractionStyle GUISupportQt IOImage ImagingCore FiltersSources)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# The VTK modules that need their object factories registered in every GUI target.
set(ADIT_VTK_AUTOINIT_MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType VTK::GUISupportQt)
