# CLI tests through the real executable, labelled "cli" (the golden runs of the
# examples: "regression"). One driver, run_case.cmake, runs a command and checks how it
# ended (exit code, stderr/stdout regexes, JSON keys and values, files written or not,
# and the --json output against a golden file). Cases are listed per area:
#   design_cases.cmake  design outputs, sweeps, invalid design configs (bad/), and the
#                       runner of design examples
#   scene_cases.cmake   simulate runs, invalid scenes (scenes/), and the runner of scene examples
#   compare_cases.cmake compare runs, invalid compare configs (compare/), and the runner of compare examples
#   examples.cmake      every data/examples/*.json, run by the runner of its "kind"
# A new case is one voidspan_cli_test() call.

# The executable the cases run: in a cross build (cmake/toolchain-aarch64.cmake) a
# wrapper that runs it through CMAKE_CROSSCOMPILING_EMULATOR, which ctest applies only
# to commands that are targets, not to what a cmake -P script starts.
set(VOIDSPAN_EXE $<TARGET_FILE:voidspan>)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/voidspan_emulated.sh
       CONTENT "#!/bin/sh\nexec ${emulator} \"$<TARGET_FILE:voidspan>\" \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(VOIDSPAN_EXE ${CMAKE_CURRENT_BINARY_DIR}/voidspan_emulated.sh)
endif()

# voidspan_cli_test(NAME EXIT code ARGS a b ... [CLEAN dir] [ERR re ...] [OUT re ...]
#                   [KEYS k ...] [EQUAL path=v ...] [RANGE path=lo:hi ...] [FILES f ...]
#                   [ABSENT f ...] [FILE_REGEX f=re ...] [ENV VAR=v ...]
#                   [GOLDEN file KIND kind EXAMPLE stem] [SAME_AS file KIND kind SAME_AS_SKIP k ...]
#                   [LABEL label] [MAX_SECONDS s])
# SAME_AS: the --json output equals another run's (its GOLDEN_ACTUAL file,
# golden_out/<test>.json) on every leaf but the kind's skipped keys and SAME_AS_SKIP.
# Lists are passed to the driver joined with "|", so no value may contain "|" or ";".
function(voidspan_cli_test name)
  cmake_parse_arguments(T "" "EXIT;CLEAN;GOLDEN;KIND;EXAMPLE;LABEL;MAX_SECONDS;SAME_AS"
                        "ARGS;ERR;OUT;KEYS;EQUAL;RANGE;FILES;ABSENT;FILE_REGEX;ENV;SAME_AS_SKIP" ${ARGN})
  set(defs -DEXE=${VOIDSPAN_EXE} -DEXPECT_EXIT=${T_EXIT})
  if(T_CLEAN)
    list(APPEND defs -DCLEAN_DIR=${T_CLEAN})
  endif()
  if(T_GOLDEN)
    list(APPEND defs -DGOLDEN=${T_GOLDEN} -DGOLDEN_KIND=${T_KIND} -DGOLDEN_EXAMPLE=${T_EXAMPLE}
         -DGOLDEN_TOOL=$<TARGET_FILE:voidspan_golden> -DGOLDEN_ACTUAL=${CMAKE_CURRENT_BINARY_DIR}/golden_out/${name}.json)
  endif()
  if(T_SAME_AS)
    list(APPEND defs -DSAME_AS=${T_SAME_AS} -DGOLDEN_KIND=${T_KIND} -DGOLDEN_TOOL=$<TARGET_FILE:voidspan_golden>
         -DGOLDEN_ACTUAL=${CMAKE_CURRENT_BINARY_DIR}/golden_out/${name}.json)
  endif()
  if(T_MAX_SECONDS)
    list(APPEND defs -DMAX_SECONDS=${T_MAX_SECONDS})
  endif()
  if(NOT T_LABEL)
    set(T_LABEL cli)
  endif()
  foreach(pair "ARGS;T_ARGS" "EXPECT_ERR;T_ERR" "EXPECT_OUT;T_OUT" "JSON_KEYS;T_KEYS" "JSON_EQUAL;T_EQUAL"
               "JSON_RANGE;T_RANGE" "EXPECT_FILES;T_FILES" "ABSENT_FILES;T_ABSENT" "FILE_REGEX;T_FILE_REGEX"
               "RUN_ENV;T_ENV" "SAME_AS_SKIP;T_SAME_AS_SKIP")
    list(GET pair 0 var)
    list(GET pair 1 src)
    if(${src})
      string(REPLACE ";" "|" joined "${${src}}")
      list(APPEND defs "-D${var}=${joined}")
    endif()
  endforeach()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT 120)
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/design_cases.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/scene_cases.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/triaxial_cases.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/compare_cases.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/examples.cmake)
