# The memory estimate of a scene against the peak resident memory of its run (issue 15
# finding 4): `simulate SCENE --steps 10 --json` reports both (/memory); the estimate
# must be within a factor 2 of the measured peak, either way.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${EXE} simulate ${SCENE} --steps 10 --out ${OUT} --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}\n${err}")
endif()
string(JSON estimate GET "${out}" memory estimated_bytes)
string(JSON peak GET "${out}" memory peak_rss_bytes)
# Whole bytes (CMake's math is integer): the numbers are printed as doubles.
string(REGEX REPLACE "\\..*" "" estimate "${estimate}")
string(REGEX REPLACE "\\..*" "" peak "${peak}")
math(EXPR twice_estimate "2 * ${estimate}")
math(EXPR twice_peak "2 * ${peak}")
message("estimate ${estimate} B, peak RSS ${peak} B")
if(peak GREATER twice_estimate OR estimate GREATER twice_peak)
  message(FATAL_ERROR "the estimate ${estimate} B is not within a factor 2 of the peak RSS ${peak} B")
endif()
