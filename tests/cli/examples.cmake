# Every data/examples/*.json is run by the runner of its "kind": a function
# voidspan_example_<kind>(stem file), defined next to the cases of that kind
# (design_cases.cmake, scene_cases.cmake). The runner adds the example's tests, at
# least golden_<stem>, which compares the run's --json output with
# tests/regression/golden/<stem>.json. An example of a kind without a runner (a new
# kind before its runner exists) or without a readable "kind" gets a test
# that fails and says so: no example can be skipped silently.
#
# To add a kind: define voidspan_example_<kind>(stem file) (a runner), and give the
# golden tool its rules (tests/regression/golden_compare.cpp, rules_for).
set(VOIDSPAN_GOLDEN_DIR ${PROJECT_SOURCE_DIR}/tests/regression/golden)

# Adds the tests of every *.json in `dir`; a failing test <prefix><stem> for those
# that no runner takes.
function(voidspan_run_examples dir prefix)
  file(GLOB examples CONFIGURE_DEPENDS ${dir}/*.json)
  foreach(f ${examples})
    get_filename_component(stem ${f} NAME_WE)
    file(READ ${f} json)
    string(JSON kind ERROR_VARIABLE err GET "${json}" kind)
    if(err)
      set(why "has no \"kind\" to choose its runner by (${err})")
    elseif(NOT COMMAND voidspan_example_${kind})
      set(why "has \"kind\": \"${kind}\", and there is no runner for kind ${kind}: define voidspan_example_${kind}() in tests/cli/ (see tests/cli/examples.cmake)")
    else()
      cmake_language(CALL voidspan_example_${kind} ${stem} ${f})
      continue()
    endif()
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
    add_test(NAME ${prefix}${stem} COMMAND ${CMAKE_COMMAND} "-DMESSAGE=${rel} ${why}" -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/fail.cmake)
    set_tests_properties(${prefix}${stem} PROPERTIES LABELS regression)
  endforeach()
endfunction()

voidspan_run_examples(${PROJECT_SOURCE_DIR}/data/examples golden_)

# The dispatch itself: an example of a kind without a runner, and one without a kind,
# must each give a failing test with that reason (here turned into passes).
voidspan_run_examples(${CMAKE_CURRENT_LIST_DIR}/examples_without_runner dispatch_)
set_tests_properties(dispatch_future_kind_demo PROPERTIES PASS_REGULAR_EXPRESSION
                     "future_kind_demo.json has \"kind\": \"future_kind\", and there is no runner for kind future_kind")
set_tests_properties(dispatch_no_kind PROPERTIES PASS_REGULAR_EXPRESSION "no_kind.json has no \"kind\"")

# The golden comparison itself: a golden file with a wrong value, a wrong state and a
# quantity the output lacks fails, naming each with the golden and the new value and
# the tolerance.
voidspan_cli_test(golden_tool_reports_every_difference EXIT 0
                  ARGS design ${PROJECT_SOURCE_DIR}/data/examples/paper_sinkhole_design.json --json
                  GOLDEN ${CMAKE_CURRENT_LIST_DIR}/examples_without_runner/paper_sinkhole_tampered.golden
                  KIND design EXAMPLE paper_sinkhole_design LABEL regression)
set_tests_properties(golden_tool_reports_every_difference PROPERTIES ENVIRONMENT VOIDSPAN_REGENERATE_GOLDEN=0
                     PASS_REGULAR_EXPRESSION
                     "/status: golden \"okk\", new \"ok\", not equal \\(exact\\).*/sag_m: golden 0.2096, new 0.2095285109542667, \\|difference\\| 7.15e-05 > tolerance 2.1e-10 \\(analytical: relative 1e-09, absolute 1e-12\\).*/no_such_quantity_m: golden 1.0, new: the output has no such quantity.*3 of 4 quantities differ")

# Every golden file belongs to an example (a renamed or removed example leaves none behind).
file(GLOB golden_files CONFIGURE_DEPENDS ${VOIDSPAN_GOLDEN_DIR}/*.json)
foreach(g ${golden_files})
  get_filename_component(stem ${g} NAME_WE)
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/data/examples/${stem}.json)
    add_test(NAME golden_orphan_${stem}
             COMMAND ${CMAKE_COMMAND}
                     "-DMESSAGE=tests/regression/golden/${stem}.json has no example data/examples/${stem}.json: remove it"
                     -P ${CMAKE_CURRENT_LIST_DIR}/fail.cmake)
    set_tests_properties(golden_orphan_${stem} PROPERTIES LABELS regression)
  endif()
endforeach()
