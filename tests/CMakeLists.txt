find_package(GTest REQUIRED)
include(GoogleTest)

set(SAFETRACK_TESTS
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

foreach(test ${SAFETRACK_TESTS})
  add_executable(${test} ${test}.cc)
  target_compile_options(${test} PRIVATE ${SAFETRACK_WARNINGS})
  target_link_libraries(${test} PRIVATE safetrack_core GTest::gtest_main)
  target_compile_definitions(${test} PRIVATE
    SAFETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${test} DISCOVERY_TIMEOUT 30)
endforeach()

# The renderer's tests link render/ as well.
set(SAFETRACK_RENDER_TESTS
  cairo_renderer_test
  frame_scene_test
  gif_sink_test
  snapshot_check_test)

foreach(test ${SAFETRACK_RENDER_TESTS})
  add_executable(${test} ${test}.cc)
  target_compile_options(${test} PRIVATE ${SAFETRACK_WARNINGS})
  target_link_libraries(${test} PRIVATE safetrack_render GTest::gtest_main)
  target_compile_definitions(${test} PRIVATE
    SAFETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${test} DISCOVERY_TIMEOUT 30)
endforeach()

# The OpenGL renderer through OSMesa and EGL (a backend that is absent is
# skipped, saying why).
add_executable(gl_renderer_test gl_renderer_test.cc)
target_compile_options(gl_renderer_test PRIVATE ${SAFETRACK_WARNINGS})
target_link_libraries(gl_renderer_test PRIVATE safetrack_render
  GTest::gtest_main)
target_compile_definitions(gl_renderer_test PRIVATE
  SAFETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(gl_renderer_test DISCOVERY_TIMEOUT 30)

# The command line, end to end: exit codes, messages and written files.
add_test(NAME cli_test
  COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
          SOURCE_DIR=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)

# Snapshot checks: the command's exit codes, reports and JUnit output, and
# fresh short runs of every controller against tests/golden/snapshots/.
add_test(NAME snapshot_cli_test
  COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
          SOURCE_DIR=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/snapshot_cli_test.sh)
add_test(NAME snapshot_goldens_test
  COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
          SOURCE_DIR=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/snapshot_goldens_test.sh)

# Sweeps end to end: a sweep killed with SIGKILL resumes, merge refuses bad
# shard sets; and a real one-node Slurm cluster (slurm-wlm and munge on
# loopback) runs the shipped sbatch script as a 4-task array, whose merged
# summary must equal a single-process run. The Slurm test exits 77 (skipped)
# where it cannot run: not root, or the packages are absent.
add_test(NAME sweep_cli_test
  COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
          SOURCE_DIR=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh)
add_test(NAME slurm_sweep_test
  COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
          SOURCE_DIR=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh)
set_tests_properties(slurm_sweep_test PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 120 RUN_SERIAL TRUE)
