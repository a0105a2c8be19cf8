cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's config needs MPI::MPI_C (platform.md).
project(MotionDiff VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOTIONDIFF_BUILD_GUI "Build the Qt6/VTK desktop application" ON)
option(MOTIONDIFF_BUILD_TESTS "Build the test suite" ON)
option(MOTIONDIFF_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MOTIONDIFF_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
set(_fuzz_default OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(_fuzz_default ON)
endif()
option(MOTIONDIFF_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" ${_fuzz_default})

add_compile_options(-Wall -Wextra -Wpedantic)
if(MOTIONDIFF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 with ASan at -O1 warns "may be used uninitialized" inside libstdc++'s
  # std::regex (a known false positive of the sanitizer's instrumentation); the
  # release build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# Where the shared real-data suite lives (beside the checkout); tests skip clearly when absent.
get_filename_component(MOTIONDIFF_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(MOTIONDIFF_SHARED_DATA "${MOTIONDIFF_SHARED_DATA}" CACHE PATH "The shared data suite")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# core stages in dependency order; each is a folder of core/ and of tests/core/.
set(MD_STAGES io signal body features match segment analysis)
add_subdirectory(core)
# The report library (Qt, no VTK) comes with the GUI; the report tool that
# `motiondiff-cli report` runs links it too (app/CMakeLists.txt).
if(MOTIONDIFF_BUILD_GUI)
  add_subdirectory(ui/report)
endif()
add_subdirectory(app)
if(MOTIONDIFF_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(MOTIONDIFF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOTIONDIFF_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(packaging/Packaging.cmake)
