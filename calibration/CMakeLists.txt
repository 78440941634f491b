# Calibration of DEM micro-parameters against triaxial targets (docs/calibration.md).
# The MPI evaluator is compiled only with VOIDSPAN_MPI (top CMakeLists: ON when MPI is
# found); every other file builds without MPI.
file(GLOB VOIDSPAN_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT VOIDSPAN_MPI)
  list(REMOVE_ITEM VOIDSPAN_CALIBRATION_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi_evaluator.cpp)
endif()
find_package(Threads REQUIRED)
add_library(voidspan_calibration STATIC ${VOIDSPAN_CALIBRATION_SOURCES})
target_include_directories(voidspan_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(voidspan_calibration
  PUBLIC OpenMP::OpenMP_CXX Threads::Threads voidspan_dem_fem
  PRIVATE NLopt::nlopt nlohmann_json::nlohmann_json Eigen3::Eigen voidspan_warnings)
# The store records which version ran each evaluation, and the version is part of the
# evaluation key.
target_compile_definitions(voidspan_calibration PRIVATE VOIDSPAN_VERSION="${PROJECT_VERSION}")
if(VOIDSPAN_MPI)
  target_link_libraries(voidspan_calibration PUBLIC MPI::MPI_CXX)
  target_compile_definitions(voidspan_calibration PUBLIC VOIDSPAN_HAVE_MPI=1)
endif()
