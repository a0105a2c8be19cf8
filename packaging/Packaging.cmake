# Installable package (cpack -G DEB). The demo takes in resources/demo have no
# stated licence: they are used in the repository only and never installed.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/markersets DESTINATION share/motiondiff
        OPTIONAL)
set(CPACK_PACKAGE_NAME motiondiff)
set(CPACK_PACKAGE_VENDOR "MotionDiff")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Compare an expert's and a novice's motion-capture takes")
set(CPACK_PACKAGE_CONTACT "MotionDiff developers")
set(CPACK_GENERATOR TGZ)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
