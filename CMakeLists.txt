cmake_minimum_required(VERSION 3.18)
project(safetrack VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

# Release by default, but only when safetrack is the top-level project: as a
# subproject it takes the parent's settings.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR AND NOT CMAKE_BUILD_TYPE
   AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SAFETRACK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SAFETRACK_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(SAFETRACK_GL
       "Build the OpenGL 3D view (safetrack::gl); OFF builds the rest without it"
       ON)
option(SAFETRACK_SANITIZE
       "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SAFETRACK_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)"
       OFF)
# A unity build compiles each library's files in batches, so Eigen, Ceres,
# CLI11 and the rest are parsed once a batch rather than once a file: a
# clean build of the binary in 59 s instead of 114 s (docs/development.md).
# OFF compiles file by file, faster after a small change.
option(SAFETRACK_UNITY_BUILD "Compile each library's files in batches" ON)

# Sanitizers instrument every target, so these come before the first one.
# EIGEN_MALLOC_ALREADY_ALIGNED=1: under ASan Eigen would switch to its own
# aligned allocator while Debian's Ceres, built without it, uses malloc, and
# matrices passed between the two would be freed by the wrong allocator.
if(SAFETRACK_SANITIZE OR SAFETRACK_FUZZ)
  set(SAFETRACK_SANITIZERS address,undefined)
  if(SAFETRACK_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "SAFETRACK_FUZZ needs clang (libFuzzer), found "
                          "${CMAKE_CXX_COMPILER_ID}; use -DCMAKE_CXX_COMPILER="
                          "clang++")
    endif()
    # Coverage instrumentation for everything the fuzzers link; only the
    # fuzzer binaries link libFuzzer's main (tests/fuzz/CMakeLists.txt).
    set(SAFETRACK_SANITIZERS fuzzer-no-link,${SAFETRACK_SANITIZERS})
  endif()
  add_compile_options(-fsanitize=${SAFETRACK_SANITIZERS}
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SAFETRACK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)

# No fused multiply-add contraction: results must not depend on -march, and
# the numpy-compatible code paths must round exactly as numpy does.
set(SAFETRACK_WARNINGS -Wall -Wextra -ffp-contract=off)

# The default scenario is compiled in from its asset file.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/assets/scenarios/pr3.toml
     SAFETRACK_DEFAULT_SCENARIO)
configure_file(src/scenario/embedded_scenario.cc.in
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenario.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             assets/scenarios/pr3.toml)

# src/ minus src/cli: the core, in layers; a folder includes only folders
# before it (tests/layering_test.py): base, model, sim, control/{p,cec,gpi},
# scenario, then run, sweep and snapshot side by side.
add_library(safetrack_core STATIC
  src/base/angles.cc
  src/base/csv.cc
  src/base/files.cc
  src/base/folder_lock.cc
  src/base/hash.cc
  src/base/interrupt.cc
  src/base/number_format.cc
  src/base/terminal_text.cc
  src/base/markup_escape.cc
  src/model/cost.cc
  src/model/noise.cc
  src/model/random_starts.cc
  src/model/reference.cc
  src/model/world.cc
  src/sim/controller.cc
  src/sim/metrics.cc
  src/sim/safety_filter.cc
  src/sim/simulator.cc
  src/sim/trajectory.cc
  src/sim/trajectory_import.cc
  src/control/p/p_controller.cc
  src/control/cec/cec_controller.cc
  src/control/cec/cec_horizon_cost.cc
  src/control/gpi/gpi_controller.cc
  src/control/gpi/gpi_grid.cc
  src/control/gpi/gpi_policy_file.cc
  src/control/gpi/gpi_problem.cc
  src/control/gpi/gpi_solver.cc
  src/control/gpi/gpi_threads.cc
  src/scenario/controllers.cc
  src/scenario/gpi_job.cc
  src/scenario/gpi_options_toml.cc
  src/scenario/figure_style.cc
  src/scenario/render_settings.cc
  src/scenario/scenario.cc
  src/scenario/toml_section.cc
  src/run/run_folder.cc
  src/run/run_job.cc
  src/run/run_manifest.cc
  src/run/staged_run_folder.cc
  src/sweep/sweep_figure_settings.cc
  src/sweep/sweep_merge.cc
  src/sweep/sweep_plan.cc
  src/sweep/sweep_records.cc
  src/sweep/sweep_report.cc
  src/sweep/sweep_runner.cc
  src/sweep/sweep_shard.cc
  src/sweep/sweep_stats.cc
  src/snapshot/snapshot_check.cc
  src/snapshot/snapshot_compare.cc
  src/snapshot/snapshot_options.cc
  src/snapshot/snapshot_replay.cc
  src/snapshot/snapshot_report.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenario.cc)
