cmake_minimum_required(VERSION 3.22)
project(wtsim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulator is useless in Debug for real runs.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WTSIM_BUILD_TESTS "Build the test suite" ON)
option(WTSIM_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)

# Sanitizer build (scripts/setup.sh → build-asan, run by the ctest test `sanitize`):
# AddressSanitizer + UBSan on every target, stopping at the first report so that a clean run
# means zero reports. -O1 keeps the instrumented unit tests and case runs affordable in CI while
# keeping the stack traces exact; asserts (Eigen's index checks) stay on. -g1 (line tables only,
# placed after the build type's -g so that it wins) is all a symbolized report needs and is much
# cheaper to compile than full debug information of the Eigen templates.
option(WTSIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(WTSIM_SANITIZE)
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's shared libubsan, loaded next to libasan, ignores log_path (its reports went only to
    # stderr, so one in a wtsim process a test starts was lost); linked statically, both runtimes
    # write their reports to the job's files (checked by tests/sanitize/canary.cpp).
    add_link_options(-static-libasan -static-libubsan)
  endif()
endif()

# Unity builds, for the sanitizer tree's cold build (CI): every Eigen/STL/doctest header is parsed
# and every common template instantiated once per batch of WTSIM_UNITY_BATCH sources instead of
# once per source. Off in a Release tree: at -O3 a batch of test files took more
# CPU than its files compiled one by one (docs/performance.md "CI wall time"), an incremental
# rebuild would recompile a whole batch, ccache would miss across worktrees, and batches of the
# libraries would change the inlining of the binary whose speed docs/performance.md reports.
# The exceptions and why: cmake/sanitize_unity.cmake. WTSIM_UNITY: the libraries and wtsim;
# WTSIM_UNITY_TESTS: wtsim_tests.
option(WTSIM_UNITY "Unity build of the libraries and wtsim (default: on in the sanitizer tree)" ${WTSIM_SANITIZE})
option(WTSIM_UNITY_TESTS "Unity build of wtsim_tests (default: on in the sanitizer tree)" ${WTSIM_SANITIZE})
set(WTSIM_UNITY_BATCH 16 CACHE STRING "Sources per unity batch (WTSIM_UNITY, WTSIM_UNITY_TESTS)")

add_library(wtsim_warnings INTERFACE)
target_compile_options(wtsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(netCDF REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # sweep manifests (runner/)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

set(WTSIM_BUILD_LABEL ${CMAKE_BUILD_TYPE})
if(WTSIM_SANITIZE)
  set(WTSIM_BUILD_LABEL "${CMAKE_BUILD_TYPE}, -O1 -fsanitize=address,undefined")
endif()
# Build-time version header (git describe at build time, so it never goes stale).
set(WTSIM_VERSION_HPP ${CMAKE_BINARY_DIR}/generated/wtsim_version.hpp)
add_custom_target(wtsim_version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${WTSIM_VERSION_HPP}
          -DVERSION=${PROJECT_VERSION} "-DBUILD_TYPE=${WTSIM_BUILD_LABEL}"
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${CMAKE_SOURCE_DIR}/scripts/version_header.cmake
  BYPRODUCTS ${WTSIM_VERSION_HPP}
  VERBATIM
  COMMENT "Generating wtsim_version.hpp")

add_subdirectory(model)
add_subdirectory(solver)
add_subdirectory(io)
add_subdirectory(runner)
add_subdirectory(tools/wtsim)

if(WTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(cmake/sanitize_unity.cmake)  # WTSIM_UNITY / WTSIM_UNITY_TESTS: the batches and what stays out
if(WTSIM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()
