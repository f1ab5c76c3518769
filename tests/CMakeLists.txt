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
  gif_sink_test)

foreach(test ${SAFETRACK_RENDER_TESTS})
  add_executable(${test} ${test}.cc)
  target_compile_options(${test} PRIVATE ${SAFETRACK_WARNINGS})
  target_link_libraries(${test} PRIVATE safetrack_render GTest::gtest_main)
  target_compile_definitions(${test} PRIVATE
    SAFETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${test} DISCOVERY_TIMEOUT 30)
endforeach()

# The command line, end to end: exit codes, messages and written files.
add_test(NAME cli_test
  COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
          SOURCE_DIR=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