# Includes are relative to the repository's root: "src/sim/simulator.h"
# (installed under include/safetrack/, so the same lines work there).
target_include_directories(safetrack_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/safetrack>)
target_compile_options(safetrack_core PRIVATE ${SAFETRACK_WARNINGS})
# Results depend on this flag (no fused multiply-add: the same bits on every
# CPU and the numpy-exact noise), so it is public: code that includes the
# core's inline functions compiles them the same way.
target_compile_options(safetrack_core PUBLIC -ffp-contract=off)
find_package(Threads REQUIRED)
# Public: the libraries whose headers the core's headers include.
target_link_libraries(safetrack_core
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus Ceres::ceres
  PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)
set_target_properties(safetrack_core PROPERTIES EXPORT_NAME core)

# render/: everything that draws. It reads trajectory records from the core;
# the core never includes it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-pdf
                  cairo-svg)
# HarfBuzz's subsetter cuts the font an SVG with text kept as text carries.
pkg_check_modules(HARFBUZZ_SUBSET REQUIRED IMPORTED_TARGET harfbuzz-subset)
find_package(Freetype REQUIRED)
find_package(GIF 5 REQUIRED)
find_package(PNG REQUIRED)
add_library(safetrack_render STATIC
  render/canvas/arena_grid.cc
  render/canvas/recording_renderer.cc
  render/canvas/scene.cc
  render/canvas/surface_grid.cc
  render/text/embedded_font.cc
  render/text/freetype_face.cc
  render/text/font_subset.cc
  render/text/text_metrics.cc
  render/cairo/cairo_canvas.cc
  render/cairo/cairo_renderer.cc
  render/cairo/cairo_vector_renderer.cc
  render/cairo/svg_document.cc
  render/codec/gif_encoder.cc
  render/codec/gif_reader.cc
  render/codec/palette.cc
  render/codec/png_io.cc
  render/animation/animation.cc
  render/animation/grid_animation.cc
  render/animation/animation_output.cc
  render/animation/frame_pipeline.cc
  render/animation/frame_scene.cc
  render/animation/frame_sink.cc
  render/animation/gif_sink.cc
  render/figures/figure_file.cc
  render/figures/run_figures.cc
  render/figures/run_figures_3d.cc
  render/figures/run_figures_common.cc
  render/figures/world_shapes.cc
  render/figures/run_figures_gpi.cc
  render/figures/run_figures_output.cc
  render/figures/sweep_figures.cc
  render/report/report_document.cc
  render/report/run_report.cc
  render/report/sweep_report_page.cc
  render/snapshot/snapshot_diff.cc
  render/snapshot/snapshot_image_files.cc
  render/snapshot/snapshot_overlay.cc
  render/snapshot/snapshot_page.cc)
target_include_directories(safetrack_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/safetrack>)
set_target_properties(safetrack_render PROPERTIES EXPORT_NAME render)
target_compile_options(safetrack_render PRIVATE ${SAFETRACK_WARNINGS})
target_compile_definitions(safetrack_render PRIVATE
  SAFETRACK_FONT_PATH="${CMAKE_CURRENT_SOURCE_DIR}/assets/fonts/DejaVuSans.ttf")
set_source_files_properties(render/text/embedded_font.cc PROPERTIES
  OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/fonts/DejaVuSans.ttf)
find_package(Threads REQUIRED)
# Cairo and FreeType types appear in render/'s headers; the codecs do not.
target_link_libraries(safetrack_render
  PUBLIC safetrack_core PkgConfig::CAIRO Freetype::Freetype
  PRIVATE GIF::GIF PNG::PNG PkgConfig::HARFBUZZ_SUBSET
          nlohmann_json::nlohmann_json Threads::Threads)

# The plotting layer (render/plot/): report figures, laid out in points.
target_sources(safetrack_render PRIVATE
  render/plot/plot_draw.cc
  render/plot/plot_layout.cc
  render/plot/plot_legend.cc
  render/plot/plot_ticks.cc)

