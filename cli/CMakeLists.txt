configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)

# Everything of the CLI except main(), so that tests can link the config readers.
file(GLOB VOIDSPAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM VOIDSPAN_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(voidspan_cli STATIC ${VOIDSPAN_CLI_SOURCES})
target_include_directories(voidspan_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(voidspan_cli PUBLIC voidspan_analytical voidspan_dem_fem voidspan_dem_strain voidspan_calibration
                      nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE voidspan_warnings)

add_executable(voidspan main.cpp)
target_link_libraries(voidspan PRIVATE voidspan_cli voidspan_warnings)
