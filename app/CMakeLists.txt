# Thin executables. The CLI is core only; every command lives in its own file
# under cli/ and registers itself (cli/Command.h).
file(GLOB _cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(motiondiff-cli ${_cli})
target_link_libraries(motiondiff-cli PRIVATE motiondiff_core)
target_compile_definitions(motiondiff-cli PRIVATE MOTIONDIFF_VERSION="${PROJECT_VERSION}")
install(TARGETS motiondiff-cli RUNTIME DESTINATION bin)

if(MOTIONDIFF_BUILD_GUI)
  add_executable(motiondiff gui/main.cpp)
  target_link_libraries(motiondiff PRIVATE motiondiff_ui)
  install(TARGETS motiondiff RUNTIME DESTINATION bin)
endif()
