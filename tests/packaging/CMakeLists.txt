# Packaging checks (label packaging): the desktop entry, the MIME types, and
# the Debian package CPack makes, built, unpacked and run, and checked by
# lintian. The scripts are in packaging/; exit code 77 is a clear skip (a tool
# is missing). packaging/test.sh runs them with the rest under xvfb-run.
set(_pkg ${CMAKE_SOURCE_DIR}/packaging)
execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE _arch
                OUTPUT_STRIP_TRAILING_WHITESPACE)
set(_deb ${CMAKE_BINARY_DIR}/package/motiondiff_${PROJECT_VERSION}_${_arch}.deb)

# desktop-file-validate exits 0 on some problems it only prints: any error or
# warning line fails the test (hints pass).
add_test(NAME packaging.desktop_entry
  COMMAND sh -c "command -v desktop-file-validate >/dev/null || { echo 'SKIP: desktop-file-validate is not installed (packaging/install-deps.sh installs it)'; exit 77; }; desktop-file-validate \"$0\"; r=$?; echo \"desktop-file-validate: $r\"; exit $r"
          ${CMAKE_SOURCE_DIR}/resources/desktop/motiondiff.desktop)
set_tests_properties(packaging.desktop_entry PROPERTIES FAIL_REGULAR_EXPRESSION "error:|warning:")
add_test(NAME packaging.mime COMMAND bash ${_pkg}/check-mime.sh ${CMAKE_SOURCE_DIR})
add_test(NAME packaging.deb_build
  COMMAND bash ${_pkg}/build-deb.sh ${CMAKE_BINARY_DIR} ${_deb} ${CMAKE_CPACK_COMMAND})
add_test(NAME packaging.deb_run
  COMMAND bash ${_pkg}/check-deb.sh ${_deb} ${CMAKE_SOURCE_DIR} ${PROJECT_VERSION})
add_test(NAME packaging.lintian COMMAND bash ${_pkg}/check-lintian.sh ${_deb})
set_tests_properties(packaging.deb_build PROPERTIES FIXTURES_SETUP deb)
set_tests_properties(packaging.deb_run packaging.lintian PROPERTIES FIXTURES_REQUIRED deb)
set_tests_properties(packaging.desktop_entry packaging.mime packaging.deb_build packaging.deb_run
  packaging.lintian PROPERTIES LABELS packaging SKIP_RETURN_CODE 77 TIMEOUT 300)
