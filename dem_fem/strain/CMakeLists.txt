# Volumetric strain on the Delaunay tessellation of the body centres (docs/strain.md):
# post-processing over the engine's public API, the only part of dem_fem that needs qhull.
find_package(Qhull CONFIG REQUIRED)  # Debian: libqhull-dev (reentrant C library qhull_r)
file(GLOB VOIDSPAN_STRAIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(voidspan_dem_strain STATIC ${VOIDSPAN_STRAIN_SOURCES})
target_include_directories(voidspan_dem_strain PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(voidspan_dem_strain PUBLIC voidspan_dem_fem nlohmann_json::nlohmann_json
                      PRIVATE Qhull::qhull_r Eigen3::Eigen voidspan_warnings)
