include(GoogleTest)

# One GoogleTest executable per part; test files are picked up by folder so that
# adding a test never needs a CMake edit.
function(voidspan_add_test_exe name)
  cmake_parse_arguments(ARG "" "" "DIRS;LIBS" ${ARGN})
  set(srcs)
  foreach(d ${ARG_DIRS})
    file(GLOB s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main voidspan_warnings)
  target_compile_definitions(${name} PRIVATE VOIDSPAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endfunction()

voidspan_add_test_exe(voidspan_tests_analytical
  DIRS unit/analytical validation/analytical LIBS voidspan_analytical GSL::gsl)
voidspan_add_test_exe(voidspan_tests_dem
  DIRS unit/dem validation/dem regression/dem LIBS voidspan_dem_fem)
voidspan_add_test_exe(voidspan_tests_cli
  DIRS unit/cli LIBS voidspan_cli)

# Tests through the real executable (every data/examples/*.json, bad inputs, outputs).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# scripts/setup.sh's package logic, against a fake dpkg-query and apt-get: it never
# installs or removes anything on the machine that runs it.
add_test(NAME setup_packages
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/setup_packages_test.sh ${PROJECT_SOURCE_DIR}/scripts/setup.sh)
set_tests_properties(setup_packages PROPERTIES LABELS "unit" TIMEOUT 60)

# The malformed-config test (docs/robustness.md): seeded mutants of every bundled example
# through the real executable under a time and a memory limit. Labelled "cli" like the
# other tests through the executable; scripts/setup.sh sanitize also runs it against the
# sanitized build.
set(VOIDSPAN_MALFORMED_TOTAL 1000 CACHE STRING "Configs the malformed-config test derives from the examples")
add_executable(voidspan_malformed_configs robustness/malformed_configs.cpp)
# The warnings but never the sanitizers: the generator is not under test, and ASan's
# larger frames overflow its stack while it writes a 5000-level nest.
target_link_libraries(voidspan_malformed_configs PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(voidspan_malformed_configs PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${VOIDSPAN_WERROR}>:-Werror>)
set(malformed_seed 15)
set(malformed_total ${VOIDSPAN_MALFORMED_TOTAL})
set(malformed_sanitized)
if(VOIDSPAN_SANITIZE)
  # ASan reserves terabytes of address space: its RSS limit replaces the address-space
  # limit, and the slower runs get more time. A sanitized run starts in ~0.15 s instead
  # of ~0.01 s, so this stage runs 300 configs (1.5 min instead of 4.5 on 2 cores), from
  # another seed: with the normal build's, the two stages cover 1300 different mutants.
  set(malformed_seed 16)
  set(malformed_total 300)
  set(malformed_sanitized --sanitized --timeout 60)
endif()
set(malformed_args --exe $<TARGET_FILE:voidspan> --examples ${PROJECT_SOURCE_DIR}/data/examples
    --work ${CMAKE_CURRENT_BINARY_DIR}/malformed --seed ${malformed_seed} --total ${malformed_total} --jobs 2
    --known ${CMAKE_CURRENT_SOURCE_DIR}/robustness/known_failures.txt ${malformed_sanitized})
add_test(NAME malformed_configs COMMAND voidspan_malformed_configs ${malformed_args})
set_tests_properties(malformed_configs PROPERTIES LABELS "cli;malformed" TIMEOUT 600)
