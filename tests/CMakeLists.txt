find_package(GTest REQUIRED)
include(GoogleTest)

# safetrack_gtests(LIBRARY PATH...): one GoogleTest binary per PATH.cc (the
# tests mirror the tree: base/angles_test.cc tests src/base/angles.cc), named
# after the file and linked with LIBRARY.
function(safetrack_gtests library)
  foreach(path ${ARGN})
    get_filename_component(test ${path} NAME)
    add_executable(${test} ${path}.cc)
    target_compile_options(${test} PRIVATE ${SAFETRACK_WARNINGS})
    target_link_libraries(${test} PRIVATE ${library} GTest::gtest_main)
    target_compile_definitions(${test} PRIVATE
      SAFETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${test} DISCOVERY_TIMEOUT 30)
  endforeach()
endfunction()

safetrack_gtests(safetrack_core
  base/angles_test
  base/files_test
  base/folder_lock_test
  base/markup_escape_test
  base/terminal_text_test
  base/name_table_test
  base/number_format_test
  control/cec/cec_controller_test
  control/gpi/gpi_controller_test
  control/gpi/gpi_explicit_mdp_test
  control/gpi/gpi_grid_test
  control/gpi/gpi_policy_file_test
  control/gpi/gpi_solver_test
  control/p/p_controller_test
  model/noise_test
  model/reference_test
  model/unicycle_test
  model/world_test
  run/run_manifest_test
  scenario/figure_style_test
  scenario/gpi_scenario_test
  scenario/scenario_test
  sim/metrics_test
  sim/noisy_closed_loop_test
  sim/safety_closed_loop_test
  sim/safety_filter_test
  sim/simulator_test
  sim/trajectory_test
  sim/trajectory_import_test
  snapshot/snapshot_compare_test
  snapshot/snapshot_replay_test
  sweep/sweep_plan_test
  sweep/sweep_run_test
  sweep/sweep_stats_test)

# The renderer's tests link render/ as well.
safetrack_gtests(safetrack_render
  render/animation/frame_scene_test
  render/canvas/surface_grid_test
  render/animation/gif_sink_test
  render/cairo/cairo_renderer_test
  render/codec/gif_encoder_test
  snapshot/snapshot_check_test)

# The OpenGL 3D view, through OSMesa and EGL (a backend that is absent is
# skipped, saying why), and the command line built without it: everything
# but the 3D view works and asking for it is refused with exit 2.
if(SAFETRACK_GL)
  safetrack_gtests(safetrack_gl render/gl/gl_renderer_test)
  add_executable(safetrack_without_gl ${PROJECT_SOURCE_DIR}/src/cli/view3d_none.cc)
  target_link_libraries(safetrack_without_gl PRIVATE safetrack_cli)
  add_test(NAME no_gl_cli_test
    COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack_without_gl>
            bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/no_gl_cli_test.sh)
endif()

# The Cairo backends for figures: vector output (SVG, PDF), text measured
# without Cairo, and figure files. text_metrics_test measures with Cairo
# directly to compare, so it sees Cairo's and FreeType's headers.
safetrack_gtests(safetrack_render
  render/cairo/cairo_vector_renderer_test
  render/figures/figure_file_test
  render/text/font_subset_test
  render/text/text_metrics_test)
target_link_libraries(text_metrics_test PRIVATE PkgConfig::CAIRO
  Freetype::Freetype)

# The plotting layer: ticks, transforms and layout (no overlapping labels).
# The GIF reader, against GIFs the test writes with giflib itself, and the
# PNG codec.
safetrack_gtests(safetrack_render render/codec/gif_reader_test
  render/codec/png_io_test)
target_link_libraries(gif_reader_test PRIVATE GIF::GIF)

safetrack_gtests(safetrack_render render/plot/plot_test)

# The report page: escaping, side-by-side tables, embedded images.
safetrack_gtests(safetrack_render render/report/report_document_test)
# The sweep's page: summary.md's tables with units, unfinished sweeps, kept runs.
safetrack_gtests(safetrack_render render/report/sweep_report_page_test)

# The run figures: their data from real and crafted runs, and the files.
safetrack_gtests(safetrack_render render/figures/run_figures_test)

# The sweep figures: bars, intervals and panels from the plan and records.
safetrack_gtests(safetrack_render render/figures/sweep_figures_test)

# safetrack_shell_test(NAME): tests/cli/NAME.sh with SAFETRACK set to the binary.
function(safetrack_shell_test name)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
            SOURCE_DIR=${PROJECT_SOURCE_DIR}
            bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}.sh)
endfunction()

# The command line, end to end: exit codes, messages and written files.
safetrack_shell_test(cli_test)

# Snapshot checks: the command's exit codes, reports and JUnit output, and
# fresh short runs of every controller against tests/golden/snapshots/.
safetrack_shell_test(snapshot_cli_test)
safetrack_shell_test(snapshot_goldens_test)

