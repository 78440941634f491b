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
# The sheet's fibre-membrane element (dem_fem/sheet/): unit and validation tests.
voidspan_add_test_exe(voidspan_tests_sheet
  DIRS unit/sheet validation/sheet LIBS voidspan_dem_fem)
# The particle-sheet contact (dem_fem/sheet/sheet_contact*).
voidspan_add_test_exe(voidspan_tests_sheet_contact
  DIRS unit/sheet_contact validation/sheet_contact LIBS voidspan_dem_fem)
voidspan_add_test_exe(voidspan_tests_cli
  DIRS unit/cli LIBS voidspan_cli)
voidspan_add_test_exe(voidspan_tests_calibration
  DIRS unit/calibration validation/calibration LIBS voidspan_calibration)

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
# The sheets inside the engine and the CLI (dem_fem/coupling/, cli/scene_config_sheets.cpp).
voidspan_add_test_exe(voidspan_tests_sheet_engine
  DIRS validation/sheet_engine LIBS voidspan_cli)
