# Writes a man page from its template and the program's own --help, so the
# page lists exactly the options the installed program takes. Run as
#   cmake -DEXE=program -DTEMPLATE=page.1.in -DOUT=page.1 -DVERSION=x.y.z
#         [-DCOMMANDS=ON] -P ManPage.cmake
# COMMANDS: also one subsection per command of `EXE --help`'s command list,
# from `EXE COMMAND --help` (motiondiff-cli).
cmake_minimum_required(VERSION 3.25)

function(md_help out)
  execute_process(COMMAND ${EXE} ${ARGN} --help OUTPUT_VARIABLE text ERROR_VARIABLE err
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${EXE} ${ARGN} --help failed (${rc}): ${err}")
  endif()
  # The program as a user types it, not the build's path to it (Qt's usage
  # line shows argv[0]).
  get_filename_component(program ${EXE} NAME)
  string(REPLACE "${EXE}" "${program}" text "${text}")
  # Verbatim in troff: backslashes as \e, minus signs as \- (options are typed
  # as ASCII hyphens), and a line starting with . or ' protected by \&.
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(REGEX REPLACE "\n+$" "" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

md_help(MD_HELP)
set(MD_COMMANDS "")
if(COMMANDS)
  execute_process(COMMAND ${EXE} --help OUTPUT_VARIABLE list)
  string(REGEX MATCH "commands:\n.*" list "${list}")
  string(REGEX MATCHALL "\n  [a-z][a-z-]*" names "${list}")
  foreach(name IN LISTS names)
    string(STRIP "${name}" name)
    md_help(usage ${name})
    string(APPEND MD_COMMANDS ".SS ${name}\n.nf\n${usage}\n.fi\n")
  endforeach()
  if(MD_COMMANDS STREQUAL "")
    message(FATAL_ERROR "${EXE} --help lists no commands")
  endif()
endif()
set(MD_VERSION "${VERSION}")
# SOURCE_DATE_EPOCH, when set, makes the date (and so the package) reproducible.
string(TIMESTAMP MD_DATE "%Y-%m-%d" UTC)
configure_file(${TEMPLATE} ${OUT} @ONLY)
