# A test that fails with MESSAGE (cmake -P): what examples.cmake adds for an example it
# cannot run, so that the gap shows in every test run. Printed plainly first:
# FATAL_ERROR re-wraps long lines.
message("${MESSAGE}")
message(FATAL_ERROR "no runner for this example")
