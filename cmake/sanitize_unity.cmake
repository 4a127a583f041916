# Sources kept out of the sanitizer tree's unity batches (CMakeLists.txt, WTSIM_SANITIZE_UNITY):
# each defines, in an anonymous namespace of the same namespace, a name that another source of its
# target also defines (e.g. `constexpr double pi`, a local `num`/`vec` helper, the SUNDIALS
# callback tables, the CLI `Args` structs), which is a redefinition once they share a translation
# unit. They are compiled on their own as in the normal build. A new source whose local names
# clash with another's breaks only this tree's build, with "redefinition of …" naming both: add
# it here.
# The test binary is not a unity build at all: most test files open `using namespace wtsim::…`
# at file scope and define local constants (E, nu, mu, test, pi, …) that then become ambiguous
# in the next file of a batch (checked with -fsyntax-only on the batches: dozens of clashes).
set_target_properties(wtsim_tests PROPERTIES UNITY_BUILD OFF)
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
foreach(target wtsim_model wtsim_io wtsim_runner wtsim_solver wtsim)
  get_target_property(target_sources ${target} SOURCES)
  foreach(source ${target_sources})
    file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${source})
    if(rel IN_LIST wtsim_unity_skipped)
      set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endforeach()
endforeach()
