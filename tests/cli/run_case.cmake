# Runs one command of the real executable and checks how it ended (cmake -P script).
#   EXE            path of voidspan
#   ARGS           arguments, separated by "|"
#   EXPECT_EXIT    required exit code
#   EXPECT_ERR     regexes (separated by "|") that stderr must match, e.g. a JSON pointer
#   EXPECT_OUT     regexes that stdout must match
#   JSON_KEYS      keys (separated by "|") that stdout, parsed as one JSON object, must hold
#   EXPECT_FILES   files (separated by "|") that must exist afterwards
#   CLEAN_DIR      directory removed before the run (fresh outputs)
#   RUN_ENV        VAR=value pairs (separated by "|") set for the run
#   JSON_KEYS      keys may be nested paths "left/regime"
#   JSON_EQUAL     path=value pairs: stdout JSON value (string or number text) equals value
#   JSON_RANGE     path=lo:hi pairs: stdout JSON number in [lo, hi]
#   ABSENT_FILES   files that must not exist afterwards
#   FILE_REGEX     file=regex pairs: the file's content must match regex
#   GOLDEN         golden file: stdout (one JSON object) is written to GOLDEN_ACTUAL and
#                  compared with it by GOLDEN_TOOL (voidspan_golden) for GOLDEN_KIND and
#                  GOLDEN_EXAMPLE; with the environment variable VOIDSPAN_REGENERATE_GOLDEN=1
#                  the golden file is rewritten from this run instead
#   SAME_AS        another run's output (one JSON object): stdout must equal it on every
#                  leaf (GOLDEN_TOOL --same-as, GOLDEN_KIND's skipped keys and the keys of
#                  SAME_AS_SKIP, separated by "|", left out); stdout is written to GOLDEN_ACTUAL
#   MAX_SECONDS    the run (process start to end) must take less than this wall time
cmake_minimum_required(VERSION 3.20)
foreach(v EXE EXPECT_EXIT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_case.cmake: ${v} is required")
  endif()
endforeach()
if(DEFINED CLEAN_DIR)
  file(REMOVE_RECURSE "${CLEAN_DIR}")
endif()
string(REPLACE "|" ";" args "${ARGS}")
set(launcher)
if(DEFINED RUN_ENV)
  string(REPLACE "|" ";" env_pairs "${RUN_ENV}")
  set(launcher ${CMAKE_COMMAND} -E env ${env_pairs})
endif()
string(TIMESTAMP t0 "%s%f")  # microseconds
execute_process(COMMAND ${launcher} "${EXE}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
string(TIMESTAMP t1 "%s%f")
math(EXPR elapsed_us "${t1} - ${t0}")
set(report "command: ${EXE} ${args}\nexit: ${rc}\nwall time: ${elapsed_us} us\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
if(NOT rc STREQUAL EXPECT_EXIT)
  message(FATAL_ERROR "expected exit ${EXPECT_EXIT}\n${report}")
endif()
if(DEFINED MAX_SECONDS)
  math(EXPR limit_us "${MAX_SECONDS} * 1000000")
  if(elapsed_us GREATER limit_us)
    message(FATAL_ERROR "took ${elapsed_us} us, above the ${MAX_SECONDS} s limit\n${report}")
  endif()
endif()
# A function, not a macro: macro arguments are re-parsed, which would eat the
# backslashes of escaped regex characters such as "\\(".
function(check_regexes list text what)
  string(REPLACE "|" ";" _res "${list}")
  foreach(re ${_res})
    if(NOT "${text}" MATCHES "${re}")
      message(FATAL_ERROR "${what} does not match \"${re}\"\n${report}")
    endif()
  endforeach()
endfunction()
# "|"-separated lists into CMake lists (functions, as above).
function(split_list list)
  string(REPLACE "|" ";" items "${list}")
  set(_items "${items}" PARENT_SCOPE)
endfunction()
# Splits "left=right" at the first "=" into _left and _right.
function(split_pair pair)
  string(FIND "${pair}" "=" eq)
  string(SUBSTRING "${pair}" 0 ${eq} left)
  math(EXPR eq "${eq} + 1")
  string(SUBSTRING "${pair}" ${eq} -1 right)
  set(_left "${left}" PARENT_SCOPE)
  set(_right "${right}" PARENT_SCOPE)
endfunction()
# The stdout JSON value at the nested path `key` ("left/regime") in _value.
function(json_value key)
  string(REPLACE "/" ";" path "${key}")
  string(JSON value ERROR_VARIABLE jerr GET "${out}" ${path})
  if(jerr)
    message(FATAL_ERROR "stdout is not a JSON object with \"${key}\": ${jerr}\n${report}")
  endif()
  set(_value "${value}" PARENT_SCOPE)
endfunction()
# Files that must exist afterwards (must_exist TRUE) or must not.
function(check_files list must_exist)
  split_list("${list}")
  foreach(f ${_items})
    if(must_exist AND NOT EXISTS "${f}")
      message(FATAL_ERROR "expected output file ${f}\n${report}")
    elseif(NOT must_exist AND EXISTS "${f}")
      message(FATAL_ERROR "${f} must not exist\n${report}")
    endif()
  endforeach()
endfunction()
# Every "left=right" pair: `how` is equal (the stdout JSON value at left is right), range
# (it is a number in right = lo:hi) or file (the file left matches the regex right).
function(check_pairs list how)
  split_list("${list}")
  foreach(p ${_items})
    split_pair("${p}")
    if(how STREQUAL "file")
      file(READ "${_left}" content)
      if(NOT content MATCHES "${_right}")
        message(FATAL_ERROR "${_left} does not match \"${_right}\"\n${report}")
      endif()
      continue()
    endif()
    json_value("${_left}")
    if(how STREQUAL "equal")
      if(NOT "${_value}" STREQUAL "${_right}")
        message(FATAL_ERROR "stdout JSON ${_left} is \"${_value}\", expected \"${_right}\"\n${report}")
      endif()
      continue()
    endif()
    string(REPLACE ":" ";" bounds "${_right}")
    list(GET bounds 0 lo)
    list(GET bounds 1 hi)
    # if(LESS/GREATER) compare as floating-point numbers.
    if(NOT _value MATCHES "^-?[0-9]" OR _value LESS lo OR _value GREATER hi)
      message(FATAL_ERROR "stdout JSON ${_left} = ${_value} is outside [${lo}, ${hi}]\n${report}")
    endif()
  endforeach()
endfunction()

if(DEFINED EXPECT_ERR)
  check_regexes("${EXPECT_ERR}" "${err}" "stderr")
endif()
if(DEFINED EXPECT_OUT)
  check_regexes("${EXPECT_OUT}" "${out}" "stdout")
endif()
if(DEFINED JSON_KEYS)
  split_list("${JSON_KEYS}")
  foreach(k ${_items})
    json_value("${k}")
  endforeach()
endif()
# The other checks: the list variable, its check, and how.
foreach(check "EXPECT_FILES;check_files;TRUE" "ABSENT_FILES;check_files;FALSE" "JSON_EQUAL;check_pairs;equal"
              "JSON_RANGE;check_pairs;range" "FILE_REGEX;check_pairs;file")
  list(GET check 0 var)
  list(GET check 1 fn)
  list(GET check 2 how)
  if(DEFINED ${var})
    cmake_language(CALL ${fn} "${${var}}" ${how})
  endif()
endforeach()
if(DEFINED GOLDEN)
  file(WRITE "${GOLDEN_ACTUAL}" "${out}")
  set(regenerate)
  if("$ENV{VOIDSPAN_REGENERATE_GOLDEN}" STREQUAL "1")
    set(regenerate --regenerate)
  endif()
  execute_process(COMMAND "${GOLDEN_TOOL}" --golden "${GOLDEN}" --actual "${GOLDEN_ACTUAL}" --kind "${GOLDEN_KIND}"
                          --example "${GOLDEN_EXAMPLE}" ${regenerate}
                  RESULT_VARIABLE grc OUTPUT_VARIABLE gout ERROR_VARIABLE gerr)
  # Plain message(): FATAL_ERROR would re-wrap the lines of the report.
  message("${gout}${gerr}")
  if(NOT grc EQUAL 0)
    message(FATAL_ERROR "${GOLDEN_EXAMPLE}: the output differs from its golden file (above)\ncommand: ${EXE} ${args}")
  endif()
endif()
if(DEFINED SAME_AS)
  file(WRITE "${GOLDEN_ACTUAL}" "${out}")
  set(skips)
  if(DEFINED SAME_AS_SKIP)
    string(REPLACE "|" ";" _skip "${SAME_AS_SKIP}")
    foreach(k ${_skip})
      list(APPEND skips --skip ${k})
    endforeach()
  endif()
  execute_process(COMMAND "${GOLDEN_TOOL}" --same-as "${SAME_AS}" --actual "${GOLDEN_ACTUAL}" --kind "${GOLDEN_KIND}" ${skips}
                  RESULT_VARIABLE grc OUTPUT_VARIABLE gout ERROR_VARIABLE gerr)
  message("${gout}${gerr}")
  if(NOT grc EQUAL 0)
    message(FATAL_ERROR "the output differs from ${SAME_AS} (above)\ncommand: ${EXE} ${args}")
  endif()
endif()
