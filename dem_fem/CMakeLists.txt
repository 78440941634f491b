# The FEM-DEM engine: every .cpp below dem_fem/ (one folder per concern, see
# docs/architecture in README). OpenMP is used by the hot loops.
file(GLOB_RECURSE VOIDSPAN_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Post-processing with its own dependencies has its own library (strain/: qhull), so
# the engine links them only where they are used.
list(FILTER VOIDSPAN_DEM_SOURCES EXCLUDE REGEX "/dem_fem/strain/")
if(VOIDSPAN_DEM_SOURCES)
  add_library(voidspan_dem_fem STATIC ${VOIDSPAN_DEM_SOURCES})
  target_include_directories(voidspan_dem_fem PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(voidspan_dem_fem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE voidspan_warnings)
  # Value-safe flags that let the contact loops vectorise: sqrt need not set errno and
  # selects may evaluate both sides (no FP traps are enabled anyway). Unlike -ffast-math
  # they change no result bit. No FMA contraction: the SIMD clones of the contact kernels
  # (model/simd_clones.h) must round exactly as the baseline build does.
  target_compile_options(voidspan_dem_fem PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
  if(NOT VOIDSPAN_SIMD_CLONES)
    target_compile_definitions(voidspan_dem_fem PRIVATE VOIDSPAN_NO_SIMD_CLONES)
  endif()
else()
  add_library(voidspan_dem_fem INTERFACE)
  target_include_directories(voidspan_dem_fem INTERFACE ${PROJECT_SOURCE_DIR})
endif()

add_subdirectory(strain)
