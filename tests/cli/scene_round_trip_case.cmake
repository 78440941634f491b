# Resolved scene configs can be fed back in (cmake -P script): `check SCENE` printed
# to a file checks again (exit 0) and prints the same resolved config; the
# resolved_config.json that `simulate --steps N` writes (version and run override
# included) checks too.
#   EXE, SCENE (a valid scene), WORK (scratch directory)
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(check_ok input output_file)
  execute_process(COMMAND "${EXE}" check "${input}" RESULT_VARIABLE rc OUTPUT_FILE "${output_file}"
                  ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check ${input}: expected exit 0, got ${rc}:\n${err}")
  endif()
endfunction()

check_ok("${SCENE}" "${WORK}/first.json")
check_ok("${WORK}/first.json" "${WORK}/second.json")
file(READ "${WORK}/first.json" first)
file(READ "${WORK}/second.json" second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "the resolved config of the resolved config differs:\n--- first\n${first}\n--- second\n${second}")
endif()

execute_process(COMMAND "${EXE}" simulate "${SCENE}" --out "${WORK}/run" --steps 5
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/run/resolved_config.json")
  message(FATAL_ERROR "simulate --steps 5 failed (exit ${rc}) or wrote no resolved_config.json:\n${err}")
endif()
check_ok("${WORK}/run/resolved_config.json" "${WORK}/third.json")
