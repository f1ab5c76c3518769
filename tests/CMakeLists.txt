find_package(GTest REQUIRED)
include(GoogleTest)

# safetrack_gtests(LIBRARY TEST...): one GoogleTest binary per TEST.cc,
# linked with LIBRARY.
function(safetrack_gtests library)
  foreach(test ${ARGN})
    add_executable(${test} ${test}.cc)
    target_compile_options(${test} PRIVATE ${SAFETRACK_WARNINGS})
    target_link_libraries(${test} PRIVATE ${library} GTest::gtest_main)
    target_compile_definitions(${test} PRIVATE
      SAFETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${test} DISCOVERY_TIMEOUT 30)
  endforeach()
endfunction()

safetrack_gtests(safetrack_core
  angles_test
  cec_controller_test
  gpi_controller_test
  gpi_grid_test
  gpi_policy_file_test
  gpi_scenario_test
  gpi_solver_test
  metrics_test
  noise_test
  p_controller_test
  reference_test
  scenario_test
  simulator_test
  sweep_plan_test
  sweep_run_test
  sweep_stats_test
  snapshot_compare_test
  trajectory_test
  unicycle_test)

# The renderer's tests link render/ as well; gl_renderer_test runs through
# OSMesa and EGL (a backend that is absent is skipped, saying why).
safetrack_gtests(safetrack_render
  cairo_renderer_test
  frame_scene_test
  gif_sink_test
  gl_renderer_test
  snapshot_check_test)

# safetrack_shell_test(NAME): tests/NAME.sh with SAFETRACK set to the binary.
function(safetrack_shell_test name)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
            SOURCE_DIR=${PROJECT_SOURCE_DIR}
            bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
endfunction()

# The command line, end to end: exit codes, messages and written files.
safetrack_shell_test(cli_test)

# Snapshot checks: the command's exit codes, reports and JUnit output, and
# fresh short runs of every controller against tests/golden/snapshots/.
safetrack_shell_test(snapshot_cli_test)
safetrack_shell_test(snapshot_goldens_test)

# Sweeps end to end: a sweep killed with SIGKILL resumes, merge refuses bad
# shard sets; and a real one-node Slurm cluster (slurm-wlm and munge on
# loopback) runs the shipped sbatch script as a 4-task array, whose merged
# summary must equal a single-process run. The Slurm test exits 77 (skipped)
# where it cannot run: not root, or the packages are absent.
safetrack_shell_test(sweep_cli_test)
safetrack_shell_test(slurm_sweep_test)
set_tests_properties(slurm_sweep_test PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 120 RUN_SERIAL TRUE)
