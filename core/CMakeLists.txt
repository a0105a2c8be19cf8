# core: the engine. Eigen and the standard library only: no Qt, no VTK.
# Each stage (io, signal, body, features, match, segment, analysis) compiles
# as its own object library so a stage builds and tests on its own;
# motiondiff_core bundles them into the one static library the programs link.
# MD_STAGES (the stage folders, in dependency order) is set by the top-level CMakeLists.txt.
set(_chain)
set(_all)
foreach(stage IN LISTS MD_STAGES)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/detail/*.cpp)
  if(_src)
    add_library(md_${stage} OBJECT ${_src})
    target_include_directories(md_${stage} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(md_${stage} PUBLIC Eigen3::Eigen Threads::Threads)
    target_compile_definitions(md_${stage} PUBLIC EIGEN_MPL2_ONLY
      PRIVATE MOTIONDIFF_SOURCE_RESOURCES="${CMAKE_SOURCE_DIR}/resources")
    list(APPEND _chain md_${stage})
    list(APPEND _all $<TARGET_OBJECTS:md_${stage}>)
  endif()
  # The object libraries a test of this stage links: this stage and those before it.
  set_property(GLOBAL PROPERTY MD_CHAIN_${stage} ${_chain})
endforeach()

add_library(motiondiff_core STATIC ${_all})
target_include_directories(motiondiff_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motiondiff_core PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_definitions(motiondiff_core PUBLIC EIGEN_MPL2_ONLY)
