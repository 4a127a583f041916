# Unity batches (CMakeLists.txt: WTSIM_UNITY for the libraries and wtsim, WTSIM_UNITY_TESTS for
# wtsim_tests; both on by default in the sanitizer tree only), and the sources kept out of them.
# Libraries and wtsim: each source listed below defines, in an anonymous namespace of the same
# namespace, a name that another source of its target also defines (e.g. `constexpr double pi`, a
# local `num`/`vec` helper, the SUNDIALS callback tables, the CLI `Args` structs), which is a
# redefinition once they share a translation unit. They are compiled on their own as in the
# normal build. A new source whose local names clash with another's breaks only a unity build,
# with "redefinition of …" naming both: add it here.
# The test binary: every test file puts its body (its `using namespace`, local constants and
# helpers) into a namespace named after the file (`namespace test_hertz {`), so nothing leaks into
# the next file of a batch. A test file without that namespace, and the two that cannot have one
# (test_main.cpp implements doctest's main; test_contact_allocation.cpp replaces the global
# operator new), are compiled on their own.
if(WTSIM_UNITY_TESTS AND TARGET wtsim_tests)
  set_target_properties(wtsim_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${WTSIM_UNITY_BATCH})
  get_target_property(test_sources wtsim_tests SOURCES)
  foreach(source ${test_sources})
    get_filename_component(stem ${source} NAME_WE)
    file(STRINGS ${source} own_scope REGEX "^namespace ${stem} {")
    if(NOT own_scope)
      set_source_files_properties(${source} TARGET_DIRECTORY wtsim_tests PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
      file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${source})
      if(NOT rel MATCHES "^tests/(test_main|contact/test_contact_allocation)\\.cpp$")
        message(STATUS "unity build: ${rel} has no `namespace ${stem} {`, so it is compiled outside the unity batches")
      endif()
    endif()
  endforeach()
endif()
set(wtsim_unity_skipped
  model/contact/halfspace_normal.cpp model/contact/kalker_coefficients.cpp
  model/geometry/polygon_properties.cpp model/geometry/wheelset_section.cpp
  model/system/wheel_rail_coupling.cpp model/wheelset/flexible_wheelset.cpp
  model/wheelset/revolved_mesh.cpp model/wheelset/stress_stiffening.cpp
  io/contact_table_output.cpp io/parameter_schema.cpp io/profile_selection.cpp
  runner/linear_growth_setup.cpp runner/slurm_task_runner.cpp
  solver/cvode_integrator.cpp solver/low_rank_update.cpp solver/rhs_adapter.cpp
  tools/wtsim/cmd_compare.cpp tools/wtsim/cmd_grow.cpp tools/wtsim/cmd_grow_linear.cpp
  tools/wtsim/cmd_modes.cpp tools/wtsim/cmd_receptance.cpp tools/wtsim/cmd_spectrum.cpp)
if(WTSIM_UNITY)
  foreach(target wtsim_model wtsim_io wtsim_runner wtsim_solver wtsim)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${WTSIM_UNITY_BATCH})
    get_target_property(target_sources ${target} SOURCES)
    foreach(source ${target_sources})
      file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${source})
      if(rel IN_LIST wtsim_unity_skipped)
        set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
      endif()
    endforeach()
  endforeach()
endif()
