# CLI tests through the real executable, all labelled "cli". One driver,
# run_case.cmake, runs a command and checks how it ended (exit code, stderr/stdout
# regexes, JSON keys and values, files written or not). Cases are listed per area:
#   design_cases.cmake  design examples (data/examples/*design*.json), outputs, sweeps,
#                       invalid design configs (bad/)
#   scene_cases.cmake   scene examples, simulate runs, invalid scenes (scenes/)
# A new case is one voidspan_cli_test() call (or one file picked up by a glob).

# voidspan_cli_test(NAME EXIT code ARGS a b ... [CLEAN dir] [MAX_SECONDS s] [ERR re ...]
#                   [OUT re ...] [KEYS k ...] [EQUAL path=v ...] [RANGE path=lo:hi ...]
#                   [FILES f ...] [ABSENT f ...] [FILE_REGEX f=re ...] [ENV VAR=v ...])
# Lists are passed to the driver joined with "|", so no value may contain "|" or ";".
function(voidspan_cli_test name)
  cmake_parse_arguments(T "" "EXIT;CLEAN;MAX_SECONDS" "ARGS;ERR;OUT;KEYS;EQUAL;RANGE;FILES;ABSENT;FILE_REGEX;ENV" ${ARGN})
  set(defs -DEXE=$<TARGET_FILE:voidspan> -DEXPECT_EXIT=${T_EXIT})
  if(T_CLEAN)
    list(APPEND defs -DCLEAN_DIR=${T_CLEAN})
  endif()
  if(T_MAX_SECONDS)
    list(APPEND defs -DMAX_SECONDS=${T_MAX_SECONDS})
  endif()
  foreach(pair "ARGS;T_ARGS" "EXPECT_ERR;T_ERR" "EXPECT_OUT;T_OUT" "JSON_KEYS;T_KEYS" "JSON_EQUAL;T_EQUAL"
               "JSON_RANGE;T_RANGE" "EXPECT_FILES;T_FILES" "ABSENT_FILES;T_ABSENT" "FILE_REGEX;T_FILE_REGEX"
               "RUN_ENV;T_ENV")
    list(GET pair 0 var)
    list(GET pair 1 src)
    if(${src})
      string(REPLACE ";" "|" joined "${${src}}")
      list(APPEND defs "-D${var}=${joined}")
    endif()
  endforeach()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "cli" TIMEOUT 120)
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/design_cases.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/scene_cases.cmake)
