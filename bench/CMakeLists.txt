# Google Benchmark programs: one per file. Figures go into docs/performance.md.
find_package(benchmark REQUIRED)
file(GLOB _bench CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS _bench)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE motiondiff_core benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE MD_SHARED_DATA="${MOTIONDIFF_SHARED_DATA}")
endforeach()
