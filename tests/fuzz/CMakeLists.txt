# libFuzzer targets, one per reader (tests/fuzz/fuzz_*.cpp); clang only.
# How to run them for hours: docs/fuzzing.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "fuzz targets need clang; skipped")
  return()
endif()
file(GLOB _fuzz CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
# The readers are the io stage: link its chain, not the whole core, so the CI's
# fuzz build compiles 18 files under clang's sanitizers instead of 90.
get_property(_io_chain GLOBAL PROPERTY MD_CHAIN_io)
foreach(src IN LISTS _fuzz)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${_io_chain})

  # Smoke test: a fixed, seeded number of runs over the seed corpus (the
  # repository's samples and fuzz regressions of the format, and the shared
  # suite when present). New inputs go to a scratch corpus in the build tree,
  # never into the source tree.
  string(REPLACE "fuzz_" "" fmt ${name})
  set(_seeds ${MD_TEST_DATA}/${fmt})
  if(EXISTS ${MD_TEST_DATA}/fuzz-regressions/${fmt})
    list(APPEND _seeds ${MD_TEST_DATA}/fuzz-regressions/${fmt})
  endif()
  if(fmt STREQUAL "c3d")
    list(APPEND _seeds ${MOTIONDIFF_SHARED_DATA}/c3d-org ${MOTIONDIFF_SHARED_DATA}/choreonet/c3d)
  else()
    list(APPEND _seeds ${MOTIONDIFF_SHARED_DATA}/${fmt})
  endif()
  set(_existing)
  foreach(d IN LISTS _seeds)
    if(IS_DIRECTORY ${d})
      list(APPEND _existing ${d})
    endif()
  endforeach()
  # The scratch corpus starts empty each time so a run is the same every time.
  set(_scratch ${CMAKE_CURRENT_BINARY_DIR}/corpus-${fmt})
  add_test(NAME ${name}_scratch
           COMMAND ${CMAKE_COMMAND} -DDIR=${_scratch} -P ${CMAKE_CURRENT_BINARY_DIR}/reset-dir.cmake)
  set_tests_properties(${name}_scratch PROPERTIES LABELS fuzz FIXTURES_SETUP ${name}_scratch)
  # Through RunSmoke.cmake, which repeats why a failed run failed at its end.
  set(_smoke_args -runs=2000 -seed=1 -max_len=65536 -rss_limit_mb=2048 -timeout=25
                  -print_final_stats=1 ${_scratch} ${_existing})
  string(REPLACE ";" "|" _smoke_args "${_smoke_args}")
  add_test(NAME ${name}_smoke
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}> "-DARGS=${_smoke_args}"
                   -DARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/artifacts-${fmt}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/RunSmoke.cmake)
  set_tests_properties(${name}_smoke PROPERTIES LABELS fuzz TIMEOUT 300
                       FIXTURES_REQUIRED ${name}_scratch)
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/reset-dir.cmake
     "file(REMOVE_RECURSE \${DIR})\nfile(MAKE_DIRECTORY \${DIR})\n")
