# QtTest GUI tests: one executable per file. They draw the 3D view, so the
# test command runs ctest under `xvfb-run -a` (packaging/test.sh).
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
# test_video writes and reads test videos itself, test_report decodes the report's. Components listed, or
# OpenCV_LIBS pulls highgui which links Qt5 (platform.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
file(GLOB _uitests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(CMAKE_AUTOMOC ON)
# One precompiled header for every GUI test (UiTestSupport.h: Qt, QtTest and
# the main window's headers): 11 of a test file's 13 s of compiling went to
# parsing them. Built with the tests' settings, then reused by each.
add_library(ui_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/PchAnchor.cpp)
set(_ui_test_defs MD_SHARED_DATA="${MOTIONDIFF_SHARED_DATA}" MD_TEST_DATA="${MD_TEST_DATA}"
  MD_GUI="$<TARGET_FILE:motiondiff>" MD_CLI="$<TARGET_FILE:motiondiff-cli>")
target_link_libraries(ui_test_pch PRIVATE motiondiff_ui Qt6::Test)
target_include_directories(ui_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ui_test_pch PRIVATE ${_ui_test_defs})
target_precompile_headers(ui_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/UiTestSupport.h)
foreach(src IN LISTS _uitests)
  # test_x.cpp -> executable ui_test_x (core's stage tests are test_<stage>), ctest ui.test_x.
  get_filename_component(name ${src} NAME_WE)
  set(exe ui_${name})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE motiondiff_ui Qt6::Test)
  target_precompile_headers(${exe} REUSE_FROM ui_test_pch)
  if(name STREQUAL "test_video" OR name STREQUAL "test_report")
    target_link_libraries(${exe} PRIVATE ${OpenCV_LIBS})
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # MD_GUI / MD_CLI: the real binaries, for the tests of their command lines
  # and of the GUI agreeing with the CLI.
  target_compile_definitions(${exe} PRIVATE ${_ui_test_defs})
  add_dependencies(${exe} motiondiff motiondiff-cli)
  add_test(NAME ui.${name} COMMAND ${exe})
  # Alone on the machine: the GUI tests measure latency and render times.
  set_tests_properties(ui.${name} PROPERTIES TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
endforeach()
