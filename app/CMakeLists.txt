# Thin executables. Every command of motiondiff-cli lives in its own file
# under cli/ (cmd_*.cpp) and registers itself (cli/Command.h); the rest of
# cli/ is what commands share (md_cli_common). motiondiff-cli is core only.
file(GLOB _commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cpp)
file(GLOB _common CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM _common ${_commands} ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(md_cli_common OBJECT ${_common})
target_link_libraries(md_cli_common PUBLIC motiondiff_core)
# report/ReportFormats.h: the report's format words (header only, no Qt).
target_include_directories(md_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli
  PRIVATE ${CMAKE_SOURCE_DIR}/ui)

add_executable(motiondiff-cli cli/main.cpp ${_commands})
target_link_libraries(motiondiff-cli PRIVATE md_cli_common motiondiff_core)
target_compile_definitions(motiondiff-cli PRIVATE MOTIONDIFF_VERSION="${PROJECT_VERSION}")
install(TARGETS motiondiff-cli RUNTIME DESTINATION bin)

if(MOTIONDIFF_BUILD_GUI)
  add_executable(motiondiff gui/main.cpp)
  target_link_libraries(motiondiff PRIVATE motiondiff_ui)
  install(TARGETS motiondiff RUNTIME DESTINATION bin)

  # The report tool `motiondiff-cli report` runs (cli/cmd_report.cpp): Qt
  # and OpenCV load only for it. Beside motiondiff-cli in the build tree.
  add_executable(motiondiff-report report/main.cpp)
  target_link_libraries(motiondiff-report PRIVATE md_cli_common motiondiff_report)
  install(TARGETS motiondiff-report RUNTIME DESTINATION lib/motiondiff)
endif()