# The OpenGL 3D view (render/gl/), a library of its own on top of render/:
# a context through OSMesa and/or EGL on Mesa's surfaceless platform,
# whichever pkg-config finds (at least one). GL functions are looked up
# through the context, so no GL library is linked. render/ reaches it only
# through the View3d interface (render/animation/view3d.h).
if(SAFETRACK_GL)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
    message(FATAL_ERROR "the OpenGL 3D view needs OSMesa (libosmesa6-dev) or "
                        "EGL (libegl-dev), which ./dev.sh installs; "
                        "-DSAFETRACK_GL=OFF builds safetrack without it")
  endif()
  add_library(safetrack_gl STATIC
    render/gl/gl_animation.cc
    render/gl/gl_camera.cc
    render/gl/gl_context.cc
    render/gl/gl_functions.cc
    render/gl/gl_mesh.cc
    render/gl/gl_renderer.cc
    render/gl/gl_scene.cc
    render/gl/gl_surface.cc
    render/gl/gl_view3d.cc)
  set_target_properties(safetrack_gl PROPERTIES EXPORT_NAME gl)
  target_compile_options(safetrack_gl PRIVATE ${SAFETRACK_WARNINGS})
  target_link_libraries(safetrack_gl PUBLIC safetrack_render
    PRIVATE Threads::Threads)
  if(OSMESA_FOUND)
    target_sources(safetrack_gl PRIVATE render/gl/gl_osmesa_context.cc)
    target_compile_definitions(safetrack_gl PUBLIC SAFETRACK_HAVE_OSMESA)
    # Headers only: libOSMesa is opened at run time (gl_osmesa_context.cc).
    target_include_directories(safetrack_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
    target_link_libraries(safetrack_gl PRIVATE ${CMAKE_DL_LIBS})
  endif()
  if(EGL_FOUND)
    target_sources(safetrack_gl PRIVATE render/gl/gl_egl_context.cc)
    target_compile_definitions(safetrack_gl PUBLIC SAFETRACK_HAVE_EGL)
    target_link_libraries(safetrack_gl PRIVATE PkgConfig::EGL)
  endif()
endif()

# The command line, once, for the program and for tests/'s build of it
# without OpenGL (safetrack_without_gl).
add_library(safetrack_cli OBJECT
  src/cli/common_flags.cc
  src/cli/flags.cc
  src/cli/gpi_command.cc
  src/cli/main.cc
  src/cli/render_command.cc
  src/cli/report_command.cc
  src/cli/run_command.cc
  src/cli/surface_command.cc
  src/cli/verify_command.cc
  src/cli/sweep_command.cc
  src/cli/snapshot_command.cc)
target_compile_definitions(safetrack_cli PRIVATE
  SAFETRACK_VERSION="${PROJECT_VERSION}")
target_compile_options(safetrack_cli PRIVATE ${SAFETRACK_WARNINGS})
target_link_libraries(safetrack_cli PUBLIC safetrack_core safetrack_render
  CLI11::CLI11)

# The Python module (python/): the compiled _safetrack beside the package's
# Python files in build/python/safetrack, so PYTHONPATH=build/python imports
# it. Built for Debian's python3 (which has python3-numpy) unless
# Python_EXECUTABLE names another; not in sanitizer or fuzzer builds (an
# instrumented extension cannot be loaded by an uninstrumented python).
option(SAFETRACK_PYTHON "Build the Python module (pybind11)" ON)
if(SAFETRACK_PYTHON AND NOT SAFETRACK_SANITIZE AND NOT SAFETRACK_FUZZ)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 REQUIRED CONFIG)
  # The module is a shared object: what it links must be position
  # independent.
  set_target_properties(safetrack_core safetrack_render PROPERTIES
    POSITION_INDEPENDENT_CODE ON)
  # NO_EXTRAS: no link-time optimization (slower to link, nothing to gain).
  pybind11_add_module(_safetrack MODULE NO_EXTRAS python/safetrack_module.cc)
  target_compile_options(_safetrack PRIVATE ${SAFETRACK_WARNINGS})
  target_link_libraries(_safetrack PRIVATE safetrack_core safetrack_render)
  if(SAFETRACK_GL)
    set_target_properties(safetrack_gl PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_link_libraries(_safetrack PRIVATE safetrack_gl)
    target_compile_definitions(_safetrack PRIVATE SAFETRACK_PYTHON_GL)
  endif()
  set(SAFETRACK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
  set_target_properties(_safetrack PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${SAFETRACK_PYTHON_DIR}/safetrack)
  # Copied at configure time, and again whenever it changes.
  set(SAFETRACK_PYTHON_FILES __init__.py env.py gpi.py pytest_plugin.py
      snapshot.py sweep.py py.typed)
  foreach(file ${SAFETRACK_PYTHON_FILES})
    configure_file(${PROJECT_SOURCE_DIR}/python/safetrack/${file}
                   ${SAFETRACK_PYTHON_DIR}/safetrack/${file} COPYONLY)
  endforeach()
  # cmake --install puts the package under the prefix, in the folder its
  # Python searches there (lib/python3.X/site-packages: ~/.local's for
  # --prefix ~/.local); an absolute path (the interpreter's own
  # site-packages, python3 -c 'import sysconfig;
  # print(sysconfig.get_paths()["platlib"])') installs it there instead.
  set(SAFETRACK_PYTHON_INSTALL_DIR
      "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
      CACHE STRING "Where cmake --install puts the Python package")
  install(TARGETS _safetrack
    LIBRARY DESTINATION ${SAFETRACK_PYTHON_INSTALL_DIR}/safetrack)
  list(TRANSFORM SAFETRACK_PYTHON_FILES
       PREPEND ${PROJECT_SOURCE_DIR}/python/safetrack/)
  install(FILES ${SAFETRACK_PYTHON_FILES}
    DESTINATION ${SAFETRACK_PYTHON_INSTALL_DIR}/safetrack)
endif()

if(SAFETRACK_UNITY_BUILD)
  set_target_properties(safetrack_core safetrack_render safetrack_cli
    PROPERTIES UNITY_BUILD ON)
  if(TARGET safetrack_gl)
    set_target_properties(safetrack_gl PROPERTIES UNITY_BUILD ON)
  endif()
endif()

add_executable(safetrack)
if(SAFETRACK_GL)
  target_sources(safetrack PRIVATE src/cli/view3d_gl.cc)
  target_link_libraries(safetrack PRIVATE safetrack_gl)
else()
  target_sources(safetrack PRIVATE src/cli/view3d_none.cc)
endif()
target_compile_options(safetrack PRIVATE ${SAFETRACK_WARNINGS})
target_link_libraries(safetrack PRIVATE safetrack_cli)

# cmake --install: the binary, the two static libraries, their headers
# under include/safetrack/ (src/... and render/..., as they are included),
# and a package config: find_package(safetrack) gives safetrack::core,
# safetrack::render and, when built, safetrack::gl (tests/consumer is such a
# project).
install(TARGETS safetrack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(SAFETRACK_LIBRARIES safetrack_core safetrack_render)
set(SAFETRACK_HEADERS_EXCLUDED PATTERN "cli" EXCLUDE)
if(SAFETRACK_GL)
  list(APPEND SAFETRACK_LIBRARIES safetrack_gl)
else()
  list(APPEND SAFETRACK_HEADERS_EXCLUDED PATTERN "gl" EXCLUDE)
endif()
install(TARGETS ${SAFETRACK_LIBRARIES} EXPORT safetrackTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(tree src render)
  install(DIRECTORY ${tree}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/safetrack/${tree}
    FILES_MATCHING PATTERN "*.h" ${SAFETRACK_HEADERS_EXCLUDED})
endforeach()
set(SAFETRACK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/safetrack)
install(EXPORT safetrackTargets NAMESPACE safetrack::
  DESTINATION ${SAFETRACK_CMAKE_DIR})
include(CMakePackageConfigHelpers)
set(SAFETRACK_CONFIG_HAVE_GL ${SAFETRACK_GL})
if(SAFETRACK_GL AND EGL_FOUND)
  set(SAFETRACK_CONFIG_HAVE_EGL TRUE)
else()
  set(SAFETRACK_CONFIG_HAVE_EGL FALSE)
endif()
configure_package_config_file(assets/cmake/safetrackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/safetrackConfig.cmake
  INSTALL_DESTINATION ${SAFETRACK_CMAKE_DIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/safetrackConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/safetrackConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/safetrackConfigVersion.cmake
  DESTINATION ${SAFETRACK_CMAKE_DIR})

if(SAFETRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SAFETRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
