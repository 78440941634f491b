# Benchmarks: built with the project, never registered with ctest.
file(GLOB VOIDSPAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${VOIDSPAN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE voidspan_cli voidspan_dem_strain voidspan_warnings)
endforeach()
