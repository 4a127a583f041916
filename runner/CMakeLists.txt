# Orchestration: one run (run driver), and the process pools that run many (sweeps, growth).
file(GLOB WTSIM_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wtsim_runner STATIC ${WTSIM_RUNNER_SOURCES})
target_link_libraries(wtsim_runner
  PUBLIC wtsim_io wtsim_model wtsim_solver
  PRIVATE nlohmann_json::nlohmann_json
  PRIVATE wtsim_warnings)
