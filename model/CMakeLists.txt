# Physics only: no SUNDIALS, no NetCDF, no file parsing.
# Sources are collected per folder so that adding a component is adding files.
file(GLOB_RECURSE WTSIM_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wtsim_model STATIC ${WTSIM_MODEL_SOURCES})
target_include_directories(wtsim_model PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(wtsim_model PUBLIC Eigen3::Eigen Threads::Threads PRIVATE wtsim_warnings)
