# Thin CLI front end: one file per subcommand, each calling into the libraries.
file(GLOB WTSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wtsim ${WTSIM_CLI_SOURCES})
set_target_properties(wtsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(wtsim PRIVATE wtsim_runner wtsim_io wtsim_solver wtsim_model CLI11::CLI11 wtsim_warnings)
