# The only library that includes SUNDIALS (and KLU directly, for the block solver of I − γJ).
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY NAMES klu REQUIRED)
file(GLOB WTSIM_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wtsim_solver STATIC ${WTSIM_SOLVER_SOURCES})
target_link_libraries(wtsim_solver
  PUBLIC wtsim_model
  PRIVATE wtsim_warnings
          SUNDIALS::arkode_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixsparse_shared
          SUNDIALS::sunnonlinsolfixedpoint_shared SUNDIALS::sunnonlinsolnewton_shared
          ${KLU_LIBRARY})
target_include_directories(wtsim_solver PRIVATE ${KLU_INCLUDE_DIR})
