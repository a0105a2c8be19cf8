# The installable package: `cpack` in the build folder makes a Debian package
# (README, "Install as a package"). It installs the two programs (their
# install() rules are in app/CMakeLists.txt), the marker sets where core looks
# for them beside the executable (analysis/PreparedTake.cpp,
# markerSetDirectory(): BIN/../share/motiondiff/markersets), a desktop entry,
# icon and MIME types so a double click on a take opens it, a man page per
# program and the batch examples. The demo takes in resources/demo have no
# stated licence: they are used in the repository only and never installed.
# Lintian's findings and what was done about each: packaging/lintian.md.
set(MD_DOC share/doc/motiondiff)

# What lintian asks of a program (packaging/lintian.md): every symbol bound at
# start-up so the relocations can be read-only (relro is the toolchain's
# default; only the two programs relink), and, in the installed copy, no
# compiler-version .comment section (dh_strip removes it too). The programs'
# own install() rules (app/CMakeLists.txt) run before this one.
foreach(_exe motiondiff-cli motiondiff)
  if(TARGET ${_exe})
    target_link_options(${_exe} PRIVATE -Wl,-z,relro,-z,now)
    install(CODE "execute_process(COMMAND \"${CMAKE_OBJCOPY}\" --remove-section=.comment
                  \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/bin/${_exe}\" COMMAND_ERROR_IS_FATAL ANY)")
  endif()
endforeach()

install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/markersets DESTINATION share/motiondiff
        FILES_MATCHING PATTERN "*.json")
install(FILES ${CMAKE_SOURCE_DIR}/resources/desktop/motiondiff.desktop
        DESTINATION share/applications)
install(FILES ${CMAKE_SOURCE_DIR}/resources/desktop/motiondiff-mime.xml
        DESTINATION share/mime/packages RENAME motiondiff.xml)
install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/motiondiff.svg
        DESTINATION share/icons/hicolor/scalable/apps)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/debian/copyright DESTINATION ${MD_DOC})
install(FILES ${CMAKE_SOURCE_DIR}/docs/batch.md ${CMAKE_SOURCE_DIR}/packaging/batch/tasks.sh
              ${CMAKE_SOURCE_DIR}/packaging/batch/motiondiff-array.sbatch
        DESTINATION ${MD_DOC}/examples)

# Who answers for the package. A placeholder until the project has an address.
set(MOTIONDIFF_PACKAGE_MAINTAINER "MotionDiff developers <motiondiff@example.org>"
    CACHE STRING "The Debian package's Maintainer field")

find_program(MD_GZIP gzip REQUIRED)
# Debian's changelog (native package: changelog.gz), compressed without a
# timestamp; SOURCE_DATE_EPOCH, when set, fixes its date.
string(TIMESTAMP MD_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
set(MD_MAINTAINER "${MOTIONDIFF_PACKAGE_MAINTAINER}")
configure_file(${CMAKE_SOURCE_DIR}/packaging/debian/changelog.in
               ${CMAKE_BINARY_DIR}/packaging/changelog @ONLY)
execute_process(COMMAND ${MD_GZIP} -9nf ${CMAKE_BINARY_DIR}/packaging/changelog)
install(FILES ${CMAKE_BINARY_DIR}/packaging/changelog.gz DESTINATION ${MD_DOC})

# A man page per program, written at build time from its template in
# packaging/man and the program's own --help (packaging/ManPage.cmake). Not
# for sanitizer builds (the asan and fuzz presets), which make no package.
function(md_man_page program)
  set(page ${CMAKE_BINARY_DIR}/man/${program}.1)
  set(template ${CMAKE_SOURCE_DIR}/packaging/man/${program}.1.in)
  add_custom_command(
    OUTPUT ${page}.gz
    # The GUI's --help needs a QApplication, not a display.
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${CMAKE_COMMAND}
            -DEXE=$<TARGET_FILE:${program}> -DTEMPLATE=${template} -DOUT=${page}
            -DVERSION=${PROJECT_VERSION} ${ARGN} -P ${CMAKE_SOURCE_DIR}/packaging/ManPage.cmake
    COMMAND ${MD_GZIP} -9nf ${page}
    DEPENDS ${program} ${template} ${CMAKE_SOURCE_DIR}/packaging/ManPage.cmake
    COMMENT "Man page ${program}.1 from ${program} --help"
    VERBATIM)
  add_custom_target(man_${program} ALL DEPENDS ${page}.gz)
  install(FILES ${page}.gz DESTINATION share/man/man1)
endfunction()
if(NOT MOTIONDIFF_SANITIZE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  md_man_page(motiondiff-cli -DCOMMANDS=ON)
  if(MOTIONDIFF_BUILD_GUI)
    md_man_page(motiondiff)
  endif()
endif()

set(CPACK_PACKAGE_NAME motiondiff)
set(CPACK_PACKAGE_VENDOR "MotionDiff")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "compare an expert's and a novice's motion-capture takes")
set(CPACK_PACKAGE_DESCRIPTION
    "MotionDiff shows a dance or sports coach how a novice's motion differs from an\n"
    "expert's. It loads two optical motion-capture takes (C3D, TRC or BVH), cleans\n"
    "them, cuts them into motions, finds which motions correspond with dynamic time\n"
    "warping, plays both skeletons in one 3D view synchronised along the warping\n"
    "path and highlights the markers that differ most.\n"
    "\n"
    "The package holds the desktop application motiondiff and the batch tool\n"
    "motiondiff-cli, which runs the same analyses (identification experiments,\n"
    "alignment, motion search) over archives of takes.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "${MOTIONDIFF_PACKAGE_MAINTAINER}")
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The Depends field from the libraries the programs link (dpkg-shlibdeps,
# from dpkg-dev).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The GUI's 3D view needs an OpenGL driver, which no library dependency names.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
include(CPack)
