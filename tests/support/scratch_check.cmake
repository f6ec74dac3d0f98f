# support/scratch_check.cmake -- the test run's own temporary directory (TMPDIR of every
# test, tests/CMakeLists.txt): MODE=setup empties it before the tests, MODE=check fails
# when a test left a file or directory in it (tests clean up what they make).
if(MODE STREQUAL "setup")
  file(REMOVE_RECURSE "${DIR}")
  file(MAKE_DIRECTORY "${DIR}")
elseif(MODE STREQUAL "check")
  file(GLOB left LIST_DIRECTORIES true "${DIR}/*" "${DIR}/.*")
  list(FILTER left EXCLUDE REGEX "/\\.\\.?$")
  if(left)
    list(JOIN left "\n  " shown)
    message(FATAL_ERROR "tests left these in their temporary directory ${DIR}:\n  ${shown}\n"
                        "(a failed test keeps its scratch directory on purpose; otherwise use test::scratch_dir)")
  endif()
else()
  message(FATAL_ERROR "scratch_check.cmake: MODE must be setup or check, not '${MODE}'")
endif()
