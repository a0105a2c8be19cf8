# Runs one libFuzzer smoke test (tests/fuzz/CMakeLists.txt). When it fails, the
# lines that say why are repeated at the end: a CI log keeps its head and tail,
# and libFuzzer's report ends with a long stack trace that hides them.
#   cmake -DFUZZER=<exe> -DARGS=<arguments joined by |> -DARTIFACTS=<dir> -P RunSmoke.cmake
string(REPLACE "|" ";" _args "${ARGS}")
file(REMOVE_RECURSE "${ARTIFACTS}")  # this run's inputs only
file(MAKE_DIRECTORY "${ARTIFACTS}")
execute_process(COMMAND "${FUZZER}" -artifact_prefix=${ARTIFACTS}/ ${_args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL
         "[^\n]*(check failed|terminate called|what\\(\\)|ERROR|SUMMARY|runtime error|Test unit written)[^\n]*"
         why "${out}")
  list(JOIN why "\n" why)
  file(GLOB inputs "${ARTIFACTS}/*")
  set(kept "")
  foreach(f IN LISTS inputs)
    file(SIZE "${f}" n)
    file(SHA1 "${f}" h)
    string(APPEND kept "\n  ${f} (${n} bytes, sha1 ${h})")
  endforeach()
  message(FATAL_ERROR "fuzz smoke failed (exit ${rc}). Why:\n${why}\nInput kept:${kept}")
endif()
