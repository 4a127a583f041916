find_package(doctest REQUIRED)
include(doctest)
file(GLOB_RECURSE WTSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER WTSIM_TEST_SOURCES EXCLUDE REGEX "/tests/sanitize/")  # the sanitizer job's canary, below
add_executable(wtsim_tests ${WTSIM_TEST_SOURCES})
target_link_libraries(wtsim_tests PRIVATE wtsim_runner wtsim_io wtsim_solver wtsim_model doctest::doctest wtsim_warnings)
target_compile_definitions(wtsim_tests PRIVATE
  WTSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  WTSIM_BINARY_DIR="${CMAKE_BINARY_DIR}"
  WTSIM_EXE="$<TARGET_FILE:wtsim>")
add_dependencies(wtsim_tests wtsim)
doctest_discover_tests(wtsim_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# Every case in cases/ must pass `wtsim check` and run end to end with a short end time.
file(GLOB_RECURSE WTSIM_CASES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cases/*.toml)
# growth cases (cases/growth/, `wtsim grow`) have their own tests below
list(FILTER WTSIM_CASES EXCLUDE REGEX "/cases/growth/")
list(FILTER WTSIM_CASES EXCLUDE REGEX "\\.sweep\\.toml$")  # sweep files are not cases: see below
foreach(case_file ${WTSIM_CASES})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/cases ${case_file})
  string(REGEX REPLACE "[/.]" "_" case_id ${rel})
  add_test(NAME case_check_${case_id} COMMAND wtsim check ${case_file})
  add_test(NAME case_run_${case_id}
           COMMAND wtsim run ${case_file} --set solver.end_time=0.002 --set solver.run_in_distance=0 --progress none
                   --overwrite -o ${CMAKE_BINARY_DIR}/case_runs/${case_id}.nc)
  # DEPENDS: the run starts after the check, which has built the case's modal bases into the
  # shared cache below; side by side under ctest -j2 both built them (11 s of CPU each for
  # fig09_solid_continuous_ekp). The run still runs when the check fails.
  set_tests_properties(case_run_${case_id} PROPERTIES FIXTURES_REQUIRED case_runs_dir DEPENDS case_check_${case_id})
  # modal bases of the flexible-track cases are built once and shared through this cache
  set_tests_properties(case_check_${case_id} case_run_${case_id} PROPERTIES
                       ENVIRONMENT "WTSIM_CACHE_DIR=${CMAKE_BINARY_DIR}/modal_cache")
endforeach()
# Every growth case must pass `wtsim check` (growth settings included) and grow one short
# generation end to end: section and modes cut down, the case's traffic and wear law kept.
file(GLOB WTSIM_GROWTH_CASES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cases/growth/*.toml)
foreach(case_file ${WTSIM_GROWTH_CASES})
  get_filename_component(case_id ${case_file} NAME_WE)
  add_test(NAME growth_case_check_${case_id} COMMAND wtsim check ${case_file})
  add_test(NAME growth_case_run_${case_id}
           COMMAND wtsim grow ${case_file} --generations 1 --jobs 2 --progress none --overwrite
                   --set growth.section_end=1.15 --set solver.run_in_distance=0.05 --set track.rail.f_max=3000
                   --set track.window_length=12
                   -o ${CMAKE_BINARY_DIR}/case_runs/growth_${case_id}.nc)
  set_tests_properties(growth_case_run_${case_id} PROPERTIES FIXTURES_REQUIRED case_runs_dir)
  set_tests_properties(growth_case_check_${case_id} growth_case_run_${case_id} PROPERTIES
                       ENVIRONMENT "WTSIM_CACHE_DIR=${CMAKE_BINARY_DIR}/modal_cache")
endforeach()
# The user ERK tables (solver/erk_tables.cpp) and the controller keys on a whole coupled model:
# a short quickstart run with each table completes (the paper cases use them at full length).
foreach(table TSITOURAS_7_4_5 BOGACKI_SHAMPINE_8_4_5)
  add_test(NAME erk_table_run_${table}
           COMMAND wtsim run ${CMAKE_SOURCE_DIR}/cases/quickstart.toml --set solver.method=\"erk\"
                   --set solver.erk_table=\"${table}\" --set solver.step_controller=\"pi\"
                   --set solver.safety_factor=0.9 --set solver.step_hold_upper=1.2
                   --set solver.end_time=0.002 --set solver.run_in_distance=0 --progress none
                   --overwrite -o ${CMAKE_BINARY_DIR}/case_runs/erk_table_${table}.nc)
  set_tests_properties(erk_table_run_${table} PROPERTIES FIXTURES_REQUIRED case_runs_dir
                       ENVIRONMENT "WTSIM_CACHE_DIR=${CMAKE_BINARY_DIR}/modal_cache")
endforeach()
add_test(NAME case_runs_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/case_runs)
set_tests_properties(case_runs_dir PROPERTIES FIXTURES_SETUP case_runs_dir)

# Every sweep file in cases/ must expand and validate (all members) with `wtsim sweep plan`.
file(GLOB_RECURSE WTSIM_SWEEPS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cases/*.sweep.toml)
foreach(sweep_file ${WTSIM_SWEEPS})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/cases ${sweep_file})
  string(REGEX REPLACE "[/.]" "_" sweep_id ${rel})
  add_test(NAME sweep_plan_${sweep_id}
           COMMAND wtsim sweep plan ${sweep_file} --no-calibrate --dir ${CMAKE_BINARY_DIR}/sweep_plans/${sweep_id})
  set_tests_properties(sweep_plan_${sweep_id} PROPERTIES ENVIRONMENT "WTSIM_CACHE_DIR=${CMAKE_BINARY_DIR}/modal_cache")
endforeach()

# sweep.nc with xarray (open_dataset + sel by value, open_mfdataset recipe) and the sweep plot script.
add_test(NAME sweep_xarray
         COMMAND ${CMAKE_SOURCE_DIR}/tests/runner/sweep_xarray.sh $<TARGET_FILE:wtsim> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/sweep_xarray_test)
set_tests_properties(sweep_xarray PROPERTIES SKIP_RETURN_CODE 77)

# `wtsim sweep slurm --submit` on a private one-node Slurm cluster (skipped without the packages).
add_test(NAME sweep_slurm
         COMMAND ${CMAKE_SOURCE_DIR}/tests/runner/slurm_cluster.sh $<TARGET_FILE:wtsim> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/slurm_test)
set_tests_properties(sweep_slurm PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# Plot scripts run on small outputs (skipped, not failed, where matplotlib is missing).
add_test(NAME plot_scripts
         COMMAND ${CMAKE_SOURCE_DIR}/tests/plot/run_plot_scripts.sh $<TARGET_FILE:wtsim> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/plot_test)
set_tests_properties(plot_scripts PROPERTIES SKIP_RETURN_CODE 77)

# CalculiX cross-check of the exported rail mesh (scripts/setup.sh installs calculix-ccx).
find_program(CCX_EXECUTABLE ccx)
if(CCX_EXECUTABLE)
  add_test(NAME external_ccx_rail_mesh
           COMMAND ${CMAKE_SOURCE_DIR}/tests/external/ccx_rail_mesh.sh $<TARGET_FILE:wtsim> ${CMAKE_BINARY_DIR}/ccx_test)
  set_tests_properties(external_ccx_rail_mesh PROPERTIES LABELS external)
endif()

# Bad-input corpus (tests/bad_input/README.md): every case's exit code and message fragments,
# plus one generated out-of-range case per bound of the case schema and the subcommand options.
add_test(NAME bad_input_corpus
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/bad_input/run_corpus.py $<TARGET_FILE:wtsim>
                 --jobs 2 --cache ${CMAKE_BINARY_DIR}/modal_cache)

# Sanitizer job (issue #17): the unit tests and a short run of every cases/paper case in the
# AddressSanitizer + UBSan tree that scripts/setup.sh builds next to this one (rebuilt first if
# stale); any report fails it. Skipped (77) where there is no such tree. The paper cases' large
# modal bases are built first by this (Release) wtsim, the same keys the instrumented runs then
# read. It is the longest test: COST puts it first, alone (RUN_SERIAL), then the rest run two at a time.
if(WTSIM_SANITIZE)
  # deliberate errors the job must detect before it may report "zero reports" (tests/sanitize/run.sh)
  add_executable(sanitize_canary ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/canary.cpp)
else()
  set(WTSIM_SANITIZE_BUILD_DIR "${CMAKE_SOURCE_DIR}/build-asan" CACHE PATH
      "Sanitizer build tree (-DWTSIM_SANITIZE=ON) run by the ctest test 'sanitize'")
  add_test(NAME sanitize COMMAND ${CMAKE_SOURCE_DIR}/tests/sanitize/run.sh --rebuild --warm-cache $<TARGET_FILE:wtsim>
                                "${WTSIM_SANITIZE_BUILD_DIR}")
  # RUN_SERIAL: the job runs its own two processes; beside another test it would starve that
  # test's TIMEOUT. TIMEOUT: the job (bench/sanitizer_job.sh times it) plus an incremental
  # --rebuild of the instrumented tree after a source change, with a margin for a loaded machine.
  set_tests_properties(sanitize PROPERTIES LABELS sanitize SKIP_RETURN_CODE 77 TIMEOUT 2400 RUN_SERIAL ON COST 100000)
endif()

# Linear growth model vs the time-domain loop (docs/growth.md "Linear growth model"): two tones
# (109 and 48 mm, either side of the pinned-pinned band where the neglected sleeper coupling is
# not bounded, see there) on case (a)'s track with the rails to 3 kHz, one generation; per tone
# tolerance = the moving-load (Doppler) bound + 3 sigma of the measured noise.
add_test(NAME linear_growth_crosscheck
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/bench/run_linear_growth.py --wtsim $<TARGET_FILE:wtsim>
                 --cycles 11,25 --f-max 3000 --positions 4 --no-dense --check
                 --work ${CMAKE_BINARY_DIR}/linear_growth_check -o ${CMAKE_BINARY_DIR}/linear_growth_check/result)
set_tests_properties(linear_growth_crosscheck PROPERTIES TIMEOUT 120)
