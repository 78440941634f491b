# Checkpoint round trip through the real executable (cmake -P script):
# a run writes checkpoint.bin; restarting from it works (exit 0); the same file cut
# in half is rejected as invalid input naming /restart_from (exit 2).
#   EXE, SCENE (a small valid scene), WORK (scratch directory)
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${SCENE}" scene)
string(JSON scene SET "${scene}" output "{\"checkpoint_every_steps\": 100}")
file(WRITE "${WORK}/first.json" "${scene}")
execute_process(COMMAND "${EXE}" simulate "${WORK}/first.json" --out "${WORK}/first" --steps 100
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 60)
set(chk "${WORK}/first/checkpoint.bin")
if(NOT rc EQUAL 0 OR NOT EXISTS "${chk}")
  message(FATAL_ERROR "first run failed (exit ${rc}) or wrote no ${chk}:\n${err}")
endif()

function(restart name checkpoint expect_exit expect_err)
  string(JSON s SET "${scene}" restart_from "\"${checkpoint}\"")
  file(WRITE "${WORK}/${name}.json" "${s}")
  execute_process(COMMAND "${EXE}" simulate "${WORK}/${name}.json" --out "${WORK}/${name}" --steps 150
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL expect_exit OR NOT err MATCHES "${expect_err}")
    message(FATAL_ERROR "${name}: expected exit ${expect_exit} and stderr matching \"${expect_err}\", "
                        "got exit ${rc}:\n${out}\n${err}")
  endif()
endfunction()
restart(restart_good "${chk}" 0 "")

file(SIZE "${chk}" size)
math(EXPR half "${size} / 2")
execute_process(COMMAND head -c ${half} "${chk}" OUTPUT_FILE "${WORK}/truncated.bin" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "could not truncate ${chk}")
endif()
restart(restart_truncated "${WORK}/truncated.bin" 2 "/restart_from")