# Run reports end to end: `run` writes one, `report` rebuilds it byte for
# byte and compares runs, bad run folders are refused; and report.html in
# headless Chromium (every image decoded, no script or outside request, a
# non-blank screenshot), skipped (77) where Chromium is absent.
safetrack_shell_test(report_cli_test)
safetrack_shell_test(report_html_chromium_test)
set_tests_properties(report_html_chromium_test PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 180)
# snapshot check --html: the review page in headless Chromium (images, no
# script, failing files first, the toggle without a script, the JUnit link).
safetrack_shell_test(snapshot_html_chromium_test)
set_tests_properties(snapshot_html_chromium_test PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 180)

# Sweeps end to end: a sweep killed with SIGKILL resumes, merge refuses bad
# shard sets; and a real one-node Slurm cluster (slurm-wlm and munge on
# loopback) runs the shipped sbatch script as a 4-task array, whose merged
# summary must equal a single-process run. The Slurm test exits 77 (skipped)
# where it cannot run: not root, or the packages are absent.
safetrack_shell_test(sweep_cli_test)
safetrack_shell_test(slurm_sweep_test)

# Ctrl-C: SIGINT stops sweeps, runs and GIFs within a second with exit 130,
# leaving no incomplete final-named file; an interrupted sweep resumes.
safetrack_shell_test(interrupt_cli_test)
# A disk that fills up part way: exit 2, complete files only, old ones kept.
safetrack_shell_test(full_disk_cli_test)

# run.json: written last, listing every file with its SHA-256; `verify`
# finds truncated, changed and missing files; reruns replace only the run's.
safetrack_shell_test(manifest_cli_test)

# One row per mistake a user makes (over 50, every entry point): exit 2, one
# message with the row's key words, nothing left in the output folder.
safetrack_shell_test(bad_inputs_test)

# Small inputs that ask for huge work (a million frames, a CEC step of
# minutes, a million-run sweep or merge, image headers promising gigabytes,
# an 8 GiB policy, a 16-million-value surface): refused up front saying what
# they would cost, or done at a bounded cost, each under prlimit --as.
safetrack_shell_test(limits_cli_test)
set_tests_properties(slurm_sweep_test PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 120 RUN_SERIAL TRUE)

# Dependencies point one way: the core never includes render/, src/'s folders
# include only the layers before them, render/ never obtains a controller's
# solution, and no symbol the core uses is defined only in render/ (nm).
add_test(NAME layering_test
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py
          ${PROJECT_SOURCE_DIR} $<TARGET_FILE:safetrack_core>
          $<TARGET_FILE:safetrack_render>
          $<$<BOOL:${SAFETRACK_GL}>:$<TARGET_FILE:safetrack_gl>>)

# Our GIFs through decoders that are not ours (Pillow and ffmpeg), every
# pixel of every frame against the frames drawn; skipped (77) without them,
# a failure under SAFETRACK_REQUIRE_ALL.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with python3-numpy
endif()
find_package(Python 3 COMPONENTS Interpreter)
if(Python_EXECUTABLE)
  add_test(NAME gif_decoders_test
    COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
            ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/gif_decoders_test.py)
  set_tests_properties(gif_decoders_test PROPERTIES SKIP_RETURN_CODE 77
    TIMEOUT 300)
  # SIGTERM, a second Ctrl-C, an interrupted GPI solve (Python: only a
  # child's return code tells an exit with 130 from death by SIGINT).
  add_test(NAME signals_cli_test
    COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
            ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/signals_cli_test.py)
  set_tests_properties(signals_cli_test PROPERTIES TIMEOUT 300)
endif()

# safetrack as a library: `cmake --install` into a temporary prefix, a tiny
# find_package(safetrack) project built against it (tests/consumer), whose
# 40-step trajectory must equal `safetrack run`'s byte for byte. In the
# sanitized build the consumer is compiled with the same sanitizers.
set(SAFETRACK_CONSUMER_FLAGS "")
if(SAFETRACK_SANITIZE)
  set(SAFETRACK_CONSUMER_FLAGS
      "-fsanitize=address,undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1")
endif()
add_test(NAME consumer_test
  COMMAND ${CMAKE_COMMAND} -E env SAFETRACK=$<TARGET_FILE:safetrack>
          SOURCE_DIR=${PROJECT_SOURCE_DIR} BUILD_DIR=${PROJECT_BINARY_DIR}
          "CONSUMER_FLAGS=${SAFETRACK_CONSUMER_FLAGS}"
          "PYTHON=$<IF:$<TARGET_EXISTS:_safetrack>,${Python_EXECUTABLE},>"
          "PYTHON_INSTALL_DIR=${SAFETRACK_PYTHON_INSTALL_DIR}"
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/consumer_test.sh)
set_tests_properties(consumer_test PROPERTIES TIMEOUT 300)

# The Python module (pytest, Debian's python3-pytest): runs saved from Python
# are the command line's folders byte for byte, a Python controller repeats
# the built-in P controller bit for bit and the starter's own loop, errors
# carry the command line's messages, a controller's exception propagates,
# and the GIL is released while a run simulates.
if(TARGET _safetrack)
  add_test(NAME python_module_test
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module_test PROPERTIES ENVIRONMENT
    "PYTHONPATH=${SAFETRACK_PYTHON_DIR};SAFETRACK=$<TARGET_FILE:safetrack>;PYTHONDONTWRITEBYTECODE=1")
endif()
