find_package(GTest REQUIRED)
include(GoogleTest)

set(MD_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

# The tests' own code at -O1 (the libraries under test keep their level): half
# the compile time of -O3 for the template-heavy test files (test_dtw.cpp 50 s
# against 24 s, a GUI test 18 s against 13 s), a quarter of the suite's build.
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  add_compile_options(-O1)
endif()

# One GoogleTest executable per core stage: tests/core/<stage>/*.cpp.
foreach(stage IN LISTS MD_STAGES)
  file(GLOB _tsrc CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/${stage}/*.cpp)
  if(_tsrc)
    get_property(_chain GLOBAL PROPERTY MD_CHAIN_${stage})
    add_executable(test_${stage} ${_tsrc} ${CMAKE_CURRENT_SOURCE_DIR}/support/TestData.cpp)
    target_include_directories(test_${stage} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_link_libraries(test_${stage} PRIVATE ${_chain} GTest::gtest GTest::gtest_main GTest::gmock)
    target_compile_definitions(test_${stage} PRIVATE
      MD_SHARED_DATA="${MOTIONDIFF_SHARED_DATA}" MD_TEST_DATA="${MD_TEST_DATA}"
      MD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    # GoogleTest and Eigen parsed once per executable, not once per file
    # (3.5 s of each test file's compile).
    target_precompile_headers(test_${stage} PRIVATE <gtest/gtest.h> <Eigen/Dense> <string> <vector>)
    gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# Tests of the command-line tool (tests/app/*.cpp, GoogleTest, run the real binary).
file(GLOB _app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/test_*.cpp)
if(_app_tests)
  add_executable(test_cli ${_app_tests} ${CMAKE_CURRENT_SOURCE_DIR}/support/TestData.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/app/CliRun.cpp)
  target_include_directories(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${CMAKE_CURRENT_SOURCE_DIR}/app)
  target_link_libraries(test_cli PRIVATE motiondiff_core GTest::gtest GTest::gtest_main)
  target_precompile_headers(test_cli PRIVATE <gtest/gtest.h> <string> <vector>)
  target_compile_definitions(test_cli PRIVATE
    MD_SHARED_DATA="${MOTIONDIFF_SHARED_DATA}" MD_TEST_DATA="${MD_TEST_DATA}"
    MD_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MD_CLI="$<TARGET_FILE:motiondiff-cli>")
  add_dependencies(test_cli motiondiff-cli)
  if(TARGET motiondiff-report)  # `motiondiff-cli report` runs it (built with the GUI)
    add_dependencies(test_cli motiondiff-report)
  endif()
  gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# One formatting for the whole tree (.clang-format): any drift fails the suite.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME style.clang_format
    COMMAND sh -c "find core app ui tests bench -name '*.cpp' -o -name '*.h' | xargs '${CLANG_FORMAT}' --dry-run -Werror"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()

if(MOTIONDIFF_BUILD_GUI)
  add_subdirectory(ui)
  # The package needs the GUI; sanitizer builds make none.
  if(NOT MOTIONDIFF_SANITIZE)
    add_subdirectory(packaging)
  endif()
endif()
if(MOTIONDIFF_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
