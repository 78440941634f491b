file(GLOB VOIDSPAN_ANALYTICAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(voidspan_analytical STATIC ${VOIDSPAN_ANALYTICAL_SOURCES})
target_include_directories(voidspan_analytical PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(voidspan_analytical PUBLIC GSL::gsl PRIVATE voidspan_warnings)
