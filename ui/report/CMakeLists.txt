# ui/report: the coach's exports (plots as PNG/SVG/PDF, the findings' CSV and
# JSON, the aligned motions as C3D/TRC, an MP4 of both skeletons, the A4 PDF
# report), drawn with Qt's painters and Charts and encoded with OpenCV. No
# VTK and no OpenGL, so it runs without a display: motiondiff-cli's `report`
# links it as the GUI does, and both write the same files from one code path.
find_package(Qt6 REQUIRED COMPONENTS Widgets Gui Charts Svg PrintSupport)
# Components listed, or OpenCV_LIBS pulls highgui which links Qt5 (platform.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

file(GLOB _report CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(motiondiff_report STATIC ${_report})
set_target_properties(motiondiff_report PROPERTIES AUTOMOC ON)
# Headers are included as "report/X.h", from the ui folder.
target_include_directories(motiondiff_report PUBLIC ${CMAKE_SOURCE_DIR}/ui)
target_link_libraries(motiondiff_report PUBLIC motiondiff_core Qt6::Widgets Qt6::Gui Qt6::Charts
  Qt6::Svg PRIVATE Qt6::PrintSupport ${OpenCV_LIBS})
target_compile_definitions(motiondiff_report PRIVATE MOTIONDIFF_VERSION="${PROJECT_VERSION}")
