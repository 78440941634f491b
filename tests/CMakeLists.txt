include(GoogleTest)

# One GoogleTest executable per kind of test and part of the code, voidspan_<kind>_<part>
# (voidspan_unit_dem, voidspan_validation_analytical, ...). The kind is the folder the
# test lives in and its ctest label, so `ctest -L validation` runs exactly
# tests/validation/*:
#   unit        tests/unit/<part>/        one function or type at a time
#   validation  tests/validation/<part>/  results against theory, papers and limits
#   regression  tests/regression/<part>/  results pinned against earlier runs (and the
#                                         golden files of the examples, tests/cli/examples.cmake)
#   cli         tests/cli/                the real executable (tests/cli/CMakeLists.txt)
# Test files are picked up by folder, so adding a test never needs a CMake edit; a new
# part folder needs its libraries here (the check below stops the configure otherwise).
set(VOIDSPAN_TEST_KINDS unit validation regression)
set(VOIDSPAN_TEST_LIBS_analytical voidspan_analytical GSL::gsl)
set(VOIDSPAN_TEST_LIBS_dem voidspan_dem_fem)
set(VOIDSPAN_TEST_LIBS_cli voidspan_cli)
set(VOIDSPAN_TEST_LIBS_sheet voidspan_dem_fem)
set(VOIDSPAN_TEST_LIBS_sheet_contact voidspan_dem_fem)
# The sheets inside the engine and the CLI (dem_fem/coupling/, cli/scene_config_sheets.cpp).
set(VOIDSPAN_TEST_LIBS_sheet_engine voidspan_cli)
set(VOIDSPAN_TEST_LIBS_calibration voidspan_calibration)
# The Delaunay strain post-processing (dem_fem/strain/, its own library: qhull).
set(VOIDSPAN_TEST_LIBS_strain voidspan_dem_strain)
# Staged scenes read from their JSON (the example) and run through the engine.
set(VOIDSPAN_TEST_LIBS_stages voidspan_cli)

foreach(kind ${VOIDSPAN_TEST_KINDS})
  file(GLOB parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${kind} ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(part ${parts})
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${part}/*.cpp)
    if(NOT srcs)
      continue()  # data folders (regression/golden, unit/cli/data)
    endif()
    if(NOT DEFINED VOIDSPAN_TEST_LIBS_${part})
      message(FATAL_ERROR "tests/${kind}/${part}/ holds tests but no libraries are set for part \"${part}\": "
                          "add set(VOIDSPAN_TEST_LIBS_${part} ...) to tests/CMakeLists.txt")
    endif()
    set(name voidspan_${kind}_${part})
    add_executable(${name} ${srcs})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${VOIDSPAN_TEST_LIBS_${part}} GTest::gtest_main voidspan_warnings)
    target_compile_definitions(${name} PRIVATE VOIDSPAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(part STREQUAL "cli")
      # Some cli tests run the program itself (the same message from the reader and from voidspan).
      target_compile_definitions(${name} PRIVATE VOIDSPAN_EXE="$<TARGET_FILE:voidspan>")
      add_dependencies(${name} voidspan)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${kind})
  endforeach()
endforeach()

# Compares an example's --json output with its golden file (tests/regression/golden/).
add_executable(voidspan_golden regression/golden_compare.cpp)
target_link_libraries(voidspan_golden PRIVATE nlohmann_json::nlohmann_json voidspan_warnings)

# The MPI evaluator against the local one, with 1 and 3 ranks: the calibration must not
# depend on the rank count (calibration/mpi_evaluator.h).
if(VOIDSPAN_MPI)
  add_executable(voidspan_mpi_calibration_check mpi/calibration/mpi_calibration_check.cpp)
  target_include_directories(voidspan_mpi_calibration_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(voidspan_mpi_calibration_check PRIVATE voidspan_calibration voidspan_warnings)
  foreach(ranks 1 3)
    add_test(NAME calibration.mpi_ranks_${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:voidspan_mpi_calibration_check>)
    set_tests_properties(calibration.mpi_ranks_${ranks} PROPERTIES LABELS "unit;mpi" TIMEOUT 60)
  endforeach()
endif()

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
  set(malformed_sanitized --sanitized --timeout 60 --outrun 3)
endif()
set(malformed_args --exe $<TARGET_FILE:voidspan> --examples ${PROJECT_SOURCE_DIR}/data/examples
    --work ${CMAKE_CURRENT_BINARY_DIR}/malformed --seed ${malformed_seed} --total ${malformed_total} --jobs 2
    --known ${CMAKE_CURRENT_SOURCE_DIR}/robustness/known_failures.txt ${malformed_sanitized})
add_test(NAME malformed_configs COMMAND voidspan_malformed_configs ${malformed_args})
set_tests_properties(malformed_configs PROPERTIES LABELS "cli" TIMEOUT 600)
