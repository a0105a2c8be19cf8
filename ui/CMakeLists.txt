# ui: Qt6 Widgets + VTK. VTK headers stay inside ui/view (the rest of ui/
# talks to the 3D view through its own class), as F3D hides VTK behind its API.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Charts Svg PrintSupport Concurrent)
# List components, and only non-Qt ones: without components VTK's config
# looks for Qt5 and fails (platform.md).
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonColor CommonMath CommonTransforms
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingContextOpenGL2
  RenderingLOD InteractionStyle InteractionWidgets FiltersSources FiltersCore FiltersGeneral
  FiltersModeling ImagingCore IOImage IOGeometry IOLegacy)
# Components listed, or OpenCV_LIBS pulls highgui which links Qt5.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE _ui CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# ui/report is its own library (report/CMakeLists.txt, added before app/).
list(FILTER _ui EXCLUDE REGEX "/ui/report/")
add_library(motiondiff_ui STATIC ${_ui} ${CMAKE_SOURCE_DIR}/resources/resources.qrc)
target_include_directories(motiondiff_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motiondiff_ui PUBLIC motiondiff_core motiondiff_report Qt6::Widgets Qt6::OpenGL
  Qt6::OpenGLWidgets Qt6::Charts Qt6::Svg Qt6::PrintSupport Qt6::Concurrent
  PRIVATE ${VTK_LIBRARIES} ${OpenCV_LIBS})
target_compile_definitions(motiondiff_ui PUBLIC
  MOTIONDIFF_DEMO_DIR="${CMAKE_SOURCE_DIR}/resources/demo"
  MOTIONDIFF_RESOURCE_DIR="${CMAKE_SOURCE_DIR}/resources"
  MOTIONDIFF_VERSION="${PROJECT_VERSION}")
# The About box names VTK's version; VTK headers stay in ui/view, so CMake tells it.
set_property(SOURCE widgets/AboutDialog.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  MD_VTK_VERSION="${VTK_VERSION}")
vtk_module_autoinit(TARGETS motiondiff_ui MODULES ${VTK_LIBRARIES})
